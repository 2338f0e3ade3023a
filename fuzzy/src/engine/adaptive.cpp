// The adaptive integration of the aggregated set (Method::adaptive): for output terms that are
// not piecewise linear, or operators whose aggregate is not piecewise polynomial.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>

#include "evaluator.hpp"
#include "integrate.hpp"

namespace fuzzy {
namespace {
using detail::GK;
using detail::gauss_kronrod;
using detail::sort_unique;

// Bisects a sign change of g on [a, b] (g(a)·g(b) < 0) to the last bit.
template <class G>
double bisect(double a, double b, double ga, G&& g) noexcept {
  for (int it = 0; it < 200; ++it) {
    const double m = std::midpoint(a, b);
    if (!(m > a && m < b)) break;
    const double gm = g(m);
    if (gm == 0.0) return m;
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return std::midpoint(a, b);
}
}  // namespace

// Adaptive Gauss-Kronrod (7-15) over the output range. The range is split first at every vertex
// and parameter of the activated terms and at the kinks of the aggregated set that sampling
// brackets: where a set is clipped (μ_k = d_k, min implication) and where two sets cross (max
// aggregation); each kink is bisected to the last bit. Between kinks the integrand is smooth and
// the Kronrod results are accepted to 1e-14 of the totals; accepted intervals reach the visitor
// in ascending order.
template <class Visitor>
void Engine::Impl::walk_adaptive(std::size_t o, Ws& ws, std::size_t n, Visitor& v) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  double* P = ws.points_.data();
  const std::size_t cap_points = ws.points_.size();
  std::size_t np = 0;
  P[np++] = lo;
  P[np++] = hi;
  for (std::size_t k = 0; k < n; ++k) {
    for (double s : slots[ws.act_slot_[k]].split) {
      if (np < cap_points) P[np++] = s;
    }
  }
  np = sort_unique(P, np);
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  auto set = [&](std::size_t k, double z) {
    return implicate(outputs[o].implication, slot_membership(slots[ws.act_slot_[k]], z), ws.act_degree_[k]);
  };
  // Kinks: bracket sign changes on 16 samples per initial interval, then bisect.
  const bool clip = outputs[o].implication == TNorm::minimum;
  const bool pairs = outputs[o].aggregation == SNorm::maximum && n >= 2 && n <= 8;
  const std::size_t initial = np;
  constexpr int samples = 16;
  auto find_kinks = [&](auto&& g) {
    for (std::size_t j = 0; j + 1 < initial; ++j) {
      const double a = P[j], w = P[j + 1] - P[j];
      double za = a, ga = g(a);
      for (int s = 1; s <= samples; ++s) {
        const double zb = s == samples ? P[j + 1] : a + w * s / samples;
        const double gb = g(zb);
        if (((ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0)) && np < cap_points) {
          P[np++] = bisect(za, zb, ga, g);
        }
        za = zb;
        ga = gb;
      }
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (clip) {
      const double d = ws.act_degree_[k];
      find_kinks([&](double z) { return slot_membership(slots[ws.act_slot_[k]], z) - d; });
    }
    if (pairs) {
      for (std::size_t l = k + 1; l < n; ++l) find_kinks([&](double z) { return set(k, z) - set(l, z); });
    }
  }
  np = sort_unique(P, np);
  // First estimate of the totals sets the tolerance.
  double area0 = 0.0, moment0 = 0.0;
  for (std::size_t j = 0; j + 1 < np; ++j) {
    const GK g = gauss_kronrod(P[j], P[j + 1], f);
    area0 += g.area;
    moment0 += std::fabs(g.moment);
  }
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  // Relative to the totals at any degree (the aggregated set's values scale with the firing
  // degrees, down to the smallest normal double); the floor only keeps an all-zero estimate finite.
  constexpr double floor = std::numeric_limits<double>::denorm_min();
  const double tol_area = 1e-14 * std::max(area0, floor);
  const double tol_moment = 1e-14 * std::max(moment0 + area0 * scale, floor);
  const double width = hi - lo;
  double* S = ws.stack2_.data();
  const std::size_t cap = ws.stack2_.size() / 2;
  // A bound on the work: an integrand whose error estimate is not finite (NaN memberships) or never
  // meets the tolerance would otherwise be bisected down to the last bit everywhere. Each bisection
  // evaluates the n activated sets at 15 nodes, so the budget keeps that to about 2^17 membership
  // evaluations per output (at least 64 bisections).
  std::size_t budget = std::max<std::size_t>(64, (std::size_t{1} << 17) / (15 * std::max<std::size_t>(n, 1)));
  for (std::size_t j = 0; j + 1 < np; ++j) {
    std::size_t sp = 0;
    S[0] = P[j];
    S[1] = P[j + 1];
    sp = 1;
    while (sp > 0) {
      --sp;
      const double a = S[2 * sp], b = S[2 * sp + 1];
      if (!(b > a)) continue;
      const GK g = gauss_kronrod(a, b, f);
      const double share = (b - a) / width;
      const double mid = std::midpoint(a, b);
      const bool tiny = !(mid > a && mid < b) || (b - a) < 1e-15 * std::max(1.0, scale);
      const bool estimable = std::isfinite(g.err_area) && std::isfinite(g.err_moment);
      if (tiny || !estimable || budget == 0 || sp + 2 >= cap ||
          (g.err_area <= tol_area * share && g.err_moment <= tol_moment * share)) {
        v.smooth(a, b, g.area, g.moment, f);
        continue;
      }
      --budget;
      // push right then left so the left half is processed first (ascending order)
      S[2 * sp] = mid;
      S[2 * sp + 1] = b;
      ++sp;
      S[2 * sp] = a;
      S[2 * sp + 1] = mid;
      ++sp;
    }
  }
}

template void Engine::Impl::walk_adaptive(std::size_t, Ws&, std::size_t, detail::CentroidVisitor&) const noexcept;
template void Engine::Impl::walk_adaptive(std::size_t, Ws&, std::size_t, detail::AreaVisitor&) const noexcept;
template void Engine::Impl::walk_adaptive(std::size_t, Ws&, std::size_t, detail::MaxVisitor&) const noexcept;

}  // namespace fuzzy
