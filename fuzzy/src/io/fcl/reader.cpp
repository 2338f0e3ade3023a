/// \file io/fcl/reader.cpp
/// IEC 61131-7 Fuzzy Control Language (docs/formats-fcl.md): a reader for the standard, fuzzylite
/// 6.0's dialect (its FclImporter and FclExporter) and jFuzzyLogic's (jfuzzylogic.cpp); a writer.
///
/// Reading: one lexer over the whole text (keywords case-insensitive, names case-sensitive;
/// comments `//`, `#`, `(* *)`, `/* */` and fuzzylite's `%` lines), one recursive-descent pass over the
/// blocks recording every position, then the rules. Each rule is translated token by token into
/// the native rule language (`NOT (a IS b)` and `NOT a IS b` become `a is not b`, `,` between
/// conclusions becomes `and`) and parsed with fuzzy::parse_rules, given a fuzzy::RulePlacement that
/// maps each piece of the translation to the FCL token it came from (rules.cpp), so that the
/// parser's errors carry the .fcl line and column.
///
/// Writing: standard FCL where the standard has the construct, fuzzylite's dialect otherwise;
/// numbers shortest round-trip; a fuzzy::Error for what neither can express.
#include "reader.hpp"
#include "../decode.hpp"

namespace fuzzy {
namespace {

using namespace fcl_format;  // NOLINT(google-build-using-namespace)

// ------------------------------------------------------------------------------------------------
// Reader

class Reader {
 public:
  Reader(std::string_view text, const std::string& file, bool compat)
      : file_(file), lex_(text, file), compat_(compat) {}

