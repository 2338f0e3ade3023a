// emit_grid (codegen.hpp): the grid path (Path::grid with partition cells, plan.hpp's Grid) as
// straight-line C. It mirrors Engine::Impl::run and evaluate_grid (fire.cpp), fuzzify,
// partition_degrees and partition_cell (evaluator.hpp) operation by operation, with the plan's
// numbers as exact hexadecimal literals, so that it computes the engine's results to the bit:
//   - the statuses first: a NaN input anywhere gives 1, else an input out of range under `error` 2;
//   - per input the clamp, the cell of x (the number of peaks <= x, counted by comparisons: the
//     same cell as the engine's guess-and-correct search) and the two degrees of the cell;
//   - the min of every corner of the block of cells, input 0 the most significant bit;
//   - the rule table as one consequent set per key (and a weight when not all are 1), the sets'
//     degrees merged by max;
//   - the area and moment of each output cell (partition_cell), the centroid, its clamp to the
//     output's range, the fallback (the default, or lock_previous's last value), lock_range.
// std::min(a, b) is spelled b < a ? b : a, std::max(a, b) a < b ? b : a and std::clamp(v, lo, hi)
// v < lo ? lo : hi < v ? hi : v, as the C++ library defines them.
#include <cstddef>
#include <string>

#include "codegen.hpp"

