/// \file rule_writer.cpp
/// Rules written back in the rule language (fuzzy::to_string of fuzzy/rule_parser.hpp), with the
/// fewest parentheses that read back to the same condition tree.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "fuzzy/number.hpp"
#include "fuzzy/rule_parser.hpp"
#include "rule_lowering.hpp"

namespace fuzzy {
namespace {

// ---------------------------------------------------------------------------------------------
// Writing rules back

/// How a writer spells a variable's or term's name: `name` as it is, or rule_name(display_name()).
enum class Spelling { name, source };

template <class T>
std::string spelt(const T& x, Spelling s) {
  return s == Spelling::name ? x.name : rule_name(x.display_name());
}

std::string proposition_text(const std::string& variable, const std::vector<Hedge>& hedges,
                             const std::string* term) {
  std::string out = variable + " is";
  bool ends_with_any = false;
  for (Hedge h : hedges) {
    out += ' ';
    out += to_string(h);
    ends_with_any = h == Hedge::any;
  }
  if (term) out += " " + *term;
  else if (!ends_with_any) out += " any";
  return out;
}


std::string condition_text(const Rule& rule, std::span<const InputVariable> inputs,
                           std::span<const OutputVariable> outputs, Spelling spelling) {
  return infix(rule.antecedent, [&](const Proposition& p) {
    const std::size_t count = p.output ? outputs.size() : inputs.size();
    const char* kind = p.output ? "output" : "input";
    if (p.variable >= count)
      throw Error("rule refers to " + std::string(kind) + " " + std::to_string(p.variable) +
                  " but there are " + std::to_string(count) + " " + kind + "s", rule.where);
    const std::string& vname = p.output ? outputs[p.variable].name : inputs[p.variable].name;
    const std::size_t terms = p.output ? outputs[p.variable].terms.size() : inputs[p.variable].terms.size();
    if (p.term != no_term && p.term >= terms)
      throw Error("rule refers to term " + std::to_string(p.term) + " of " + kind + " '" + vname +
                  "', which has " + std::to_string(terms) + " terms", rule.where);
    const std::string var = p.output ? spelt(outputs[p.variable], spelling) : spelt(inputs[p.variable], spelling);
    if (p.term == no_term) return proposition_text(var, p.hedges, nullptr);
    const std::string term = p.output ? spelt(outputs[p.variable].terms[p.term], spelling)
                                      : spelt(inputs[p.variable].terms[p.term], spelling);
    return proposition_text(var, p.hedges, &term);
  });
}

std::string rule_text(const Rule& rule, std::span<const InputVariable> inputs,
                      std::span<const OutputVariable> outputs, Spelling spelling) {
  std::string out = "if " + condition_text(rule, inputs, outputs, spelling) + " then ";
  if (rule.consequent.empty()) throw Error("rule has no conclusion", rule.where);

  for (std::size_t i = 0; i < rule.consequent.size(); ++i) {
    const Conclusion& c = rule.consequent[i];
    if (c.variable >= outputs.size())
      throw Error("rule refers to output " + std::to_string(c.variable) + " but there are " +
                  std::to_string(outputs.size()) + " outputs", rule.where);
    const OutputVariable& v = outputs[c.variable];
    if (c.term >= v.terms.size())
      throw Error("rule refers to term " + std::to_string(c.term) + " of output '" + v.name +
                  "', which has " + std::to_string(v.terms.size()) + " terms", rule.where);
    if (i > 0) out += " and ";
    const std::string term = spelt(v.terms[c.term], spelling);
    out += proposition_text(spelt(v, spelling), c.hedges, &term);
  }
  if (rule.weight != 1.0) out += " with " + format_number(rule.weight);
  return out;
}

}  // namespace

std::string to_string(const Rule& rule, std::span<const InputVariable> inputs,
                      std::span<const OutputVariable> outputs) {
  return rule_text(rule, inputs, outputs, Spelling::name);
}

std::string to_source(const Rule& rule, std::span<const InputVariable> inputs,
                      std::span<const OutputVariable> outputs) {
  return rule_text(rule, inputs, outputs, Spelling::source);
}

std::string rule_name(std::string_view name) {
  if (name.empty()) throw Error("an empty name cannot be written in a rule");
  if (name.find_first_of("\n\r") != std::string_view::npos)
    throw Error("the name '" + std::string(name) + "' has a line break, which a rule cannot hold");
  if (is_identifier(name) && !is_rule_keyword(name)) return std::string(name);
  const bool single = name.find('\'') != std::string_view::npos;
  if (single && name.find('"') != std::string_view::npos)
    throw Error("the name '" + std::string(name) + "' has both quotes (' and \"), which a rule cannot hold");
  const char q = single ? '"' : '\'';
  return q + std::string(name) + q;
}

}  // namespace fuzzy