  EngineSpec run() {
    Token t = lex_.next();
    if (t.kind == Token::Kind::end) lex_.fail(t, "empty file: expected FUNCTION_BLOCK");
    if (!t.is("FUNCTION_BLOCK")) {
      lex_.fail(t,
                "expected FUNCTION_BLOCK at the start of the file, found " + describe(t) +
                    (t.kind == Token::Kind::word ? suggest(t.text, std::vector<std::string>{"FUNCTION_BLOCK"})
                                                 : ""));
    }
    const Token start = t;
    {
      const auto [raw, where] = lex_.raw_to_end_of_statement();
      spec_.name = raw.empty() ? std::filesystem::path(file_).stem().string() : std::string(raw);
      if (spec_.name.empty()) spec_.name = "engine";
      optional_semicolon();
    }
    for (;;) {
      t = lex_.next();
      if (t.kind == Token::Kind::end) {
        lex_.fail(t, "missing END_FUNCTION_BLOCK (the file ends inside the FUNCTION_BLOCK of line " +
                         std::to_string(start.line) + ")");
      }
      if (t.is("END_FUNCTION_BLOCK")) break;
      if (t.is("VAR_INPUT") || t.is("VAR_OUTPUT")) {
        read_declarations(t);
      } else if (t.is("FUZZIFY")) {
        read_fuzzify(t);
      } else if (t.is("DEFUZZIFY")) {
        read_defuzzify(t);
      } else if (t.is("RULEBLOCK")) {
        read_ruleblock(t);
      } else if (t.is("VAR")) {
        lex_.fail(t,
                  "VAR blocks (internal variables) are not supported: declare VAR_INPUT and VAR_OUTPUT only");
      } else if (t.is("OPTION")) {
        lex_.fail(t, "OPTION blocks (manufacturer-specific settings) are not supported");
      } else {
        std::vector<std::string> known(std::begin(block_keywords), std::end(block_keywords));
        lex_.fail(t,
                  "expected a block (VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK) or "
                  "END_FUNCTION_BLOCK, found " +
                      describe(t) + (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
      }
    }
    optional_semicolon();
    if (const Token extra = lex_.next(); extra.kind != Token::Kind::end) {
      lex_.fail(extra, "unexpected " + describe(extra) +
                           " after END_FUNCTION_BLOCK (a file holds one function block)");
    }
    finish();
    return std::move(spec_);
  }

 private:
  // ---------------------------------------------------------------------------- small parsers

  Token expect_symbol(std::string_view s, std::string_view after_what) {
    const Token t = lex_.next();
    if (!t.sym(s)) {
      lex_.fail(t, "expected '" + std::string(s) + "' " + std::string(after_what) + ", found " + describe(t));
    }
    return t;
  }

  Token expect_name(std::string_view what) {
    const Token t = lex_.next();
    if (t.kind != Token::Kind::word) lex_.fail(t, "expected " + std::string(what) + ", found " + describe(t));
    return t;
  }

  double expect_number(std::string_view what, bool nan_allowed = false) {
    const Token t = lex_.next();
    double v = 0.0;
    const lex::Number n = t.kind == Token::Kind::number || t.kind == Token::Kind::word ? lex::number(t.text, v)
                                                                                      : lex::Number::invalid;
    if (n == lex::Number::out_of_range)
      lex_.fail(t, std::string(what) + ": " + out_of_range_message(t.text));
    if (n != lex::Number::ok) lex_.fail(t, "expected " + std::string(what) + " (a number), found " + describe(t));
    if (std::isnan(v) && !nan_allowed) lex_.fail(t, "NaN is not allowed as " + std::string(what));
    return v;
  }

  void optional_semicolon() {
    if (lex_.peek().sym(";")) lex_.next();
  }

  /// A statement ends with ';' or, as fuzzylite writes rules and reads everything, at the end of
  /// its line.
  void end_statement(const Token& last, std::string_view what) {
    const Token t = lex_.peek();
    if (t.sym(";")) {
      lex_.next();
      return;
    }
    if (t.kind != Token::Kind::end && t.line == last.line) {
      lex_.fail(t, "expected ';' after " + std::string(what) + ", found " + describe(t));
    }
  }

  // The last token read, for end_statement (tokens are values; this keeps the code short).
  Token last_ = {};
  Token next_tracked() { return last_ = lex_.next(); }

  template <class E, std::size_t N>
  std::optional<E> read_named(const names::Row<E> (&table)[N], std::string_view keyword, std::string_view kind) {
    expect_symbol(":", "after " + std::string(keyword));
    const Token t = next_tracked();
    if (t.is("NONE")) return std::nullopt;
    if (t.kind == Token::Kind::word) {
      for (const names::Row<E>& n : table)
        if (iequal(n.fcl, t.text) || iequal(n.fll, t.text)) return n.value;
      if (const std::optional<E> j = jfl_name(static_cast<const E*>(nullptr), t.text)) {
        jfl();
        return *j;
      }
      if (t.is("COGF"))
        lex_.fail(t, "METHOD : COGF (jFuzzyLogic's centre of gravity of FUNCTION terms) is not supported");
    }
    lex_.fail(t, "unknown " + std::string(kind) + " " + describe(t) + " in " + std::string(keyword) +
                     (t.kind == Token::Kind::word ? suggest(t.text, names_of(table)) : ""));
  }

  void once(std::map<std::string, Token>& seen, const Token& key, const std::string& where) {
    const std::string k = lowercase(key.text);
    if (const auto it = seen.find(k); it != seen.end())
      lex_.fail(key, "duplicate " + std::string(key.text) + " in " + where + first_at(it->second));
    seen.emplace(k, key);
  }

  std::vector<std::string> declared_names() const {
    std::vector<std::string> out;
    for (const auto& [name, d] : declared_) out.push_back(name);
    return out;
  }

  // ---------------------------------------------------------------------------- blocks

  void read_declarations(const Token& opener) {
    const bool output = opener.is("VAR_OUTPUT");
    for (;;) {
      Token t = lex_.next();
      if (t.kind == Token::Kind::end) {
        lex_.fail(t, "missing END_VAR (the file ends inside the " + std::string(opener.text) + " of line " +
                         std::to_string(opener.line) + ")");
      }
      if (t.is("END_VAR")) {
        optional_semicolon();
        return;
      }
      if (is_block_keyword(t)) lex_.fail(t, "missing END_VAR before " + describe(t));
      std::vector<Token> names;
      for (;;) {
        if (t.kind != Token::Kind::word) lex_.fail(t, "expected a variable name, found " + describe(t));
        if (!is_identifier(t.text)) lex_.fail(t, "variable name " + describe(t) + " is not an identifier");
        names.push_back(t);
        const Token sep = lex_.next();
        if (sep.sym(":")) break;
        if (!sep.sym(","))
          lex_.fail(sep, "expected ':' and the type after " + describe(t) + ", found " + describe(sep));
        t = lex_.next();
      }
      const Token type = next_tracked();
      if (!type.is("REAL") && !type.is("LREAL")) {
        lex_.fail(type, "unsupported type " + describe(type) + " (fuzzy variables are REAL)");
      }
      end_statement(type, "the declaration");
      std::optional<std::pair<double, double>> range;
      Token range_key;
      if (lex_.peek().is("RANGE")) {  // jFuzzyLogic's var_def: x : REAL; RANGE := (a .. b);
        jfl();
        range_key = lex_.next();
        std::map<std::string, Token> once_here;
        Span span;
        read_range(span, once_here, range_key, "'" + std::string(names.back().text) + "'");
        range = std::make_pair(span.min, span.max);
      }
      for (const Token& n : names) {
        const std::string name(n.text);
        if (const auto it = declared_.find(name); it != declared_.end())
          lex_.fail(n, "variable '" + name + "' is declared twice" + first_at(it->second.name));
        DeclaredVariable d;
        d.output = output;
        d.name = n;
        d.range = range;
        d.range_key = range_key;
        if (output) {
          d.index = spec_.outputs.size();
          OutputVariable v;
          v.name = name;
          v.where = lex_.at(n);
          v.default_value = std::numeric_limits<double>::quiet_NaN();  // fuzzylite's default
          spec_.outputs.push_back(std::move(v));
        } else {
          d.index = spec_.inputs.size();
          InputVariable v;
          v.name = name;
          v.where = lex_.at(n);
          spec_.inputs.push_back(std::move(v));
        }
        declared_.emplace(name, d);
      }
    }
  }

  DeclaredVariable& variable_of_block(const Token& opener, bool output) {
    const Token n = expect_name(output ? "the name of an output variable" : "the name of an input variable");
    const auto it = declared_.find(std::string(n.text));
    const char* const decl = output ? "VAR_OUTPUT" : "VAR_INPUT";
    if (it == declared_.end()) {
      lex_.fail(n, "variable '" + std::string(n.text) + "' of " + std::string(opener.text) +
                       " is not declared in " + decl + suggest(n.text, declared_names()));
    }
    DeclaredVariable& d = it->second;
    if (d.output != output) {
      lex_.fail(n, std::string(n.text.data(), n.text.size()) + " is declared in " +
                       (d.output ? "VAR_OUTPUT" : "VAR_INPUT") + " (line " + std::to_string(d.name.line) +
                       "): use " + (d.output ? "DEFUZZIFY" : "FUZZIFY"));
    }
    if (d.block) {
      lex_.fail(n, "duplicate " + std::string(opener.text) + " block for '" + std::string(n.text) + "'" +
                       first_at(*d.block));
    }
    d.block = n;
    return d;
  }

  template <class Var>
  void read_range(Var& v, std::map<std::string, Token>& seen, const Token& key, const std::string& where) {
    once(seen, key, where);
    if (lex_.peek().sym(":=")) lex_.next();
    const Token open = expect_symbol("(", "after RANGE :=");
    const Token lo_token = lex_.peek();
    const double lo = expect_number("the lower end of the range");
    expect_symbol("..", "between the ends of the range");
    const double hi = expect_number("the upper end of the range");
    const Token close = expect_symbol(")", "after the range");
    if (!std::isfinite(lo) || !std::isfinite(hi))
      lex_.fail(lo_token, "the range of " + where + " must be finite");
    if (lo == hi) lex_.fail(open, "empty range of " + where + ": both ends are " + format_number(lo));
    if (lo > hi) {
      lex_.fail(open,
                "inverted range of " + where + ": " + format_number(lo) + " is above " + format_number(hi));
    }
    v.min = lo;
    v.max = hi;
    end_statement(close, "RANGE");
  }

  /// TERM name := membership ;
  Term read_term(const std::vector<Term>& terms, const std::string& owner, bool output) {
    const Token n = expect_name("a term name");
    if (!is_identifier(n.text)) lex_.fail(n, "term name " + describe(n) + " is not an identifier");
    for (const Term& t : terms) {
      if (t.name == n.text) {
        lex_.fail(n, "duplicate term '" + t.name + "' in " + owner + " (first at line " +
                         std::to_string(t.where.line) + ")");
      }
    }
    expect_symbol(":=", "after the term name");
    Term term;
    term.name = std::string(n.text);
    term.where = lex_.at(n);
    const std::string who = "term '" + term.name + "' of " + owner;
    const Token first = lex_.peek();
    auto make = [&](std::string_view type, const std::vector<double>& params, const Token& at) {
      try {
        term.mf = make_membership(type, params);
      } catch (const Error& e) {
        lex_.fail(at, who + ": " + e.message());
      }
    };
    if (first.kind == Token::Kind::number) {  // a singleton
      const double v = expect_number("the singleton's value");
      if (!std::isfinite(v)) lex_.fail(first, who + ": the singleton's value must be finite");
      term.mf = Singleton{v};
      end_statement(first, "the term");
      return term;
    }
    if (first.sym("(")) {  // the standard's points (x, y) (x, y) ...
      std::vector<double> params;
      Token close;
      while (lex_.peek().sym("(")) {
        lex_.next();
        params.push_back(expect_number("the x of a point"));
        expect_symbol(",", "between the x and y of a point");
        params.push_back(expect_number("the y of a point"));
        close = expect_symbol(")", "after a point");
      }
      make("points", params, first);
      end_statement(close, "the points");
      return term;
    }
    if (first.kind != Token::Kind::word) {
      lex_.fail(first,
                "expected a membership function (a number, points '(x, y) ...' or a type such as "
                "Triangle), found " +
                    describe(first));
    }
    lex_.next();
    if (const JflTerm* j = find_jfl_term(first.text, compat_)) {
      jfl();
      read_jfl_term(*j, first, who);
      term.mf = jfl_term_;
      return term;
    }
    const TermClass* cls = find_term_class(first.text);
    if (!cls) {
      std::vector<std::string> known;
      for (const TermClass& c : term_classes) known.emplace_back(c.fcl);
      lex_.fail(first, "unknown membership function type '" + std::string(first.text) + "'" +
                           suggest(first.text, known));
    }
    if (cls->ours == "function" || cls->ours == "linear") {
      if (!output) {
        lex_.fail(first, who + ": " + std::string(cls->fcl) +
                             " terms are Takagi-Sugeno conclusions and belong to outputs (DEFUZZIFY)");
      }
    }
    if (cls->ours == "function") {
      const auto [formula, at] = lex_.raw_to_end_of_statement();
      if (formula.empty()) lex_.fail(at, who + ": Function needs a formula");
      term.mf = Function{std::string(formula)};
      end_statement(at, "the formula");
      return term;
    }
    std::vector<double> params;
    std::vector<Token> at;
    Token last = first;
    for (;;) {
      const Token t = lex_.peek();
      if (t.sym(";") || t.kind == Token::Kind::end || t.line != first.line) break;
      const double v = expect_number("a parameter of " + std::string(cls->fcl), true);
      if (std::isnan(v)) lex_.fail(t, who + ": NaN is not allowed as a parameter");
      params.push_back(v);
      at.push_back(t);
      last = t;
    }
    end_statement(last, "the parameters");
    // fuzzylite's optional trailing height: only 1 is representable.
    const bool has_height = (cls->count >= 0 && params.size() == static_cast<std::size_t>(cls->count) + 1 &&
                             cls->ours != "singleton") ||
                            (cls->ours == "points" && params.size() % 2 == 1 && params.size() > 1);
    if (has_height) {
      if (params.back() != 1.0) {
        lex_.fail(at.back(),
                  who + ": a height other than 1 (" + format_number(params.back()) + ") is not supported");
      }
      params.pop_back();
    }
    if (cls->count >= 0 && params.size() != static_cast<std::size_t>(cls->count)) {
      lex_.fail(first, who + ": " + std::string(cls->fcl) + " takes " + std::to_string(cls->count) +
                           " parameters (" + std::string(cls->params) + ")" +
                           (cls->ours == "singleton" ? "" : " and an optional height") + ", found " +
                           std::to_string(params.size()));
    }
    if (cls->ours == "linear" && params.size() != spec_.inputs.size() + 1) {
      lex_.fail(first, who + ": Linear takes one coefficient per input and a constant (" +
                           std::to_string(spec_.inputs.size() + 1) + " numbers for the " +
                           std::to_string(spec_.inputs.size()) + " inputs declared), found " +
                           std::to_string(params.size()));
    }
    make(cls->ours, params, first);
    return term;
  }

  /// jFuzzyLogic's membership keyword and its parameters (numbers, over any lines; SINGLETONS:
  /// points), into jfl_term_.
  void read_jfl_term(const JflTerm& j, const Token& first, const std::string& who) {
    std::vector<double> params;
    Token last = first;
    for (int i = 0; j.count < 0 ? lex_.peek().sym("(") : i < j.count; ++i) {
      if (j.count < 0) {
        lex_.next();
        params.push_back(expect_number("the x of a point"));
        expect_symbol(",", "between the x and y of a point");
      }
      const Token t = lex_.peek();
      if (double v = 0.0; t.kind == Token::Kind::word && !parse_number(t.text, v)) {
        lex_.fail(t, who + ": a parameter naming a variable ('" + std::string(t.text) +
                         "', jFuzzyLogic's) is not supported; write a number");
      }
      if (t.kind != Token::Kind::number && t.kind != Token::Kind::word) {
        lex_.fail(t, who + ": " + std::string(j.keyword) + " takes " + std::to_string(j.count) + " parameters (" +
                         std::string(j.params) + "), found " + describe(t));
      }
      params.push_back(expect_number("a parameter of " + std::string(j.keyword)));
      last = j.count < 0 ? expect_symbol(")", "after a point") : t;
    }
    if (params.empty()) lex_.fail(first, who + ": SINGLETONS needs points (x, y)");
    try {
      jfl_term_ = jfl_membership(j, params);
    } catch (const Error& e) {
      lex_.fail(first, who + ": " + e.message());
    }
    end_statement(last, "the parameters");
  }

  void jfl() { spec_.dialect = "jFuzzyLogic FCL"; }

  void read_enabled() {
    expect_symbol(":", "after ENABLED");
    const Token t = next_tracked();
    if (t.is("FALSE")) lex_.fail(t, "disabled elements (ENABLED : FALSE) are not supported");
    if (!t.is("TRUE")) lex_.fail(t, "expected TRUE or FALSE after ENABLED :, found " + describe(t));
    end_statement(t, "ENABLED");
  }

  /// LOCK : PREVIOUS | RANGE (fuzzylite's). Returns {previous, range}.
  std::pair<bool, bool> read_lock(bool output) {
    expect_symbol(":", "after LOCK");
    bool previous = false, range = false;
    for (;;) {
      const Token t = next_tracked();
      if (t.is("RANGE")) {
        range = true;
      } else if (t.is("PREVIOUS") && output) {
        previous = true;
      } else if (t.is("PREVIOUS")) {
        lex_.fail(t, "LOCK : PREVIOUS applies to outputs (an input's lock is RANGE)");
      } else {
        lex_.fail(t, std::string("expected ") + (output ? "PREVIOUS or RANGE" : "RANGE") +
                         " after LOCK :, found " + describe(t));
      }
      if (!lex_.peek().sym("|")) break;
      lex_.next();
    }
    end_statement(last_, "LOCK");
    return {previous, range};
  }

  void read_fuzzify(const Token& opener) {
    DeclaredVariable& d = variable_of_block(opener, false);
    InputVariable& v = spec_.inputs[d.index];
    v.where = lex_.at(*d.block);
    const std::string where = "input '" + v.name + "'";
    std::map<std::string, Token> seen;
    declared_range(d, v, seen);
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Token::Kind::end || is_block_keyword(t)) {
        lex_.fail(t, "missing END_FUZZIFY of '" + v.name + "' (FUZZIFY at line " +
                         std::to_string(opener.line) + ") before " + describe(t));
      }
      if (t.is("END_FUZZIFY")) break;
      if (t.is("RANGE")) {
        read_range(v, seen, t, where);
      } else if (t.is("TERM")) {
        v.terms.push_back(read_term(v.terms, where, false));
      } else if (t.is("LOCK")) {
        once(seen, t, where);
        read_lock(false);
        v.out_of_range = OutOfRange::clamp;
      } else if (t.is("ENABLED")) {
        once(seen, t, where);
        read_enabled();
      } else {
        lex_.fail(t,
                  "unexpected " + describe(t) + " in FUZZIFY (expected RANGE, TERM, LOCK or END_FUZZIFY)" +
                      (t.kind == Token::Kind::word
                           ? suggest(t.text, std::vector<std::string>{"RANGE", "TERM", "LOCK", "END_FUZZIFY"})
                           : ""));
      }
    }
    optional_semicolon();
    finish_variable(v, seen, opener, where);
  }

