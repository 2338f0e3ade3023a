// The general backend in double (codegen.hpp): NAME_evaluate for any plan the exact mode
// evaluates, computing what Engine::Impl::evaluate_general computes (engine/fire.cpp: fuzzify,
// fuzzify_and_fire, fire_rule, gather; engine/exact.cpp: defuzzify; engine/sampled.cpp: weighted)
// with the same operations in the same order. Fuzzification and firing are straight-line code, one
// statement per term and per rule; the defuzzification of a Mamdani output is emit_defuzzify's.
#include <algorithm>
#include <string>
#include <variant>
#include <vector>

#include "codegen.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy::detail::codegen {
namespace {

std::string num(std::size_t v) { return std::to_string(v); }

// The antecedent of a non-simple rule as one C expression: the postfix program of the plan
// (fuzzify_and_fire's stack machine) turned into nested calls, operands in the same order.
std::string antecedent(const Context& c, const LoweredRule& r) {
  const Plan& p = c.plan;
  std::vector<std::string> stack;
  for (std::size_t k = r.begin; k < r.end; ++k) {
    const Instr& ins = p.program[k];
    if (ins.kind == Step::Kind::proposition) {
      std::string mu = ins.degree == no_term ? "1.0" : (ins.output ? "od[" : "d[") + num(ins.degree) + "]";
      for (std::size_t h = ins.hedge_end; h > ins.hedge_begin; --h) mu = c_hedge(c, p.hedges[h - 1], mu, false);
      stack.push_back(mu);
    } else {
      std::string b = std::move(stack.back());
      stack.pop_back();
      std::string a = std::move(stack.back());
      stack.back() = ins.connective == Connective::and_ ? c_tnorm(c, r.conjunction, a, b)
                                                        : c_snorm(c, r.disjunction, a, b);
    }
  }
  return stack.empty() ? "0.0" : stack.back();
}

// Firing one rule (fire_rule: fire_conclusions or fire_general), its degree in g.
std::string fire(const Context& c, const LoweredRule& r) {
  const Plan& p = c.plan;
  std::string s;
  if (r.weight != 1.0) s += "  g = g * " + c_double(r.weight) + ";\n";  // x * 1 == x: skipped
  s += "  if (!(g > " + c_double(p.fire) + ")) g = 0.0;\n";
  if (!p.degree_hedges && !p.chained) {
    for (std::size_t k = r.concl_begin; k < r.concl_end; ++k) s += "  act[" + num(k) + "] = g;\n";
    return s;
  }
  // fire_general: the conclusion hedges act on the degree (carried over when cumulative), and the
  // output degrees the chained conditions read.
  s += "  h = g;\n";
  for (std::size_t k = r.concl_begin; k < r.concl_end; ++k) {
    std::string d = p.cumulative ? "h" : "g";
    for (std::size_t hh = p.concl_hedge_end[k]; hh > p.concl_hedge_begin[k]; --hh)
      d = c_hedge(c, p.hedges[hh - 1], d, p.concl_inverse[k] != 0);
    if (p.concl_hedge_end[k] > p.concl_hedge_begin[k]) {
      s += "  h = g > 0.0 ? " + d + " : " + (p.cumulative ? "h" : "g") + ";\n";
    } else if (!p.cumulative) {
      s += "  h = g;\n";
    }
    s += "  act[" + num(k) + "] = h;\n";
    if (p.chained) {
      const std::size_t o = p.concl_output[k];
      const std::string od = "od[" + num(p.output_offset[o] + p.slots[p.concl_slot[k]].term) + "]";
      s += "  if (h > 0.0) " + od + " = " + c_snorm(c, p.outputs[o].aggregation, od, "h") + ";\n";
    }
  }
  return s;
}

// The order in which fired conclusions reach gather(): the rules' order, or on the rule table the
// keys' order (walk_table's odometer visits the keys of the nonzero terms in ascending order).
std::vector<std::size_t> firing_order(const Plan& p) {
  std::vector<std::size_t> order;
  if (p.path == Path::table) {
    for (std::size_t key = 0; key + 1 < p.table.begin.size(); ++key) {
      for (std::uint32_t k = p.table.begin[key]; k < p.table.begin[key + 1]; ++k) {
        const LoweredRule& r = p.rules[p.table.rules[k]];
        for (std::size_t cc = r.concl_begin; cc < r.concl_end; ++cc) order.push_back(cc);
      }
    }
    return order;
  }
  for (const LoweredRule& r : p.rules)
    for (std::size_t cc = r.concl_begin; cc < r.concl_end; ++cc) order.push_back(cc);
  return order;
}

// gather(o): the fired (slot, degree) pairs of output o in sl[] and dg[], n of them.
std::string gather(const Context& c, std::size_t o, const std::vector<std::size_t>& order) {
  const Plan& p = c.plan;
  const OutputPlan& oi = p.outputs[o];
  std::string s = "  n = 0;\n";
  if (p.path == Path::grid || p.path == Path::table_direct) {
    // Firing merged the degrees per set (max), listed in the order of the output's sets.
    std::vector<std::size_t> seen;
    for (std::size_t slot : oi.fast.slots) {
      std::string e;
      for (std::size_t cc : order) {
        if (p.concl_output[cc] != o || p.concl_slot[cc] != slot) continue;
        e = e.empty() ? "act[" + num(cc) + "]" : c_snorm(c, SNorm::maximum, e, "act[" + num(cc) + "]");
      }
      if (e.empty()) continue;
      s += "  g = " + e + ";\n  if (g > 0.0) {\n    sl[n] = " + num(slot) + ";\n    dg[n] = g;\n    ++n;\n  }\n";
    }
    return s;
  }
  for (std::size_t cc : order) {
    if (p.concl_output[cc] != o) continue;
    s += "  " + c.name + (oi.merge ? "_gather_merge" : "_gather") + "(&n, sl, dg, " + num(p.concl_slot[cc]) +
         ", act[" + num(cc) + "]);\n";
  }
  return s;
}

// weighted(o, ws, n): the (w, z) pairs of a Takagi-Sugeno or Tsukamoto output, then the average or sum.
std::string weighted(const Context& c, std::size_t o) {
  const Plan& p = c.plan;
  const OutputVariable& ov = p.spec.outputs[o];
  const std::string n = c.name + "_";
  std::string s = "  for (k = 0; k < n; ++k) {\n    switch (sl[k]) {\n";
  for (std::size_t slot = 0; slot < p.slots.size(); ++slot) {
    if (p.slots[slot].output != o) continue;
    const Membership& mf = ov.terms[p.slots[slot].term].mf;
    std::string z;
    if (const auto* k = std::get_if<Singleton>(&mf)) {
      z = "      z[k] = " + c_double(k->value) + ";\n";
    } else if (const auto* lin = std::get_if<Linear>(&mf)) {
      const std::size_t ni = p.spec.inputs.size();
      z = "      z[k] = " + c_double(lin->coefficients.size() > ni ? lin->coefficients[ni] : 0.0) + ";\n";
      for (std::size_t i = 0; i < ni && i < lin->coefficients.size(); ++i)
        z += "      z[k] += " + c_double(lin->coefficients[i]) + " * x[" + num(i) + "];\n";
    } else if (std::holds_alternative<Function>(mf)) {
      throw Error("cannot generate: output '" + ov.name + "' has a Function term; the C generator admits none");
    } else if (ov.weighted_terms == WeightedTerms::degree ||
               (ov.weighted_terms == WeightedTerms::invert_or_degree && !is_monotonic(mf))) {
      z = "      z[k] = " + c_membership(c, mf, "dg[k]") + ";\n";
    } else {
      // A degree above 1 (an unbounded-sum disjunction) is inverted at 1.
      z = "      z[k] = " + c_tsukamoto(c, mf, n + "min(dg[k], 1.0)", ov.min, ov.max) + ";\n";
    }
    s += "    case " + num(slot) + ":\n" + z + "      break;\n";
  }
  s += "    default:\n      z[k] = NAN;\n      break;\n    }\n  }\n";
  if (p.spec.sugeno == SugenoSemantics::locations) {
    // Octave's toolkit: the pairs sorted by z (stable), equal z merged with the aggregation.
    s += "  if (n > 1) {\n"
         "    for (k = 1; k < n; ++k) {\n"
         "      const double zi = z[k], wi = dg[k];\n"
         "      size_t j = k;\n"
         "      while (j > 0 && z[j - 1] > zi) {\n        z[j] = z[j - 1];\n        dg[j] = dg[j - 1];\n        --j;\n      }\n"
         "      z[j] = zi;\n      dg[j] = wi;\n    }\n"
         "    for (k = 0; k + 1 < n; ++k) {\n"
         "      if (z[k] == z[k + 1]) {\n        dg[k + 1] = " +
         c_snorm(c, p.outputs[o].aggregation, "dg[k]", "dg[k + 1]") + ";\n        dg[k] = 0.0;\n      }\n    }\n  }\n";
  }
  const Defuzzifier d = ov.defuzzifier;
  s += "  num = 0.0;\n  den = 0.0;\n  for (k = 0; k < n; ++k) {\n    if (dg[k] == 0.0) continue;\n";
  if (d == Defuzzifier::weighted_average_custom || d == Defuzzifier::weighted_sum_custom) {
    // fuzzylite 6.0's custom forms: the implication multiplies, the aggregation sums.
    const TNorm imp = p.outputs[o].implication;
    const SNorm agg = p.outputs[o].aggregation;
    s += "    num = " + c_snorm(c, agg, "num", c_tnorm(c, imp, "dg[k]", "z[k]")) + ";\n";
    s += "    den = " + c_snorm(c, agg, "den", "dg[k]") + ";\n  }\n";
    s += d == Defuzzifier::weighted_sum_custom ? "  v = num;\n" : "  v = num / den;\n";
    return s;
  }
  s += "    num += dg[k] * z[k];\n    den += dg[k];\n  }\n";
  s += d == Defuzzifier::weighted_sum ? "  v = num;\n  (void)den;\n" : "  v = num / den;\n";
  return s;
}

}  // namespace

