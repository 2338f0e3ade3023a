// Stage 1: EngineSpec -> Plan. Validates the description, lowers the rules to postfix programs,
// and chooses per output how it is fired and defuzzified (docs/architecture.md, "Engine").
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <utility>

#include "plan.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/rule_parser.hpp"
#include "../rule_lowering.hpp"

namespace fuzzy::detail {
namespace {

Error rule_error(const Rule& r, std::string msg) {
  if (r.where.line > 0 || !r.where.file.empty()) return Error(std::move(msg), r.where);
  return Error(std::move(msg));
}

Error term_error(const Term& t, const std::string& msg) {
  Error e(msg);
  return t.where.line > 0 ? e.at(t.where) : e;
}

bool is_sugeno(const Membership& mf) {
  return std::holds_alternative<Singleton>(mf) || std::holds_alternative<Linear>(mf) ||
         std::holds_alternative<Function>(mf);
}

void check_power(const Rule& r, const std::vector<Hedge>& hedges) {
  for (const Hedge& h : hedges) {
    if (h.kind() == Hedge::pow_ && !(std::isfinite(h.exponent()) && h.exponent() > 0.0))
      throw rule_error(r, "power hedge exponent must be finite and > 0");
  }
}

Shape make_shape(const Membership& mf, const std::vector<Hedge>& hedges, double lo, double hi) {
  std::vector<double> nodes{lo, hi};
  for (double v : vertices(mf)) {
    if (v > lo && v < hi) nodes.push_back(v);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  auto h = [&](double mu) {
    for (auto it = hedges.rbegin(); it != hedges.rend(); ++it) mu = apply(*it, mu);
    return mu;
  };
  Shape s;
  s.x = nodes;
  s.yl.assign(nodes.size(), 0.0);
  s.yr.assign(nodes.size(), 0.0);
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    // The term is linear on the open segment: take two interior points, extrapolate to its ends,
    // and use the exact value at an end where the function is continuous there.
    const double a = nodes[i], b = nodes[i + 1], w = b - a;
    const double p = a + w / 3.0, q = a + 2.0 * w / 3.0;
    const double mp = h(membership(mf, p)), mq = h(membership(mf, q));
    const double slope = (mq - mp) / (q - p);
    double ya = mp - slope * (p - a), yb = mq + slope * (b - q);
    const double va = h(membership(mf, a)), vb = h(membership(mf, b));
    if (std::fabs(ya - va) < 1e-9) ya = va;
    if (std::fabs(yb - vb) < 1e-9) yb = vb;
    s.yr[i] = ya;
    s.yl[i + 1] = yb;
  }
  s.yl[0] = s.yr[0];
  s.yr.back() = s.yl.back();
  const std::size_t n = nodes.size();
  s.first = 0;
  while (s.first + 1 < n && s.yr[s.first] == 0.0 && s.yl[s.first + 1] == 0.0) ++s.first;
  s.last = n - 1;
  while (s.last > s.first && s.yl[s.last] == 0.0 && s.yr[s.last - 1] == 0.0) --s.last;
  return s;
}

// --- validation -------------------------------------------------------------------------------

void validate_variables(EngineSpec& spec, Plan& m) {
  if (spec.inputs.empty()) throw Error("engine '" + spec.name + "' has no input variable");
  if (spec.outputs.empty()) throw Error("engine '" + spec.name + "' has no output variable");
  std::vector<std::string> names;
  for (const auto& v : spec.inputs) {
    validate(v);
    names.push_back(v.name);
  }
  for (const auto& v : spec.outputs) {
    validate(v);
    names.push_back(v.name);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (names[i] == names[j]) {
        const SourceLocation& w =
            i < spec.inputs.size() ? spec.inputs[i].where : spec.outputs[i - spec.inputs.size()].where;
        Error e("duplicate variable name '" + names[i] + "'");
        throw (w.line > 0 ? e.at(w) : e);
      }
    }
  }
  if (spec.integration != Integration::exact) {
    if (spec.resolution == 0) {
      spec.resolution = spec.integration == Integration::fuzzylite     ? 100
                        : spec.integration == Integration::jfuzzylogic ? 1000
                                                                       : 101;
    }
    if (spec.resolution < 2 || spec.resolution > 100000000) {
      throw Error("resolution must be between 2 and 1e8, got " + std::to_string(spec.resolution));
    }
  }
  if (spec.integration == Integration::fuzzylite) {
    m.eps = fuzzylite_eps;
    m.fire = fuzzylite_eps;
  }
}

void validate_terms(const EngineSpec& spec) {
  for (const auto& v : spec.inputs) {
    for (const auto& t : v.terms) {
      if (std::holds_alternative<Linear>(t.mf) || std::holds_alternative<Function>(t.mf)) {
        throw term_error(t, "term '" + t.name + "' of input '" + v.name + "' is a " +
                                std::string(type_name(t.mf)) + ", which only output terms of a "
                                "weighted_average or weighted_sum output can be");
      }
    }
  }
  for (const auto& o : spec.outputs) {
    const bool weighted = is_weighted(o.defuzzifier);
    if (o.resolution < 0 || o.resolution == 1 || o.resolution > 100000000) {
      Error e("resolution of output '" + o.name + "' must be 0 or between 2 and 1e8, got " +
              std::to_string(o.resolution));
      throw (o.where.line > 0 ? e.at(o.where) : e);
    }
    for (const auto& t : o.terms) {
      const bool sugeno = is_sugeno(t.mf);
      // fuzzylite's readings (WeightedTerms) take μ(w) where a term is not inverted.
      const bool inverted = weighted && !sugeno && o.weighted_terms != WeightedTerms::degree &&
                            is_monotonic(t.mf);
      if (weighted && !sugeno && !is_monotonic(t.mf) && o.weighted_terms == WeightedTerms::invert) {
        throw term_error(t, "output '" + o.name + "' uses " + std::string(name(o.defuzzifier)) +
                                ", which needs constant, linear or function terms (Takagi-Sugeno) or "
                                "monotonic ones (Tsukamoto: ramp, sigmoid, sshape, zshape, concave); "
                                "term '" + t.name + "' is a " + std::string(type_name(t.mf)));
      }
      if (inverted) {  // Tsukamoto: the term is inverted, which needs a finite shape
        // Within +-2^500, as the exact modes' ranges: beyond, the inverses' 2 * end and d * d
        // overflow to inf, and inf - inf is NaN.
        for (const double p : parameters(t.mf)) {
          if (!(std::fabs(p) <= 0x1p500)) {
            throw term_error(t, "Tsukamoto term '" + t.name + "' of output '" + o.name +
                                    "' needs finite parameters within +-2^500 (it is inverted at each "
                                    "rule's degree, and beyond that its inverse overflows)");
          }
        }
        const auto* g = std::get_if<Sigmoid>(&t.mf);
        if (g != nullptr && g->slope == 0.0) {
          throw term_error(t, "Tsukamoto term '" + t.name + "' of output '" + o.name +
                                  "' is a sigmoid of slope 0, constant at 0.5, which has no inverse "
                                  "(it is inverted at each rule's degree)");
        }
      }
      if (!weighted && sugeno) {
        throw term_error(t, std::string(type_name(t.mf)) + " term '" + t.name + "' of output '" +
                                o.name + "' has no area: use defuzzifier = weighted_average or weighted_sum");
      }
      if (const auto* lin = std::get_if<Linear>(&t.mf)) {
        const std::size_t n = lin->coefficients.size(), ni = spec.inputs.size();
        if (n != ni && n != ni + 1) {
          throw term_error(t, "linear term '" + t.name + "' of output '" + o.name + "' has " +
                                  std::to_string(n) + " coefficients; the engine has " +
                                  std::to_string(ni) + " inputs, so it needs " + std::to_string(ni) +
                                  " (no constant) or " + std::to_string(ni + 1));
        }
      }
    }
  }
}

// Function terms: formulas over the inputs, then the outputs (their latest values).
void compile_functions(const EngineSpec& spec, Plan& m) {
  std::vector<std::string> variable_names;
  for (const auto& v : spec.inputs) variable_names.push_back(v.name);
  for (const auto& v : spec.outputs) variable_names.push_back(v.name);
  for (const auto& o : spec.outputs) {
    for (const auto& t : o.terms) {
      const auto* f = std::get_if<Function>(&t.mf);
      if (f == nullptr) {
        m.term_function.push_back(no_term);
        continue;
      }
      try {
        m.functions.push_back(Expression::parse(f->formula, variable_names));
      } catch (const Error& e) {
        const int column = e.location() ? e.location()->column : 0;
        throw term_error(t, "in the formula of term '" + t.name + "' of output '" + o.name + "' (\"" +
                                f->formula + "\", column " + std::to_string(column) + "): " + e.message());
      }
      for (std::size_t u : m.functions.back().uses()) {
        if (u >= spec.inputs.size()) m.stateful = true;  // reads an output's latest value
      }
      m.term_function.push_back(m.functions.size() - 1);
    }
  }
}

// --- inputs -----------------------------------------------------------------------------------

// Term offsets, the finite triangles, and which inputs are partitions.
void plan_inputs(const EngineSpec& spec, Plan& m) {
  m.input_offset.resize(spec.inputs.size());
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    m.input_offset[i] = m.term_count;
    m.term_count += spec.inputs[i].terms.size();
    for (const Term& t : spec.inputs[i].terms) {
      FlatTriangle f;
      const Triangle* tri = std::get_if<Triangle>(&t.mf);
      if (tri != nullptr && m.eps == 0.0 && std::isfinite(tri->a) && std::isfinite(tri->c)) {
        f = {true, tri->a, tri->b, tri->c};
      }
      m.flat.push_back(f);
      m.peak.push_back(f.b);
    }
    const std::size_t off = m.input_offset[i], nt = spec.inputs[i].terms.size();
    bool part = nt >= 2;
    for (std::size_t t = 0; part && t < nt; ++t) {
      const FlatTriangle& f = m.flat[off + t];
      if (!f.is) part = false;
      else if (t + 1 < nt) {
        const FlatTriangle& g = m.flat[off + t + 1];
        if (!(g.is && f.b < g.b && g.a == f.b && f.c == g.b)) part = false;
      }
    }
    const double peak0 = part ? m.flat[off].b : 0.0;
    double inv = part ? static_cast<double>(nt - 1) / (m.flat[off + nt - 1].b - m.flat[off].b) : 0.0;
    if (!std::isfinite(inv)) inv = 0.0;  // only a guess: the search corrects it
    m.input.push_back({spec.inputs[i].min, spec.inputs[i].max, peak0, inv, m.flat[off].a, m.flat[off + nt - 1].c,
                       off, nt, 0, spec.inputs[i].out_of_range.value_or(spec.out_of_range), part});
  }
}