  void read_defuzzify(const Token& opener) {
    DeclaredVariable& d = variable_of_block(opener, true);
    OutputVariable& v = spec_.outputs[d.index];
    v.where = lex_.at(*d.block);
    const std::string where = "output '" + v.name + "'";
    std::map<std::string, Token> seen;
    declared_range(d, v, seen);
    bool have_method = false;
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Token::Kind::end || is_block_keyword(t)) {
        lex_.fail(t, "missing END_DEFUZZIFY of '" + v.name + "' (DEFUZZIFY at line " +
                         std::to_string(opener.line) + ") before " + describe(t));
      }
      if (t.is("END_DEFUZZIFY")) break;
      if (t.is("RANGE")) {
        read_range(v, seen, t, where);
      } else if (t.is("TERM")) {
        v.terms.push_back(read_term(v.terms, where, true));
      } else if (t.is("METHOD")) {
        once(seen, t, where);
        const std::optional<Defuzzifier> m = read_named(names::defuzzifiers, "METHOD", "defuzzification method");
        if (!m) lex_.fail(last_, "an output needs a defuzzification METHOD (NONE given)");
        v.defuzzifier = *m;
        have_method = true;
        end_statement(last_, "METHOD");
      } else if (t.is("ACCU")) {
        once(seen, t, where);
        v.aggregation = read_named(names::snorms, "ACCU", "accumulation method");
        output_accu_.emplace(d.index, t);
        jfl_context_.accumulated.insert(d.index);
        end_statement(last_, "ACCU");
      } else if (t.is("DEFAULT")) {
        once(seen, t, where);
        read_default(v);
      } else if (t.is("LOCK")) {
        once(seen, t, where);
        const auto [previous, range] = read_lock(true);
        v.lock_previous = previous;  // fuzzylite: LOCK sets both flags
        v.lock_range = range;
      } else if (t.is("ENABLED")) {
        once(seen, t, where);
        read_enabled();
      } else {
        const std::vector<std::string> known{"RANGE",   "TERM", "METHOD",       "ACCU",
                                             "DEFAULT", "LOCK", "END_DEFUZZIFY"};
        lex_.fail(t,
                  "unexpected " + describe(t) +
                      " in DEFUZZIFY (expected RANGE, TERM, METHOD, ACCU, DEFAULT, LOCK or END_DEFUZZIFY)" +
                      (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
      }
    }
    optional_semicolon();
    if (!have_method) {  // jFuzzyLogic's default (FunctionBlock.fclTreeDefuzzify); the standard names one
      jfl();
      v.defuzzifier = Defuzzifier::centroid;
      spec_.notes.push_back({"output '" + v.name + "' names no METHOD: COG, jFuzzyLogic's default", lex_.at(*d.block)});
    }
    finish_variable(v, seen, opener, where);
    v.resolution = is_integral(v.defuzzifier) ? fuzzylite_resolution : 0;
  }

