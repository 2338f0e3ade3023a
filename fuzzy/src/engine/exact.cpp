// The exact defuzzification: the walk over the aggregated set's exact pieces (linear, or
// polynomial for the probabilistic sum) for any integral defuzzifier, and the closed-form centroid
// over precomputed intervals (Method::fast_centroid). Also the dispatch from a plan's Method to its
// defuzzifier.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>
#include <numbers>

#include "evaluator.hpp"
#include "integrate.hpp"

namespace fuzzy {
using detail::AreaVisitor;
using detail::CentroidVisitor;
using detail::MaxVisitor;
using detail::partition_cell;
using detail::kMaxGauss;
using detail::sort_unique;

detail::GaussTable::GaussTable() {
  for (int n = 1; n <= kMaxGauss; ++n) {
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        if (n == 1) p0 = 1.0;
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::fabs(dx) < 1e-17) break;
      }
      node[n][i] = 0.5 * (1.0 - x);
      weight[n][i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2/((1-x²)P'²) scaled by 1/2
    }
  }
}

const detail::GaussTable& detail::gauss() {
  static const GaussTable table;
  return table;
}

double Engine::Impl::defuzzify(std::size_t o, Ws& ws) const noexcept {
  if (path == Path::grid || path == Path::table_direct) return fast_centroid(o, ws, 0);  // no fired set: the default
  const std::size_t n = gather(o, ws);
  if (n == 0) return fallback(o, ws);
  switch (outputs[o].method) {
    case Method::weighted: return weighted(o, ws, n);
    case Method::sampled_fuzzylite: return sampled_fuzzylite(o, ws, n);
    case Method::sampled_octave: return sampled_octave(o, ws, n);
    case Method::sampled_jfuzzylogic: return sampled_jfuzzylogic(o, ws, n);
    case Method::fast_centroid:
    case Method::exact:
    case Method::adaptive: break;
  }
  return integral(o, ws, n);
}

