/// \file io/fis/writer.cpp
/// MATLAB / Octave .fis files written (docs/formats-fis.md), and the mapping between .fis names and
/// rule-language identifiers; a fuzzy::Error for what a .fis cannot express, before anything is written.
#include "common.hpp"

namespace fuzzy {
namespace {

using namespace fis_format;  // NOLINT(google-build-using-namespace)

// ------------------------------------------------------------------------------------------------
// The writer

[[noreturn]] void refuse(const std::string& feature, const std::string& element) {
  throw Error("cannot write a .fis: " + feature + " (" + element + ")");
}

std::string fis_tnorm(TNorm t) { return std::string(names::name_of(names::tnorms, &names::Row<TNorm>::fis, t)); }
std::string fis_snorm(SNorm s) { return std::string(names::name_of(names::snorms, &names::Row<SNorm>::fis, s)); }
std::string fis_defuzzifier(Defuzzifier d) {
  const std::string_view n = names::name_of(names::defuzzifiers, &names::Row<Defuzzifier>::fis, d);
  if (n.empty()) refuse("defuzzifier '" + std::string(name(d)) + "' has no MATLAB/Octave equivalent", "an output");
  return std::string(n);
}

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    out += format_number(v[i]);
  }
  return out + "]";
}

/// 'type',[parameters] in the .fis order of the type.
std::string fis_term(const Term& t, const std::string& owner, std::size_t inputs) {
  struct V {
    const std::string& who;
    std::size_t inputs;
    std::string operator()(const Triangle& m) const { return "'trimf'," + numbers({m.a, m.b, m.c}); }
    std::string operator()(const Trapezoid& m) const { return "'trapmf'," + numbers({m.a, m.b, m.c, m.d}); }
    std::string operator()(const Rectangle& m) const {  // a point is MATLAB's trimf [b b b]
      return m.start == m.end ? "'trimf'," + numbers({m.start, m.start, m.start})
                              : "'rectmf'," + numbers({m.start, m.end});
    }
    std::string operator()(const Gaussian& m) const { return "'gaussmf'," + numbers({m.sigma, m.mean}); }
    std::string operator()(const Gaussian2& m) const {
      return "'gauss2mf'," + numbers({m.sigma1, m.mean1, m.sigma2, m.mean2});
    }
    std::string operator()(const Bell& m) const { return "'gbellmf'," + numbers({m.width, m.slope, m.center}); }
    std::string operator()(const Sigmoid& m) const { return "'sigmf'," + numbers({m.slope, m.inflection}); }
    std::string operator()(const SigmoidDifference& m) const {
      return "'dsigmf'," + numbers({m.rising, m.left, m.falling, m.right});
    }
    std::string operator()(const SigmoidProduct& m) const {
      return "'psigmf'," + numbers({m.rising, m.left, m.falling, m.right});
    }
    std::string operator()(const SShape& m) const { return "'smf'," + numbers({m.start, m.end}); }
    std::string operator()(const ZShape& m) const { return "'zmf'," + numbers({m.start, m.end}); }
    std::string operator()(const PiShape& m) const {
      return "'pimf'," + numbers({m.bottom_left, m.top_left, m.top_right, m.bottom_right});
    }
    std::string operator()(const Ramp& m) const { return "'rampmf'," + numbers({m.start, m.end}); }
    std::string operator()(const Cosine& m) const { return "'cosinemf'," + numbers({m.center, m.width}); }
    std::string operator()(const Concave& m) const { return "'concavemf'," + numbers({m.inflection, m.end}); }
    std::string operator()(const Spike& m) const { return "'spikemf'," + numbers({m.center, m.width}); }
    std::string operator()(const Binary& m) const { return "'binarymf'," + numbers({m.start, m.direction}); }
    std::string operator()(const PiecewiseLinear& m) const {
      std::vector<double> flat;
      for (const auto& [x, y] : m.points) {
        flat.push_back(x);
        flat.push_back(y);
      }
      return "'discretemf'," + numbers(flat);
    }
    std::string operator()(const Singleton& m) const { return "'constant'," + numbers({m.value}); }
    std::string operator()(const Linear& m) const {
      if (m.coefficients.size() != inputs + 1) {
        refuse("a linear term with " + std::to_string(m.coefficients.size()) + " coefficients for " +
                   std::to_string(inputs) + " inputs (c1 ... cn c0 needed)",
               who);
      }
      return "'linear'," + numbers(m.coefficients);
    }
    std::string operator()(const Function&) const {
      refuse("Function terms have no MATLAB/Octave equivalent", who);
    }
  };
  return std::visit(V{owner, inputs}, t.mf);
}