// --- rules ------------------------------------------------------------------------------------

// The rule's antecedent as a postfix program: the one place that reads Rule::antecedent. A
// Condition is well formed by construction (a connective joins two or more operands).
std::vector<Step> lower_antecedent(const Rule& r) { return lower(r.antecedent); }

// Appends the rule's program to the plan, validating its propositions.
void lower_condition(const EngineSpec& spec, const Rule& r, Plan& m) {
  const std::vector<Step> steps = lower_antecedent(r);
  std::size_t depth = 0;
  for (const Step& s : steps) {
    Instr ins{s.kind, s.connective};
    if (s.kind == Step::Kind::proposition) {
      const Proposition& p = s.proposition;
      check_power(r, p.hedges);
      const bool any = !p.hedges.empty() && p.hedges.back() == Hedge::any;
      if (p.output) {
        if (p.variable >= spec.outputs.size()) throw rule_error(r, "proposition on an unknown output index");
        if (p.term == no_term && !any) throw rule_error(r, "proposition without a term");
        if (p.term != no_term && p.term >= spec.outputs[p.variable].terms.size()) {
          throw rule_error(r, "proposition on an unknown term index of output '" +
                                  spec.outputs[p.variable].name + "'");
        }
        ins.output = true;
        ins.degree = any ? no_term : m.output_offset[p.variable] + p.term;
        m.chained = true;
      } else if (p.variable >= spec.inputs.size()) {
        throw rule_error(r, "proposition on an unknown input index");
      } else if (p.term == no_term) {
        if (!any) throw rule_error(r, "proposition without a term");
        ins.degree = no_term;
      } else {
        if (p.term >= spec.inputs[p.variable].terms.size()) {
          throw rule_error(r, "proposition on an unknown term index of input '" +
                                  spec.inputs[p.variable].name + "'");
        }
        ins.degree = any ? no_term : m.input_offset[p.variable] + p.term;
      }
      ins.hedge_begin = m.hedges.size();
      m.hedges.insert(m.hedges.end(), p.hedges.begin(), p.hedges.end());
      ins.hedge_end = m.hedges.size();
      ++depth;
      m.max_stack = std::max(m.max_stack, depth);
    } else {
      --depth;
    }
    m.program.push_back(ins);
  }
}