  template <class Var>
  void declared_range(const DeclaredVariable& d, Var& v, std::map<std::string, Token>& seen) {
    if (!d.range) return;
    std::tie(v.min, v.max) = *d.range;
    seen.emplace("range", d.range_key);
  }

  /// DEFAULT := value [| NC]  or the standard's DEFAULT := NC.
  void read_default(OutputVariable& v) {
    expect_symbol(":=", "after DEFAULT");
    Token t = next_tracked();
    bool nc = false;
    if (t.is("NC")) {
      nc = true;
      v.default_value = std::numeric_limits<double>::quiet_NaN();
    } else {
      double value = 0.0;
      if ((t.kind != Token::Kind::number && t.kind != Token::Kind::word) || !parse_number(t.text, value))
        lex_.fail(t, "expected the default value (a number, nan or NC), found " + describe(t));
      if (std::isinf(value)) lex_.fail(t, "the default value must be finite or nan");
      v.default_value = value;
      if (lex_.peek().sym("|")) {
        lex_.next();
        t = next_tracked();
        if (!t.is("NC")) lex_.fail(t, "expected NC after '|', found " + describe(t));
        nc = true;
      }
    }
    v.lock_previous = v.lock_previous || nc;
    end_statement(last_, "DEFAULT");
  }

  template <class Var>
  void finish_variable(Var& v, const std::map<std::string, Token>& seen, const Token& opener,
                       const std::string& where) {
    if (v.terms.empty()) lex_.fail(opener, where + " has no terms (add TERM name := ...;)");
    if (seen.count("range") == 0) {
      // The standard makes RANGE optional: the span of the terms' points and singletons, as other
      // FCL tools do; in jFuzzyLogic's files, the span it estimates for each term (jfl_universe);
      // fuzzylite's named forms need an explicit RANGE.
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Term& t : v.terms) {
        const bool plain = std::holds_alternative<PiecewiseLinear>(t.mf) || std::holds_alternative<Singleton>(t.mf);
        if (const auto u = plain || !spec_.dialect.empty() ? jfl_universe(t.mf) : std::nullopt) {
          lo = std::min(lo, u->first), hi = std::max(hi, u->second);
        } else {
          lex_.fail(opener, where +
                                " has no RANGE (required when terms are not points or singletons: "
                                "RANGE := (min .. max);)");
        }
      }
      if (!(lo < hi)) lex_.fail(opener, where + " has no RANGE and its terms span no interval");
      v.min = lo;
      v.max = hi;
    }
    try {
      validate(v);
    } catch (const Error& e) {
      if (e.location()) throw;
      throw Error(e.message(), v.where);
    }
  }

