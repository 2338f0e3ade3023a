// The peers' sampled modes (Method::sampled_fuzzylite, sampled_octave, sampled_jfuzzylogic), sample
// for sample, and the weighted forms (Method::weighted: Takagi-Sugeno and Tsukamoto outputs).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>

#include "evaluator.hpp"
#include "integrate.hpp"

namespace fuzzy {
using detail::fuzzylite_eps;
using detail::abscissa_scale;
using detail::nan;

namespace {
// The mean of the samples at the maximum, sum / count as the peers compute it; where that sum
// overflows (a range reaching past ±DBL_MAX / count), the sum of x / count, which cannot. A mean of
// samples between the first and the last, up to rounding.
template <class EachAtMax>
double mean_at_maximum(double sum, double count, double first, double last, EachAtMax each_at_max) noexcept {
  double mean = sum / count;
  if (!std::isfinite(mean)) {
    mean = 0.0;
    each_at_max([&](double x) { mean += x / count; });
  }
  return std::clamp(mean, first, last);
}
}  // namespace

// fuzzylite 6.0's integral defuzzifiers, sample for sample (midpoint rule, its 1e-6 comparisons).
double Engine::Impl::sampled_fuzzylite(std::size_t o, const Ws& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  const int N = outputs[o].resolution;
  const double dx = (hi - lo) / N;
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  const double e = fuzzylite_eps;
  auto eq = [e](double a, double b) { return a == b || std::fabs(a - b) < e; };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {
      const double s = abscissa_scale(lo, hi);  // 1 unless y·x could overflow
      double area = 0.0, xc = 0.0;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        xc += y * (x * s);
        area += y;
      }
      if (!(area > 0.0)) return fallback(o, ws);  // no sample saw the set
      return std::clamp(xc / area / s, lo, hi);  // a mean of samples in [lo, hi], up to rounding
    }
    case Defuzzifier::bisector: {
      int counter = N, left = 0, right = 0;
      double left_area = 0.0, right_area = 0.0, x_left = lo, x_right = hi;
      while (counter-- > 0) {
        if (eq(left_area, right_area) || left_area < right_area) {
          x_left = lo + (left + 0.5) * dx;
          left_area += f(x_left);
          ++left;
        } else {
          x_right = hi - (right + 0.5) * dx;
          right_area += f(x_right);
          ++right;
        }
      }
      // No sample saw the set (a narrow term between samples): the default, as for the centroid.
      if (!(left_area + right_area > 0.0)) return fallback(o, ws);
      const double total = left_area + right_area;
      double x = (left_area * x_right + right_area * x_left) / total;
      // where the products overflow (a range reaching DBL_MAX): the same mean, as a convex combination
      if (!std::isfinite(x)) x = x_right * (left_area / total) + x_left * (right_area / total);
      return std::clamp(x, lo, hi);
    }
    case Defuzzifier::mean_of_maximum: {
      double ymax = -1.0, xs = lo, xl = hi;
      bool same = false;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        if (!eq(y, ymax) && y > ymax) {
          ymax = y;
          xs = xl = x;
          same = true;
        } else if (eq(y, ymax) && same) {
          xl = x;
        } else if (!eq(y, ymax) && y < ymax) {
          same = false;
        }
      }
      return std::midpoint(xs, xl);  // (xl + xs) / 2, without overflow near DBL_MAX
    }
    case Defuzzifier::smallest_of_maximum: {
      double ymax = -1.0, xs = hi;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        if (!eq(y, ymax) && y > ymax) {
          xs = x;
          ymax = y;
        }
      }
      return xs;
    }
    case Defuzzifier::largest_of_maximum: {
      double ymax = -1.0, xl = lo;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        if (eq(y, ymax) || y > ymax) {
          ymax = y;
          xl = x;
        }
      }
      return xl;
    }
    default: return fallback(o, ws);
  }
}

