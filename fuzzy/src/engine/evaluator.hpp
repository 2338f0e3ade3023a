#pragma once
// The evaluator backend: Engine::Impl runs a Plan (plan.hpp) with no data of its own. Its stages
// live in fire.cpp (fuzzification and firing, the grid and general paths), exact.cpp (the exact
// walk and the closed-form centroid), adaptive.cpp (adaptive integration) and sampled.cpp (the
// peers' sampled modes and the weighted forms); engine.cpp is the facade.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "plan.hpp"
#include "fuzzy/engine.hpp"

namespace fuzzy {

namespace detail {
struct CentroidVisitor;

// The number of peaks <= x of a partition input (peaks ascending, nt of them): a guess from the
// mean spacing (exact for equal spacing), then corrected against the peaks themselves, so it is
// exact whatever the spacing. The guess is written without branches: max(0, NaN) is 0 (a NaN
// from inf * 0), min/max/truncation give its value otherwise.
[[gnu::always_inline]] inline std::size_t peaks_at_or_below(double x, const double* pk, std::size_t nt,
                                                            double peak0, double peak_inv) noexcept {
  const double guess = std::min(std::max(0.0, (x - peak0) * peak_inv + 1.0), static_cast<double>(nt));
  std::size_t hi = static_cast<std::size_t>(static_cast<std::int64_t>(guess));
  while (hi > 0 && x < pk[hi - 1]) --hi;
  while (hi < nt && !(x < pk[hi])) ++hi;
  return hi;
}

// The cell of a partition input holding x: terms k and k + 1 (nt >= 2 terms), with their degrees.
// Outside the cell every term is 0. The same quotients as membership(Triangle): inside the peaks
// b_k <= x < b_{k+1} the falling side of term k ((c - x) / (c - b), 1 at x = b) and the rising
// side of term k + 1 ((x - a) / (b - a)); below the first peak only term 0 (rising from a0),
// above the last only term nt - 1 (falling to cl). Both evaluation paths fuzzify through it.
struct PartitionCell {
  std::size_t k;
  double lo, hi;  // the degrees of terms k and k + 1
};
[[gnu::always_inline]] inline PartitionCell partition_degrees(double x, const double* pk, std::size_t nt,
                                                              double peak0, double peak_inv, double a0,
                                                              double cl) noexcept {
  const std::size_t hi = peaks_at_or_below(x, pk, nt, peak0, peak_inv);
  if (hi > 0 && hi < nt) {
    const double w = pk[hi] - pk[hi - 1];
    return {hi - 1, (pk[hi] - x) / w, (x - pk[hi - 1]) / w};
  }
  if (hi == 0) return {0, x < a0 ? 0.0 : (x - a0) / (pk[0] - a0), 0.0};
  const double b = pk[nt - 1];
  return {nt - 2, 0.0, x > cl ? 0.0 : x == b ? 1.0 : (cl - x) / (cl - b)};
}

// Fuzzification, input by input, for both evaluation paths: a NaN input ends it with nan_input, an
// input out of its range with OutOfRange::error with out_of_range (a NaN anywhere takes
// precedence); otherwise the input is clamped or kept as its rule says, and a partition input's
// cell (partition_degrees) goes to the policy's cell(i, x, cell), another input to terms(i, x).
// N != 0: N inputs, every one a partition (the grid path); N == 0: n inputs of any kind.
template <std::size_t N, class Policy>
[[gnu::always_inline]] inline Status fuzzify(const InputPlan* ins, std::size_t n, std::span<const double> in,
                                             const double* peaks, Policy& policy) noexcept {
  const std::size_t count = N != 0 ? N : n;
#pragma GCC unroll 6
  for (std::size_t i = 0; i < count; ++i) {
    const InputPlan& g = ins[i];
    double x = in[i];
    if (std::isnan(x)) return Status::nan_input;
    if (x < g.lo || x > g.hi) {
      if (g.oor == OutOfRange::error) {
        for (std::size_t j = i + 1; j < count; ++j)
          if (std::isnan(in[j])) return Status::nan_input;
        return Status::out_of_range;
      }
      if (g.oor == OutOfRange::clamp) x = std::clamp(x, g.lo, g.hi);
    }
    if (N != 0 || g.partition) {
      policy.cell(i, x, partition_degrees(x, peaks + g.off, g.nt, g.peak0, g.peak_inv, g.a0, g.cl));
    } else {
      policy.terms(i, x);
    }
  }
  return Status::ok;
}

// One cell of an output partition with min implication: on s in [0, 1] (z = p + w s) the set is
// max(min(A, 1 - s), min(B, s)) = f + g - min(f, g), and min(min(A, 1 - s), min(B, s)) =
// min(m, s, 1 - s) with m = min(A, B). Its area and its moment in s, in closed form; the general
// path and the grid path both use this, so they agree to the bit. Always inlined: as a plain
// inline function GCC 12 left it out of line in the grid path (K_P 32 -> 42 ns, FLC 33 -> 46 ns).
struct CellSums {
  double area, moment;
};
[[gnu::always_inline]] inline CellSums partition_cell(double A, double B) noexcept {
  const double c = 1.0 - A;
  const double area_a = A - 0.5 * A * A;
  // ∫ s min(A, 1 - s) ds = A (1 - A)² / 2 + A² (3 - 2A) / 6, written so that A = 0 and A = 1
  // give 0 and 1/6 exactly.
  const double moment_a = 0.5 * A * c * c + A * A * (3.0 - 2.0 * A) * (1.0 / 6.0);
  const double area_b = B - 0.5 * B * B;
  const double moment_b = B * B * B * (1.0 / 3.0) + 0.5 * B * (1.0 - B * B);
  // min(A, B) >= 0.5 ? 0.25 : m - m², symmetric about s = 1/2, without a branch: t = min(A, B, 1/2)
  // gives 1/2 - 1/4 = 1/4 exactly at and above 1/2.
  const double t = std::min(std::min(A, B), 0.5);
  const double area_m = t - t * t;
  return {area_a + area_b - area_m, moment_a + moment_b - 0.5 * area_m};
}
}  // namespace detail

struct Engine::Impl : detail::Plan {
  using Ws = detail::WorkspaceData;
  using Slot = detail::Slot;
  using Shape = detail::Shape;
  using Instr = detail::Instr;
  using LoweredRule = detail::LoweredRule;
  using FastOutput = detail::FastOutput;
  using OutputPlan = detail::OutputPlan;
  using RuleTable = detail::RuleTable;
  using FlatTriangle = detail::FlatTriangle;
  using Grid = detail::Grid;
  using Method = detail::Method;
  using Path = detail::Path;