/// The index code of "variable is [hedges] term": term + hedge / 10, negative for NOT.
std::string fis_code(std::size_t term, const std::vector<Hedge>& hedges, const std::string& who) {
  std::size_t i = 0;
  bool negate = false;
  if (i < hedges.size() && hedges[i].kind() == Hedge::not_) {
    negate = true;
    ++i;
  }
  if (i < hedges.size() && hedges[i].kind() == Hedge::any) {
    if (negate) refuse("'not any' has no .fis code", who);
    if (i + 1 != hedges.size()) refuse("hedges after 'any'", who);
    return "0.99";  // fuzzylite's code for "any"
  }
  double e = 0.0;
  if (i < hedges.size()) {
    const Hedge h = hedges[i];
    switch (h.kind()) {
      case Hedge::very: e = 2.0; break;
      case Hedge::somewhat: e = 0.5; break;
      case Hedge::pow_: e = h.exponent(); break;
      default:
        refuse("hedge '" + std::string(name(h)) +
                   "' has no .fis code (only not, very, somewhat and power(e) with e = 0.1, 0.2, ... 9.9)",
               who);
    }
    ++i;
  }
  if (i != hedges.size()) {
    refuse("a .fis holds at most one hedge (very, somewhat or power(e)) with an optional outer not", who);
  }
  std::string code = std::to_string(term + 1);
  if (e != 0.0) {
    const double tenths = std::round(e * 10.0);
    if (!(tenths >= 1.0 && tenths <= 99.0) || tenths / 10.0 != e) {
      refuse("hedge power(" + format_number(e) +
                 ") has no .fis code (the exponent must be a multiple of 0.1 in [0.1, 9.9])",
             who);
    }
    const int dd = static_cast<int>(tenths);
    char frac[16];
    if (dd % 10 == 0)
      std::snprintf(frac, sizeof frac, ".%d", dd / 10);
    else
      std::snprintf(frac, sizeof frac, ".%02d", dd);
    code += frac;
  }
  return negate ? "-" + code : code;
}