  void read_ruleblock(const Token& opener) {
    RuleBlock block;
    block.where = lex_.at(opener);
    if (const Token n = lex_.peek(); n.kind == Token::Kind::word && n.line == opener.line && !is_setting(n)) {
      lex_.next();
      block.name = std::string(n.text);
    }
    optional_semicolon();
    const std::size_t index = spec_.blocks.size();
    const std::string where = block.name.empty() ? "RULEBLOCK" : "RULEBLOCK '" + block.name + "'";
    std::map<std::string, Token> seen;
    std::map<long long, Token> numbers;
    BlockOps ops;
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Token::Kind::end || is_block_keyword(t)) {
        lex_.fail(t, "missing END_RULEBLOCK (RULEBLOCK at line " + std::to_string(opener.line) + ") before " +
                         describe(t));
      }
      if (t.is("END_RULEBLOCK")) break;
      if (t.is("AND")) {
        once(seen, t, where);
        block.conjunction = read_named(names::tnorms, "AND", "t-norm");
        if (block.conjunction) ops = {true, true, lex_.at(t)};
        end_statement(last_, "AND");
      } else if (t.is("OR")) {
        once(seen, t, where);
        block.disjunction = read_named(names::snorms, "OR", "s-norm");
        if (block.disjunction) ops = {true, false, lex_.at(t)};
        end_statement(last_, "OR");
      } else if (t.is("ACT")) {
        once(seen, t, where);
        block.implication = read_named(names::tnorms, "ACT", "activation method");
        end_statement(last_, "ACT");
      } else if (t.is("ACCU")) {  // the standard's place for it; ours is per output
        once(seen, t, where);
        const std::optional<SNorm> s = read_named(names::snorms, "ACCU", "accumulation method");
        if (s) block_accu_.push_back({index, *s, t});
        end_statement(last_, "ACCU");
      } else if (t.is("ENABLED")) {
        once(seen, t, where);
        read_enabled();
      } else if (t.is("RULE")) {
        const Token num = lex_.next();
        if (num.kind == Token::Kind::word && lex_.peek().sym(":")) {  // jFuzzyLogic's rule_name : ID
          jfl();
          lex_.next();
          read_rule(t, index);
          continue;
        }
        long long n = 0;
        const auto [ptr, ec] = std::from_chars(num.text.data(), num.text.data() + num.text.size(), n);
        if (num.kind != Token::Kind::number || ec != std::errc() ||
            ptr != num.text.data() + num.text.size() || n < 0)
          lex_.fail(num, "expected the rule's number after RULE, found " + describe(num));
        if (const auto it = numbers.find(n); it != numbers.end() && spec_.dialect.empty() && !compat_)
          lex_.fail(num,
                    "duplicate rule number " + std::to_string(n) + " in " + where + first_at(it->second));
        numbers.emplace(n, num);
        expect_symbol(":", "after the rule's number");
        read_rule(t, index);
      } else {
        const std::vector<std::string> known{"AND", "OR", "ACT", "ACCU", "RULE", "END_RULEBLOCK"};
        lex_.fail(t, "unexpected " + describe(t) +
                         " in RULEBLOCK (expected AND, OR, ACT, ACCU, RULE or END_RULEBLOCK)" +
                         (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
      }
    }
    optional_semicolon();
    spec_.blocks.push_back(std::move(block));
    jfl_context_.block_ops.push_back(ops);
  }