  explicit Impl(detail::Plan plan) : detail::Plan(std::move(plan)) {}

  /// Sizes a workspace for the plan (allocates).
  void size(Ws& ws) const;

  // --- the whole evaluation (fire.cpp) ---------------------------------------------------------
  Status run(std::span<const double> in, std::span<double> out, Ws& ws) const noexcept;
  Status evaluate_general(std::span<const double> in, std::span<double> out, Ws& ws) const noexcept;
  template <std::size_t N>
  Status evaluate_grid(std::span<const double> in, double& value, const Ws& ws) const noexcept;

  // --- fuzzification and firing (fire.cpp) -----------------------------------------------------
  Status fuzzify_and_fire(std::span<const double> in, Ws& ws) const noexcept;
  template <bool Direct, class Conj>
  void walk_table(Ws& ws, Conj conj) const noexcept;
  void fire_rule(const LoweredRule& r, double degree, Ws& ws) const noexcept;
  void fire_general(const LoweredRule& r, double degree, Ws& ws) const noexcept;
  /// The fired conclusions of output o as (slot, degree) pairs in act_slot_ / act_degree_.
  std::size_t gather(std::size_t o, Ws& ws) const noexcept;

  // --- defuzzification (exact.cpp, adaptive.cpp, sampled.cpp) ----------------------------------
  double defuzzify(std::size_t o, Ws& ws) const noexcept;
  double integral(std::size_t o, Ws& ws, std::size_t n) const noexcept;  // centroid .. maxima
  template <class Visitor>
  void walk_exact(std::size_t o, Ws& ws, std::size_t n, Visitor& v) const noexcept;
  template <class Visitor>
  void walk_adaptive(std::size_t o, Ws& ws, std::size_t n, Visitor& v) const noexcept;
  double fast_centroid(std::size_t o, Ws& ws, std::size_t n) const noexcept;
  template <bool clip>
  detail::CentroidVisitor fast_centroid_sum(const FastOutput& f, const double* deg) const noexcept;
  double sampled_fuzzylite(std::size_t o, const Ws& ws, std::size_t n) const noexcept;
  double sampled_octave(std::size_t o, const Ws& ws, std::size_t n) const noexcept;
  double sampled_jfuzzylogic(std::size_t o, const Ws& ws, std::size_t n) const noexcept;
  double weighted(std::size_t o, Ws& ws, std::size_t n) const noexcept;

  // --- shared pieces ---------------------------------------------------------------------------
  double slot_membership(const Slot& s, double z) const noexcept {
    double mu = membership(spec.outputs[s.output].terms[s.term].mf, z, eps);
    for (auto it = s.hedges.rbegin(); it != s.hedges.rend(); ++it) mu = apply(*it, mu);
    return mu;
  }
  /// μ_agg(z) of output o from the activated list in the workspace.
  double aggregated(std::size_t o, const Ws& ws, std::size_t n, double z) const noexcept {
    const OutputPlan& oi = outputs[o];
    double acc = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double mu = slot_membership(slots[ws.act_slot_[k]], z);
      acc = apply(oi.aggregation, acc, implicate(oi.implication, mu, ws.act_degree_[k]));
    }
    return acc;
  }
  /// The value of output o when nothing fired: the last value (lock_previous) or the default.
  double fallback(std::size_t o, const Ws& ws) const noexcept {
    const OutputVariable& ov = spec.outputs[o];
    if (ov.lock_previous && !std::isnan(ws.previous_[o])) return ws.previous_[o];
    return ov.fallback();
  }
};

}  // namespace fuzzy
