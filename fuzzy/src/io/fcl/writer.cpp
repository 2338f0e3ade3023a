/// \file io/fcl/writer.cpp
/// FCL written (docs/formats-fcl.md): standard FCL where the standard has the construct,
/// fuzzylite's dialect otherwise; a fuzzy::Error for what neither can express.
#include "common.hpp"
#include "../written_names.hpp"

namespace fuzzy {
namespace {

using namespace fcl_format;  // NOLINT(google-build-using-namespace)

// ------------------------------------------------------------------------------------------------
// Writer

[[noreturn]] void refuse(const std::string& message) {
  throw Error("cannot write FCL: " + message);
}

std::string num(double v) {
  return format_number(v);
}

std::string write_term(const Term& t, const std::string& owner, std::size_t inputs) {
  const std::string who = "term '" + t.name + "' of " + owner;
  if (!is_identifier(t.name)) refuse(who + ": the name is not an identifier");
  std::string out = "  TERM " + t.name + " := ";
  if (const auto* p = std::get_if<PiecewiseLinear>(&t.mf)) {
    for (std::size_t i = 0; i < p->points.size(); ++i) {
      out += (i ? " (" : "(") + num(p->points[i].first) + ", " + num(p->points[i].second) + ")";
    }
  } else if (const auto* s = std::get_if<Singleton>(&t.mf)) {
    out += num(s->value);
  } else if (const auto* f = std::get_if<Function>(&t.mf)) {
    const std::string& x = f->formula;
    if (x.empty() || x.find_first_of(";\n\r#") != std::string::npos || x.find("//") != std::string::npos ||
        x.find("(*") != std::string::npos) {
      refuse(who + ": the formula '" + x + "' is empty or holds ';', a line break or a comment marker");
    }
    out += "Function " + x;
  } else {
    const TermClass* cls = term_class_of(type_name(t.mf));
    if (!cls) refuse(who + ": membership type '" + std::string(type_name(t.mf)) + "' has no FCL form");
    const std::vector<double> params = parameters(t.mf);
    if (cls->ours == "linear" && params.size() != inputs + 1) {
      refuse(who + ": Linear has " + std::to_string(params.size()) + " coefficients but the engine has " +
             std::to_string(inputs) + " inputs (FCL's Linear takes one per input and a constant)");
    }
    out += cls->fcl;
    for (double v : params) out += " " + num(v);
  }
  return out + ";\n";
}

void write_hedges(std::string& out, const std::vector<Hedge>& hedges, const std::string& who) {
  for (const Hedge& h : hedges) {
    if (h.kind() == Hedge::pow_) refuse(who + ": power hedge " + to_string(h) + " has no FCL form");
    out += name(h);
    out += ' ';
  }
}

/// A rule in FCL (fuzzylite's lower-case spelling, which the standard's case-insensitive keywords
/// allow): parentheses where the postfix form needs them, hedges by name.
std::string write_rule(const Rule& r, const EngineSpec& spec, std::size_t index) {
  const std::string who = "rule " + std::to_string(index + 1) +
                          (r.where.line > 0 ? " (line " + std::to_string(r.where.line) + ")" : "");
  const std::string condition = infix(r.antecedent, [&](const Proposition& p) {
    const bool out = p.output;
    if ((out && p.variable >= spec.outputs.size()) || (!out && p.variable >= spec.inputs.size()))
      refuse(who + ": a condition names a variable index outside the engine");
    const std::string& var = out ? spec.outputs[p.variable].name : spec.inputs[p.variable].name;
    const std::vector<Term>& terms = out ? spec.outputs[p.variable].terms : spec.inputs[p.variable].terms;
    std::string text = var + " is ";
    write_hedges(text, p.hedges, who);
    if (p.term == no_term) {
      if (p.hedges.empty() || p.hedges.back().kind() != Hedge::any) refuse(who + ": a condition has no term");
      text.pop_back();
    } else {
      if (p.term >= terms.size()) refuse(who + ": a condition names a term index outside '" + var + "'");
      text += terms[p.term].name;
    }
    return text;
  });
  if (r.consequent.empty()) refuse(who + ": no conclusion");
  std::string out = "if " + condition + " then ";
  for (std::size_t i = 0; i < r.consequent.size(); ++i) {
    const Conclusion& c = r.consequent[i];
    if (c.variable >= spec.outputs.size() || c.term >= spec.outputs[c.variable].terms.size())
      refuse(who + ": a conclusion names an output or term outside the engine");
    if (i) out += " and ";
    out += spec.outputs[c.variable].name + " is ";
    write_hedges(out, c.hedges, who);
    out += spec.outputs[c.variable].terms[c.term].name;
  }
  if (!(r.weight >= 0.0 && r.weight <= 1.0)) refuse(who + ": weight " + num(r.weight) + " outside [0, 1]");
  if (r.weight != 1.0) out += " with " + num(r.weight);
  return out;
}

/// The tokens of jFuzzyLogic's lexer (Fcl.g) that read as keywords in any case: a name spelt so is
/// not an identifier there.
constexpr std::string_view jfl_keywords[] = {
    "ACT", "AND", "ASUM", "BDIF", "BSUM", "COA", "COSINE", "COG", "COGS", "COGF", "COS", "DEFAULT", "DEFUZZIFY",
    "DMAX", "DMIN", "DSIGM", "EINSTEIN", "END_DEFUZZIFY", "END_FUNCTION_BLOCK", "END_FUZZIFY", "END_RULEBLOCK",
    "END_VAR", "EXP", "HAMACHER", "FUNCTION", "GAUSS", "GAUSS2", "GBELL", "FUNCTION_BLOCK", "FUZZIFY", "IF", "IS",
    "LM", "LN", "LOG", "MAX", "METHOD", "MIN", "NIPMIN", "NIPMAX", "MM", "NC", "NOT", "NSUM", "OR", "PROBOR", "PROD",
    "RANGE", "RM", "RULE", "RULEBLOCK", "SIGM", "SIN", "SINGLETONS", "SUM", "TAN", "TERM", "THEN", "TRAPE", "TRIAN",
    "REAL", "VAR_INPUT", "VAR_OUTPUT", "WITH",
    // and IEC 61131-7's words that jFuzzyLogic's grammar lacks
    "ACCU", "LOCK", "PREVIOUS", "VAR"};

bool ascii_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

/// jFuzzyLogic's ID: a letter, then letters, digits and '_'; not a keyword.
bool fcl_identifier(const std::string& s) {
  if (s.empty() || !ascii_letter(s.front())) return false;
  for (char c : s)
    if (!ascii_letter(c) && !lex::is_digit(c) && c != '_') return false;
  for (std::string_view k : jfl_keywords)
    if (detail::iequal(s, k)) return false;
  return true;
}

/// `items` (variables, or the terms of one) named by identifiers jFuzzyLogic reads: a name that is
/// not one gets an 'x' before a leading '_' and '_' after it until it is one and unique among the
/// names, e.g. "_1st" -> x_1st, "min" -> min_. The name users see stays: it becomes the label.
template <class Items>
void fcl_names(Items& items, std::vector<std::string>& taken) {
  for (const auto& x : items) taken.push_back(x.name);
  for (auto& x : items) {
    if (fcl_identifier(x.name) || !is_identifier(x.name)) continue;  // a non-identifier is refused later
    const std::string shown = x.display_name();
    std::string id = ascii_letter(x.name.front()) ? x.name : "x" + x.name;
    while (!fcl_identifier(id) || std::find(taken.begin(), taken.end(), id) != taken.end()) id += '_';
    taken.push_back(id);
    x.name = id;
    x.label = shown == id ? std::string() : shown;
  }
}

EngineSpec with_fcl_names(EngineSpec spec) {
  std::vector<std::string> variables;  // FCL declares inputs and outputs in one name space
  fcl_names(spec.inputs, variables);
  fcl_names(spec.outputs, variables);
  for (auto& v : spec.inputs) {
    std::vector<std::string> terms;
    fcl_names(v.terms, terms);
  }
  for (auto& v : spec.outputs) {
    std::vector<std::string> terms;
    fcl_names(v.terms, terms);
  }
  return spec;
}

bool plain_name(const std::string& s) {
  return !s.empty() && s.find_first_of(";\n\r#") == std::string::npos && s.find("//") == std::string::npos &&
         s.find("(*") == std::string::npos && s.front() != ' ' && s.back() != ' ';
}

}  // namespace

std::string write_fcl(const EngineSpec& original) {
  lex::refuse_fuzzylite_weighted_terms(original, "FCL");
  const EngineSpec spec = with_fcl_names(original);
  if (!plain_name(spec.name))
    refuse("engine name '" + spec.name + "' cannot be written after FUNCTION_BLOCK");
  std::ostringstream out;
  out << "// " << detail::semantics_pragma(spec) << "\n";
  // The names as written, where they are not the identifiers the file uses (written_names.hpp).
  std::string written;
  try {
    written = detail::written_names_line(spec);
  } catch (const Error& e) {
    refuse(e.message());
  }
  if (!written.empty()) out << "// " << written << "\n";
  out << "// IEC 61131-7 FCL written by fuzzytrack; named terms, hedges and extra operators in fuzzylite "
         "6.0's dialect.\n\n";
  out << "FUNCTION_BLOCK " << spec.name << "\n\n";
  std::map<std::string, int> declared;  // FCL declares inputs and outputs in one name space
  auto names = [&](const auto& vars, const char* kind) {
    out << kind << "\n";
    for (const auto& v : vars) {
      if (!is_identifier(v.name)) refuse(std::string("variable '") + v.name + "' is not an identifier");
      if (++declared[v.name] > 1) refuse("two variables are named '" + v.name + "'");
      out << "  " << v.name << ": REAL;\n";
    }
    out << "END_VAR\n\n";
  };
  names(spec.inputs, "VAR_INPUT");
  names(spec.outputs, "VAR_OUTPUT");
  auto range = [&](double lo, double hi) { out << "  RANGE := (" << num(lo) << " .. " << num(hi) << ");\n"; };

  for (const InputVariable& v : spec.inputs) {
    const std::string who = "input '" + v.name + "'";
    out << "FUZZIFY " << v.name << "\n";
    range(v.min, v.max);
    for (const Term& t : v.terms) {
      if (std::holds_alternative<Linear>(t.mf) || std::holds_alternative<Function>(t.mf))
        refuse("term '" + t.name + "' of " + who + ": " + std::string(type_name(t.mf)) +
               " terms belong to outputs");
      out << write_term(t, who, spec.inputs.size());
    }
    const OutOfRange o = v.out_of_range.value_or(spec.out_of_range);
    if (o == OutOfRange::clamp) out << "  LOCK : RANGE;\n";
    out << "END_FUZZIFY\n\n";
  }

  // Unset per-output and per-block operators: written with the engine's value when the spec has no
  // rule blocks (a native engine: the file then states every operator, as fuzzylite needs to
  // evaluate it) or when the engine's value is not the default; otherwise left unwritten, which
  // reads back as unset.
  const EngineSpec defaults{};
  const bool explicit_all = spec.blocks.empty();
  for (const OutputVariable& v : spec.outputs) {
    const std::string who = "output '" + v.name + "'";
    out << "DEFUZZIFY " << v.name << "\n";
    range(v.min, v.max);
    for (const Term& t : v.terms) out << write_term(t, who, spec.inputs.size());
    const std::string_view method = code_of(names::defuzzifiers, v.defuzzifier);
    if (method.empty()) refuse("output '" + v.name + "': defuzzifier '" + std::string(name(v.defuzzifier)) + "' has no FCL method");
    out << "  METHOD : " << method << ";\n";
    if (is_integral(v.defuzzifier) && v.resolution != 0 && v.resolution != fuzzylite_resolution) {
      refuse(who + ": resolution " + std::to_string(v.resolution) +
             " has no FCL form (fuzzylite's FCL reader samples at 100)");
    }
    std::optional<SNorm> accu = v.aggregation;
    // Written for a Takagi-Sugeno output too: it merges equal values (sugeno=locations), and the
    // engine's plan for it (its order of summation, so the last bits) depends on the aggregation.
    if (!accu && (explicit_all || spec.aggregation != defaults.aggregation)) accu = spec.aggregation;
    if (accu) out << "  ACCU : " << code_of(names::snorms, *accu) << ";\n";
    out << "  DEFAULT := " << num(v.fallback());
    if (v.lock_previous && !v.lock_range) out << " | NC";
    out << ";\n";
    if (v.lock_range) out << (v.lock_previous ? "  LOCK : PREVIOUS | RANGE;\n" : "  LOCK : RANGE;\n");
    out << "END_DEFUZZIFY\n\n";
  }

  std::vector<RuleBlock> blocks = spec.blocks;
  if (blocks.empty() && !spec.rules.empty()) blocks.push_back(RuleBlock{});
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const RuleBlock& block = blocks[b];
    if (!block.name.empty() && !is_identifier(block.name))
      refuse("rule block '" + block.name + "' is not an identifier");
    out << "RULEBLOCK " << block.name << "\n";
    auto tnorm = [&](const char* key, const std::optional<TNorm>& set, TNorm engine, TNorm def) {
      if (set)
        out << "  " << key << " : " << code_of(names::tnorms, *set) << ";\n";
      else if (explicit_all || engine != def)
        out << "  " << key << " : " << code_of(names::tnorms, engine) << ";\n";
    };
    tnorm("AND", block.conjunction, spec.conjunction, defaults.conjunction);
    if (block.disjunction) {
      out << "  OR : " << code_of(names::snorms, *block.disjunction) << ";\n";
    } else if (explicit_all || spec.disjunction != defaults.disjunction) {
      out << "  OR : " << code_of(names::snorms, spec.disjunction) << ";\n";
    }
    tnorm("ACT", block.implication, spec.implication, defaults.implication);
    std::size_t number = 0;
    for (std::size_t i = 0; i < spec.rules.size(); ++i) {
      const Rule& r = spec.rules[i];
      if (r.block >= blocks.size())
        refuse("rule " + std::to_string(i + 1) + " names a rule block outside the engine");
      if (r.block != b) continue;
      out << "  RULE " << ++number << " : " << write_rule(r, spec, i) << ";\n";
    }
    out << "END_RULEBLOCK\n\n";
  }
  out << "END_FUNCTION_BLOCK\n";
  return out.str();
}

}  // namespace fuzzy