  /// A word that starts a RULEBLOCK setting rather than naming the block ("RULEBLOCK" alone on its
  /// line is followed by them in fuzzylite's files).
  bool is_setting(const Token& t) {
    return t.is("AND") || t.is("OR") || t.is("ACT") || t.is("ACCU") || t.is("RULE") ||
           t.is("END_RULEBLOCK") || t.is("ENABLED");
  }

  /// The rule's tokens: to ';' or to the end of the line, continuing on the next line when the line
  /// ends inside the rule (after a connective, IS, a hedge, THEN, WITH, '(' or ',', or inside
  /// parentheses).
  void read_rule(const Token& keyword, std::size_t block) {
    PendingRule r;
    r.block = block;
    r.keyword = keyword;
    int depth = 0;
    for (;;) {
      const Token t = lex_.peek();
      if (t.kind == Token::Kind::end) break;
      if (t.sym(";")) {
        lex_.next();
        break;
      }
      if (!r.tokens.empty() && t.line != r.tokens.back().line) {
        const Token& b = r.tokens.back();
        const bool open =
            depth > 0 || b.sym("(") || b.sym(",") ||
            (b.kind == Token::Kind::word &&
             (b.is("IF") || b.is("THEN") || b.is("AND") || b.is("OR") || b.is("IS") || b.is("NOT") ||
              b.is("WITH") || b.is("VERY") || b.is("SOMEWHAT") || b.is("EXTREMELY") || b.is("SELDOM")));
        // a line that starts with THEN, AND, OR or WITH continues the rule (jFuzzyLogic's rules end at ';')
        const bool continues = t.is("THEN") || t.is("AND") || t.is("OR") || t.is("WITH");
        if ((!open && !continues) || t.is("RULE") || t.is("END_RULEBLOCK") || is_block_keyword(t)) break;
        if (t.kind == Token::Kind::word) {  // "AND : MIN" on the next line is a setting, not a continuation
          const Token n = peek_second();
          if (n.sym(":")) break;
        }
      }
      if (t.kind == Token::Kind::symbol && !t.sym("(") && !t.sym(")") && !t.sym(",")) {
        lex_.fail(t, "unexpected " + describe(t) + " in a rule");
      }
      if (r.tokens.empty() && t.line != keyword.line && (t.is("RULE") || t.is("END_RULEBLOCK"))) break;
      if (t.sym("(")) ++depth;
      if (t.sym(")")) --depth;
      r.tokens.push_back(lex_.next());
    }
    if (r.tokens.empty()) throw Error("empty rule: expected IF ... THEN ...", lex_.after(keyword));
    rules_.push_back(std::move(r));
  }