// Octave fuzzy-logic-toolkit 0.4.6 (evalfis/defuzz): N samples linspace(lo, hi, N).
double Engine::Impl::sampled_octave(std::size_t o, const Ws& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  const int N = outputs[o].resolution;
  const double delta = (hi - lo) / (N - 1);
  auto xs = [&](int i) { return i == N - 1 ? hi : lo + i * delta; };
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {
      // trapz(x, x·y) / trapz(x, y), the abscissae scaled by a power of two (1 unless the sums
      // could overflow)
      const double s = abscissa_scale(lo, hi);
      double num = 0.0, den = 0.0;
      double xp = xs(0) * s, yp = f(xs(0));
      for (int i = 1; i < N; ++i) {
        const double x = xs(i) * s, y = f(xs(i));
        num += (x - xp) * (x * y + xp * yp);
        den += (x - xp) * (y + yp);
        xp = x;
        yp = y;
      }
      if (!(den > 0.0)) return fallback(o, ws);  // no sample saw the set
      return std::clamp(num / den / s, lo, hi);  // a weighted mean of samples in [lo, hi], up to rounding
    }
    case Defuzzifier::bisector: {
      // The toolkit's bisection over sample indices; it returns the index itself (a bug in 0.4.6),
      // here the sample at that index is returned.
      auto left_area = [&](int m) {  // trapz over the first m samples (others zeroed)
        double s = 0.0;
        double xp = xs(0), yp = m >= 1 ? f(xp) : 0.0;
        for (int i = 1; i < N; ++i) {
          const double x = xs(i), y = i < m ? f(x) : 0.0;
          s += (x - xp) * (y + yp);
          xp = x;
          yp = y;
        }
        return 0.5 * s;
      };
      const double half = 0.5 * left_area(N);
      int upper = N, lower = 1, count = 1, midpoint = 1;
      while (lower <= upper && count++ < N) {
        midpoint = static_cast<int>(std::round(0.5 * (lower + upper)));
        if (left_area(midpoint) - half > 0.0) upper = midpoint; else lower = midpoint;
      }
      return xs(midpoint - 1);
    }
    case Defuzzifier::mean_of_maximum:
    case Defuzzifier::smallest_of_maximum:
    case Defuzzifier::largest_of_maximum: {
      double ymax = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < N; ++i) ymax = std::max(ymax, f(xs(i)));
      double sum = 0.0, count = 0.0, smallest = nan, largest = nan;
      for (int i = 0; i < N; ++i) {
        const double x = xs(i);
        if (f(x) == ymax) {
          sum += x;
          count += 1.0;
          if (std::isnan(smallest)) smallest = x;
          largest = x;
        }
      }
      if (count == 0.0) return fallback(o, ws);  // no sample has a value (NaN memberships)
      if (ov.defuzzifier == Defuzzifier::smallest_of_maximum) return smallest;
      if (ov.defuzzifier == Defuzzifier::largest_of_maximum) return largest;
      return mean_at_maximum(sum, count, smallest, largest, [&](auto add) {
        for (int i = 0; i < N; ++i) {
          if (f(xs(i)) == ymax) add(xs(i));
        }
      });
    }
    default: return fallback(o, ws);
  }
}

// jFuzzyLogic (DefuzzifierContinuous and its subclasses): N samples (default 1000) x_0 = lo,
// x_{i+1} = x_i + (hi - lo)/N as it accumulates them (hi itself is not sampled); the centroid
// weighs the accumulated x, the others report lo + i·step. No sample above 0: the default.
double Engine::Impl::sampled_jfuzzylogic(std::size_t o, const Ws& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min;
  const int N = outputs[o].resolution;
  const double step = (ov.max - lo) / N;
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  auto at = [&](int i) { return lo + step * i; };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {  // DefuzzifierCenterOfGravity
      const double s = abscissa_scale(lo, ov.max);  // 1 unless x·y could overflow
      double x = lo, sum = 0.0, weighted_sum = 0.0;
      for (int i = 0; i < N; ++i, x += step) {
        const double y = f(x);
        sum += y;
        weighted_sum += (x * s) * y;
      }
      if (!(sum > 0.0)) return fallback(o, ws);
      return std::clamp(weighted_sum / sum / s, lo, ov.max);  // a weighted mean of samples, up to rounding
    }
    case Defuzzifier::bisector: {  // DefuzzifierCenterOfArea: sums from both ends until they meet
      // (the upper end's samples at lo + i·step, which differs from the accumulated x by rounding)
      double x_low = lo, sum_low = 0.0, sum_high = 0.0;
      int low = 0, high = N - 1;
      while (low < high) {
        if (sum_low <= sum_high) {
          ++low;
          x_low += step;
          sum_low += f(x_low);
        } else {
          --high;
          sum_high += f(at(high));
        }
      }
      if (!(sum_low > 0.0)) return fallback(o, ws);
      return at(low);
    }
    case Defuzzifier::mean_of_maximum:
    case Defuzzifier::smallest_of_maximum:
    case Defuzzifier::largest_of_maximum: {  // DefuzzifierMeanMax, LeftMostMax, RightMostMax
      double x = lo, ymax = 0.0, first = 0.0, last = 0.0, sum_at_max = 0.0;
      int count = 0;
      for (int i = 0; i < N; ++i, x += step) {
        const double y = f(x);
        if (y > ymax) {
          ymax = y;
          first = last = at(i);
          sum_at_max = at(i);
          count = 1;
        } else if (y == ymax && count > 0) {
          last = at(i);
          sum_at_max += at(i);
          ++count;
        }
      }
      if (!(ymax > 0.0)) return fallback(o, ws);
      if (ov.defuzzifier == Defuzzifier::smallest_of_maximum) return first;
      if (ov.defuzzifier == Defuzzifier::largest_of_maximum) return last;
      return mean_at_maximum(sum_at_max, count, first, last, [&](auto add) {
        double xi = lo;
        for (int i = 0; i < N; ++i, xi += step) {
          if (f(xi) == ymax) add(at(i));
        }
      });
    }
    default: return fallback(o, ws);
  }
}

