// The adaptive integration of one Mamdani output in C (Method::adaptive, adaptive.cpp:
// walk_adaptive, integrate.hpp: gauss_kronrod, qk_error and the visitors' smooth pieces), written
// operation by operation as the evaluator does it: the same initial points, the same 16 samples
// per interval to bracket the kinks and bisection to the last bit, the same Gauss-Kronrod 7-15
// rule (its nodes and weights as exact literals), tolerances, splitting order and work budget.
//
// The walk is shared by the adaptive outputs; each output contributes a static const description
// (range, implication, aggregation, split points) and its memberships (general_terms.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "general_defuzzify.hpp"
#include "../engine/integrate.hpp"

namespace fuzzy::detail::codegen {
namespace {

// The size of the workspace's points_ (Engine::Impl::size): the cap on the breakpoints and kinks
// walk_adaptive collects. The generated walk caps them the same way, so it stops where the
// evaluator stops.
std::size_t engine_points(const Plan& m) {
  std::size_t points = m.max_points;
  std::size_t all = 2;
  for (const auto& s : m.slots) all += 3 * s.shape.x.size() + s.split.size() + 2;
  all += 3 * m.concl_slot.size();
  for (std::size_t c = 0; c < m.concl_slot.size(); ++c) {
    all += 3 * m.slots[m.concl_slot[c]].shape.x.size() + m.slots[m.concl_slot[c]].split.size();
  }
  points = std::max(points, all);
  if (std::any_of(m.slots.begin(), m.slots.end(), [](const Slot& s) { return !s.linear; })) points += 4096;
  return points;
}

// The most points walk_adaptive can hold for output o: its initial points and at most one kink per
// sign change among 16 samples of each initial interval, per function it brackets (a clipped set,
// and a pair of sets under max aggregation); no more than the evaluator's cap.
std::size_t adaptive_points(const Plan& plan, std::size_t o) {
  const Bounds b = bounds_of(plan, o);
  const std::size_t cap = engine_points(plan);
  const std::size_t initial = std::min(cap, b.split);
  const std::size_t functions = b.active + (plan.outputs[o].aggregation == SNorm::maximum ? b.pairs : 0);
  return std::min(cap, initial + 16 * (initial - 1) * functions);
}

// The integrands: `f` of the set it is called with (aggregated, a clipped set minus its degree,
// the difference of two implied sets), over the activated list.
constexpr const char* kSet = R"(typedef struct @dz_set {
  double (*f)(const struct @dz_set *, double);
  size_t n, k, l;
  const size_t *slot;
  const double *degree;
} @dz_set;
static int @dz_finite(double x) { return x - x == 0.0; }
)";

constexpr const char* kKronrod = R"(typedef struct @dz_gk {
  double area, moment, err_area, err_moment;
} @dz_gk;
static const double @dz_xgk[8] = {$XGK};
static const double @dz_wgk[8] = {$WGK};
static const double @dz_wg[4] = {$WG};
static double @dz_wk(int i) { return @dz_wgk[i < 7 ? i : (i == 7 ? 7 : 14 - i)]; }
static double @dz_qk_error(double diff, double resasc) {
  double err = @abs(diff);
  if (resasc != 0.0 && err != 0.0) err = resasc * @min(1.0, pow(200.0 * err / resasc, 1.5));
  return err;
}
static @dz_gk @dz_kronrod(double a, double b, const @dz_set *f) {
  const double c = @dz_mid(a, b), h = 0.5 * (b - a);
  double fv[15], xv[15], ka = 0.0, km = 0.0, ga = 0.0, gm = 0.0, mean_a, mean_m, asc_a = 0.0, asc_m = 0.0;
  int i, j;
  @dz_gk r;
  xv[7] = c;
  fv[7] = f->f(f, c);
  for (j = 0; j < 7; ++j) {
    const double dx = h * @dz_xgk[j];
    xv[j] = c - dx;
    xv[14 - j] = c + dx;
    fv[j] = f->f(f, xv[j]);
    fv[14 - j] = f->f(f, xv[14 - j]);
  }
  for (i = 0; i < 15; ++i) {
    ka += @dz_wk(i) * fv[i];
    km += @dz_wk(i) * fv[i] * xv[i];
  }
  for (j = 1; j < 7; j += 2) {
    ga += @dz_wg[j / 2] * (fv[j] + fv[14 - j]);
    gm += @dz_wg[j / 2] * (fv[j] * xv[j] + fv[14 - j] * xv[14 - j]);
  }
  ga += @dz_wg[3] * fv[7];
  gm += @dz_wg[3] * fv[7] * xv[7];
  mean_a = 0.5 * ka;
  mean_m = 0.5 * km;
  for (i = 0; i < 15; ++i) {
    asc_a += @dz_wk(i) * @abs(fv[i] - mean_a);
    asc_m += @dz_wk(i) * @abs(fv[i] * xv[i] - mean_m);
  }
  r.area = ka * h;
  r.moment = km * h;
  r.err_area = @dz_qk_error((ka - ga) * h, asc_a * h);
  r.err_moment = @dz_qk_error((km - gm) * h, asc_m * h);
  return r;
}
)";

