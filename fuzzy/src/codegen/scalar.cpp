// The float and fixed-point backend (scalar.hpp): the model of a grid-path plan, the header's
// declarations and the source. The bound is computed in scalar_bound.cpp.
#include "scalar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "fuzzy/error.hpp"
#include "../engine/evaluator.hpp"

namespace fuzzy::detail::codegen {
namespace scalar {
namespace {

std::string_view type_name(CScalar s) noexcept {
  switch (s) {
    case CScalar::float_: return "float";
    case CScalar::q15: return "q15";
    case CScalar::q31: return "q31";
    case CScalar::double_: break;
  }
  return "double";
}

[[noreturn]] void refuse(const Context& c, const std::string& why) {
  throw Error("cannot generate " + c.name + " in " + std::string(type_name(c.options.scalar)) + ": " + why +
              "; use --scalar double");
}

// The largest f with max(|lo|, |hi|) * 2^f <= 2^bits - 1: the Qm.f format fitted to a range.
int fit_frac(double lo, double hi, int bits) {
  const double m = std::max(std::fabs(lo), std::fabs(hi));
  const double qmax = std::ldexp(1.0, bits) - 1.0;
  if (!(m > 0.0)) return bits;
  int f = static_cast<int>(std::floor(std::log2(qmax / m)));
  while (std::ldexp(m, f) > qmax) --f;
  while (std::ldexp(m, f + 1) <= qmax) ++f;
  return f;
}

// Fixed point: the ramp constants of a rise, inner or fall piece (Piece's E, S, B, R, rho).
void fixed_ramp(const Context& c, Piece& p, int frac) {
  const double w = p.b1 - p.b0;
  const double wx = std::ldexp(w, frac);
  int e = 29 - static_cast<int>(std::floor(std::log2(wx)));
  e = std::clamp(e, 0, 30);
  const double wxe = std::ldexp(wx, e);
  if (wxe < std::ldexp(1.0, 20)) refuse(c, "an input cell is narrower than 2^-20 of its fixed-point quantum");
  p.E = e;
  p.S = 31;
  const double bscaled = std::ldexp(p.type == Piece::fall ? p.b1 : p.b0, frac + e);
  if (!(std::fabs(bscaled) < std::ldexp(1.0, 62))) refuse(c, "an input's peaks do not fit its fixed-point format");
  p.B = static_cast<std::int64_t>(p.type == Piece::fall ? std::ceil(bscaled) : std::floor(bscaled));
  const double r_real = std::ldexp(1.0, degree_bits + p.S) / wxe;
  p.R = static_cast<std::int64_t>(std::nearbyint(r_real));
  p.rho = std::fabs(static_cast<double>(p.R) / r_real - 1.0) + std::ldexp(1.0, -50);
}

// The branches of input i's cell search that inputs in [lo, hi] reach (partition_degrees' tests).
std::vector<Piece> branches(const Plan& plan, std::size_t i) {
  const InputPlan& g = plan.input[i];
  const double* pk = plan.peak.data() + g.off;
  const std::size_t nt = g.nt;
  struct Region {
    Piece piece;
    double u, v;
    bool u_incl, v_incl;
  };
  std::vector<Region> all;
  auto add = [&](Piece::Type t, Piece::Test test, double edge, std::size_t k, double b0, double b1, double u,
                 bool ui, double v, bool vi) {
    Piece p;
    p.type = t;
    p.test = test;
    p.edge = edge;
    p.k = k;
    p.b0 = b0;
    p.b1 = b1;
    all.push_back({p, u, v, ui, vi});
  };
  const double inf = std::numeric_limits<double>::infinity();
  add(Piece::zero, Piece::lt, g.a0, 0, 0, 0, -inf, false, g.a0, false);
  add(Piece::rise, Piece::lt, pk[0], 0, g.a0, pk[0], g.a0, true, pk[0], false);
  for (std::size_t h = 1; h < nt; ++h)
    add(Piece::inner, Piece::lt, pk[h], h - 1, pk[h - 1], pk[h], pk[h - 1], true, pk[h], false);
  add(Piece::fall, Piece::le, g.cl, nt - 2, pk[nt - 1], g.cl, pk[nt - 1], true, g.cl, true);
  add(Piece::zero, Piece::none, 0, nt - 2, 0, 0, g.cl, false, inf, false);
  std::vector<Piece> out;
  for (const Region& r : all) {
    const bool lower_ok = r.u_incl ? r.u <= g.hi : r.u < g.hi;
    const bool upper_ok = r.v_incl ? r.v >= g.lo : r.v > g.lo;
    const bool nonempty = r.u < r.v || (r.u == r.v && r.u_incl && r.v_incl);
    if (!(lower_ok && upper_ok && nonempty)) continue;
    Piece p = r.piece;
    p.x0 = std::max(r.u, g.lo);
    p.x1 = std::min(r.v, g.hi);
    out.push_back(p);
  }
  out.back().test = Piece::none;
  return out;
}

}  // namespace

Model build_model(const Context& c) {
  const Plan& plan = c.plan;
  const CScalar s = c.options.scalar;
  if (plan.path != Path::grid || !plan.grid.cells)
    refuse(c, "only engines on the grid path with partition output cells (explain shows the plan) have a " +
                  std::string(type_name(s)) + " form");
  if (plan.stateful) refuse(c, "lock_previous state is not supported in this scalar type");
  Model m;
  m.fixed = s != CScalar::float_;
  m.qbits = s == CScalar::q15 ? 15 : 31;
  m.c_type = s == CScalar::float_ ? "float" : s == CScalar::q15 ? "int16_t" : "int32_t";
  for (std::size_t i = 0; i < plan.grid.n; ++i) {
    const InputPlan& g = plan.input[i];
    if (g.oor == OutOfRange::extrapolate)
      refuse(c, "input " + plan.spec.inputs[i].name + " extrapolates (out_of_range = extrapolate): no bounded input box");
    Input in;
    in.lo = g.lo;
    in.hi = g.hi;
    in.oor = g.oor;
    in.stride = g.stride;
    if (m.fixed) {
      in.frac = fit_frac(g.lo, g.hi, m.qbits);
      in.qlo = static_cast<std::int64_t>(std::ceil(std::ldexp(g.lo, in.frac)));
      in.qhi = static_cast<std::int64_t>(std::floor(std::ldexp(g.hi, in.frac)));
    }
    std::vector<Piece> br = branches(plan, i);
    if (g.oor == OutOfRange::clamp) {
      for (const bool upper : {false, true}) {
        const double x = upper ? g.hi : g.lo;
        const PartitionCell pc = partition_degrees(x, plan.peak.data() + g.off, g.nt, g.peak0, g.peak_inv, g.a0, g.cl);
        Piece p;
        p.type = upper ? Piece::above : Piece::below;
        p.k = pc.k;
        p.x0 = p.x1 = x;
        p.dlo = pc.lo;
        p.dhi = pc.hi;
        in.pieces.push_back(p);
      }
    }
    for (Piece& p : br) {
      if (m.fixed && (p.type == Piece::rise || p.type == Piece::inner || p.type == Piece::fall))
        fixed_ramp(c, p, in.frac);
      in.pieces.push_back(p);
    }
    m.inputs.push_back(std::move(in));
  }
  for (const Grid::Cell& cl : plan.grid.cell) m.cells.push_back({cl.p, cl.w, cl.falling, cl.rising});
  const OutputVariable& ov = plan.spec.outputs[0];
  m.out_lo = plan.grid.out_lo;
  m.out_hi = plan.grid.out_hi;
  m.fallback = ov.fallback();
  if (ov.lock_range && !std::isnan(m.fallback)) m.fallback = std::clamp(m.fallback, m.out_lo, m.out_hi);
  if (m.fixed) {
    double lo = m.out_lo, hi = m.out_hi;
    if (std::isfinite(m.fallback)) {
      lo = std::min(lo, m.fallback);
      hi = std::max(hi, m.fallback);
    } else if (!std::isnan(m.fallback)) {
      refuse(c, "the output's default is infinite");
    }
    m.out_frac = fit_frac(lo, hi, m.qbits);
    m.out_qlo = static_cast<std::int64_t>(std::ceil(std::ldexp(m.out_lo, m.out_frac)));
    m.out_qhi = static_cast<std::int64_t>(std::floor(std::ldexp(m.out_hi, m.out_frac)));
    double pmin = m.cells.front().p, zmax = pmin, wmax = 0.0, sumw = 0.0;
    for (const Cell& cl : m.cells) {
      pmin = std::min(pmin, cl.p);
      zmax = std::max(zmax, cl.p + cl.w);
      wmax = std::max(wmax, cl.w);
      sumw += cl.w;
    }
    m.zref = std::ldexp(std::floor(std::ldexp(pmin, m.out_frac)), -m.out_frac);
    const double span = zmax - m.zref;
    // Every product below 2^62 (scalar_bound.cpp checks each one on every sub-box).
    const double g1 = 62 - degree_bits - std::log2(std::max(wmax, span));
    const double g2 = 0.5 * (62 - std::log2(wmax * (span + wmax)));
    const double g3 = 62 - std::max(m.out_frac, 0) - std::log2(sumw * (span + wmax));
    const double g = std::min({g1, g2, g3, static_cast<double>(degree_bits) + 1.0});
    m.G = static_cast<int>(std::floor(g)) - 1;
    if (m.G < 8) refuse(c, "the output's cells do not fit a 64-bit fixed-point sum");
  }
  return m;
}

}  // namespace scalar

namespace {

using scalar::Model;
using scalar::Piece;

std::string c_int(std::int64_t v) { return "INT64_C(" + std::to_string(v) + ")"; }

// The C of cell_sums in float: one block-local temporary per operation.
struct FloatText {
  using T = std::string;
  std::string& body;
  const std::string& name;
  int n = 0;
  T tmp(const std::string& e) {
    T t = "t" + std::to_string(n++);
    body += "    const float " + t + " = " + e + ";\n";
    return t;
  }
  T constant(double v, int = 0) { return c_float(static_cast<float>(v)); }
  T add(const T& a, const T& b) { return tmp(a + " + " + b); }
  T sub(const T& a, const T& b) { return tmp(a + " - " + b); }
  T mul(const T& a, const T& b) { return tmp(a + " * " + b); }
  T min(const T& a, const T& b) { return tmp(name + "_min(" + a + ", " + b + ")"); }
  T nonneg(const T& a) { return a; }
};

// The same in fixed point: int64_t values with `scale` fraction bits; a product keeps the smaller
// scale of its factors, rounded (NAME_mul).
struct FixedText {
  struct T {
    std::string e;
    int scale;
  };
  std::string& body;
  const std::string& name;
  int n = 0;
  T tmp(const std::string& e, int scale) {
    T t{"t" + std::to_string(n++), scale};
    body += "    const int64_t " + t.e + " = " + e + ";\n";
    return t;
  }
  T constant(double v, int den = 0) {
    const double q = den != 0 ? std::nearbyint(std::ldexp(1.0, scalar::degree_bits) / den)
                              : std::nearbyint(std::ldexp(v, scalar::degree_bits));
    return {c_int(static_cast<std::int64_t>(q)), scalar::degree_bits};
  }
  T add(const T& a, const T& b) { return tmp(a.e + " + " + b.e, a.scale); }
  T sub(const T& a, const T& b) { return tmp(a.e + " - " + b.e, a.scale); }
  T mul(const T& a, const T& b) {
    return tmp(name + "_mul(" + a.e + ", " + b.e + ", " + std::to_string(std::max(a.scale, b.scale)) + ")",
               std::min(a.scale, b.scale));
  }
  T min(const T& a, const T& b) { return tmp("(" + b.e + " < " + a.e + " ? " + b.e + " : " + a.e + ")", a.scale); }
  T nonneg(const T& a) { return tmp(a.e + " < 0 ? INT64_C(0) : " + a.e, a.scale); }
};

std::string fmt_bound(double b) {
  // The shortest of a few decimal spellings that is >= b.
  char buf[64];
  for (int digits = 3; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, b);
    if (std::strtod(buf, nullptr) >= b) return buf;
  }
  std::snprintf(buf, sizeof buf, "%a", std::nextafter(b, HUGE_VAL));
  return buf;
}

double deg_q(double d) { return std::nearbyint(std::ldexp(d, scalar::degree_bits)); }

// One input's fuzzification: the tests of the evaluator's cell search, then each branch's degrees.
std::string emit_input(const Context& c, const Model& m, std::size_t i) {
  const scalar::Input& in = m.inputs[i];
  const std::string I = std::to_string(i), n = c.name;
  std::string s = "  {\n";
  s += m.fixed ? "    const int64_t x = in[" + I + "];\n" : "    const float x = in[" + I + "];\n";
  auto lt = [&](double v) {
    return m.fixed ? "x < " + c_int(static_cast<std::int64_t>(std::ceil(std::ldexp(v, in.frac))))
                   : "x < " + c_float(float_up(v));
  };
  auto le = [&](double v) {
    return m.fixed ? "x <= " + c_int(static_cast<std::int64_t>(std::floor(std::ldexp(v, in.frac))))
                   : "x <= " + c_float(float_down(v));
  };
  auto ramp = [&](const Piece& p, bool falling) {
    const std::string xe = "x * " + c_int(std::int64_t{1} << p.E);
    const std::string d = falling ? c_int(p.B) + " - " + xe : xe + " - " + c_int(p.B);
    return n + "_ramp(" + d + ", " + c_int(p.R) + ")";
  };
  auto fl = [](double v) { return c_float(static_cast<float>(v)); };
  const std::string one = m.fixed ? c_int(std::int64_t{1} << scalar::degree_bits) : "1.0f";
  const std::string zero = m.fixed ? "INT64_C(0)" : "0.0f";
  bool first = true;
  for (const Piece& p : in.pieces) {
    std::string cond;
    if (p.type == Piece::below) cond = lt(in.lo);
    else if (p.type == Piece::above) cond = m.fixed ? "x > " + c_int(in.qhi) : "x > " + c_float(float_down(in.hi));
    else if (p.test == Piece::lt) cond = lt(p.edge);
    else if (p.test == Piece::le) cond = le(p.edge);
    s += cond.empty() ? "    else {\n" : std::string(first ? "    if (" : "    else if (") + cond + ") {\n";
    first = false;
    std::string lo = zero, hi = zero;
    switch (p.type) {
      case Piece::below:
      case Piece::above:
        lo = m.fixed ? c_int(static_cast<std::int64_t>(deg_q(p.dlo))) : fl(p.dlo);
        hi = m.fixed ? c_int(static_cast<std::int64_t>(deg_q(p.dhi))) : fl(p.dhi);
        break;
      case Piece::zero: break;
      case Piece::rise: lo = m.fixed ? ramp(p, false) : "(x - " + fl(p.b0) + ") / " + fl(p.b1 - p.b0); break;
      case Piece::inner:
        if (m.fixed) {
          hi = ramp(p, false);
        } else {
          lo = "(" + fl(p.b1) + " - x) / " + fl(p.b1 - p.b0);
          hi = "(x - " + fl(p.b0) + ") / " + fl(p.b1 - p.b0);
        }
        break;
      case Piece::fall: {
        hi = m.fixed ? ramp(p, true) : "(" + fl(p.b1) + " - x) / " + fl(p.b1 - p.b0);
        const double bq = m.fixed ? std::ldexp(p.b0, in.frac) : static_cast<double>(static_cast<float>(p.b0));
        if (m.fixed && bq == std::floor(bq)) hi = "x == " + c_int(static_cast<std::int64_t>(bq)) + " ? " + one + " : " + hi;
        if (!m.fixed && bq == p.b0) hi = "x == " + fl(p.b0) + " ? 1.0f : " + hi;
        break;
      }
    }
    s += "      dhi[" + I + "] = " + hi + ";\n";
    if (m.fixed && p.type == Piece::inner) s += "      dlo[" + I + "] = " + one + " - dhi[" + I + "];\n";
    else s += "      dlo[" + I + "] = " + lo + ";\n";
    if (p.k * in.stride != 0) s += "      key += " + std::to_string(p.k * in.stride) + "u;\n";
    s += "    }\n";
  }
  return s + "  }\n";
}

}  // namespace