// Marks a rule that is a plain conjunction of hedge-free input propositions (`simple`).
void mark_simple(LoweredRule& cr, Plan& m) {
  cr.simple = true;
  cr.simple_begin = m.simple_index.size();
  for (std::size_t k = cr.begin; k < cr.end; ++k) {
    const Instr& ins = m.program[k];
    if (ins.kind == Step::Kind::proposition) {
      if (ins.hedge_begin != ins.hedge_end || ins.degree == no_term || ins.output) cr.simple = false;
      else m.simple_index.push_back(ins.degree);
    } else if (ins.connective != Connective::and_) {
      cr.simple = false;
    }
  }
  if (!cr.simple) m.simple_index.resize(cr.simple_begin);
  cr.simple_end = m.simple_index.size();
}

// The consequent set (output, term, hedges) of a conclusion, shared by equal conclusions.
std::size_t slot_of(const EngineSpec& spec, const Conclusion& c, const std::vector<Hedge>& set_hedges, Plan& m) {
  for (std::size_t s = 0; s < m.slots.size(); ++s) {
    if (m.slots[s].output == c.variable && m.slots[s].term == c.term && m.slots[s].hedges == set_hedges) return s;
  }
  Slot s{c.variable, c.term, set_hedges, false, {}, {}};
  const OutputVariable& ov = spec.outputs[c.variable];
  const Membership& mf = ov.terms[c.term].mf;
  s.linear = is_piecewise_linear(mf) && std::all_of(set_hedges.begin(), set_hedges.end(), [](Hedge h) {
               return h == Hedge::not_ || h == Hedge::any;
             });
  if (s.linear) s.shape = make_shape(mf, set_hedges, ov.min, ov.max);
  std::vector<double> pts = is_piecewise_linear(mf) ? vertices(mf) : parameters(mf);
  for (double p : pts) {
    if (p > ov.min && p < ov.max) s.split.push_back(p);
  }
  m.slots.push_back(std::move(s));
  return m.slots.size() - 1;
}