// AreaVisitor::smooth's search of the bisector inside an accepted interval.
constexpr const char* kAreaSmooth = R"(static void @dz_area_smooth(@dz_vis *v, double a, double b, double piece, const @dz_set *f) {
  if (v->done) return;
  if (v->cum + piece >= v->target && piece > 0.0) {
    double lo = a, hi = b;
    int it;
    for (it = 0; it < 200; ++it) {
      const double mid = @dz_mid(lo, hi);
      if (!(mid > lo && mid < hi)) break;
      if (v->cum + @dz_kronrod(a, mid, f).area < v->target) lo = mid; else hi = mid;
    }
    v->result = @dz_mid(lo, hi);
    v->done = 1;
    return;
  }
  v->cum += piece;
}
)";

// One adaptive output's description, and walk_adaptive over it.
constexpr const char* kWalk = R"(typedef struct @dz_adaptive {
  double lo, hi, scale, width, tiny;
  int clip, max_agg;
  size_t cap_points;
  const size_t *split_off, *split_cnt;
  const double *split;
  double (*agg)(const @dz_set *, double);
  double (*kink)(const @dz_set *, double);
  double (*pair)(const @dz_set *, double);
} @dz_adaptive;
static double @dz_bisect(double a, double b, double ga, const @dz_set *g) {
  int it;
  for (it = 0; it < 200; ++it) {
    const double m = @dz_mid(a, b);
    double gm;
    if (!(m > a && m < b)) break;
    gm = g->f(g, m);
    if (gm == 0.0) return m;
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return @dz_mid(a, b);
}
static size_t @dz_kinks(double *P, size_t np, size_t initial, size_t cap, const @dz_set *g) {
  size_t j;
  for (j = 0; j + 1 < initial; ++j) {
    const double a = P[j], w = P[j + 1] - P[j];
    double za = a, ga = g->f(g, a);
    int s;
    for (s = 1; s <= 16; ++s) {
      const double zb = s == 16 ? P[j + 1] : a + w * s / 16;
      const double gb = g->f(g, zb);
      if (((ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0)) && np < cap) P[np++] = @dz_bisect(za, zb, ga, g);
      za = zb;
      ga = gb;
    }
  }
  return np;
}
static void @dz_walk_adaptive(@dz_vis *v, const @dz_adaptive *o, size_t n, const size_t slot[], const double degree[]) {
  double P[$POINTS], S[2 * $STACK];
  size_t np = 0, initial, j, k, l, budget;
  double area0 = 0.0, moment0 = 0.0, tol_area, tol_moment;
  @dz_set f;
  const int pairs = o->max_agg && n >= 2 && n <= 8;
  f.f = o->agg;
  f.n = n;
  f.k = f.l = 0;
  f.slot = slot;
  f.degree = degree;
  P[np++] = o->lo;
  P[np++] = o->hi;
  for (k = 0; k < n; ++k) {
    const double *sp = o->split + o->split_off[slot[k]];
    size_t i;
    for (i = 0; i < o->split_cnt[slot[k]]; ++i) {
      if (np < o->cap_points) P[np++] = sp[i];
    }
  }
  np = @dz_sort_unique(P, np);
  initial = np;
  for (k = 0; k < n; ++k) {
    @dz_set g = f;
    g.k = k;
    if (o->clip) {
      g.f = o->kink;
      np = @dz_kinks(P, np, initial, o->cap_points, &g);
    }
    if (pairs) {
      g.f = o->pair;
      for (l = k + 1; l < n; ++l) {
        g.l = l;
        np = @dz_kinks(P, np, initial, o->cap_points, &g);
      }
    }
  }
  np = @dz_sort_unique(P, np);
  for (j = 0; j + 1 < np; ++j) {
    const @dz_gk g = @dz_kronrod(P[j], P[j + 1], &f);
    area0 += g.area;
    moment0 += @abs(g.moment);
  }
  tol_area = $TOL * @max(area0, $FLOOR);
  tol_moment = $TOL * @max(moment0 + area0 * o->scale, $FLOOR);
  budget = (size_t)1 << 17;
  budget /= 15 * (n > 1 ? n : 1);
  if (budget < 64) budget = 64;
  for (j = 0; j + 1 < np; ++j) {
    size_t sp = 1;
    S[0] = P[j];
    S[1] = P[j + 1];
    while (sp > 0) {
      double a, b, share, mid;
      int tiny, estimable;
      @dz_gk g;
      --sp;
      a = S[2 * sp];
      b = S[2 * sp + 1];
      if (!(b > a)) continue;
      g = @dz_kronrod(a, b, &f);
      share = (b - a) / o->width;
      mid = @dz_mid(a, b);
      tiny = !(mid > a && mid < b) || (b - a) < o->tiny;
      estimable = @dz_finite(g.err_area) && @dz_finite(g.err_moment);
      if (tiny || !estimable || budget == 0 || sp + 2 >= $STACK ||
          (g.err_area <= tol_area * share && g.err_moment <= tol_moment * share)) {
        @dz_smooth(v, a, b, g.area, g.moment, &f);
        continue;
      }
      --budget;
      S[2 * sp] = mid;
      S[2 * sp + 1] = b;
      ++sp;
      S[2 * sp] = a;
      S[2 * sp + 1] = mid;
      ++sp;
    }
  }
}
)";

