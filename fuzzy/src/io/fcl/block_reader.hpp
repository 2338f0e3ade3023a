#pragma once
// Private to the FCL reader: the reader of one FUNCTION_BLOCK, its steps in reader.cpp (the block
// and the file), variables.cpp (declarations, FUZZIFY, DEFUZZIFY), terms.cpp (TERM) and
// ruleblock.cpp (RULEBLOCK, the rules' tokens).
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reader.hpp"

namespace fuzzy::fcl_format {

/// Reads one FUNCTION_BLOCK, from the token after its keyword `start` to its END_FUNCTION_BLOCK,
/// into an EngineSpec (the blocks, then the rules once every variable is known).
class BlockReader {
 public:
  BlockReader(Lexer& lex, const std::string& file, bool compat) : file_(file), lex_(lex), compat_(compat) {}

  EngineSpec run(const Token& start);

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

  void read_declarations(const Token& opener);

  DeclaredVariable& variable_of_block(const Token& opener, bool output);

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
  Term read_term(const std::vector<Term>& terms, const std::string& owner, bool output);

  /// jFuzzyLogic's membership keyword and its parameters (numbers, over any lines; SINGLETONS:
  /// points), into jfl_term_.
  void read_jfl_term(const JflTerm& j, const Token& first, const std::string& who);
  Membership read_jfl_function(const std::string& who);

  void jfl() { spec_.dialect = "jFuzzyLogic FCL"; }

  void read_enabled();

  /// LOCK : PREVIOUS | RANGE (fuzzylite's). Returns {previous, range}.
  std::pair<bool, bool> read_lock(bool output);

  void read_fuzzify(const Token& opener);

  void read_defuzzify(const Token& opener);

  template <class Var>
  void declared_range(const DeclaredVariable& d, Var& v, std::map<std::string, Token>& seen) {
    if (!d.range) return;
    std::tie(v.min, v.max) = *d.range;
    seen.emplace("range", d.range_key);
  }

  /// DEFAULT := value [| NC]  or the standard's DEFAULT := NC.
  void read_default(OutputVariable& v);

  template <class Var>
  void finish_variable(Var& v, const std::map<std::string, Token>& seen, const Token& opener,
                       const std::string& where) {
    if (v.terms.empty()) lex_.fail(opener, where + " has no terms (add TERM name := ...;)");
    if (seen.count("range") == 0) {
      // The standard makes RANGE optional: the span of the terms' points and singletons, as other
      // FCL tools do; in jFuzzyLogic's files, the span it estimates for each term (jfl_universe);
      // fuzzylite's named forms need an explicit RANGE.
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      bool formulas = false;  // jFuzzyLogic's FUNCTION terms: their value is known only when evaluated
      for (const Term& t : v.terms) {
        if (std::holds_alternative<Function>(t.mf) && !spec_.dialect.empty()) {
          formulas = true;
          continue;
        }
        const bool plain = std::holds_alternative<PiecewiseLinear>(t.mf) || std::holds_alternative<Singleton>(t.mf);
        if (const auto u = plain || !spec_.dialect.empty() ? jfl_universe(t.mf) : std::nullopt) {
          lo = std::min(lo, u->first), hi = std::max(hi, u->second);
        } else {
          lex_.fail(opener, where +
                                " has no RANGE (required when terms are not points or singletons: "
                                "RANGE := (min .. max);)");
        }
      }
      if (formulas && !(lo < hi)) {
        // The weighted average of FUNCTION values does not use the range: a unit one, from the
        // other terms' lowest value if any.
        if (!std::isfinite(lo)) lo = 0.0;
        hi = lo + 1.0;
      }
      if (!(lo < hi)) lex_.fail(opener, where + " has no RANGE and its terms span no interval");
      v.min = lo;
      v.max = hi;
    }
    check_dsigm(v.terms, where, v.min, v.max, everywhere(v));
    try {
      validate(v);
    } catch (const Error& e) {
      if (e.location()) throw;
      throw Error(e.message(), v.where);
    }
  }

  /// Where a variable's terms are evaluated beyond its range: an input that is not clamped.
  static bool everywhere(const InputVariable& v) noexcept { return v.out_of_range != OutOfRange::clamp; }
  static bool everywhere(const OutputVariable&) noexcept { return false; }

  /// jFuzzyLogic's DSIGM terms of the variable just read (dsigm_) must equal their reading as the
  /// absolute difference on its domain (jfl_dsigm_exact); clears dsigm_.
  void check_dsigm(const std::vector<Term>& terms, const std::string& where, double lo, double hi, bool all);

  /// A term parameter that names a variable (jFuzzyLogic's Value of type VAR_REFERENCE) is refused
  /// at the name: `t` is a word that is not a number.
  void refuse_variable_parameter(const Token& t, const std::string& who);

  void read_ruleblock(const Token& opener);

  /// A word that starts a RULEBLOCK setting rather than naming the block ("RULEBLOCK" alone on its
  /// line is followed by them in fuzzylite's files).
  bool is_setting(const Token& t);

  /// The rule's tokens: to ';' or to the end of the line, continuing on the next line when the line
  /// ends inside the rule (after a connective, IS, a hedge, THEN, WITH, '(' or ',', or inside
  /// parentheses).
  void read_rule(const Token& keyword, std::size_t block);

  Token peek_second();

  // ---------------------------------------------------------------------------- rules

  void finish();

  const std::string& file_;
  Lexer& lex_;
  EngineSpec spec_;
  std::map<std::string, DeclaredVariable> declared_;
  std::map<std::size_t, Token> output_accu_;
  std::vector<BlockAccu> block_accu_;
  std::vector<PendingRule> rules_;
  bool compat_ = false;  ///< --compat jfuzzylogic: jFuzzyLogic's readings
  JflContext jfl_context_;
  Membership jfl_term_ = Singleton{0.0};
  std::map<std::string, Token> dsigm_;  ///< the DSIGM terms of the variable being read, by name
};

}  // namespace fuzzy::fcl_format