void lower_conclusions(const EngineSpec& spec, const Rule& r, TNorm implication,
                       std::vector<std::optional<TNorm>>& output_implication, Plan& m) {
  if (r.consequent.empty()) throw rule_error(r, "rule has no conclusion");
  for (const Conclusion& c : r.consequent) {
    if (c.variable >= spec.outputs.size()) throw rule_error(r, "conclusion on an unknown output index");
    if (c.term >= spec.outputs[c.variable].terms.size()) {
      throw rule_error(r, "conclusion on an unknown term index of output '" + spec.outputs[c.variable].name + "'");
    }
    if (std::find(c.hedges.begin(), c.hedges.end(), Hedge::any) != c.hedges.end()) {
      throw rule_error(r, "'any' cannot be used in a conclusion");
    }
    check_power(r, c.hedges);
    const OutputVariable& cov = spec.outputs[c.variable];
    const bool weighted_output = is_weighted(cov.defuzzifier);
    // Hedges act on the rule's degree (fuzzylite; and Sugeno conclusions under reshape, by the
    // inverse), or reshape the output term (the consequent set's hedges).
    const bool on_degree = m.cumulative || weighted_output;
    const std::vector<Hedge> set_hedges = on_degree ? std::vector<Hedge>{} : c.hedges;
    m.concl_hedge_begin.push_back(m.hedges.size());
    if (on_degree) m.hedges.insert(m.hedges.end(), c.hedges.begin(), c.hedges.end());
    m.concl_hedge_end.push_back(m.hedges.size());
    m.concl_inverse.push_back(on_degree && !m.cumulative ? 1 : 0);
    if (on_degree && !c.hedges.empty()) m.degree_hedges = true;
    // The custom weighted forms use the implication: one per output, as for Mamdani outputs.
    const bool custom = cov.defuzzifier == Defuzzifier::weighted_average_custom ||
                        cov.defuzzifier == Defuzzifier::weighted_sum_custom;
    if (!weighted_output || custom) {
      if (output_implication[c.variable] && *output_implication[c.variable] != implication) {
        throw rule_error(r, "output '" + cov.name + "' is concluded on by rule blocks with different "
                            "implications (" + std::string(name(*output_implication[c.variable])) +
                            " and " + std::string(name(implication)) + "); one output takes one implication");
      }
      output_implication[c.variable] = implication;
    }
    const std::size_t slot = slot_of(spec, c, set_hedges, m);
    m.outputs[c.variable].conclusions.push_back(m.concl_slot.size());
    m.concl_slot.push_back(slot);
    m.concl_output.push_back(c.variable);
  }
}

