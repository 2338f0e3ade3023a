// The certified bound of the float and fixed-point code (scalar.hpp; docs/codegen.md, "Float and
// fixed point"). Both the generated code and fuzzy::Engine (in double) are compared with the real
// function f: the same operations on the same constants in exact arithmetic. For each of the two an
// analysis of its operation sequence carries, for every intermediate, an enclosure [lo, hi] of its
// real value over a sub-box of the inputs and a bound e on |computed - real|:
//   float-like rounding (u = 2^-24 for float, 2^-53 for the evaluator): |fl(z) - z| <= u |z| + eta;
//   fixed point: sums exact, a rounded product off by at most half its quantum;
//   a constant: |its value in the code - its real value|.
// Fusing a product into an addition (FMA) drops one rounding, so the bound holds either way.
// |generated - exact| <= e_generated + e_evaluator on the sub-box; the bound is the maximum over
// the sub-boxes, each branch of the cell search cut into 1, 2, 4, ... parts until no sub-box leaves
// open whether the code falls back and a finer cut gains less than 5%.
#include <algorithm>
#include <cmath>
#include <limits>

#include "scalar.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy::detail::codegen::scalar {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

double down(double x) { return x - std::fabs(x) * 0x1p-50 - 0x1p-1070; }
double up(double x) { return x + std::fabs(x) * 0x1p-50 + 0x1p-1070; }

struct V {
  double lo = 0.0, hi = 0.0;  // the real value's enclosure
  double e = 0.0;             // |computed - real|
  int scale = 0;              // fixed point: fraction bits
};
double to_float(double v) { return static_cast<double>(static_cast<float>(v)); }
double mag(const V& a) { return std::max(std::fabs(a.lo), std::fabs(a.hi)); }

// The analysis arithmetic (cell_sums' Ar): one of the evaluator in double, the float code, the
// fixed-point code.
struct Arith {
  using T = V;
  enum Kind { engine, float_code, fixed_code } kind;
  double u = 0.0, eta = 0.0;
  bool overflow = false;

  static Arith make(Kind k) {
    Arith a{k};
    if (k == engine) a.u = 0x1p-53, a.eta = 0x1p-1074;
    if (k == float_code) a.u = 0x1p-24, a.eta = 0x1p-150;
    return a;
  }
  double round_err(double mag_result) const { return u * mag_result + eta; }
  void check(const V& a, int scale) {
    if (kind == fixed_code && (mag(a) + a.e) * std::ldexp(1.0, scale) >= 0x1p62) overflow = true;
  }
  // A constant whose real value is v, or 1/den (den != 0) with v the double nearest it.
  V constant(double v, int den = 0) {
    const double rerr = den != 0 ? std::fabs(v) * 0x1p-53 : 0.0;
    V r{down(v - rerr), up(v + rerr), rerr, degree_bits};
    if (kind == float_code) r.e += std::fabs(to_float((v)) - v);
    if (kind == fixed_code) r.e += std::fabs(std::ldexp(std::nearbyint(std::ldexp(v, degree_bits)), -degree_bits) - v);
    if (den != 0 && kind == fixed_code)
      r.e = std::fabs(std::ldexp(std::nearbyint(std::ldexp(1.0, degree_bits) / den), -degree_bits) - v) + rerr;
    return r;
  }
  V finish(double lo, double hi, double prop, int scale) {
    V r{down(lo), up(hi), prop, scale};
    if (kind != fixed_code) r.e = prop + round_err(mag(r) + prop);
    check(r, scale);
    return r;
  }
  V add(const V& a, const V& b) { return finish(a.lo + b.lo, a.hi + b.hi, a.e + b.e, a.scale); }
  V sub(const V& a, const V& b) { return finish(a.lo - b.hi, a.hi - b.lo, a.e + b.e, a.scale); }
  V mul(const V& a, const V& b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    const double prop = mag(a) * b.e + mag(b) * a.e + a.e * b.e;
    const int out = std::min(a.scale, b.scale);
    if (kind == fixed_code &&
        (mag(a) + a.e) * (mag(b) + b.e) * std::ldexp(1.0, a.scale + b.scale) >= 0x1p62)
      overflow = true;
    V r = finish(*std::min_element(p, p + 4), *std::max_element(p, p + 4), prop, out);
    if (kind == fixed_code) r.e += std::ldexp(1.0, -out - 1);
    return r;
  }
  V div(const V& a, const V& b) {  // b > 0 (float-like kinds only)
    const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    V r{down(*std::min_element(q, q + 4)), up(*std::max_element(q, q + 4)), 0.0, 0};
    const double den = b.lo - b.e;
    const double prop = den > 0.0 ? (a.e + mag(r) * b.e) / den : inf;
    r.e = prop + round_err(mag(r) + prop);
    return r;
  }
  static V min(const V& a, const V& b) {
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi), std::max(a.e, b.e), a.scale};
  }
  static V max(const V& a, const V& b) {
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi), std::max(a.e, b.e), a.scale};
  }
  V nonneg(const V& a) const {
    if (kind != fixed_code) return a;
    return {std::max(a.lo, 0.0), std::max(a.hi, 0.0), a.e, a.scale};
  }
};