ScalarHeader scalar_header(const Context& c) {
  const Model m = scalar::build_model(c);
  const scalar::Bound b = scalar::certify(c, m);
  if (m.fixed && b.fallback_reached && std::isnan(m.fallback))
    throw Error("cannot generate " + c.name + " in fixed point: some inputs fire no rule and the output's default "
                "is NaN, which has no fixed-point value; use --scalar float or double");
  const Plan& plan = c.plan;
  ScalarHeader h;
  h.c_type = m.c_type;
  h.bound = b.value;
  std::string& d = h.declarations;
  const std::string& U = c.upper;
  if (m.fixed) {
    const std::string T = m.c_type;
    d += "/* Fixed point: each value is real = q * 2^-F with F per variable (Qm.F fitted to its range).\n";
    for (std::size_t i = 0; i < m.inputs.size(); ++i)
      d += " *   input " + std::to_string(i) + " " + c_comment(plan.spec.inputs[i].name) + ": F = " +
           std::to_string(m.inputs[i].frac) + ", range [" + std::to_string(m.inputs[i].qlo) + ", " +
           std::to_string(m.inputs[i].qhi) + "]\n";
    d += " *   output 0 " + c_comment(plan.spec.outputs[0].name) + ": F = " + std::to_string(m.out_frac) +
         ", range [" + std::to_string(m.out_qlo) + ", " + std::to_string(m.out_qhi) + "]\n";
    d += " * Integer arithmetic only (int64_t inside, one division per evaluation). A NaN cannot be\n"
         " * passed, so status 1 does not occur; status 2 (an input out of range under out_of_range =\n"
         " * error) writes " + U + "_Q_NAN. */\n";
    std::string in_scale = "0x1p+0", sep;
    for (std::size_t i = m.inputs.size(); i-- > 0;) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%a", std::ldexp(1.0, m.inputs[i].frac));
      in_scale = i + 1 == m.inputs.size() ? std::string(buf)
                                          : "(i) == " + std::to_string(i) + " ? " + buf + " : " + in_scale;
    }
    char out_scale[48];
    std::snprintf(out_scale, sizeof out_scale, "%a", std::ldexp(1.0, m.out_frac));
    d += "#define " + U + "_IN_SCALE(i) (" + in_scale + ")\n";
    d += "#define " + U + "_OUT_SCALE(o) (" + std::string(out_scale) + ")\n";
    d += "#define " + U + "_Q_NAN " + (m.qbits == 15 ? "INT16_MIN" : "INT32_MIN") + "\n";
    d += "/* Conversions (host side, in double): the nearest q, and the real value of q. */\n";
    d += "#define " + U + "_TO_Q(i, x) ((" + T + ")((x) * " + U + "_IN_SCALE(i) + ((x) < 0 ? -0.5 : 0.5)))\n";
    d += "#define " + U + "_FROM_Q(o, q) ((double)(q) / " + U + "_OUT_SCALE(o))\n";
  }
  d += "/* |generated - exact| <= " + U + "_ERROR_BOUND (output units) for every input";
  d += m.fixed ? " q in range (exact: fuzzy::Engine in double at q's real value). "
               : " float (exact: fuzzy::Engine in double at the same input). ";
  d += "Computed by a forward error analysis of this file's operations (";
  d += m.fixed ? "each rounded product by its half quantum"
               : "each float operation |fl(a op b) - a op b| <= 2^-24 |a op b| + 2^-150";
  d += ", the constants' and conversions' rounding, and the double evaluator's own rounding by 2^-53), "
       "magnitudes bounded by interval arithmetic over " + std::to_string(b.boxes) +
       " sub-boxes of the inputs' cells; valid with or without FMA contraction. */\n";
  d += "#define " + U + "_ERROR_BOUND " + fmt_bound(b.value) + "\n";
  return h;
}

