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
                           std::span<const OutputVariable> outputs) {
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
    const std::string* tname = p.term == no_term ? nullptr
                               : p.output ? &outputs[p.variable].terms[p.term].name
                                          : &inputs[p.variable].terms[p.term].name;
    return proposition_text(vname, p.hedges, tname);
  });
}

}  // namespace

std::string to_string(const Rule& rule, std::span<const InputVariable> inputs,
                      std::span<const OutputVariable> outputs) {
  std::string out = "if " + condition_text(rule, inputs, outputs) + " then ";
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
    out += proposition_text(v.name, c.hedges, &v.terms[c.term].name);
  }
  if (rule.weight != 1.0) out += " with " + format_number(rule.weight);
  return out;
}

}  // namespace fuzzy