V clip01(V d) {
  d.lo = std::clamp(d.lo, 0.0, 1.0);
  d.hi = std::clamp(d.hi, 0.0, 1.0);
  return d;
}

// The degrees (lo, hi) of piece p on inputs [x0, x1] under arithmetic `ar`, as the code of that
// arithmetic computes them (float-like: the evaluator's quotients; fixed: the ramps).
void ramp_degrees(Arith& ar, const Piece& p, int frac, double x0, double x1, V& dlo, V& dhi) {
  const V zero{0.0, 0.0, 0.0, degree_bits};
  dlo = dhi = zero;
  if (p.type == Piece::zero) return;
  // w = b1 - b0 as the double evaluator has it (wd) and its exact error (two-sum).
  const double wd = p.b1 - p.b0;
  const double bv = wd - p.b1, av = wd - bv;
  const double werr = std::fabs((p.b1 - av) + (-p.b0 - bv)) * (1.0 + 0x1p-50) + 0x1p-1070;
  const V x{x0, x1, 0.0, degree_bits};
  auto cst = [&](double v) {
    V r{v, v, 0.0, degree_bits};
    if (ar.kind == Arith::float_code) r.e = std::fabs(to_float((v)) - v);
    return r;
  };
  V w{down(wd - werr), up(wd + werr), werr, degree_bits};
  if (ar.kind == Arith::float_code) w.e += std::fabs(to_float((wd)) - wd);
  Arith real = Arith::make(Arith::engine);  // enclosures only (the fixed code's real values)
  Arith& a = ar.kind == Arith::fixed_code ? real : ar;
  V d;
  if (p.type == Piece::rise || p.type == Piece::inner) d = a.div(a.sub(x, cst(p.b0)), w);
  else d = a.div(a.sub(cst(p.b1), x), w);
  if (ar.kind == Arith::fixed_code) {
    const double delta = std::ldexp(1.0, -(frac + p.E)) / (wd - werr);
    d.e = delta + (1.0 + delta) * p.rho + std::ldexp(1.0, -degree_bits - 1);
  }
  d = clip01(d);
  d.scale = degree_bits;
  if (p.type == Piece::rise) {
    dlo = d;
  } else if (p.type == Piece::fall) {
    dhi = d;
  } else if (ar.kind == Arith::fixed_code) {
    dhi = d;
    dlo = V{1.0 - d.hi, 1.0 - d.lo, d.e, degree_bits};
  } else {
    dhi = d;
    dlo = clip01(a.div(a.sub(cst(p.b1), x), w));
  }
}

struct Sums {
  V area, moment;  // moment: from z = 0 (float-like) or from zref (fixed)
};

// The whole sequence up to the sums, on one sub-box: per input its piece and [x0, x1].
struct BoxInput {
  const Piece* piece;
  const Piece* under;  // below/above: the branch holding the range's end
  double x0, x1;
};