// Every rule, block by block, with its block's operators.
void lower_rules(const EngineSpec& spec, Plan& m) {
  const std::size_t block_count = std::max<std::size_t>(spec.blocks.size(), 1);
  std::vector<std::size_t> order(spec.rules.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Rule& r = spec.rules[i];
    if (r.block >= block_count) {
      throw rule_error(r, "rule names block " + std::to_string(r.block) + " but the engine has " +
                              std::to_string(block_count) + " block(s)");
    }
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return spec.rules[a].block < spec.rules[b].block; });
  m.cumulative = spec.conclusion_hedges == ConclusionHedges::degree;
  // Per output: the implication of the blocks that conclude on it (one, or a clear error).
  std::vector<std::optional<TNorm>> output_implication(spec.outputs.size());
  for (const std::size_t rule_index : order) {
    const Rule& r = spec.rules[rule_index];
    const RuleBlock* block = spec.blocks.empty() ? nullptr : &spec.blocks[r.block];
    if (!(r.weight >= 0.0 && r.weight <= 1.0)) {
      throw rule_error(r, "rule weight must be in [0, 1], got " + std::to_string(r.weight));
    }
    LoweredRule cr{m.program.size(), 0, r.weight, m.concl_slot.size(), 0};
    cr.spec_index = rule_index;
    cr.conjunction = block && block->conjunction ? *block->conjunction : spec.conjunction;
    cr.disjunction = block && block->disjunction ? *block->disjunction : spec.disjunction;
    cr.implication = block && block->implication ? *block->implication : spec.implication;
    lower_condition(spec, r, m);
    cr.end = m.program.size();
    mark_simple(cr, m);
    lower_conclusions(spec, r, cr.implication, output_implication, m);
    cr.concl_end = m.concl_slot.size();
    m.rules.push_back(cr);
  }
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    m.outputs[o].implication = output_implication[o].value_or(spec.implication);
  }
  // The table conjoins with the one conjunction every rule has: a single block's (a file whose
  // operators are all in its one rule block) evaluates as the same engine with them at its top.
  m.table_conjunction = m.rules.empty() ? spec.conjunction : m.rules.front().conjunction;
}

// --- outputs and fast paths ---------------------------------------------------------------

