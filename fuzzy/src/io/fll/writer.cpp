/// \file io/fll/writer.cpp
/// The fuzzylite Language written (docs/formats.md): what fuzzylite 6.0's FllExporter writes,
/// numbers shortest round-trip, a fuzzy::Error for what .fll cannot express.
#include "common.hpp"
#include "../written_names.hpp"

namespace fuzzy {
namespace {

using namespace fll_format;  // NOLINT(google-build-using-namespace)

// ------------------------------------------------------------------------------------------------
// Writer

[[noreturn]] void refuse(const std::string& what) {
  throw Error("cannot write .fll: " + what);
}

void check_text(std::string_view text, const std::string& what) {
  if (text.find_first_of("#\n\r") != std::string_view::npos)
    refuse(what + " contains '#' or a line break, which .fll cannot hold");
}

std::string hedge_word(Hedge h, const std::string& rule) {
  if (h.kind() == Hedge::pow_) {
    if (h.exponent() == 2.0) return "very";
    if (h.exponent() == 0.5) return "somewhat";
    refuse("the power hedge " + to_string(h) + " in rule '" + rule +
           "' (fuzzylite knows μ² = very and √μ = somewhat, not other powers)");
  }
  return std::string(name(h));
}

std::string rule_text(const Rule& r, const EngineSpec& spec, std::size_t index) {
  const std::string label = r.text.empty() ? "#" + std::to_string(index + 1) : r.text;
  const std::string condition = infix(r.antecedent, [&](const Proposition& p) {
    std::string text;
    if (p.output) {
      if (p.variable >= spec.outputs.size())
        refuse("rule '" + label + "' names output " + std::to_string(p.variable) + ", which does not exist");
      text = spec.outputs[p.variable].name + " is";
    } else {
      if (p.variable >= spec.inputs.size())
        refuse("rule '" + label + "' names input " + std::to_string(p.variable) + ", which does not exist");
      text = spec.inputs[p.variable].name + " is";
    }
    for (const Hedge& h : p.hedges) text += " " + hedge_word(h, label);
    if (p.term != no_term) {
      const auto& terms = p.output ? spec.outputs[p.variable].terms : spec.inputs[p.variable].terms;
      if (p.term >= terms.size()) refuse("rule '" + label + "' names a term that does not exist");
      text += " " + terms[p.term].name;
    } else if (p.hedges.empty() || p.hedges.back().kind() != Hedge::any) {
      refuse("rule '" + label + "' has a proposition without a term");
    }
    return text;
  });
  std::string out = "if " + condition + " then ";
  if (r.consequent.empty()) refuse("rule '" + label + "' has no conclusion");
  for (std::size_t i = 0; i < r.consequent.size(); ++i) {
    const Conclusion& c = r.consequent[i];
    if (c.variable >= spec.outputs.size() || c.term >= spec.outputs[c.variable].terms.size())
      refuse("rule '" + label + "' concludes on a variable or term that does not exist");
    if (i > 0) out += " and ";
    out += spec.outputs[c.variable].name + " is";
    for (const Hedge& h : c.hedges) out += " " + hedge_word(h, label);
    out += " " + spec.outputs[c.variable].terms[c.term].name;
  }
  if (r.weight != 1.0) out += " with " + format_number(r.weight);
  return out;
}

std::string term_line(const Term& t, const std::string& owner, std::size_t inputs) {
  check_text(t.name, "the name of term '" + t.name + "' of " + owner);
  std::string out = "  term: " + t.name + " ";
  if (const auto* f = std::get_if<Function>(&t.mf)) {
    check_text(f->formula, "the formula of Function term '" + t.name + "' of " + owner);
    if (f->formula.empty()) refuse("the Function term '" + t.name + "' of " + owner + " has no formula");
    return out + "Function " + f->formula + "\n";
  }
  std::string_view cls;
  if (std::holds_alternative<Singleton>(t.mf))
    cls = "Constant";
  else if (std::holds_alternative<Linear>(t.mf))
    cls = "Linear";
  else if (std::holds_alternative<PiecewiseLinear>(t.mf))
    cls = "Discrete";
  else if (std::holds_alternative<Gaussian2>(t.mf))
    cls = "GaussianProduct";
  else {
    const std::string_view type = type_name(t.mf);
    for (const auto& c : term_classes)
      if (c.type == type) cls = c.fll;
  }
  if (cls.empty()) refuse("term '" + t.name + "' of " + owner + " has a type .fll does not know");
  if (const auto* lin = std::get_if<Linear>(&t.mf)) {
    if (lin->coefficients.size() != inputs + 1)
      refuse("Linear term '" + t.name + "' of " + owner + " has " + std::to_string(lin->coefficients.size()) +
             " coefficients; the engine has " + std::to_string(inputs) + " inputs, so " +
             std::to_string(inputs + 1) + " are expected");
  }
  out += cls;
  for (double p : parameters(t.mf)) out += " " + format_number(p);
  return out + "\n";
}

}  // namespace

std::string write_fll(const EngineSpec& spec) {
  check_text(spec.name, "the engine's name");
  const std::size_t n = spec.inputs.size();
  // The settings .fll has no key for (fuzzylite ignores the comment; our reader applies it).
  std::string out = "# " + detail::semantics_pragma(spec) + "\n";
  // The names as written, where they are not the identifiers the file uses (written_names.hpp).
  std::string names;
  try {
    names = detail::written_names_line(spec);
  } catch (const Error& e) {
    refuse(e.message());
  }
  if (!names.empty()) out += "# " + names + "\n";
  out += "Engine: " + spec.name + "\n";

  for (const auto& v : spec.inputs) {
    const std::string owner = "input '" + v.name + "'";
    check_text(v.name, "the name of " + owner);
    const OutOfRange oor = v.out_of_range.value_or(spec.out_of_range);
    out += "InputVariable: " + v.name + "\n";
    out += "  enabled: true\n";
    out += "  range: " + format_number(v.min) + " " + format_number(v.max) + "\n";
    out += std::string("  lock-range: ") + (oor == OutOfRange::clamp ? "true" : "false") + "\n";
    for (const auto& t : v.terms) {
      if (is_sugeno_term(t.mf))
        refuse("term '" + t.name + "' of " + owner + " is a " + std::string(type_name(t.mf)) +
               ", which fuzzylite evaluates as a constant degree in an input");
      out += term_line(t, owner, n);
    }
  }


  for (const auto& v : spec.outputs) {
    const std::string owner = "output '" + v.name + "'";
    check_text(v.name, "the name of " + owner);
    out += "OutputVariable: " + v.name + "\n";
    out += "  enabled: true\n";
    out += "  range: " + format_number(v.min) + " " + format_number(v.max) + "\n";
    out += std::string("  lock-range: ") + (v.lock_range ? "true" : "false") + "\n";
    const bool weighted = is_weighted(v.defuzzifier);
    if (v.aggregation)
      out += "  aggregation: " + std::string(fll_name(*v.aggregation)) + "\n";
    else if (weighted && spec.sugeno == SugenoSemantics::rules && v.defuzzifier != Defuzzifier::weighted_average_custom &&
             v.defuzzifier != Defuzzifier::weighted_sum_custom)
      out += "  aggregation: none\n";  // this weighted output does not aggregate
    else  // merging equal Sugeno outputs (sugeno = locations) and the custom forms use it
      out += "  aggregation: " + std::string(fll_name(spec.aggregation)) + "\n";
    out += "  defuzzifier: " + std::string(fll_name(v.defuzzifier));
    if (weighted) {
      // Automatic: fuzzylite picks Takagi-Sugeno or Tsukamoto per term, as we do; TakagiSugeno
      // takes every term's μ(w) (WeightedTerms::degree).
      out += v.weighted_terms == WeightedTerms::degree ? " TakagiSugeno" : " Automatic";
    } else {
      const int resolution = v.resolution > 0 ? v.resolution : spec.resolution > 0 ? spec.resolution : 100;
      out += " " + std::to_string(resolution);
    }
    out += "\n";
    out += "  default: " + format_number(v.fallback()) + "\n";
    out += std::string("  lock-previous: ") + (v.lock_previous ? "true" : "false") + "\n";
    for (const auto& t : v.terms) {
      if (!weighted && is_sugeno_term(t.mf))
        refuse("term '" + t.name + "' of " + owner + " is a " + std::string(type_name(t.mf)) +
               " in an output defuzzified with " + std::string(fll_name(v.defuzzifier)) +
               " (fuzzylite would read it as a constant membership)");
      if (weighted && v.weighted_terms == WeightedTerms::invert && !is_sugeno_term(t.mf) && !tsukamoto_term(t.mf))
        refuse("term '" + t.name + "' of " + owner + " (" + std::string(type_name(t.mf)) +
               ") in a weighted output: fuzzylite would evaluate it at the rule's degree");
      out += term_line(t, owner, n);
    }
  }

  // Rule blocks. Without blocks, one block carries the engine's operators. An unset operator is
  // written as the engine's when a rule of the block needs it, else as "none".
  std::vector<RuleBlock> blocks = spec.blocks;
  if (blocks.empty()) {
    RuleBlock b;
    b.conjunction = spec.conjunction;
    b.disjunction = spec.disjunction;
    b.implication = spec.implication;
    blocks.push_back(b);
  }
  for (std::size_t i = 0; i < spec.rules.size(); ++i) {
    const std::size_t block = spec.blocks.empty() ? 0 : spec.rules[i].block;
    if (block >= blocks.size())
      refuse("rule " + std::to_string(i + 1) + " names rule block " + std::to_string(block) +
             " but the engine has " + std::to_string(blocks.size()));
  }
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const RuleBlock& b = blocks[bi];
    check_text(b.name, "the name of rule block " + std::to_string(bi + 1));
    bool need_and = false, need_or = false, need_implication = false;
    std::string rules;
    for (std::size_t i = 0; i < spec.rules.size(); ++i) {
      const Rule& r = spec.rules[i];
      const std::size_t block = spec.blocks.empty() ? 0 : r.block;
      if (block != bi) continue;
      need_and = need_and || r.antecedent.uses(Connective::and_);
      need_or = need_or || r.antecedent.uses(Connective::or_);
      for (const Conclusion& c : r.consequent)
        if (c.variable < spec.outputs.size() && !is_weighted(spec.outputs[c.variable].defuzzifier))
          need_implication = true;
      rules += "  rule: " + rule_text(r, spec, i) + "\n";
    }
    out += "RuleBlock: " + b.name + "\n";
    out += "  enabled: true\n";
    const auto tn = [](const std::optional<TNorm>& t, TNorm engine, bool needed) -> std::string {
      if (t) return std::string(fll_name(*t));
      return needed ? std::string(fll_name(engine)) : "none";
    };
    out += "  conjunction: " + tn(b.conjunction, spec.conjunction, need_and) + "\n";
    out += "  disjunction: " +
           (b.disjunction ? std::string(fll_name(*b.disjunction))
            : need_or     ? std::string(fll_name(spec.disjunction))
                          : std::string("none")) +
           "\n";
    out += "  implication: " + tn(b.implication, spec.implication, need_implication) + "\n";
    out += "  activation: General\n";
    out += rules;
  }
  return out;
}

}  // namespace fuzzy