std::string emit_scalar(const Context& c) {
  const Model m = scalar::build_model(c);
  const Plan& plan = c.plan;
  const Grid& g = plan.grid;
  const std::string& n = c.name;
  const std::string T = m.fixed ? "int64_t" : "float";
  std::string s;
  // Helpers, the rule table.
  if (m.fixed) {
    s += "static int64_t " + n + "_mul(int64_t a, int64_t b, int s) {\n"
         "  return (a * b + ((int64_t)1 << (s - 1))) >> s;\n}\n";
    bool ramps = false;
    for (const scalar::Input& in : m.inputs)
      for (const Piece& p : in.pieces) ramps = ramps || p.type == Piece::rise || p.type == Piece::inner || p.type == Piece::fall;
    if (ramps)
      s += "static int64_t " + n + "_ramp(int64_t d, int64_t r) {\n"
         "  const int64_t v = (d * r + ((int64_t)1 << 30)) >> 31;\n"
         "  return v > " + c_int(std::int64_t{1} << scalar::degree_bits) + " ? " +
         c_int(std::int64_t{1} << scalar::degree_bits) + " : v;\n}\n";
  } else {
    s += "static float " + n + "_min(float a, float b) { return b < a ? b : a; }\n";
    s += "static float " + n + "_max(float a, float b) { return a < b ? b : a; }\n";
  }
  s += "static const unsigned char " + n + "_slot[" + std::to_string(g.by_key.size()) + "] = {";
  for (std::size_t k = 0; k < g.by_key.size(); ++k) s += (k % 16 == 0 ? "\n  " : " ") + std::to_string(g.by_key[k].slot) + ",";
  s += "\n};\n";
  if (!g.unit) {
    s += std::string("static const ") + (m.fixed ? "int64_t " : "float ") + n + "_weight[" +
         std::to_string(g.by_key.size()) + "] = {";
    for (std::size_t k = 0; k < g.by_key.size(); ++k) {
      const double w = g.by_key[k].weight;
      s += (k % 8 == 0 ? "\n  " : " ") +
           (m.fixed ? c_int(static_cast<std::int64_t>(deg_q(w))) : c_float(static_cast<float>(w))) + ",";
    }
    s += "\n};\n";
  }
  s += "\nint " + n + "_evaluate(const " + m.c_type + " in[], " + m.c_type + " out[]) {\n";
  const std::size_t ni = m.inputs.size();
  const std::string N = std::to_string(ni);
  s += "  " + T + " dlo[" + N + "], dhi[" + N + "], cd[" + std::to_string(std::size_t{1} << ni) + "];\n";
  s += "  " + T + " sd[" + std::to_string(g.slots + 1) + "] = {0};\n";
  s += "  " + T + " area = 0, moment = 0, v;\n  unsigned key = 0u;\n";
  if (!m.fixed) {
    s += "  if (";
    for (std::size_t i = 0; i < ni; ++i) s += (i ? " || " : "") + std::string("in[") + std::to_string(i) + "] != in[" + std::to_string(i) + "]";
    s += ") {\n    out[0] = NAN;\n    return 1;\n  }\n";
  }
  std::string errs;
  for (std::size_t i = 0; i < ni; ++i) {
    const scalar::Input& in = m.inputs[i];
    if (in.oor != OutOfRange::error) continue;
    const std::string x = "in[" + std::to_string(i) + "]";
    errs += (errs.empty() ? "" : " || ") +
            (m.fixed ? x + " < " + std::to_string(in.qlo) + " || " + x + " > " + std::to_string(in.qhi)
                     : x + " < " + c_float(float_up(in.lo)) + " || " + x + " > " + c_float(float_down(in.hi)));
  }
  if (!errs.empty())
    s += "  if (" + errs + ") {\n    out[0] = " + (m.fixed ? c.upper + "_Q_NAN" : std::string("NAN")) + ";\n    return 2;\n  }\n";
  for (std::size_t i = 0; i < ni; ++i) s += emit_input(c, m, i);
  // The corners' conjunctions (min), as evaluate_grid forms them.
  const std::string mn = m.fixed ? "" : n + "_min";
  auto min_expr = [&](const std::string& a, const std::string& b2) {
    return m.fixed ? "(" + b2 + " < " + a + " ? " + b2 + " : " + a + ")" : mn + "(" + a + ", " + b2 + ")";
  };
  s += "  cd[0] = dlo[0];\n  cd[1] = dhi[0];\n";
  std::size_t corners = 2;
  for (std::size_t i = 1; i < ni; ++i) {
    const std::string I = std::to_string(i);
    for (std::size_t j = corners; j-- > 0;) {
      const std::string J = "cd[" + std::to_string(j) + "]";
      s += "  cd[" + std::to_string(2 * j + 1) + "] = " + min_expr(J, "dhi[" + I + "]") + ";\n";
      s += "  cd[" + std::to_string(2 * j) + "] = " + min_expr(J, "dlo[" + I + "]") + ";\n";
    }
    corners *= 2;
  }
  // Each corner's rule: its set's degree is the max over the corners concluding on it.
  s += "  {\n    unsigned char q;\n";
  for (std::size_t k = 0; k < corners; ++k) {
    const std::string at = "key + " + std::to_string(g.corner[k]) + "u";
    std::string val = "cd[" + std::to_string(k) + "]";
    if (!g.unit) val = m.fixed ? n + "_mul(" + val + ", " + n + "_weight[" + at + "], 30)" : val + " * " + n + "_weight[" + at + "]";
    s += "    q = " + n + "_slot[" + at + "];\n";
    s += m.fixed ? "    if (sd[q] < " + val + ") sd[q] = " + val + ";\n" : "    sd[q] = " + n + "_max(sd[q], " + val + ");\n";
  }
  s += "  }\n";
  // The output's cells (partition_cell), summed.
  for (const scalar::Cell& cl : m.cells) {
    s += "  {\n";
    if (m.fixed) {
      FixedText ar{s, n};
      const FixedText::T A{"sd[" + std::to_string(cl.falling) + "]", scalar::degree_bits};
      const FixedText::T B{"sd[" + std::to_string(cl.rising) + "]", scalar::degree_bits};
      FixedText::T as, ms;
      scalar::cell_sums(ar, A, B, as, ms);
      const FixedText::T W{c_int(static_cast<std::int64_t>(std::nearbyint(std::ldexp(cl.w, m.G)))), m.G};
      const FixedText::T P{c_int(static_cast<std::int64_t>(std::nearbyint(std::ldexp(cl.p - m.zref, m.G)))), m.G};
      s += "    area += " + ar.mul(W, as).e + ";\n";
      const FixedText::T term = ar.add(ar.mul(P, as), ar.mul(W, ms));
      s += "    moment += " + ar.mul(W, term).e + ";\n";
    } else {
      FloatText ar{s, n};
      std::string as, ms;
      scalar::cell_sums(ar, "sd[" + std::to_string(cl.falling) + "]", "sd[" + std::to_string(cl.rising) + "]", as, ms);
      const std::string W = c_float(static_cast<float>(cl.w)), P = c_float(static_cast<float>(cl.p));
      s += "    area += " + W + " * " + as + ";\n";
      s += "    moment += " + W + " * (" + P + " * " + as + " + " + W + " * " + ms + ");\n";
    }
    s += "  }\n";
  }
  if (m.fixed) {
    const std::int64_t fb = std::isnan(m.fallback)
                                ? std::int64_t{0}
                                : static_cast<std::int64_t>(std::nearbyint(std::ldexp(m.fallback, m.out_frac)));
    const std::string num = m.out_frac > 0 ? "moment * " + c_int(std::int64_t{1} << m.out_frac) : "moment";
    const std::string den = m.out_frac < 0 ? "area * " + c_int(std::int64_t{1} << -m.out_frac) : "area";
    s += "  if (area > 0) {\n";
    s += "    const int64_t den = " + den + ";\n";
    s += "    v = " + c_int(static_cast<std::int64_t>(std::ldexp(m.zref, m.out_frac))) + " + (" + num + " + den / 2) / den;\n";
    s += "    if (v < " + c_int(m.out_qlo) + ") v = " + c_int(m.out_qlo) + ";\n";
    s += "    if (v > " + c_int(m.out_qhi) + ") v = " + c_int(m.out_qhi) + ";\n";
    // A NaN default is refused by scalar_header unless the analysis shows it is never reached.
    s += "  } else {\n    v = " + (std::isnan(m.fallback) ? c.upper + "_Q_NAN" : c_int(fb)) + ";\n  }\n";
    s += "  out[0] = (" + m.c_type + ")v;\n  return 0;\n}\n";
  } else {
    const std::string lo = c_float(static_cast<float>(m.out_lo)), hi = c_float(static_cast<float>(m.out_hi));
    s += "  if (area > 0.0f) {\n    v = moment / area;\n";
    s += "    v = v < " + lo + " ? " + lo + " : " + hi + " < v ? " + hi + " : v;\n";
    s += "  } else {\n    v = " + c_float(static_cast<float>(m.fallback)) + ";\n  }\n";
    s += "  out[0] = v;\n  return 0;\n}\n";
  }
  return s;
}

}  // namespace fuzzy::detail::codegen
