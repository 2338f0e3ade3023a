#pragma once
// The integral defuzzifiers as visitors of the aggregated set's pieces, and the quadrature they
// use. The exact walk (exact.cpp) hands them linear and polynomial pieces, the adaptive
// integration (adaptive.cpp) smooth ones with their Kronrod sums; each defuzzifier is written once:
//   CentroidVisitor  centroid (and the first pass of the bisector)
//   AreaVisitor      bisector: where the cumulative area reaches half
//   MaxVisitor       mean / smallest / largest of maximum
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>

#include "plan.hpp"

namespace fuzzy::detail {

// Gauss-Legendre nodes on [0, 1], computed once (Newton on P_n); n = 1 .. kMaxGauss (exact.cpp).
struct GaussTable {
  std::array<std::array<double, kMaxGauss>, kMaxGauss + 1> node{};
  std::array<std::array<double, kMaxGauss>, kMaxGauss + 1> weight{};
  GaussTable();
};
const GaussTable& gauss();

// Gauss-Kronrod 7-15 on [-1, 1].
// Gauss-Kronrod 7-15 on [-1, 1].
inline constexpr std::array<double, 8> kXgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                        0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
inline constexpr std::array<double, 8> kWgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr std::array<double, 4> kWg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                       0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// Sorts a small array in place (insertion sort is fastest for the sizes seen here) and removes
// duplicates; returns the new size.
inline std::size_t sort_unique(double* p, std::size_t n) noexcept {
  if (n > 64) {
    std::sort(p, p + n);
  } else {
    for (std::size_t i = 1; i < n; ++i) {
      const double v = p[i];
      std::size_t j = i;
      while (j > 0 && p[j - 1] > v) {
        p[j] = p[j - 1];
        --j;
      }
      p[j] = v;
    }
  }
  return static_cast<std::size_t>(std::unique(p, p + n) - p);
}


/// Whether the line from ya to yb crosses the level d strictly between its ends. Compared by sign,
/// not by the product (ya - d)(yb - d), which underflows to zero at tiny degrees.
inline bool crosses(double ya, double yb, double d) noexcept { return (ya < d && yb > d) || (ya > d && yb < d); }

struct GK {
  double area, moment, err_area, err_moment;
};

// QUADPACK's error estimate for a 15-point Kronrod result: the Gauss-Kronrod difference, scaled
// by the integrand's variation (resasc) so that smooth integrands are not refined needlessly.
inline double qk_error(double diff, double resasc) noexcept {
  double err = std::fabs(diff);
  if (resasc != 0.0 && err != 0.0) err = resasc * std::min(1.0, std::pow(200.0 * err / resasc, 1.5));
  return err;
}

template <class F>
GK gauss_kronrod(double a, double b, F&& f) noexcept {
  const double c = std::midpoint(a, b), h = 0.5 * (b - a);
  double fv[15], xv[15];
  xv[7] = c;
  fv[7] = f(c);
  for (int j = 0; j < 7; ++j) {
    const double dx = h * kXgk[j];
    xv[j] = c - dx;
    xv[14 - j] = c + dx;
    fv[j] = f(xv[j]);
    fv[14 - j] = f(xv[14 - j]);
  }
  auto weight = [](int i) { return kWgk[i < 7 ? i : (i == 7 ? 7 : 14 - i)]; };
  double ka = 0.0, km = 0.0, ga = 0.0, gm = 0.0;
  for (int i = 0; i < 15; ++i) {
    ka += weight(i) * fv[i];
    km += weight(i) * fv[i] * xv[i];
  }
  for (int j = 1; j < 7; j += 2) {  // the Gauss points are the odd Kronrod points
    ga += kWg[j / 2] * (fv[j] + fv[14 - j]);
    gm += kWg[j / 2] * (fv[j] * xv[j] + fv[14 - j] * xv[14 - j]);
  }
  ga += kWg[3] * fv[7];
  gm += kWg[3] * fv[7] * xv[7];
  const double mean_a = 0.5 * ka, mean_m = 0.5 * km;
  double asc_a = 0.0, asc_m = 0.0;
  for (int i = 0; i < 15; ++i) {
    asc_a += weight(i) * std::fabs(fv[i] - mean_a);
    asc_m += weight(i) * std::fabs(fv[i] * xv[i] - mean_m);
  }
  return {ka * h, km * h, qk_error((ka - ga) * h, asc_a * h), qk_error((km - gm) * h, asc_m * h)};
}

template <class F>
double kronrod_area(double a, double b, F&& f) noexcept {
  return gauss_kronrod(a, b, f).area;
}


struct CentroidVisitor {
  double area = 0.0, moment = 0.0;
  template <class F>
  void smooth(double, double, double piece_area, double piece_moment, F&&) noexcept {
    area += piece_area;
    moment += piece_moment;
  }
  void linear(double a, double b, double fa, double fb) noexcept {
    const double w = b - a;
    area += 0.5 * w * (fa + fb);
    moment += w * (a * (2.0 * fa + fb) + b * (fa + 2.0 * fb)) * (1.0 / 6.0);
  }
  template <class F>
  void poly(double a, double b, int degree, F&& f) noexcept {
    const int n = std::min(kMaxGauss, (degree + 3) / 2);
    const auto& g = gauss();
    const double w = b - a;
    for (int i = 0; i < n; ++i) {
      const double z = a + w * g.node[n][i];
      const double y = f(z);
      area += w * g.weight[n][i] * y;
      moment += w * g.weight[n][i] * y * z;
    }
  }
};

struct AreaVisitor {  // bisector, second pass: find where the cumulative area reaches `target`
  double target = 0.0, cum = 0.0, result = nan;
  bool done = false;
  template <class F>
  void smooth(double a, double b, double piece, double, F&& f) noexcept {
    if (done) return;
    if (cum + piece >= target && piece > 0.0) {
      double lo = a, hi = b;
      for (int it = 0; it < 200; ++it) {
        const double mid = std::midpoint(lo, hi);
        if (!(mid > lo && mid < hi)) break;
        if (cum + kronrod_area(a, mid, f) < target) lo = mid; else hi = mid;
      }
      result = std::midpoint(lo, hi);
      done = true;
      return;
    }
    cum += piece;
  }
  void linear(double a, double b, double fa, double fb) noexcept {
    if (done) return;
    const double w = b - a;
    const double piece = 0.5 * w * (fa + fb);
    if (cum + piece >= target && piece > 0.0) {
      // Solved with the values scaled by a power of two towards 1 (exact), so that fa² does not
      // underflow at tiny degrees.
      const double top = std::max(fa, fb);
      const double sc = top > 0.0 ? std::ldexp(1.0, -std::ilogb(top)) : 1.0;
      const double ga = fa * sc, r = (target - cum) * sc;
      const double k = (fb * sc - ga) / (2.0 * w);
      const double disc = std::max(0.0, ga * ga + 4.0 * k * r);
      double u = (ga + std::sqrt(disc)) > 0.0 ? 2.0 * r / (ga + std::sqrt(disc)) : 0.0;
      result = a + std::clamp(u, 0.0, w);
      done = true;
      return;
    }
    cum += piece;
  }
  template <class F>
  void poly(double a, double b, int degree, F&& f) noexcept {
    if (done) return;
    auto integral = [&](double lo, double hi) {
      CentroidVisitor c;
      c.poly(lo, hi, degree, f);
      return c.area;
    };
    const double piece = integral(a, b);
    if (cum + piece >= target && piece > 0.0) {
      double lo = a, hi = b;
      for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
        const double mid = std::midpoint(lo, hi);
        if (mid == lo || mid == hi) break;
        if (cum + integral(a, mid) < target) lo = mid; else hi = mid;
      }
      result = std::midpoint(lo, hi);
      done = true;
      return;
    }
    cum += piece;
  }
};