// Per output: its operators, resolution, whether the exact walk applies, and the workspace's
// bounds on breakpoints and activated sets.
void plan_outputs(const EngineSpec& spec, Plan& m) {
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    OutputPlan& oi = m.outputs[o];
    const OutputVariable& ov = spec.outputs[o];
    const bool weighted = is_weighted(ov.defuzzifier);
    oi.aggregation = ov.aggregation.value_or(spec.aggregation);
    oi.resolution = spec.integration == Integration::exact ? 0 : ov.resolution > 0 ? ov.resolution : spec.resolution;
    bool exact = (oi.implication == TNorm::minimum || oi.implication == TNorm::product) &&
                 (oi.aggregation == SNorm::maximum || oi.aggregation == SNorm::probabilistic_sum ||
                  oi.aggregation == SNorm::bounded_sum || oi.aggregation == SNorm::unbounded_sum);
    oi.merge = oi.aggregation == SNorm::maximum && !weighted;
    std::size_t points = 2, active = 0;
    std::vector<std::size_t> seen;
    for (std::size_t c : oi.conclusions) {
      const Slot& s = m.slots[m.concl_slot[c]];
      if (!s.linear) exact = false;
      const bool fresh = std::find(seen.begin(), seen.end(), m.concl_slot[c]) == seen.end();
      if (oi.merge && !fresh) continue;
      seen.push_back(m.concl_slot[c]);
      ++active;
      points += s.shape.x.size() + 2 * s.shape.x.size() + s.split.size() + 2;
    }
    m.max_points = std::max(m.max_points, points);
    m.max_active = std::max(m.max_active, std::max<std::size_t>(active, 1));
    oi.method = weighted                                      ? Method::weighted
                : spec.integration == Integration::fuzzylite ? Method::sampled_fuzzylite
                : spec.integration == Integration::octave    ? Method::sampled_octave
                : spec.integration == Integration::jfuzzylogic ? Method::sampled_jfuzzylogic
                : exact                                       ? Method::exact
                                                              : Method::adaptive;
    // The exact and adaptive integrals' moments ∫z·μ(z)dz (which also steer the adaptive
    // refinement) stay below DBL_MAX for |z| ≤ 2^500; the sampled modes scale their abscissae
    // instead (abscissa_scale).
    if ((oi.method == Method::exact || oi.method == Method::adaptive) &&
        std::max(std::fabs(ov.min), std::fabs(ov.max)) > 0x1p500) {
      Error e("output '" + ov.name + "' has the range [" + format_number(ov.min) + ", " + format_number(ov.max) +
              "]: its exact " + std::string(name(ov.defuzzifier)) + " needs a range within ±2^500 (about " +
              "±3.27e150), where the moment ∫z·μ(z)dz cannot overflow (the --compat modes accept any range)");
      throw (ov.where.line > 0 ? e.at(ov.where) : e);
    }
  }
  if (m.max_active > kMaxGauss * 2 - 3) {
    for (OutputPlan& oi : m.outputs) {  // polynomial degree too high for the Gauss table
      if (oi.aggregation == SNorm::probabilistic_sum && oi.method == Method::exact) oi.method = Method::adaptive;
    }
  }
}

// The rule table, when every rule is a plain conjunction naming each input exactly once, all with
// one conjunction (table_conjunction): keys are the tuples of the rules' terms. Returns whether it
// applies.
bool plan_table(const EngineSpec& spec, Plan& m) {
  std::size_t keys = 1;
  bool ok = !m.rules.empty() && !m.chained && !m.degree_hedges &&
            std::all_of(m.rules.begin(), m.rules.end(),
                        [&](const LoweredRule& cr) { return cr.conjunction == m.table_conjunction; });
  RuleTable& table = m.table;
  table.stride.assign(spec.inputs.size(), 0);
  for (std::size_t i = spec.inputs.size(); i-- > 0;) {
    table.stride[i] = keys;
    m.input[i].stride = keys;
    keys *= spec.inputs[i].terms.size();
    if (keys > (1u << 20)) ok = false;
  }
  std::vector<std::size_t> key_of(m.rules.size(), 0);
  for (std::size_t r = 0; ok && r < m.rules.size(); ++r) {
    const LoweredRule& cr = m.rules[r];
    if (!cr.simple || cr.simple_end - cr.simple_begin != spec.inputs.size()) {
      ok = false;
      break;
    }
    std::vector<bool> seen(spec.inputs.size(), false);
    std::size_t key = 0;
    for (std::size_t k = cr.simple_begin; k < cr.simple_end; ++k) {
      const std::size_t deg = m.simple_index[k];
      std::size_t input = spec.inputs.size() - 1;
      while (m.input_offset[input] > deg) --input;
      if (seen[input]) ok = false;
      seen[input] = true;
      key += (deg - m.input_offset[input]) * table.stride[input];
    }
    key_of[r] = key;
  }
  if (!ok) return false;
  table.begin.assign(keys + 1, 0);
  for (std::size_t r = 0; r < m.rules.size(); ++r) ++table.begin[key_of[r] + 1];
  for (std::size_t k = 0; k < keys; ++k) table.begin[k + 1] += table.begin[k];
  table.rules.assign(m.rules.size(), 0);
  std::vector<std::uint32_t> fill(table.begin.begin(), table.begin.end() - 1);
  for (std::size_t r = 0; r < m.rules.size(); ++r) table.rules[fill[key_of[r]]++] = static_cast<std::uint32_t>(r);
  table.entry_begin.assign(keys + 1, 0);
  for (std::size_t k = 0; k < keys; ++k) {
    for (std::uint32_t e = table.begin[k]; e < table.begin[k + 1]; ++e) {
      const LoweredRule& cr = m.rules[table.rules[e]];
      for (std::size_t c = cr.concl_begin; c < cr.concl_end; ++c) {
        table.entries.push_back({cr.weight, static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(m.concl_slot[c])});
      }
    }
    table.entry_begin[k + 1] = static_cast<std::uint32_t>(table.entries.size());
  }
  table.single = m.concl_slot.size() < RuleTable::none;
  table.by_key.assign(keys, {0.0, RuleTable::none, 0});
  for (std::size_t k = 0; k < keys; ++k) {
    const std::uint32_t n = table.entry_begin[k + 1] - table.entry_begin[k];
    if (n > 1) table.single = false;
    if (n == 1) table.by_key[k] = table.entries[table.entry_begin[k]];
  }
  if (!table.single) table.by_key.clear();
  return true;
}