  Token peek_second() {
    // The lexer restores its state on peek; two-token lookahead by copying it.
    Lexer copy = lex_;
    copy.next();
    return copy.next();
  }

  // ---------------------------------------------------------------------------- rules

  void finish() {
    const DeclaredVariable* missing = nullptr;  // the first one declared
    for (const auto& [name, d] : declared_) {
      if (!d.block && (!missing || d.name.offset < missing->name.offset)) missing = &d;
    }
    if (missing) {
      lex_.fail(missing->name, std::string(missing->output ? "output" : "input") + " '" +
                                   std::string(missing->name.text) + "' has no " +
                                   (missing->output ? "DEFUZZIFY" : "FUZZIFY") + " block");
    }
    read_rules(lex_, rules_, spec_, compat_);
    apply_block_accumulation(lex_, block_accu_, output_accu_, spec_, jfl_context_.accumulated);
    complete_de_morgan(spec_);
    if (lex_.c_comment()) jfl();
    // What fuzzylite's import implies (docs/formats-fcl.md, "Semantics").
    spec_.out_of_range = OutOfRange::extrapolate;
    spec_.conclusion_hedges = ConclusionHedges::degree;
    spec_.sugeno = SugenoSemantics::rules;
    spec_.sources = {file_};
    jfl_readings(spec_, jfl_context_, compat_);
  }

  const std::string& file_;
  Lexer lex_;
  EngineSpec spec_;
  std::map<std::string, DeclaredVariable> declared_;
  std::map<std::size_t, Token> output_accu_;
  std::vector<BlockAccu> block_accu_;
  std::vector<PendingRule> rules_;
  bool compat_ = false;  ///< --compat jfuzzylogic: jFuzzyLogic's readings
  JflContext jfl_context_;
  Membership jfl_term_ = Singleton{0.0};
};

}  // namespace

EngineSpec read_fcl(std::string_view bytes, const std::string& file, const ReadOptions& options) {
  return detail::read_engine_text(bytes, file, options, [&](const std::string& text) {  // decode.hpp
    return Reader(text, file, options.compat == "jfuzzylogic").run();
  });
}

EngineSpec read_fcl_file(const std::string& path, const ReadOptions& options) {
  return read_fcl(read_text_file(path, "FCL file"), path, options);
}

}  // namespace fuzzy