std::string fis_string(const std::string& s, const std::string& who) {
  for (char c : s) {
    if (c == '\'' || c == '\n' || c == '\r') refuse("a quote or line break in a name", who);
  }
  return "'" + s + "'";
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Names

std::string fis_name_to_identifier(std::string_view name) {
  if (name.empty()) throw Error("empty name");
  std::string out;
  for (const char c : name) {
    if (is_alnum(c) || c == '_') {
      out += c;
    } else if (c == '-') {
      out += "__";
    } else {
      throw Error("name '" + std::string(name) + "' has the character '" + std::string(1, c) +
                  "' (names may have letters, digits, '_' and '-')");
    }
  }
  if (is_digit(out.front())) out.insert(out.begin(), '_');
  if (is_rule_keyword(out)) out += '_';
  return out;
}

std::string fis_name_alias(std::string_view name) {
  try {
    return fis_name_to_identifier(name);
  } catch (const Error&) {
    if (name.empty()) throw;
  }
  std::string out;
  bool run = false;  // inside a run of characters an identifier cannot hold
  for (const char c : name) {
    const bool kept = is_alnum(c) || c == '_';
    if (kept) out += c;
    else if (c == '-') out += "__";
    else if (!run) out += '_';
    run = !kept && c != '-';
  }
  if (is_digit(out.front())) out.insert(out.begin(), '_');
  if (is_rule_keyword(out)) out += '_';
  return out;
}

std::string identifier_to_fis_name(std::string_view identifier) {
  std::string s(identifier);
  if (s.size() > 1 && s.back() == '_' && is_rule_keyword(std::string_view(s).substr(0, s.size() - 1))) s.pop_back();
  if (s.size() > 1 && s[0] == '_' && is_digit(s[1])) s.erase(0, 1);
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '_' && i + 1 < s.size() && s[i + 1] == '_') {
      out += '-';
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

namespace {

/// A variable's or term's .fis name: as written (its label), else the identifier's .fis spelling.
template <class Var>
std::string fis_name(const Var& v) {
  return v.label.empty() ? identifier_to_fis_name(v.name) : v.label;
}

}  // namespace

std::string write_fis(const EngineSpec& spec) {
  lex::refuse_fuzzylite_weighted_terms(spec, "a .fis");
  const std::string engine = "engine '" + spec.name + "'";
  if (spec.inputs.empty()) refuse("a .fis needs at least one input", engine);
  if (spec.outputs.empty()) refuse("a .fis needs at least one output", engine);
  // Rule blocks: one, with the engine's operators.
  if (spec.blocks.size() > 1) {
    refuse("several rule blocks (a .fis has one [Rules] section with the [System] operators)", engine);
  }
  // The operators every rule uses: the single block's own, else the engine's.
  TNorm conjunction = spec.conjunction, implication = spec.implication;
  SNorm disjunction = spec.disjunction;
  if (spec.blocks.size() == 1) {
    const RuleBlock& b = spec.blocks.front();
    conjunction = b.conjunction.value_or(conjunction);
    disjunction = b.disjunction.value_or(disjunction);
    implication = b.implication.value_or(implication);
  }
  std::optional<SNorm> aggregation;  // every output's, which a .fis has one of
  // Type and DefuzzMethod: one defuzzifier for the Mamdani outputs, one for the Sugeno ones.
  std::optional<Defuzzifier> mamdani, sugeno;
  for (const OutputVariable& v : spec.outputs) {
    const std::string who = "output '" + v.display_name() + "'";
    std::optional<Defuzzifier>& slot = is_weighted(v.defuzzifier) ? sugeno : mamdani;
    if (slot && *slot != v.defuzzifier) {
      refuse("outputs with different defuzzifiers (" + std::string(name(*slot)) + ", " +
                 std::string(name(v.defuzzifier)) + "): a .fis has one DefuzzMethod",
             who);
    }
    slot = v.defuzzifier;
    const SNorm own = v.aggregation.value_or(spec.aggregation);
    if (aggregation && *aggregation != own) {
      refuse("outputs with different aggregations (" + std::string(name(*aggregation)) + ", " +
                 std::string(name(own)) + "): a .fis has one AggMethod",
             who);
    }
    aggregation = own;
  }
  std::string type = "mamdani";
  Defuzzifier defuzz = Defuzzifier::centroid;
  if (mamdani && sugeno) {
    // fuzzylite's 'hybrid': read back as Sugeno exactly the outputs with only constant/linear terms.
    type = "hybrid";
    defuzz = *mamdani;
    if (*sugeno != Defuzzifier::weighted_average) {
      refuse("a hybrid system's Takagi-Sugeno outputs must use the weighted average", engine);
    }
    for (const OutputVariable& v : spec.outputs) {
      const bool only_sugeno_terms = std::all_of(v.terms.begin(), v.terms.end(), [](const Term& t) {
        return std::holds_alternative<Singleton>(t.mf) || std::holds_alternative<Linear>(t.mf) ||
               std::holds_alternative<Function>(t.mf);
      });
      if (is_weighted(v.defuzzifier) != only_sugeno_terms) {
        refuse(is_weighted(v.defuzzifier)
                   ? "in a system mixing Mamdani and Takagi-Sugeno outputs, a weighted-average output needs "
                     "constant or linear terms only"
                   : "in a system mixing Mamdani and Takagi-Sugeno outputs, a Mamdani output cannot have "
                     "only constant or linear terms",
               "output '" + v.name + "'");
      }
    }
  } else if (sugeno) {
    type = "sugeno";
    defuzz = *sugeno;
  } else {
    defuzz = *mamdani;
  }

  // Rules, checked before anything is written.
  std::vector<std::string> rule_lines;
  for (std::size_t r = 0; r < spec.rules.size(); ++r) {
    const Rule& rule = spec.rules[r];
    const std::string who = "rule " + std::to_string(r + 1) + (rule.text.empty() ? "" : " '" + rule.text + "'");
    std::vector<std::string> in(spec.inputs.size(), "0");
    std::vector<std::string> out(spec.outputs.size(), "0");
    // The postfix program must be p1 p2 op p3 op ... (flat, one connective): check its shape.
    const std::vector<Step> program = lower(rule.antecedent);
    if (program.size() % 2 == 0) refuse("a malformed antecedent", who);
    for (std::size_t s = 0; s < program.size(); ++s) {
      const bool expect_prop = s == 0 || s % 2 == 1;
      if ((program[s].kind == Step::Kind::proposition) != expect_prop) {
        refuse("nested conditions (a .fis joins all conditions of a rule with one connective)", who);
      }
    }
    std::optional<Connective> connective;
    std::size_t props = 0;
    bool any_used = false;
    for (std::size_t s = 0; s < program.size(); ++s) {
      const Step& step = program[s];
      if (step.kind == Step::Kind::connective) {
        if (connective && *connective != step.connective) {
          refuse("'and' and 'or' in one rule (a .fis joins all conditions of a rule with one connective)", who);
        }
        connective = step.connective;
        continue;
      }
      const Proposition& p = step.proposition;
      if (p.output) refuse("a condition on an output variable (chained systems)", who);
      if (p.variable >= spec.inputs.size()) refuse("a condition on an unknown input", who);
      if (in[p.variable] != "0") {
        refuse("two conditions on input '" + spec.inputs[p.variable].name + "' (a .fis has one index per input)",
               who);
      }
      const bool any = !p.hedges.empty() && p.hedges.back().kind() == Hedge::any;
      if (!any && p.term >= spec.inputs[p.variable].terms.size()) refuse("a condition on an unknown term", who);
      any_used = any_used || any;
      in[p.variable] = fis_code(any ? 0 : p.term, p.hedges, who);
      ++props;
    }
    if (props == 0) refuse("a rule without conditions", who);
    if (any_used && connective == Connective::or_) {
      refuse("'is any' in an 'or' rule (MATLAB and Octave read its code as 'not used')", who);
    }
    if (rule.consequent.empty()) refuse("a rule without conclusions", who);
    for (const Conclusion& c : rule.consequent) {
      if (c.variable >= spec.outputs.size()) refuse("a conclusion on an unknown output", who);
      if (c.term >= spec.outputs[c.variable].terms.size()) refuse("a conclusion on an unknown term", who);
      if (out[c.variable] != "0") {
        refuse("two conclusions on output '" + spec.outputs[c.variable].name + "' (a .fis has one index per output)",
               who);
      }
      if (!c.hedges.empty() && c.hedges.back().kind() == Hedge::any) refuse("'any' in a conclusion", who);
      out[c.variable] = fis_code(c.term, c.hedges, who);
    }
    if (!(rule.weight >= 0.0 && rule.weight <= 1.0)) refuse("a weight outside [0, 1]", who);
    std::string line;
    for (std::size_t i = 0; i < in.size(); ++i) line += (i ? " " : "") + in[i];
    line += ", ";
    for (std::size_t j = 0; j < out.size(); ++j) line += (j ? " " : "") + out[j];
    line += " (" + format_number(rule.weight) + ") : ";
    line += connective == Connective::or_ ? "2" : "1";
    rule_lines.push_back(std::move(line));
  }

  std::ostringstream os;
  // The settings a .fis has no key for (MATLAB, Octave and fuzzylite skip the comment).
  os << "% " << detail::semantics_pragma(spec);
  // An output that returns NaN when no rule fires, where the reader's default is MATLAB's
  // midpoint of the range (a `Default=` key would stop Octave's readfis).
  std::string defaults;
  for (const OutputVariable& v : spec.outputs) {
    defaults += std::string(defaults.empty() ? "" : ",") + (v.default_value && std::isnan(*v.default_value) ? "nan" : "-");
  }
  if (defaults.find("nan") != std::string::npos) os << " defaults=" << defaults;
  os << "\n";
  os << "[System]\n";
  os << "Name=" << fis_string(spec.name, engine) << "\n";
  os << "Type='" << type << "'\n";
  os << "Version=2.0\n";
  os << "NumInputs=" << spec.inputs.size() << "\n";
  os << "NumOutputs=" << spec.outputs.size() << "\n";
  os << "NumRules=" << spec.rules.size() << "\n";
  os << "AndMethod='" << fis_tnorm(conjunction) << "'\n";
  os << "OrMethod='" << fis_snorm(disjunction) << "'\n";
  os << "ImpMethod='" << fis_tnorm(implication) << "'\n";
  os << "AggMethod='" << fis_snorm(aggregation.value_or(spec.aggregation)) << "'\n";
  os << "DefuzzMethod='" << fis_defuzzifier(defuzz) << "'\n";
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const InputVariable& v = spec.inputs[i];
    const std::string who = "input '" + v.display_name() + "'";
    os << "\n[Input" << i + 1 << "]\n";
    os << "Name=" << fis_string(fis_name(v), who) << "\n";
    os << "Range=" << numbers({v.min, v.max}) << "\n";
    if (v.out_of_range) {
      // fuzzylite's lock-range: 1 = clamp, 0 = evaluate where the input is.
      if (*v.out_of_range != OutOfRange::error)  // 'error' is in the fuzzytrack comment line only
        os << "LockRange=" << (*v.out_of_range == OutOfRange::clamp ? 1 : 0) << "\n";
    }
    os << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      os << "MF" << t + 1 << "=" << fis_string(fis_name(v.terms[t]), who) << ":"
         << fis_term(v.terms[t], "term '" + v.terms[t].display_name() + "' of " + who, spec.inputs.size()) << "\n";
    }
  }
  for (std::size_t j = 0; j < spec.outputs.size(); ++j) {
    const OutputVariable& v = spec.outputs[j];
    const std::string who = "output '" + v.display_name() + "'";
    os << "\n[Output" << j + 1 << "]\n";
    os << "Name=" << fis_string(fis_name(v), who) << "\n";
    os << "Range=" << numbers({v.min, v.max}) << "\n";
    // fuzzylite's keys, only where they change what the file means.
    if (v.default_value && !std::isnan(*v.default_value)) os << "Default=" << format_number(*v.default_value) << "\n";
    if (v.lock_previous) os << "LockPrevious=1\n";
    if (v.lock_range) os << "LockRange=1\n";
    os << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      os << "MF" << t + 1 << "=" << fis_string(fis_name(v.terms[t]), who) << ":"
         << fis_term(v.terms[t], "term '" + v.terms[t].display_name() + "' of " + who, spec.inputs.size()) << "\n";
    }
  }
  os << "\n[Rules]\n";
  for (const std::string& l : rule_lines) os << l << "\n";
  return os.str();
}

}  // namespace fuzzy