// The closed-form centroid (Method::fast_centroid) of output o: its elementary intervals and each
// set's line on them. Applies to exact centroid outputs with max aggregation.
void plan_fast_output(const EngineSpec& spec, std::size_t o, Plan& m) {
  OutputPlan& oi = m.outputs[o];
  std::vector<std::size_t> local_slots;
  for (std::size_t s = 0; s < m.slots.size(); ++s) {
    if (m.slots[s].output == o) local_slots.push_back(s);
  }
  if (!(oi.method == Method::exact && oi.merge && spec.outputs[o].defuzzifier == Defuzzifier::centroid)) return;
  FastOutput f;
  std::vector<double> nodes;
  for (std::size_t s : local_slots) nodes.insert(nodes.end(), m.slots[s].shape.x.begin(), m.slots[s].shape.x.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  using Line = FastOutput::Line;
  for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
    const double p = nodes[j], q = nodes[j + 1], mid = std::midpoint(p, q);
    FastOutput::Interval iv{p, q, q - p, static_cast<std::uint32_t>(f.lines.size()), 0};
    for (std::size_t s : local_slots) {
      const Shape& sh = m.slots[s].shape;
      std::size_t i = 0;
      while (i + 2 < sh.x.size() && sh.x[i + 1] <= mid) ++i;
      double gp = 0.0, gq = 0.0;
      sh.ends(i, p, q, gp, gq);
      if (gp == 0.0 && gq == 0.0) continue;
      f.lines.push_back({gp, gq, static_cast<std::uint32_t>(s)});
    }
    iv.end = static_cast<std::uint32_t>(f.lines.size());
    if (iv.end - iv.begin > 8) return;  // the local buffers of fast_centroid_sum hold 8
    if (iv.end - iv.begin == 2) {
      const Line& a = f.lines[iv.begin];
      const Line& b = f.lines[iv.begin + 1];
      auto falls = [](const Line& l) { return l.gp == 1.0 && l.gq == 0.0; };
      auto rises = [](const Line& l) { return l.gp == 0.0 && l.gq == 1.0; };
      if ((falls(a) && rises(b)) || (falls(b) && rises(a))) {
        iv.pair = true;
        iv.falling = falls(a) ? a.slot : b.slot;
        iv.rising = falls(a) ? b.slot : a.slot;
      }
    }
    f.intervals.push_back(iv);
  }
  f.slots = std::move(local_slots);
  oi.fast = std::move(f);
  oi.method = Method::fast_centroid;
}