template <class Visitor>
void Engine::Impl::walk_exact(std::size_t o, Ws& ws, std::size_t n, Visitor& v) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  double* P = ws.points_.data();
  std::size_t np = 0;
  P[np++] = lo;
  P[np++] = hi;
  const bool clip = outputs[o].implication == TNorm::minimum;
  for (std::size_t k = 0; k < n; ++k) {
    const Shape& s = slots[ws.act_slot_[k]].shape;
    const double d = ws.act_degree_[k];
    for (std::size_t i = std::max<std::size_t>(s.first, 1); i <= s.last && i + 1 < s.x.size(); ++i) {
      P[np++] = s.x[i];
    }
    if (clip) {
      for (std::size_t i = s.first; i < s.last; ++i) {
        const double y0 = s.yr[i], y1 = s.yl[i + 1];
        if (detail::crosses(y0, y1, d)) {
          P[np++] = s.x[i] + (d - y0) / (y1 - y0) * (s.x[i + 1] - s.x[i]);
        }
      }
    }
  }
  np = sort_unique(P, np);

  double* L = ws.line_l_.data();
  double* R = ws.line_r_.data();
  double* X = ws.cross_.data();
  std::size_t* cursor = ws.cursor_.data();
  for (std::size_t k = 0; k < n; ++k) cursor[k] = 0;
  for (std::size_t j = 0; j + 1 < np; ++j) {
    const double p = P[j], q = P[j + 1];
    if (!(q > p)) continue;
    const double mid = std::midpoint(p, q);
    int degree = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Shape& s = slots[ws.act_slot_[k]].shape;
      if (mid < s.x[s.first] || mid > s.x[s.last]) {  // outside the support: zero here
        L[k] = R[k] = 0.0;
        continue;
      }
      // segment containing mid (the pieces are visited left to right: a cursor suffices)
      std::size_t i = cursor[k];
      while (i + 2 < s.x.size() && s.x[i + 1] <= mid) ++i;
      cursor[k] = i;
      double gp, gq;
      s.ends(i, p, q, gp, gq);
      const double d = ws.act_degree_[k];
      if (clip) {
        // At the set's own kink the line y0 + slope (z - x0) evaluates to d up to its rounding, a
        // few ulps of |y0| + |slope (z - x0)| (1 - (1 - 1e-14) is not 1e-14): that is d.
        constexpr double ulps = 4.0 * std::numeric_limits<double>::epsilon();
        const double y0 = s.yr[i];
        if (std::fabs(gp - d) <= ulps * (std::fabs(y0) + std::fabs(gp - y0))) gp = d;
        if (std::fabs(gq - d) <= ulps * (std::fabs(y0) + std::fabs(gq - y0))) gq = d;
      }
      L[k] = clip ? std::min(d, gp) : d * gp;
      R[k] = clip ? std::min(d, gq) : d * gq;
      if (clip && detail::crosses(gp, gq, d)) {
        // The set is clipped inside (p, q) but the kink's abscissa rounded onto an end (at a tiny
        // degree, 2 - 1e-18 is 2): the plateau reaches that end, and the slope beyond it is
        // narrower than one ulp there.
        if (std::fabs(d - gp) >= std::fabs(gq - d)) R[k] = d; else L[k] = d;
      }
      if (L[k] > 0.0 || R[k] > 0.0) ++degree;
    }
    switch (outputs[o].aggregation) {
      case SNorm::maximum: {
        std::size_t nc = 0;
        for (std::size_t a = 0; a < n; ++a) {
          for (std::size_t b = a + 1; b < n; ++b) {
            const double da = L[a] - L[b], db = R[a] - R[b];
            if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
              const double t = da / (da - db);
              if (t > 0.0 && t < 1.0) X[nc++] = t;
            }
          }
        }
        nc = sort_unique(X, nc);
        double ta = 0.0;
        auto env = [&](double t) {
          double m = 0.0;
          for (std::size_t k = 0; k < n; ++k) m = std::max(m, L[k] + (R[k] - L[k]) * t);
          return m;
        };
        double fa = 0.0;
        for (std::size_t k = 0; k < n; ++k) fa = std::max(fa, L[k]);
        for (std::size_t c = 0; c <= nc; ++c) {
          const double tb = c < nc ? X[c] : 1.0;
          double fb;
          if (c < nc) {
            fb = env(tb);
          } else {
            fb = 0.0;
            for (std::size_t k = 0; k < n; ++k) fb = std::max(fb, R[k]);
          }
          const double za = ta == 0.0 ? p : p + (q - p) * ta;
          const double zb = c < nc ? p + (q - p) * tb : q;
          v.linear(za, zb, fa, fb);
          ta = tb;
          fa = fb;
        }
        break;
      }
      case SNorm::unbounded_sum:
      case SNorm::bounded_sum: {
        double s0 = 0.0, s1 = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
          s0 += L[k];
          s1 += R[k];
        }
        if (outputs[o].aggregation == SNorm::bounded_sum && (s0 - 1.0) * (s1 - 1.0) < 0.0) {
          const double z = p + (q - p) * (1.0 - s0) / (s1 - s0);
          v.linear(p, z, std::min(1.0, s0), 1.0);
          v.linear(z, q, 1.0, std::min(1.0, s1));
        } else if (outputs[o].aggregation == SNorm::bounded_sum) {
          v.linear(p, q, std::min(1.0, s0), std::min(1.0, s1));
        } else {
          v.linear(p, q, s0, s1);
        }
        break;
      }
      default: {  // probabilistic sum: polynomial of degree <= number of non-zero pieces
        const double w = q - p;
        auto f = [&](double z) {
          const double t = (z - p) / w;
          // a + b - ab folded over the sets, not 1 - Π(1 - f_k): the same polynomial, without the
          // cancellation that makes 1 - (1 - 1e-18) zero.
          double sum = 0.0;
          for (std::size_t k = 0; k < n; ++k) {
            const double fk = L[k] + (R[k] - L[k]) * t;
            sum = sum + fk - sum * fk;
          }
          return sum;
        };
        v.poly(p, q, std::max(degree, 1), f);
        break;
      }
    }
  }
}

double Engine::Impl::integral(std::size_t o, Ws& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const bool exact = outputs[o].method == Method::exact;
  auto walk = [&](auto& vis) {
    if (exact) walk_exact(o, ws, n, vis);
    else walk_adaptive(o, ws, n, vis);
  };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {
      if (outputs[o].method == Method::fast_centroid) return fast_centroid(o, ws, n);
      CentroidVisitor c;
      walk(c);
      if (!(c.area > 0.0)) return fallback(o, ws);
      return std::clamp(c.moment / c.area, ov.min, ov.max);
    }
    case Defuzzifier::bisector: {
      CentroidVisitor c;
      walk(c);
      if (!(c.area > 0.0)) return fallback(o, ws);
      AreaVisitor a;
      a.target = 0.5 * c.area;
      walk(a);
      return std::isnan(a.result) ? ov.max : std::clamp(a.result, ov.min, ov.max);
    }
    case Defuzzifier::mean_of_maximum:
    case Defuzzifier::smallest_of_maximum:
    case Defuzzifier::largest_of_maximum: {
      MaxVisitor m;
      walk(m);
      if (!(m.height > 0.0)) return fallback(o, ws);
      if (ov.defuzzifier == Defuzzifier::smallest_of_maximum) return m.smallest;
      if (ov.defuzzifier == Defuzzifier::largest_of_maximum) return m.largest;
      return m.mean();
    }
    default: return fallback(o, ws);
  }
}