std::string emit_general(const Context& c) {
  const Plan& p = c.plan;
  const std::string n = c.name + "_";
  const std::size_t ni = p.spec.inputs.size(), no = p.spec.outputs.size();
  for (std::size_t o = 0; o < no; ++o) {
    const Method m = p.outputs[o].method;
    if (m == Method::sampled_fuzzylite || m == Method::sampled_octave || m == Method::sampled_jfuzzylogic) {
      throw Error("cannot generate: output '" + p.spec.outputs[o].name + "' is defuzzified by sampling (" +
                  std::string(name(m)) + "); the C generator takes the exact integration only");
    }
  }
  std::string s = emit_term_support(c);
  // gather()'s two forms: append, or merge per set under max aggregation (OutputPlan::merge).
  s += c.upper + "_MAYBE_UNUSED static inline void " + n +
       "gather(size_t *n, size_t sl[], double dg[], size_t slot, double a) {\n"
       "  if (!(a > 0.0)) return;\n  sl[*n] = slot;\n  dg[*n] = a;\n  ++*n;\n}\n";
  s += c.upper + "_MAYBE_UNUSED static inline void " + n +
       "gather_merge(size_t *n, size_t sl[], double dg[], size_t slot, double a) {\n"
       "  size_t k = 0;\n  if (!(a > 0.0)) return;\n"
       "  while (k < *n && sl[k] != slot) ++k;\n"
       "  if (k < *n) {\n    dg[k] = " + n + "max(dg[k], a);\n    return;\n  }\n"
       "  sl[*n] = slot;\n  dg[*n] = a;\n  ++*n;\n}\n\n";
  std::vector<bool> weighted_out(no);
  for (std::size_t o = 0; o < no; ++o) {
    weighted_out[o] = p.outputs[o].method == Method::weighted;
    if (!weighted_out[o]) s += emit_defuzzify(c, o) + "\n";
  }
  const bool any_weighted = std::find(weighted_out.begin(), weighted_out.end(), true) != weighted_out.end();

  const std::size_t nconcl = std::max<std::size_t>(p.concl_slot.size(), 1);
  std::size_t per_output = 1;
  for (const OutputPlan& oi : p.outputs) per_output = std::max(per_output, oi.conclusions.size());
  s += "int " + n + "evaluate(" + (c.stateful ? n + "state *state, " : std::string()) +
       "const double in[], double out[]) {\n";
  s += "  double x[" + num(std::max<std::size_t>(ni, 1)) + "];\n";
  s += "  double d[" + num(std::max<std::size_t>(p.term_count, 1)) + "];\n";
  s += "  double act[" + num(nconcl) + "];\n";
  if (p.chained) s += "  double od[" + num(std::max<std::size_t>(p.output_term_count, 1)) + "];\n";
  s += "  size_t sl[" + num(per_output) + "];\n  double dg[" + num(per_output) + "];\n";
  if (any_weighted) s += "  double z[" + num(per_output) + "];\n  double num, den;\n  size_t k;\n";
  s += "  double g, v, mu;\n";
  if (p.degree_hedges || p.chained) s += "  double h;\n";
  s += "  size_t i, n;\n";
  // fuzzify(): a NaN input anywhere gives 1, else an input out of its range under `error` gives 2.
  s += "  for (i = 0; i < " + c.upper + "_INPUTS; ++i) {\n    if (in[i] != in[i]) {\n"
       "      for (i = 0; i < " + c.upper + "_OUTPUTS; ++i) out[i] = NAN;\n      return 1;\n    }\n  }\n";
  std::string err;
  for (std::size_t i = 0; i < ni; ++i) {
    const InputPlan& g = p.input[i];
    if (g.oor == OutOfRange::error) {
      err += std::string(err.empty() ? "" : " ||\n      ") + "in[" + num(i) + "] < " + c_double(g.lo) + " || in[" +
             num(i) + "] > " + c_double(g.hi);
    }
  }
  if (!err.empty()) {
    s += "  if (" + err + ") {\n    for (i = 0; i < " + c.upper + "_OUTPUTS; ++i) out[i] = NAN;\n    return 2;\n  }\n";
  }
  for (std::size_t i = 0; i < ni; ++i) {
    const InputPlan& g = p.input[i];
    const std::string in = "in[" + num(i) + "]";
    s += "  /* input " + num(i) + ": " + c_comment(p.spec.inputs[i].name) + " */\n";
    if (g.oor == OutOfRange::clamp) {
      s += "  x[" + num(i) + "] = " + in + " < " + c_double(g.lo) + " ? " + c_double(g.lo) + " : " + c_double(g.hi) +
           " < " + in + " ? " + c_double(g.hi) + " : " + in + ";\n";
    } else {
      s += "  x[" + num(i) + "] = " + in + ";\n";
    }
    const std::vector<Term>& terms = p.spec.inputs[i].terms;
    for (std::size_t t = 0; t < terms.size(); ++t) {
      s += "  mu = " + c_membership(c, terms[t].mf, "x[" + num(i) + "]") + ";\n";
      s += "  d[" + num(g.off + t) + "] = mu != mu ? 0.0 : mu;\n";
    }
  }
  if (p.chained) s += "  for (i = 0; i < " + num(p.output_term_count) + "; ++i) od[i] = 0.0;\n";
  // Firing, rule by rule (fuzzify_and_fire's loop; the rule table fires the same degrees).
  for (const LoweredRule& r : p.rules) {
    s += "  /* rule " + num(r.spec_index + 1) + " */\n";
    if (r.simple) {
      // simple_degree: a plain conjunction, stopping at the first proposition that does not hold.
      s += "  g = d[" + num(p.simple_index[r.simple_begin]) + "];\n";
      for (std::size_t k = r.simple_begin + 1; k < r.simple_end; ++k) {
        s += "  if (g > 0.0) g = " + c_tnorm(c, r.conjunction, "g", "d[" + num(p.simple_index[k]) + "]") + ";\n";
      }
    } else {
      s += "  g = " + antecedent(c, r) + ";\n";
    }
    s += fire(c, r);
  }
  // Per output: gather, defuzzify, then what evaluate_general does with the value.
  const std::vector<std::size_t> order = firing_order(p);
  for (std::size_t o = 0; o < no; ++o) {
    const OutputVariable& ov = p.spec.outputs[o];
    s += "  /* output " + num(o) + ": " + c_comment(ov.name) + " */\n";
    s += gather(c, o, order);
    const std::string prev = "state->previous[" + num(o) + "]";
    std::string fallback = c_double(ov.fallback());
    if (ov.lock_previous && c.stateful) fallback = prev + " == " + prev + " ? " + prev + " : " + fallback;
    s += "  if (n == 0) {\n    v = " + fallback + ";\n  } else {\n";
    if (weighted_out[o]) {
      std::string w = weighted(c, o);
      std::string indented;
      for (std::size_t a = 0; a < w.size();) {
        const std::size_t e = w.find('\n', a);
        indented += "  " + w.substr(a, e - a + 1);
        a = e + 1;
      }
      s += indented;
    } else {
      s += "    v = " + n + "defuzzify_" + num(o) + "(n, sl, dg);\n";
    }
    s += "  }\n";
    if (ov.lock_range) {
      s += "  if (v == v) v = v < " + c_double(ov.min) + " ? " + c_double(ov.min) + " : " + c_double(ov.max) +
           " < v ? " + c_double(ov.max) + " : v;\n";
    }
    if (c.stateful) s += "  if (v - v == 0.0) " + prev + " = v;\n";  // finite
    s += "  out[" + num(o) + "] = v;\n";
  }
  s += "  (void)x;\n  (void)d;\n  (void)act;\n  (void)g;\n  (void)mu;\n  return 0;\n}\n";
  return s;
}

}  // namespace fuzzy::detail::codegen
