/// \file io/fcl/variables.cpp
/// The FCL reader's variables (docs/formats-fcl.md): VAR_INPUT / VAR_OUTPUT declarations (with
/// jFuzzyLogic's RANGE after them), FUZZIFY and DEFUZZIFY blocks with their RANGE, METHOD, ACCU,
/// DEFAULT, LOCK and ENABLED statements.
#include "block_reader.hpp"

namespace fuzzy::fcl_format {

void BlockReader::read_declarations(const Token& opener) {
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

DeclaredVariable& BlockReader::variable_of_block(const Token& opener, bool output) {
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

void BlockReader::read_enabled() {
  expect_symbol(":", "after ENABLED");
  const Token t = next_tracked();
  if (t.is("FALSE")) lex_.fail(t, "disabled elements (ENABLED : FALSE) are not supported");
  if (!t.is("TRUE")) lex_.fail(t, "expected TRUE or FALSE after ENABLED :, found " + describe(t));
  end_statement(t, "ENABLED");
}

/// LOCK : PREVIOUS | RANGE (fuzzylite's). Returns {previous, range}.
std::pair<bool, bool> BlockReader::read_lock(bool output) {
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

void BlockReader::read_fuzzify(const Token& opener) {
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

void BlockReader::read_defuzzify(const Token& opener) {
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
      jfl_context_.defaulted.insert(d.index);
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

/// DEFAULT := value [| NC]  or the standard's DEFAULT := NC.
void BlockReader::read_default(OutputVariable& v) {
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

}  // namespace fuzzy::fcl_format