double Engine::Impl::fast_centroid(std::size_t o, Ws& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const FastOutput& f = outputs[o].fast;
  double* deg = ws.slot_degree_.data();
  if (path != Path::grid && path != Path::table_direct) {  // from the gathered list; in the direct mode firing wrote them already
    for (std::size_t s : f.slots) deg[s] = 0.0;
    for (std::size_t k = 0; k < n; ++k) deg[ws.act_slot_[k]] = ws.act_degree_[k];
  }
  const double* degc = deg;
  const CentroidVisitor acc = outputs[o].implication == TNorm::minimum ? fast_centroid_sum<true>(f, degc)
                                                                 : fast_centroid_sum<false>(f, degc);
  if (!(acc.area > 0.0)) return fallback(o, ws);
  return std::clamp(acc.moment / acc.area, ov.min, ov.max);
}

template <bool clip>
detail::CentroidVisitor Engine::Impl::fast_centroid_sum(const FastOutput& f, const double* deg) const noexcept {
  CentroidVisitor acc;
  const FastOutput::Line* lines = f.lines.data();
  for (const FastOutput::Interval& iv : f.intervals) {
    if (clip && iv.pair) {
      // On s in [0, 1] (z = p + w s): max(min(A, 1 - s), min(B, s)) = f + g - min(f, g), and
      // min(min(A, 1 - s), min(B, s)) = min(m, s, 1 - s) with m = min(A, B).
      const double A = deg[iv.falling], B = deg[iv.rising];
      if (!(A > 0.0) && !(B > 0.0)) continue;
      const auto [area_s, moment_s] = partition_cell(A, B);
      acc.area += iv.w * area_s;
      acc.moment += iv.w * (iv.p * area_s + iv.w * moment_s);
      continue;
    }
    double a0[8], a1[8], dd[8];
    std::size_t m = 0;
    for (std::uint32_t l = iv.begin; l < iv.end; ++l) {
      const FastOutput::Line& ln = lines[l];
      const double d = deg[ln.slot];
      if (d > 0.0) {
        a0[m] = ln.gp;
        a1[m] = ln.gq;
        dd[m] = d;
        ++m;
      }
    }
    if (m == 0) continue;
    const double p = iv.p, q = iv.q, w = iv.w;
    auto z = [&](double t) { return t == 0.0 ? p : t == 1.0 ? q : p + w * t; };
    auto val = [&](std::size_t k, double t) {
      const double g = a0[k] + (a1[k] - a0[k]) * t;
      return clip ? std::min(dd[k], g) : dd[k] * g;
    };
    if (m == 1) {
      // The general code below for one set: at most one kink, no crossings.
      const double d0 = dd[0], g0 = a0[0], g1 = a1[0];
      if (clip && detail::crosses(g0, g1, d0)) {
        const double t = (d0 - g0) / (g1 - g0);
        const double zt = z(t), vt = d0;  // at its kink a clipped set is its degree (no cancellation)
        acc.linear(p, zt, val(0, 0.0), vt);
        acc.linear(zt, q, vt, val(0, 1.0));
      } else {
        acc.linear(p, q, val(0, 0.0), val(0, 1.0));
      }
      continue;
    }
    if (m == 2) {
      // The general code below for two sets, unrolled: the same pieces, the same arithmetic.
      double T[4];
      int own[4] = {-1, -1, -1, -1};  // the set whose kink T[i] is
      std::size_t nt = 0;
      T[nt++] = 0.0;
      if (clip) {
        for (int k = 0; k < 2; ++k) {
          if (detail::crosses(a0[k], a1[k], dd[k])) {
            own[nt] = k;
            T[nt++] = (dd[k] - a0[k]) / (a1[k] - a0[k]);
          }
        }
        if (nt == 3 && T[1] > T[2]) {
          std::swap(T[1], T[2]);
          std::swap(own[1], own[2]);
        }
      }
      T[nt++] = 1.0;
      double ta = T[0], za = p;
      double va0 = val(0, ta), va1 = val(1, ta);
      for (std::size_t s = 1; s < nt; ++s) {
        const double tb = T[s], zb = z(tb);
        const double vb0 = own[s] == 0 ? dd[0] : val(0, tb), vb1 = own[s] == 1 ? dd[1] : val(1, tb);
        const double fa = std::max(std::max(0.0, va0), va1);
        const double fb = std::max(std::max(0.0, vb0), vb1);
        const double da = va0 - va1, db = vb0 - vb1;
        bool cross = false;
        double u = 0.0;
        if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
          u = da / (da - db);
          cross = u > 0.0 && u < 1.0;
        }
        if (cross) {
          const double f1 = std::max(std::max(0.0, va0 + (vb0 - va0) * u), va1 + (vb1 - va1) * u);
          const double t1 = ta + (tb - ta) * u;
          const double z1 = z(t1);
          acc.linear(za, z1, fa, f1);
          acc.linear(z1, zb, f1, fb);
        } else {
          acc.linear(za, zb, fa, fb);
        }
        ta = tb;
        za = zb;
        va0 = vb0;
        va1 = vb1;
      }
      continue;
    }
    // Kinks where a set is clipped: between them every set is linear on the interval.
    double T[10];
    std::size_t own[10];  // the set whose kink T[i] is (m: none)
    std::size_t nt = 0;
    own[nt] = m;
    T[nt++] = 0.0;
    if (clip) {
      for (std::size_t k = 0; k < m; ++k) {
        if (detail::crosses(a0[k], a1[k], dd[k])) {
          own[nt] = k;
          T[nt++] = (dd[k] - a0[k]) / (a1[k] - a0[k]);
        }
      }
    }
    own[nt] = m;
    T[nt++] = 1.0;
    for (std::size_t i = 2; i < nt; ++i) {  // insertion sort of the few kinks; duplicates are harmless
      const double v = T[i - 1];
      const std::size_t w_own = own[i - 1];
      std::size_t k = i - 1;
      while (k > 0 && T[k - 1] > v) {
        T[k] = T[k - 1];
        own[k] = own[k - 1];
        --k;
      }
      T[k] = v;
      own[k] = w_own;
    }
    for (std::size_t s = 0; s + 1 < nt; ++s) {
      const double ta = T[s], tb = T[s + 1];
      if (m == 1) {
        acc.linear(z(ta), z(tb), val(0, ta), val(0, tb));
        continue;
      }
      double va[8], vb[8];
      double fa = 0.0, fb = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        va[k] = own[s] == k ? dd[k] : val(k, ta);
        vb[k] = own[s + 1] == k ? dd[k] : val(k, tb);
        fa = std::max(fa, va[k]);
        fb = std::max(fb, vb[k]);
      }
      // Crossings of two sets inside the sub-interval: the envelope switches lines there.
      double X[28];
      std::size_t nx = 0;
      for (std::size_t a = 0; a < m; ++a) {
        for (std::size_t b = a + 1; b < m; ++b) {
          const double da = va[a] - va[b], db = vb[a] - vb[b];
          if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
            const double u = da / (da - db);
            if (u > 0.0 && u < 1.0) X[nx++] = u;
          }
        }
      }
      if (nx > 1) nx = sort_unique(X, nx);
      double u0 = 0.0, f0 = fa;
      for (std::size_t c = 0; c <= nx; ++c) {
        double u1 = 1.0, f1 = fb;
        if (c < nx) {
          u1 = X[c];
          f1 = 0.0;
          for (std::size_t k = 0; k < m; ++k) f1 = std::max(f1, va[k] + (vb[k] - va[k]) * u1);
        }
        const double t0 = u0 == 0.0 ? ta : ta + (tb - ta) * u0;
        const double t1 = u1 == 1.0 ? tb : ta + (tb - ta) * u1;
        acc.linear(z(t0), z(t1), f0, f1);
        u0 = u1;
        f0 = f1;
      }
    }
  }
  return acc;
}

template detail::CentroidVisitor Engine::Impl::fast_centroid_sum<true>(const FastOutput&, const double*) const noexcept;
template detail::CentroidVisitor Engine::Impl::fast_centroid_sum<false>(const FastOutput&, const double*) const noexcept;

}  // namespace fuzzy