// `at_lower`: every degree at the lower end of its enclosure (a point), for the area's lower bound.
Sums run(Arith& ar, const Plan& plan, const Model& m, const std::vector<BoxInput>& box, bool at_lower = false) {
  const Grid& g = plan.grid;
  const std::size_t n = box.size();
  std::vector<V> dlo(n), dhi(n);
  std::size_t key = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const BoxInput& b = box[i];
    const Piece& p = *b.piece;
    key += p.k * m.inputs[i].stride;
    if (p.type == Piece::below || p.type == Piece::above) {
      Arith eng = Arith::make(Arith::engine);
      ramp_degrees(eng, *b.under, m.inputs[i].frac, b.x0, b.x1, dlo[i], dhi[i]);
      // The code holds the evaluator's degrees at the range's end, rounded.
      auto held = [&](V d, double dd) {
        if (ar.kind == Arith::float_code) d.e += std::fabs(to_float((dd)) - dd);
        if (ar.kind == Arith::fixed_code)
          d.e += std::fabs(std::ldexp(std::nearbyint(std::ldexp(dd, degree_bits)), -degree_bits) - dd);
        return d;
      };
      dlo[i] = held(dlo[i], p.dlo);
      dhi[i] = held(dhi[i], p.dhi);
    } else {
      ramp_degrees(ar, p, m.inputs[i].frac, b.x0, b.x1, dlo[i], dhi[i]);
    }
    if (at_lower) {
      dlo[i] = V{dlo[i].lo, dlo[i].lo, 0.0, degree_bits};
      dhi[i] = V{dhi[i].lo, dhi[i].lo, 0.0, degree_bits};
    }
  }
  std::vector<V> cd(std::size_t{1} << n);
  cd[0] = dlo[0];
  cd[1] = dhi[0];
  std::size_t corners = 2;
  for (std::size_t i = 1; i < n; ++i) {
    for (std::size_t j = corners; j-- > 0;) {
      const V c = cd[j];
      cd[2 * j + 1] = Arith::min(c, dhi[i]);
      cd[2 * j] = Arith::min(c, dlo[i]);
    }
    corners *= 2;
  }
  std::vector<V> sd(g.slots + 1, V{0.0, 0.0, 0.0, degree_bits});
  for (std::size_t c = 0; c < corners; ++c) {
    const Grid::Entry& e = g.by_key[key + g.corner[c]];
    const V val = g.unit ? cd[c] : ar.mul(cd[c], ar.constant(e.weight));
    sd[e.slot] = Arith::max(sd[e.slot], val);
  }
  Sums s{V{0.0, 0.0, 0.0, m.G}, V{0.0, 0.0, 0.0, m.G}};
  for (const Cell& cl : m.cells) {
    V as, ms;
    cell_sums(ar, sd[cl.falling], sd[cl.rising], as, ms);
    V W, P;
    if (ar.kind == Arith::fixed_code) {
      const double pr = cl.p - m.zref;  // exact: zref is a multiple of the cells' quantum or coarser
      W = V{cl.w, cl.w, std::fabs(std::ldexp(std::nearbyint(std::ldexp(cl.w, m.G)), -m.G) - cl.w), m.G};
      P = V{down(pr), up(pr), std::fabs(std::ldexp(std::nearbyint(std::ldexp(pr, m.G)), -m.G) - pr) +
                                  std::fabs(pr) * 0x1p-52, m.G};
    } else {
      W = V{cl.w, cl.w, ar.kind == Arith::float_code ? std::fabs(to_float(cl.w) - cl.w) : 0.0, 0};
      P = V{cl.p, cl.p, ar.kind == Arith::float_code ? std::fabs(to_float(cl.p) - cl.p) : 0.0, 0};
    }
    s.area = ar.add(s.area, ar.mul(W, as));
    s.moment = ar.add(s.moment, ar.mul(W, ar.add(ar.mul(P, as), ar.mul(W, ms))));
  }
  return s;
}

struct BoxResult {
  double bound;
  bool fallback;  // the fallback may be written
  bool open;      // whether the code falls back is not decided on this box
};