// The grid path (Grid), when the engine is one fast output over partition inputs and a table
// with at most one conclusion per key. Returns whether it applies.
bool plan_grid(const EngineSpec& spec, Plan& m) {
  Grid& g = m.grid;
  const std::size_t ni = spec.inputs.size();
  const bool ok = m.path == Path::table_direct && m.table.single && m.table_conjunction == TNorm::minimum &&
                  m.fire == 0.0 && m.eps == 0.0 && spec.outputs.size() == 1 && ni >= 1 &&
                  ni <= Grid::max_inputs && m.slots.size() <= Grid::max_slots && !m.chained &&
                  !m.degree_hedges &&
                  std::all_of(m.input.begin(), m.input.end(), [](const InputPlan& in) { return in.partition; });
  if (!ok) return false;
  g.n = ni;
  g.slots = m.slots.size();
  g.by_key.reserve(m.table.by_key.size());
  for (const auto& e : m.table.by_key) {
    if (e.concl == RuleTable::none) g.by_key.push_back({0.0, static_cast<std::uint32_t>(g.slots)});
    else g.by_key.push_back({e.weight, e.slot});
  }
  for (const auto& e : g.by_key) {
    if (e.slot != g.slots && e.weight != 1.0) g.unit = false;
  }
  for (std::size_t c = 0; c < (std::size_t{1} << ni); ++c) {
    for (std::size_t i = 0; i < ni; ++i) {
      if ((c >> (ni - 1 - i)) & 1u) g.corner[c] += m.table.stride[i];
    }
  }
  const OutputPlan& oi = m.outputs[0];
  g.clip = oi.implication == TNorm::minimum;
  g.cells = g.clip && std::all_of(oi.fast.intervals.begin(), oi.fast.intervals.end(),
                                  [](const FastOutput::Interval& iv) { return iv.pair; });
  if (g.cells) {
    for (const auto& iv : oi.fast.intervals) g.cell.push_back({iv.p, iv.w, iv.falling, iv.rising});
  }
  g.out_lo = spec.outputs[0].min;
  g.out_hi = spec.outputs[0].max;
  g.lock_range = spec.outputs[0].lock_range;
  return true;
}

// The firing path: the grid, else the rule table (direct when every output is a fast centroid,
// which reads the merged degrees firing writes), else every rule's program.
void plan_path(const EngineSpec& spec, Plan& m) {
  m.path = Path::general;
  if (!plan_table(spec, m)) return;
  const bool fast = std::all_of(m.outputs.begin(), m.outputs.end(),
                                [](const OutputPlan& oi) { return oi.method == Method::fast_centroid; });
  m.path = fast ? Path::table_direct : Path::table;
  if (plan_grid(spec, m)) m.path = Path::grid;
}

}  // namespace

Plan compile(EngineSpec spec) {
  Plan m;
  validate_variables(spec, m);
  validate_terms(spec);
  compile_functions(spec, m);
  for (const auto& o : spec.outputs) {
    m.output_offset.push_back(m.output_term_count);
    m.output_term_count += o.terms.size();
    if (o.lock_previous) m.stateful = true;
  }
  plan_inputs(spec, m);
  m.outputs.resize(spec.outputs.size());
  lower_rules(spec, m);
  plan_outputs(spec, m);
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) plan_fast_output(spec, o, m);
  plan_path(spec, m);
  m.spec = std::move(spec);
  return m;
}

std::string_view name(Method m) noexcept {
  switch (m) {
    case Method::fast_centroid: return "closed-form centroid";
    case Method::exact: return "exact pieces";
    case Method::adaptive: return "adaptive Gauss-Kronrod";
    case Method::sampled_fuzzylite: return "fuzzylite sampling";
    case Method::sampled_octave: return "Octave sampling";
    case Method::sampled_jfuzzylogic: return "jFuzzyLogic sampling";
    case Method::weighted: return "weighted";
  }
  return "adaptive Gauss-Kronrod";
}

std::string_view name(Path p) noexcept {
  switch (p) {
    case Path::grid: return "grid";
    case Path::table_direct: return "rule table (direct)";
    case Path::table: return "rule table";
    case Path::general: return "general";
  }
  return "general";
}

std::string describe_plan(const Plan& plan, std::size_t o) {
  const OutputPlan& op = plan.outputs[o];
  const OutputVariable& ov = plan.spec.outputs[o];
  std::string s = "plan: path " + std::string(name(plan.path)) + ", " + std::string(name(ov.defuzzifier)) +
                  " by " + std::string(name(op.method));
  if (op.method == Method::sampled_fuzzylite || op.method == Method::sampled_octave ||
      op.method == Method::sampled_jfuzzylogic) {
    s += " (" + std::to_string(op.resolution) + " samples)";
  }
  return s;
}

}  // namespace fuzzy::detail