double Engine::Impl::weighted(std::size_t o, Ws& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const bool compat = spec.integration == Integration::fuzzylite;
  // Each fired conclusion gives a pair (w, z): z the Sugeno term's value at the inputs, or the
  // point where the (monotonic) Tsukamoto term reaches w.
  double* z = ws.act_value_.data();
  double* w = ws.act_degree_.data();
  for (std::size_t k = 0; k < n; ++k) {
    const Membership& mf = ov.terms[slots[ws.act_slot_[k]].term].mf;
    if (const auto* c = std::get_if<Singleton>(&mf)) {
      z[k] = c->value;
    } else if (const auto* lin = std::get_if<Linear>(&mf)) {
      const std::size_t ni = spec.inputs.size();
      double acc = lin->coefficients.size() > ni ? lin->coefficients[ni] : 0.0;
      for (std::size_t i = 0; i < ni; ++i) acc += lin->coefficients[i] * ws.x_[i];
      z[k] = acc;
    } else if (std::holds_alternative<Function>(mf)) {
      const std::size_t ni = spec.inputs.size();
      std::copy(ws.x_.begin(), ws.x_.end(), ws.vars_.begin());
      std::copy(ws.values_.begin(), ws.values_.end(), ws.vars_.begin() + static_cast<std::ptrdiff_t>(ni));
      z[k] = functions[term_function[output_offset[o] + slots[ws.act_slot_[k]].term]].evaluate(ws.vars_);
    } else if (ov.weighted_terms == WeightedTerms::degree ||
               (ov.weighted_terms == WeightedTerms::invert_or_degree && !is_monotonic(mf))) {
      z[k] = membership(mf, w[k], compat ? 1e-6 : 0.0);  // fuzzylite's reading: μ(w)
    } else {
      // A degree above 1 (an unbounded-sum disjunction) reaches the term's top: inverted at 1, not
      // into a NaN (fuzzylite's formulas give NaN there); the weight stays w.
      const double wk = std::min(w[k], 1.0);
      z[k] = compat ? tsukamoto_fuzzylite(mf, wk, ov.min, ov.max) : tsukamoto(mf, wk, ov.min, ov.max);
    }
  }
  if (spec.sugeno == SugenoSemantics::locations && n > 1) {
    // Octave's toolkit: sort the pairs by z, merge equal z with the aggregation, drop zeros.
    for (std::size_t i = 1; i < n; ++i) {  // stable insertion sort by z
      const double zi = z[i], wi = w[i];
      std::size_t j = i;
      while (j > 0 && z[j - 1] > zi) {
        z[j] = z[j - 1];
        w[j] = w[j - 1];
        --j;
      }
      z[j] = zi;
      w[j] = wi;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (z[i] == z[i + 1]) {
        w[i + 1] = apply(outputs[o].aggregation, w[i], w[i + 1]);
        w[i] = 0.0;
      }
    }
  }
  double num = 0.0, den = 0.0;
  const Defuzzifier d = ov.defuzzifier;
  if (d == Defuzzifier::weighted_average_custom || d == Defuzzifier::weighted_sum_custom) {
    // fuzzylite 6.0's custom forms: the implication multiplies, the aggregation sums.
    const TNorm imp = outputs[o].implication;
    const SNorm agg = outputs[o].aggregation;
    for (std::size_t k = 0; k < n; ++k) {
      if (w[k] == 0.0) continue;
      num = apply(agg, num, apply(imp, w[k], z[k]));
      den = apply(agg, den, w[k]);
    }
    return d == Defuzzifier::weighted_sum_custom ? num : num / den;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (w[k] == 0.0) continue;
    num += w[k] * z[k];
    den += w[k];
  }
  if (d == Defuzzifier::weighted_sum) return num;
  return num / den;  // den > 0: n > 0 pairs fired with w > 0
}

// The grid path (Impl::Grid): N inputs (0: grid.n, at run time). Computes what fuzzify_and_fire,
// walk_table<true, ConjMin> and fast_centroid compute, with the same operations on the same

}  // namespace fuzzy