std::string smooth_dispatch(bool area, bool max) {
  std::string s = "static void @dz_smooth(@dz_vis *v, double a, double b, double piece_area, double piece_moment, const @dz_set *f) {\n";
  s += "  if (v->kind == 0) {\n    v->area += piece_area;\n    v->moment += piece_moment;\n    return;\n  }\n";
  if (area) s += "  if (v->kind == 1) {\n    @dz_area_smooth(v, a, b, piece_area, f);\n    return;\n  }\n";
  if (max) {
    s += "  {\n    const double fa = f->f(f, a), fm = f->f(f, @dz_mid(a, b)), fb = f->f(f, b);\n"
         "    @dz_point(v, a, fa);\n    @dz_point(v, @dz_mid(a, b), fm);\n    @dz_point(v, b, fb);\n"
         "    if (b > a && @dz_at(v, fa) && @dz_at(v, fm) && @dz_at(v, fb)) @dz_flat(v, a, b);\n  }\n";
  }
  if (!area || !max) s += "  (void)a;\n  (void)b;\n  (void)f;\n";
  s += "}\n";
  return s;
}

template <std::size_t N>
std::string literals(const std::array<double, N>& v) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + c_double(v[i]);
  return s;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> adaptive_support(const Context& c, bool area, bool max) {
  const Plan& plan = c.plan;
  std::size_t points = 2;
  bool any = false;
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
    if (plan.outputs[o].method != Method::adaptive) continue;
    any = true;
    points = std::max(points, adaptive_points(plan, o));
  }
  if (!any) return {};
  std::string walk = kWalk, kronrod = kKronrod;
  const auto put = [](std::string& text, const std::string& key, const std::string& value) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) text.replace(at, key.size(), value);
  };
  put(kronrod, "$XGK", literals(kXgk));
  put(kronrod, "$WGK", literals(kWgk));
  put(kronrod, "$WG", literals(kWg));
  put(walk, "$POINTS", std::to_string(points));
  // The interval stack: the evaluator's holds points + 200 intervals and is never full, as the
  // depth-first bisection keeps at most one pending interval per level and intervals narrower than
  // 1e-15 of the range's scale (at most 2^51 times narrower than the range) are accepted.
  put(walk, "$STACK", "64");
  put(walk, "$TOL", c_double(1e-14));
  put(walk, "$FLOOR", c_double(std::numeric_limits<double>::denorm_min()));
  std::vector<std::pair<std::string, std::string>> chunks = {
      {"@dz_set @dz_finite", kSet}, {"@dz_gk @dz_xgk @dz_wgk @dz_wg @dz_wk @dz_qk_error @dz_kronrod", kronrod}};
  if (area) chunks.emplace_back("@dz_area_smooth", kAreaSmooth);
  chunks.emplace_back("@dz_smooth", smooth_dispatch(area, max));
  chunks.emplace_back("@dz_adaptive @dz_bisect @dz_kinks @dz_walk_adaptive", walk);
  return chunks;
}

