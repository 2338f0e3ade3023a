#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reader.hpp"

namespace fuzzy::fcl_format {
namespace {

/// One rule translated into the native language, and where each piece came from.
struct Native {
  std::string text;
  RulePlacement placement;

  void add(std::string_view s, const Token& source) {
    if (!text.empty()) text += ' ';
    placement.pieces.push_back({text.size(), text.size() + s.size(), source.line, source.column, s == source.text});
    text += s;
  }
};

Native translate(const Lexer& lex, const PendingRule& r) {
  Native out;
  out.placement.start = lex.at(r.tokens.front());
  out.placement.end = lex.after(r.tokens.back());
  out.placement.line_text = [&lex](int line) { return lex.at(line, 1).line_text; };
  out.placement.line_end = out.placement.text_end = "the end of the rule";
  const std::vector<Token>& t = r.tokens;
  bool consequent = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Token& tok = t[i];
    if (tok.is("THEN")) consequent = true;
    if (tok.is("NOT") && !consequent && (i == 0 || !t[i - 1].is("IS"))) {
      // The standard's NOT before a condition: NOT (v IS [NOT] t) and NOT v IS [NOT] t.
      const bool paren = i + 1 < t.size() && t[i + 1].sym("(");
      std::size_t j = i + (paren ? 2 : 1);
      if (j + 1 < t.size() && t[j].kind == Token::Kind::word && t[j + 1].is("IS")) {
        out.add(t[j].text, t[j]);
        out.add(t[j + 1].text, t[j + 1]);
        out.add("not", tok);
        std::size_t k = j + 2;
        // hedges and the term, up to the closing parenthesis
        while (k < t.size() && t[k].kind == Token::Kind::word && !t[k].is("AND") && !t[k].is("OR") &&
               !t[k].is("THEN")) {
          out.add(t[k].text, t[k]);
          ++k;
        }
        if (paren) {
          if (k >= t.size() || !t[k].sym(")")) {
            lex.fail(k < t.size() ? t[k] : t.back(),
                      "NOT ( ... ) is supported around one condition 'variable IS term' only");
          }
          ++k;
        }
        i = k - 1;
        continue;
      }
      lex.fail(tok,
                "NOT before a parenthesised condition is supported around one 'variable IS term' "
                "only (write 'variable IS NOT term')");
    }
    if (tok.sym(",")) {
      if (!consequent) lex.fail(tok, "unexpected ',' in a condition (join conditions with AND or OR)");
      out.add("and", tok);
      continue;
    }
    out.add(tok.text, tok);
  }
  return out;
}

std::string rule_text(const PendingRule& r) {
  std::string out;
  for (const Token& t : r.tokens) {
    if (!out.empty() && !t.sym(")") && !t.sym(",") && out.back() != '(') out += ' ';
    out += t.text;
  }
  return out;
}

}  // namespace

void read_rules(const Lexer& lex, const std::vector<PendingRule>& rules, EngineSpec& spec) {
  // Conditions may name outputs (fuzzylite's chained engines): the outputs are offered to the
  // parser as extra inputs after the real ones, and their propositions marked afterwards.
  std::vector<InputVariable> conditions = spec.inputs;
  for (const OutputVariable& o : spec.outputs) {
    InputVariable v;
    v.name = o.name;
    v.min = o.min;
    v.max = o.max;
    v.terms = o.terms;
    v.where = o.where;
    conditions.push_back(std::move(v));
  }
  const std::size_t n_in = spec.inputs.size();
  for (const PendingRule& r : rules) {
    const Native n = translate(lex, r);
    std::vector<Rule> parsed = parse_rules(n.text, n.placement, conditions, spec.outputs);
    if (parsed.size() != 1) lex.fail(r.tokens.front(), "expected one rule 'IF ... THEN ...'");
    Rule rule = std::move(parsed.front());
    rule.antecedent.for_each([&](Proposition& p) {
      if (!p.output && p.variable >= n_in) {
        p.output = true;
        p.variable -= n_in;
      }
    });
    rule.block = r.block;
    rule.where = lex.at(r.tokens.front());
    rule.text = rule_text(r);
    spec.rules.push_back(std::move(rule));
  }
}

namespace {

std::optional<SNorm> dual(TNorm t) noexcept {
  switch (t) {
    case TNorm::minimum:
      return SNorm::maximum;
    case TNorm::product:
      return SNorm::probabilistic_sum;
    case TNorm::bounded_difference:
      return SNorm::bounded_sum;
    case TNorm::drastic:
      return SNorm::drastic;
    case TNorm::einstein:
      return SNorm::einstein;
    case TNorm::hamacher:
      return SNorm::hamacher;
    case TNorm::nilpotent_minimum:
      return SNorm::nilpotent_maximum;
  }
  return std::nullopt;
}

std::optional<TNorm> dual(SNorm s) noexcept {
  switch (s) {
    case SNorm::maximum:
      return TNorm::minimum;
    case SNorm::probabilistic_sum:
      return TNorm::product;
    case SNorm::bounded_sum:
      return TNorm::bounded_difference;
    case SNorm::drastic:
      return TNorm::drastic;
    case SNorm::einstein:
      return TNorm::einstein;
    case SNorm::hamacher:
      return TNorm::hamacher;
    case SNorm::nilpotent_maximum:
      return TNorm::nilpotent_minimum;
    case SNorm::normalized_sum:
    case SNorm::unbounded_sum:
      return std::nullopt;  // no dual t-norm
  }
  return std::nullopt;
}

}  // namespace

/// The standard pairs AND and OR by De Morgan (MIN with MAX, PROD with ASUM, BDIF with BSUM): a
/// block that names one of them and whose rules use the other gets the dual. (fuzzylite leaves the
/// other unset and cannot evaluate such a block; blocks that do not need it are left as written.)
void complete_de_morgan(EngineSpec& spec) {
  for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
    RuleBlock& block = spec.blocks[b];
    bool uses_and = false, uses_or = false;
    for (const Rule& r : spec.rules) {
      if (r.block != b) continue;
      uses_and = uses_and || r.antecedent.uses(Connective::and_);
      uses_or = uses_or || r.antecedent.uses(Connective::or_);
    }
    if (uses_or && !block.disjunction && block.conjunction) block.disjunction = dual(*block.conjunction);
    if (uses_and && !block.conjunction && block.disjunction) block.conjunction = dual(*block.disjunction);
  }
}

}  // namespace fuzzy::fcl_format
