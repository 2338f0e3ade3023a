/// \file io/fcl/terms.cpp
/// The FCL reader's TERM statements (docs/formats-fcl.md, "Terms" and "jFuzzyLogic's dialect"):
/// the standard's points and singletons, fuzzylite's named membership functions, jFuzzyLogic's
/// keywords.
#include "block_reader.hpp"
#include "../point_term.hpp"

namespace fuzzy::fcl_format {

/// TERM name := membership ;
Term BlockReader::read_term(const std::vector<Term>& terms, const std::string& owner, bool output) {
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
      refuse_variable_parameter(lex_.peek(), who);
      params.push_back(expect_number("the x of a point"));
      expect_symbol(",", "between the x and y of a point");
      refuse_variable_parameter(lex_.peek(), who);
      params.push_back(expect_number("the y of a point"));
      close = expect_symbol(")", "after a point");
    }
    if (params.size() == 2) {
      // One point (jFuzzyLogic's `(points)+`): MembershipFunctionPieceWiseLinear gives its y at
      // every x (y[0] up to x[0], y[n-1] beyond); the same function as two points at x.
      spec_.notes.push_back({who + " has one point: read as " + format_number(params[1]) +
                                 " everywhere, as jFuzzyLogic evaluates it (written as two points at x = " +
                                 format_number(params[0]) + ")",
                             lex_.at(first)});
      params.insert(params.end(), {params[0], params[1]});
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
  if (iequal(first.text, "FUNCTION") && (first.text != "Function" || compat_)) {
    // jFuzzyLogic's FUNCTION (fuzzylite's class is spelled exactly "Function")
    jfl();
    if (!output) lex_.fail(first, who + ": FUNCTION terms are singletons at a computed value and belong to outputs");
    term.mf = read_jfl_function(who);
    return term;
  }
  const TermClass* cls = find_term_class(first.text);
  if (!cls && declared_.count(std::string(first.text)) != 0) refuse_variable_parameter(first, who);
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
void BlockReader::read_jfl_term(const JflTerm& j, const Token& first, const std::string& who) {
  std::vector<double> params;
  Token last = first;
  for (int i = 0; j.count < 0 ? lex_.peek().sym("(") : i < j.count; ++i) {
    if (j.count < 0) {
      lex_.next();
      refuse_variable_parameter(lex_.peek(), who);
      params.push_back(expect_number("the x of a point"));
      expect_symbol(",", "between the x and y of a point");
    }
    const Token t = lex_.peek();
    refuse_variable_parameter(t, who);
    if (t.kind != Token::Kind::number && t.kind != Token::Kind::word) {
      lex_.fail(t, who + ": " + std::string(j.keyword) + " takes " + std::to_string(j.count) + " parameters (" +
                       std::string(j.params) + "), found " + describe(t));
    }
    params.push_back(expect_number("a parameter of " + std::string(j.keyword)));
    last = j.count < 0 ? expect_symbol(")", "after a point") : t;
  }
  if (params.empty()) lex_.fail(first, who + ": SINGLETONS needs points (x, y)");
  const std::string_view k = j.keyword;
  if (k == "TRIAN" || k == "TRAPE") {  // MembershipFunctionTriangular / Trapetzoidal at a point
    if (auto point = detail::point_term(params, k == "TRIAN" ? 3 : 4)) {
      jfl_term_ = *point;
      end_statement(last, "the parameters");
      return;
    }
  }
  if (k == "DSIGM") dsigm_.insert_or_assign(who, first);
  try {
    jfl_term_ = jfl_membership(j, params);
  } catch (const Error& e) {
    lex_.fail(first, who + ": " + e.message());
  }
  end_statement(last, "the parameters");
}

/// jFuzzyLogic's FUNCTION formula: the rest of the statement, translated (jfl_formula) over the
/// variables declared so far; errors at the formula's column.
Membership BlockReader::read_jfl_function(const std::string& who) {
  const auto [raw, at] = lex_.raw_to_end_of_statement();
  if (raw.empty()) lex_.fail(at, who + ": FUNCTION needs a formula");
  std::vector<std::string> variables;
  for (const InputVariable& v : spec_.inputs) variables.push_back(v.name);
  for (const OutputVariable& v : spec_.outputs) variables.push_back(v.name);
  std::size_t offset = 0;
  std::string formula;
  try {
    formula = jfl_formula(raw, variables, offset);
  } catch (const Error& e) {
    throw Error(who + ": FUNCTION: " + e.message(), lex_.at(at.line, at.column + static_cast<int>(offset)));
  }
  end_statement(at, "the formula");
  return Function{formula};
}

void BlockReader::refuse_variable_parameter(const Token& t, const std::string& who) {
  if (double v = 0.0; t.kind != Token::Kind::word || parse_number(t.text, v)) return;
  lex_.fail(t, who + ": a parameter naming a variable ('" + std::string(t.text) +
                   "': jFuzzyLogic moves the term with that variable's value at evaluation time) is not "
                   "supported: the engine's membership functions have constant parameters; write a number");
}

void BlockReader::check_dsigm(const std::vector<Term>& terms, const std::string& where, double lo, double hi,
                              bool all) {
  for (const Term& t : terms) {
    const auto it = dsigm_.find("term '" + t.name + "' of " + where);
    const auto* m = std::get_if<SigmoidDifference>(&t.mf);
    if (it == dsigm_.end() || !m || jfl_dsigm_exact(*m, lo, hi, all)) continue;
    lex_.fail(it->second,
              it->first +
                  ": jFuzzyLogic's DSIGM is max(0, sig(a1, c1) - sig(a2, c2)), 0 where the second sigmoid is above "
                  "the first; the engine's difference of sigmoids is the absolute difference, equal only where the "
                  "first is not below the second, which this term is not on " +
                  (all ? std::string("the input's values (an input is not clamped to its range without LOCK : RANGE)")
                       : "[" + format_number(lo) + ", " + format_number(hi) + "]") +
                  ": not supported");
  }
  dsigm_.clear();
}

}  // namespace fuzzy::fcl_format