// |generated - exact| on one sub-box.
BoxResult box_bound(const Plan& plan, const Model& m, const std::vector<BoxInput>& box, Arith::Kind kind) {
  Arith eng = Arith::make(Arith::engine), gen = Arith::make(kind);
  const Sums se = run(eng, plan, m, box), sg = run(gen, plan, m, box);
  if (gen.overflow) throw Error("internal: the fixed-point sums may overflow");
  // The area is nondecreasing in every degree (a union of clipped sets, weights >= 0): its value at
  // the degrees' lower ends bounds it below without the dependency losses of the intervals.
  Arith point = Arith::make(Arith::engine);
  const Sums sl = run(point, plan, m, box, true);
  const double alo = std::max({se.area.lo, sg.area.lo, sl.area.lo}), ahi = std::min(se.area.hi, sg.area.hi);
  const double q = m.fixed ? std::ldexp(1.0, -m.out_frac) : 0.0;
  const double gfb = m.fixed ? (std::isnan(m.fallback) ? NAN : std::nearbyint(m.fallback / q) * q)
                             : to_float((m.fallback));
  const double glo = m.fixed ? static_cast<double>(m.out_qlo) * q : to_float((m.out_lo));
  const double ghi = m.fixed ? static_cast<double>(m.out_qhi) * q : to_float((m.out_hi));
  if (ahi == 0.0 && se.area.e == 0.0 && sg.area.e == 0.0) {  // nothing fires: both write the fallback
    return {std::isnan(m.fallback) ? 0.0 : std::fabs(gfb - m.fallback), true, false};
  }
  if (!(alo > se.area.e && alo > sg.area.e)) {  // either may fall back: any pair of values
    if (std::isnan(m.fallback)) return {inf, true, true};
    const double top = std::max({ghi, gfb, m.out_hi, m.fallback}), bottom = std::min({glo, gfb, m.out_lo, m.fallback});
    return {top - bottom, true, true};
  }
  const V A{alo, ahi, 0.0, 0};
  double zmin = inf, zmax = -inf;
  for (const Cell& cl : m.cells) {
    zmin = std::min(zmin, cl.p);
    zmax = std::max(zmax, cl.p + cl.w);
  }
  // The evaluator: fl(M / A) (its clamp's constants are exact).
  V ae = A;
  ae.e = se.area.e;
  const V ce = eng.div(se.moment, ae);
  const double cmag = std::min(mag(ce), std::max(std::fabs(zmin), std::fabs(zmax)));
  double e_eng = (se.moment.e + cmag * se.area.e) / (alo - se.area.e);
  e_eng += eng.round_err(cmag + e_eng);
  double e_gen;
  if (!m.fixed) {
    e_gen = (sg.moment.e + cmag * sg.area.e) / (alo - sg.area.e);
    e_gen += gen.round_err(cmag + e_gen);
    e_gen = std::max({e_gen, std::fabs(glo - m.out_lo), std::fabs(ghi - m.out_hi)});
  } else {
    const double cm = std::min(std::max(std::fabs(sg.moment.lo), std::fabs(sg.moment.hi)) / alo, zmax - m.zref);
    e_gen = (sg.moment.e + cm * sg.area.e) / (alo - sg.area.e);
    const double aint = std::max(1.0, std::floor(std::ldexp(alo - sg.area.e, m.G)));
    e_gen += q * (0.5 + 0.5 / aint);
    if ((mag(sg.moment) + sg.moment.e) * std::ldexp(1.0, m.G + std::max(m.out_frac, 0)) >= 0x1p62)
      throw Error("internal: the fixed-point division may overflow");
    e_gen = std::max({e_gen, std::fabs(glo - m.out_lo), std::fabs(ghi - m.out_hi)});
  }
  return {e_gen + e_eng, false, false};
}

}  // namespace

Bound certify(const Context& c, const Model& m) {
  const Plan& plan = c.plan;
  const Arith::Kind kind = m.fixed ? Arith::fixed_code : Arith::float_code;
  const std::size_t n = m.inputs.size();
  Bound best{inf, 0, false};
  constexpr std::size_t budget = 400000;
  for (int parts = 1; parts <= 1 << 20; parts *= 2) {
    // Each input's sub-intervals: every branch cut into `parts`, the clamped ends as points.
    std::vector<std::vector<BoxInput>> axes(n);
    std::size_t boxes = 1;
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<Piece>& ps = m.inputs[i].pieces;
      for (const Piece& p : ps) {
        if (p.type == Piece::below || p.type == Piece::above) {
          const Piece* under = nullptr;
          for (const Piece& q : ps) {
            if (q.type != Piece::below && q.type != Piece::above && q.x0 <= p.x0 && p.x0 <= q.x1) {
              under = &q;
              if (p.type == Piece::below) break;
            }
          }
          axes[i].push_back({&p, under, p.x0, p.x0});
          continue;
        }
        const int k = p.x1 > p.x0 ? parts : 1;
        for (int j = 0; j < k; ++j) {
          const double a = p.x0 + (p.x1 - p.x0) * j / k, b = j + 1 == k ? p.x1 : p.x0 + (p.x1 - p.x0) * (j + 1) / k;
          axes[i].push_back({&p, nullptr, j == 0 ? p.x0 : a, b});
        }
      }
      boxes *= axes[i].size();
    }
    if (boxes > budget && best.boxes != 0) break;
    double worst = 0.0;
    bool fallback = false, open = false;
    std::vector<std::size_t> idx(n, 0);
    std::vector<BoxInput> box(n);
    for (;;) {
      for (std::size_t i = 0; i < n; ++i) box[i] = axes[i][idx[i]];
      const BoxResult r = box_bound(plan, m, box, kind);
      worst = std::max(worst, r.bound);
      fallback = fallback || r.fallback;
      open = open || r.open;
      std::size_t i = n;
      while (i-- > 0 && ++idx[i] == axes[i].size()) idx[i] = 0;
      if (i == static_cast<std::size_t>(-1)) break;
    }
    const bool improved = worst < 0.95 * best.value;
    if (worst < best.value) best = {worst, boxes, fallback};
    if (!improved && parts >= 4 && !open) break;
  }
  if (!std::isfinite(best.value))
    throw Error("cannot generate " + c.name + " in this scalar type: no finite error bound (some inputs fire "
                "rules of vanishing degree next to inputs that fire none, and the default is NaN); use --scalar double");
  best.value = up(best.value * (1.0 + 0x1p-20));
  return best;
}

}  // namespace fuzzy::detail::codegen::scalar