/// A power of two to multiply an output's abscissae by in the sampled modes' sums of z·μ: 1 on
/// every range within ±2^500, else one that brings |z| below 1 (scaling by 2^k is exact, so the
/// mean divided back is the same mean, without the overflow). The exact and adaptive modes accept
/// only ranges within ±2^500 (compile.cpp), where z·dz cannot overflow.
inline double abscissa_scale(double lo, double hi) noexcept {
  const double m = std::max(std::fabs(lo), std::fabs(hi));
  return m < 0x1p500 ? 1.0 : std::ldexp(1.0, -(std::ilogb(m) + 1));
}

struct MaxVisitor {  // the set where μ is maximal; values compared with a relative 1e-12 of the height
  double height = -1.0, smallest = nan, largest = nan;
  double length = 0.0, moment = 0.0;    // of the flat pieces at the height (its measure)
  double points = 0.0, point_sum = 0.0; // of the isolated maximisers (when it has no length)
  bool at(double v) const noexcept { return v >= height - 1e-12 * std::fabs(height); }
  void raise(double v) noexcept {
    if (v > height + 1e-12 * std::fabs(height)) {
      height = v;
      smallest = largest = nan;
      length = moment = points = point_sum = 0.0;
      last = nan;
    } else if (v > height) {
      height = v;
    }
  }
  double last = nan;  // the last point counted (consecutive pieces share their ends)
  void point(double z, double v) noexcept {
    raise(v);
    if (!at(v)) return;
    largest = std::isnan(largest) ? z : std::max(largest, z);
    smallest = std::isnan(smallest) ? z : std::min(smallest, z);
    if (z == last) return;
    last = z;
    points += 1.0;
    point_sum += z;
  }
  void flat(double a, double b) noexcept {  // [a, b] lies at the height
    length += b - a;
    moment += 0.5 * (a + b) * (b - a);
  }
  void linear(double a, double b, double fa, double fb) noexcept {
    point(a, fa);
    point(b, fb);
    if (b > a && at(fa) && at(fb)) flat(a, b);
  }
  template <class F>
  void smooth(double a, double b, double, double, F&& f) noexcept {
    // Accepted intervals are small near the kinks, where plateaus begin and end (the kinks
    // themselves are interval ends): sample the ends and the middle.
    const double fa = f(a), fm = f(std::midpoint(a, b)), fb = f(b);
    point(a, fa);
    point(std::midpoint(a, b), fm);
    point(b, fb);
    if (b > a && at(fa) && at(fm) && at(fb)) flat(a, b);
  }
  template <class F>
  void poly(double a, double b, int, F&& f) noexcept {
    // 1 − Π(1 − f_k) with f_k linear: Π of non-negative linear functions is log-concave, so the
    // maximum of the aggregate on a piece is at one of its ends; it is flat there when the middle
    // is at the height too.
    const double fa = f(a), fm = f(std::midpoint(a, b)), fb = f(b);
    point(a, fa);
    point(b, fb);
    if (b > a && at(fa) && at(fm) && at(fb)) flat(a, b);
  }
  /// The mean of the maximising set: of its length where it has some, else of its points.
  double mean() const noexcept { return length > 0.0 ? moment / length : point_sum / points; }
};

}  // namespace fuzzy::detail
