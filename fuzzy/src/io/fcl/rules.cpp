#include <map>
#include <optional>
#include <set>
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

/// Unparenthesised AND and OR in one group: IEC binds AND tighter, jFuzzyLogic (its grammar's
/// `condition : subcondition ((AND^|OR^) subcondition)*`) groups left to right. The two differ
/// when an AND follows an OR. `opens[i]` / `closes[i]`: parentheses to put before token i for the
/// left-to-right reading; returns the first AND that follows an OR (for the note), if any.
std::optional<Token> left_to_right(const PendingRule& r, std::vector<int>& opens, std::vector<int>& closes) {
  const std::vector<Token>& t = r.tokens;
  opens.assign(t.size() + 1, 0);
  closes.assign(t.size() + 1, 0);
  struct Group {
    std::size_t start;
    std::vector<std::size_t> ops;
  };
  std::vector<Group> groups{{0, {}}};
  std::optional<Token> differs;
  auto close = [&](const Group& g) {
    bool has_and = false, has_or = false, seen_or = false;
    for (std::size_t i : g.ops) {
      has_and = has_and || t[i].is("AND");
      has_or = has_or || t[i].is("OR");
      if (t[i].is("AND") && seen_or && !differs) differs = t[i];
      seen_or = seen_or || t[i].is("OR");
    }
    if (!has_and || !has_or) return;
    opens[g.start] += static_cast<int>(g.ops.size()) - 1;
    for (std::size_t k = 1; k < g.ops.size(); ++k) ++closes[g.ops[k]];
  };
  for (std::size_t i = 0; i < t.size() && !t[i].is("THEN"); ++i) {
    if (t[i].sym("(")) {
      groups.push_back({i + 1, {}});
    } else if (t[i].sym(")") && groups.size() > 1) {
      close(groups.back());
      groups.pop_back();
    } else if (t[i].is("AND") || t[i].is("OR")) {
      groups.back().ops.push_back(i);
    } else if (t[i].is("IF")) {
      groups.back().start = i + 1;
    }
  }
  while (!groups.empty()) {
    close(groups.back());
    groups.pop_back();
  }
  return differs;
}

Native translate(const Lexer& lex, const PendingRule& r, bool jfl, EngineSpec& spec) {
  std::vector<int> opens, closes;
  const std::optional<Token> differs = left_to_right(r, opens, closes);
  if (differs && !jfl) {
    spec.notes.push_back({"AND after OR without parentheses: AND binds tighter (IEC 61131-7); jFuzzyLogic "
                          "reads AND and OR left to right: --compat jfuzzylogic",
                          lex.at(*differs)});
  }
  Native out;
  out.placement.start = lex.at(r.tokens.front());
  out.placement.end = lex.after(r.tokens.back());
  out.placement.line_text = [&lex](int line) { return lex.at(line, 1).line_text; };
  out.placement.line_end = out.placement.text_end = "the end of the rule";
  const std::vector<Token>& t = r.tokens;
  bool consequent = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Token& tok = t[i];
    for (int k = 0; jfl && k < closes[i]; ++k) out.add(")", tok);
    for (int k = 0; jfl && k < opens[i]; ++k) out.add("(", tok);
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

void read_rules(const Lexer& lex, const std::vector<PendingRule>& rules, EngineSpec& spec, bool jfl_order) {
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
    const Native n = translate(lex, r, jfl_order, spec);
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

/// The standard's ACCU in a RULEBLOCK: the aggregation of every output its rules conclude.
void apply_block_accumulation(const Lexer& lex, const std::vector<BlockAccu>& block_accu,
                              const std::map<std::size_t, Token>& output_accu, EngineSpec& spec,
                              std::set<std::size_t>& accumulated) {
  std::map<std::size_t, std::pair<SNorm, Token>> from_block;  // output -> (norm, ACCU token)
  for (const BlockAccu& a : block_accu) {
    for (const Rule& r : spec.rules) {
      if (r.block != a.block) continue;
      for (const Conclusion& c : r.consequent) {
        OutputVariable& o = spec.outputs[c.variable];
        if (const auto it = output_accu.find(c.variable); it != output_accu.end() && o.aggregation != a.norm) {
          lex.fail(a.where, "this ACCU contradicts the ACCU of output '" + o.name + "' at line " +
                                std::to_string(it->second.line));
        }
        if (const auto it = from_block.find(c.variable); it != from_block.end() && it->second.first != a.norm) {
          lex.fail(a.where, "this ACCU contradicts the ACCU at line " + std::to_string(it->second.second.line) +
                                " for output '" + o.name + "' (an output accumulates one way)");
        }
        from_block.emplace(c.variable, std::make_pair(a.norm, a.where));
        o.aggregation = a.norm;
        accumulated.insert(c.variable);
      }
    }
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