std::string emit_adaptive(const Context& c, std::size_t o) {
  const Plan& plan = c.plan;
  const OutputPlan& oi = plan.outputs[o];
  const OutputVariable& ov = plan.spec.outputs[o];
  const std::string d = "@a" + std::to_string(o) + "_";
  std::ostringstream s;
  // Per slot of the plan: its split points (none for the other outputs' slots).
  std::string off, cnt, split;
  std::size_t at = 0;
  for (std::size_t k = 0; k < plan.slots.size(); ++k) {
    const Slot& sl = plan.slots[k];
    const bool here = sl.output == o;
    off += (k ? ", " : "") + std::to_string(here ? at : 0);
    cnt += (k ? ", " : "") + std::to_string(here ? sl.split.size() : 0);
    if (!here) continue;
    for (double x : sl.split) split += (at++ ? ", " : "") + c_double(x);
  }
  if (at == 0) split = "0.0";
  s << "static const size_t " << d << "soff[" << plan.slots.size() << "] = {" << off << "};\n";
  s << "static const size_t " << d << "scnt[" << plan.slots.size() << "] = {" << cnt << "};\n";
  s << "static const double " << d << "split[" << std::max<std::size_t>(at, 1) << "] = {" << split << "};\n";
  // slot_membership: the set's term at z with its hedges, the last first.
  s << "static double " << d << "mu(size_t s, double z) {\n  switch (s) {\n";
  for (std::size_t k = 0; k < plan.slots.size(); ++k) {
    const Slot& sl = plan.slots[k];
    if (sl.output != o) continue;
    s << "    case " << k << ": {\n      const double m = " << c_membership(c, ov.terms[sl.term].mf, "z") << ";\n";
    s << "      return " << c_hedged(c, sl.hedges, "m") << ";\n    }\n";
  }
  s << "    default: break;\n  }\n  return 0.0;\n}\n";
  // implicate() and apply(SNorm) of the output's operators.
  s << "static double " << d << "imp(double a, double b) { return " << c_implicate(c, oi.implication, "a", "b") << "; }\n";
  s << "static double " << d << "snorm(double a, double b) { return " << c_snorm(c, oi.aggregation, "a", "b") << "; }\n";
  // aggregated(), a clipped set minus its degree, and the difference of two implied sets.
  s << "static double " << d << "agg(const @dz_set *f, double z) {\n  double acc = 0.0;\n  size_t k;\n"
    << "  for (k = 0; k < f->n; ++k) acc = " << d << "snorm(acc, " << d << "imp(" << d
    << "mu(f->slot[k], z), f->degree[k]));\n  return acc;\n}\n";
  const bool clip = oi.implication == TNorm::minimum;
  if (clip) s << "static double " << d << "kink(const @dz_set *f, double z) { return " << d << "mu(f->slot[f->k], z) - f->degree[f->k]; }\n";
  const bool max_agg = oi.aggregation == SNorm::maximum;
  if (max_agg) {
    s << "static double " << d << "pair(const @dz_set *f, double z) {\n  return " << d << "imp(" << d
      << "mu(f->slot[f->k], z), f->degree[f->k]) - " << d << "imp(" << d << "mu(f->slot[f->l], z), f->degree[f->l]);\n}\n";
  }
  const double scale = std::max(std::fabs(ov.min), std::fabs(ov.max));
  const std::size_t cap = std::min(engine_points(plan), adaptive_points(plan, o));
  s << "static const @dz_adaptive " << d << "plan = {" << c_double(ov.min) << ", " << c_double(ov.max) << ", "
    << c_double(scale) << ", " << c_double(ov.max - ov.min) << ", " << c_double(1e-15 * std::max(1.0, scale)) << ", "
    << (clip ? 1 : 0) << ", " << (max_agg ? 1 : 0) << ", " << cap << ", " << d << "soff, " << d << "scnt, " << d
    << "split, " << d << "agg, " << (clip ? d + "kink" : "0") << ", " << (max_agg ? d + "pair" : "0") << "};\n";
  s << "static void @walk_" << o << "(@dz_vis *v, size_t n, const size_t slot[], const double degree[]) {\n"
    << "  @dz_walk_adaptive(v, &" << d << "plan, n, slot, degree);\n}\n";
  s << emit_integral(c, o, "@walk_" + std::to_string(o));
  return s.str();
}

}  // namespace fuzzy::detail::codegen