namespace fuzzy::detail::codegen {
namespace {

std::string lit(double v) { return c_double(v); }

std::string min_of(const std::string& a, const std::string& b) { return b + " < " + a + " ? " + b + " : " + a; }

// The static const data: each input's peaks and the rule table.
std::string grid_data(const Context& c) {
  const Plan& p = c.plan;
  const Grid& g = p.grid;
  std::string s;
  for (std::size_t i = 0; i < g.n; ++i) {
    const InputPlan& in = p.input[i];
    s += "/* The peaks of input " + std::to_string(i) + "'s triangles, ascending. */\n";
    s += "static const double " + c.name + "_peak_" + std::to_string(i) + "[" + std::to_string(in.nt) + "] = {";
    for (std::size_t k = 0; k < in.nt; ++k) s += (k ? ", " : "") + lit(p.peak[in.off + k]);
    s += "};\n";
  }
  s += "/* The rule table: per key (sum of term index times stride), the consequent set of its rule\n"
       " * (" + std::to_string(g.slots) + ": no rule)";
  s += g.unit ? ". */\n" : " and the rule's weight. */\n";
  const char* type = g.slots < 255 ? "unsigned char" : "unsigned short";
  s += "static const " + std::string(type) + " " + c.name + "_slot[" + std::to_string(g.by_key.size()) + "] = {";
  for (std::size_t k = 0; k < g.by_key.size(); ++k) s += (k ? ", " : "") + std::to_string(g.by_key[k].slot);
  s += "};\n";
  if (!g.unit) {
    s += "static const double " + c.name + "_weight[" + std::to_string(g.by_key.size()) + "] = {";
    for (std::size_t k = 0; k < g.by_key.size(); ++k) s += (k ? ", " : "") + lit(g.by_key[k].weight);
    s += "};\n";
  }
  // partition_cell, the same expressions (1/6 and 1/3 as the doubles C++ folds them to).
  s += "\n/* The area and moment of one output cell with min implication (the sets falling and rising\n"
       " * across it at degrees A and B), on s in [0, 1]. */\n";
  s += "static void " + c.name + "_cell(double A, double B, double *area, double *moment) {\n";
  s += "  const double c = 1.0 - A;\n";
  s += "  const double area_a = A - 0.5 * A * A;\n";
  s += "  const double moment_a = 0.5 * A * c * c + A * A * (3.0 - 2.0 * A) * " + lit(1.0 / 6.0) + ";\n";
  s += "  const double area_b = B - 0.5 * B * B;\n";
  s += "  const double moment_b = B * B * B * " + lit(1.0 / 3.0) + " + 0.5 * B * (1.0 - B * B);\n";
  s += "  const double m = " + min_of("A", "B") + ";\n";
  s += "  const double t = " + min_of("m", "0.5") + ";\n";
  s += "  const double area_m = t - t * t;\n";
  s += "  *area = area_a + area_b - area_m;\n";
  s += "  *moment = moment_a + moment_b - 0.5 * area_m;\n";
  s += "}\n\n";
  return s;
}

// Input i: the clamp, the cell and its degrees lo_i, hi_i, and its part of the key.
std::string fuzzify_input(const Context& c, std::size_t i) {
  const InputPlan& in = c.plan.input[i];
  const std::string I = std::to_string(i), x = "x" + I, pk = c.name + "_peak_" + I;
  const double* peak = c.plan.peak.data() + in.off;
  std::string s = "  /* input " + I + ": " + c_comment(c.plan.spec.inputs[i].display_name()) + " */\n";
  s += "  x = in[" + I + "];\n";
  if (in.oor == OutOfRange::clamp) {
    s += "  x = x < " + lit(in.lo) + " ? " + lit(in.lo) + " : " + lit(in.hi) + " < x ? " + lit(in.hi) + " : x;\n";
  }
  s += "  h = (size_t)(";
  for (std::size_t k = 0; k < in.nt; ++k) s += std::string(k ? " + " : "") + "(x >= " + lit(peak[k]) + ")";
  s += ");\n";
  const std::string nt = std::to_string(in.nt);
  s += "  if (h > 0 && h < " + nt + ") {\n";
  s += "    const double w = " + pk + "[h] - " + pk + "[h - 1];\n";
  s += "    k = h - 1;\n";
  s += "    lo" + I + " = (" + pk + "[h] - x) / w;\n";
  s += "    hi" + I + " = (x - " + pk + "[h - 1]) / w;\n";
  s += "  } else if (h == 0) {\n";
  s += "    k = 0;\n";
  s += "    lo" + I + " = x < " + lit(in.a0) + " ? 0.0 : (x - " + lit(in.a0) + ") / " + lit(peak[0] - in.a0) + ";\n";
  s += "    hi" + I + " = 0.0;\n";
  s += "  } else {\n";
  s += "    k = " + std::to_string(in.nt - 2) + ";\n";
  s += "    lo" + I + " = 0.0;\n";
  const double b = peak[in.nt - 1];
  s += "    hi" + I + " = x > " + lit(in.cl) + " ? 0.0 : x == " + lit(b) + " ? 1.0 : (" + lit(in.cl) + " - x) / " +
       lit(in.cl - b) + ";\n";
  s += "  }\n";
  s += "  key += k * " + std::to_string(in.stride) + "u;\n";
  return s;
}

}  // namespace

std::string emit_grid(const Context& c) {
  const Plan& p = c.plan;
  const Grid& g = p.grid;
  const OutputVariable& ov = p.spec.outputs[0];
  const std::size_t n = g.n;
  std::string s = grid_data(c);
  s += c.stateful ? "int " + c.name + "_evaluate(" + c.name + "_state *state, const double in[], double out[]) {\n"
                  : "int " + c.name + "_evaluate(const double in[], double out[]) {\n";
  s += "  double x, area = 0.0, moment = 0.0, v;\n  size_t h, k, key = 0;\n";
  for (std::size_t i = 0; i < n; ++i) s += "  double lo" + std::to_string(i) + ", hi" + std::to_string(i) + ";\n";
  s += "  double sd[" + std::to_string(g.slots + 1) + "] = {0.0};\n";
  // The statuses, as fuzzify gives them: NaN anywhere first, then `error` inputs out of range.
  s += "  if (";
  for (std::size_t i = 0; i < n; ++i) s += std::string(i ? " || " : "") + "in[" + std::to_string(i) + "] != in[" + std::to_string(i) + "]";
  s += ") {\n    out[0] = NAN;\n    return 1;\n  }\n";
  std::string err;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.input[i].oor != OutOfRange::error) continue;
    const std::string I = std::to_string(i);
    err += std::string(err.empty() ? "" : " || ") + "in[" + I + "] < " + lit(p.input[i].lo) + " || in[" + I + "] > " +
           lit(p.input[i].hi);
  }
  if (!err.empty()) s += "  if (" + err + ") {\n    out[0] = NAN;\n    return 2;\n  }\n";
  for (std::size_t i = 0; i < n; ++i) s += fuzzify_input(c, i);
  // The corners' conjunctions, level by level as evaluate_grid builds them: c<i>_<j> is the min
  // over inputs 0..i, j's bits choosing hi (1) or lo (0), input 0 the most significant.
  s += "  {\n";
  s += "    const double c0_0 = lo0, c0_1 = hi0;\n";
  for (std::size_t i = 1; i < n; ++i) {
    const std::string I = std::to_string(i), P = std::to_string(i - 1);
    for (std::size_t j = 0; j < (std::size_t{1} << (i + 1)); ++j) {
      const std::string prev = "c" + P + "_" + std::to_string(j / 2);
      s += "    const double c" + I + "_" + std::to_string(j) + " = " +
           min_of(prev, (j % 2 ? "hi" : "lo") + I) + ";\n";
    }
  }
  const std::string last = "c" + std::to_string(n - 1) + "_";
  for (std::size_t j = 0; j < (std::size_t{1} << n); ++j) {
    const std::string at = "key + " + std::to_string(g.corner[j]) + "u";
    const std::string slot = c.name + "_slot[" + at + "]";
    const std::string d = g.unit ? last + std::to_string(j) : last + std::to_string(j) + " * " + c.name + "_weight[" + at + "]";
    s += "    {\n      const double d = " + d + ";\n      double *t = &sd[" + slot + "];\n";
    s += "      *t = *t < d ? d : *t;\n    }\n";
  }
  s += "  }\n";
  // The output cells: area and moment summed in the order of the plan's cells.
  for (const Grid::Cell& cl : g.cell) {
    s += "  {\n    double a, m;\n    " + c.name + "_cell(sd[" + std::to_string(cl.falling) + "], sd[" +
         std::to_string(cl.rising) + "], &a, &m);\n";
    s += "    area += " + lit(cl.w) + " * a;\n";
    s += "    moment += " + lit(cl.w) + " * (" + lit(cl.p) + " * a + " + lit(cl.w) + " * m);\n  }\n";
  }
  const std::string fallback =
      ov.lock_previous ? "(state->previous[0] == state->previous[0] ? state->previous[0] : " + lit(ov.fallback()) + ")"
                       : lit(ov.fallback());
  s += "  if (area > 0.0) {\n    v = moment / area;\n";
  s += "    v = v < " + lit(g.out_lo) + " ? " + lit(g.out_lo) + " : " + lit(g.out_hi) + " < v ? " + lit(g.out_hi) + " : v;\n";
  s += "  } else {\n    v = " + fallback + ";\n  }\n";
  if (g.lock_range) {
    s += "  if (v == v) v = v < " + lit(g.out_lo) + " ? " + lit(g.out_lo) + " : " + lit(g.out_hi) + " < v ? " +
         lit(g.out_hi) + " : v;\n";
  }
  if (c.stateful) s += "  if (v - v == 0.0) state->previous[0] = v;\n";
  s += "  out[0] = v;\n  return 0;\n}\n";
  return s;
}

}  // namespace fuzzy::detail::codegen
