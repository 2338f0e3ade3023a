// One Mamdani output's defuzzification in C (codegen.hpp, emit_defuzzify): the closed-form
// centroid (Method::fast_centroid, exact.cpp: fast_centroid, fast_centroid_sum) and the walk over
// the aggregated set's exact pieces (Method::exact, exact.cpp: walk_exact) with every integral
// defuzzifier (integrate.hpp's visitors), written operation by operation as the evaluator does
// them, so that the C computes the same doubles. The adaptive integration (Method::adaptive) is in
// general_defuzzify_adaptive.cpp; the pieces both share are in general_defuzzify.hpp.
//
// The C uses `@` for the engine's prefix (NAME_) while it is assembled here; dz_text() puts it in.
// The support functions shared by the outputs (@dz_*) are written once, with the first output,
// and only the chunks of them the engine's outputs call; they use the general backend's @min, @max
// and @abs (std::min, std::max, std::fabs in comparisons; general_terms.cpp).
#include "general_defuzzify.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <sstream>

#include "../engine/integrate.hpp"

namespace fuzzy::detail::codegen {
namespace {

// --- the support, chunk by chunk (each starts with its own identifier) ------------------------

// std::clamp; std::midpoint within the +-2^500 that exact and adaptive outputs are limited to.
constexpr const char* kClamp =
    "static double @dz_clamp(double v, double lo, double hi) { return v < lo ? lo : hi < v ? hi : v; }\n";
constexpr const char* kMid = "static double @dz_mid(double a, double b) { return (a + b) / 2; }\n";
constexpr const char* kCrosses =
    R"(static int @dz_crosses(double ya, double yb, double d) { return (ya < d && yb > d) || (ya > d && yb < d); }
)";
// sort_unique (integrate.hpp): insertion sort, then std::unique's "keep the first of equal runs".
constexpr const char* kSortUnique = R"(static size_t @dz_sort_unique(double *p, size_t n) {
  size_t i, k = 0;
  for (i = 1; i < n; ++i) {
    const double v = p[i];
    size_t j = i;
    while (j > 0 && p[j - 1] > v) {
      p[j] = p[j - 1];
      --j;
    }
    p[j] = v;
  }
  if (n == 0) return 0;
  for (i = 1; i < n; ++i) {
    if (!(p[k] == p[i])) p[++k] = p[i];
  }
  return k + 1;
}
)";
// Where two of m lines (from va[k] at 0 to vb[k] at 1) cross strictly inside (0, 1), pair by pair.
constexpr const char* kCrossings =
    R"(static size_t @dz_crossings(const double *va, const double *vb, size_t m, double *X) {
  size_t nx = 0, a, b;
  for (a = 0; a < m; ++a) {
    for (b = a + 1; b < m; ++b) {
      const double da = va[a] - va[b], db = vb[a] - vb[b];
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
        const double u = da / (da - db);
        if (u > 0.0 && u < 1.0) X[nx++] = u;
      }
    }
  }
  return nx;
}
)";
// CentroidVisitor::linear.
constexpr const char* kCentroidLinear =
    R"(static void @dz_centroid_linear(double acc[2], double a, double b, double fa, double fb) {
  const double w = b - a;
  acc[0] += 0.5 * w * (fa + fb);
  acc[1] += w * (a * (2.0 * fa + fb) + b * (fa + 2.0 * fb)) * $SIXTH;
}
)";
// partition_cell (evaluator.hpp).
constexpr const char* kCell = R"(static void @dz_cell(double A, double B, double out[2]) {
  const double c = 1.0 - A;
  const double area_a = A - 0.5 * A * A;
  const double moment_a = 0.5 * A * c * c + A * A * (3.0 - 2.0 * A) * $SIXTH;
  const double area_b = B - 0.5 * B * B;
  const double moment_b = B * B * B * $THIRD + 0.5 * B * (1.0 - B * B);
  const double t = @min(@min(A, B), 0.5);
  const double area_m = t - t * t;
  out[0] = area_a + area_b - area_m;
  out[1] = moment_a + moment_b - 0.5 * area_m;
}
)";
// FastOutput's tables and fast_centroid_sum's two lambdas z(t) and val(k, t).
constexpr const char* kFastTypes = R"(typedef struct @dz_iv {
  double p, q, w;
  unsigned begin, end, pair, falling, rising;
} @dz_iv;
typedef struct @dz_line {
  double gp, gq;
  unsigned slot;
} @dz_line;
static double @dz_z(double p, double q, double w, double t) { return t == 0.0 ? p : t == 1.0 ? q : p + w * t; }
static double @dz_val(int clip, const double *a0, const double *a1, const double *dd, size_t k, double t) {
  const double g = a0[k] + (a1[k] - a0[k]) * t;
  return clip ? @min(dd[k], g) : dd[k] * g;
}
)";
// Shape::ends.
constexpr const char* kEnds =
    R"(static void @dz_ends(const double *x, const double *yl, const double *yr, size_t i, double p, double q,
                    double *gp, double *gq) {
  const double x0 = x[i], x1 = x[i + 1], y0 = yr[i], y1 = yl[i + 1];
  const double slope = x1 > x0 ? (y1 - y0) / (x1 - x0) : 0.0;
  *gp = p == x0 ? y0 : y0 + slope * (p - x0);
  *gq = q == x1 ? y1 : y0 + slope * (q - x0);
}
)";
// The visitors of integrate.hpp as one struct: kind 0 CentroidVisitor, 1 AreaVisitor, 2 MaxVisitor.
constexpr const char* kVisType = R"(typedef struct @dz_vis {
  int kind, done;
  double area, moment;            /* centroid; moment is also the maximum's (of its flat pieces) */
  double target, cum, result;     /* area: the bisector's second pass */
  double height, smallest, largest, length, points, point_sum, last;  /* maximum */
} @dz_vis;
static void @dz_vis_init(@dz_vis *v, int kind) {
  v->kind = kind;
  v->done = 0;
  v->area = v->moment = v->target = v->cum = 0.0;
  v->result = NAN;
  v->height = -1.0;
  v->smallest = v->largest = v->last = NAN;
  v->length = v->points = v->point_sum = 0.0;
}
)";
// MaxVisitor's pieces.
constexpr const char* kMaxPieces =
    R"(static int @dz_at(const @dz_vis *v, double y) { return y >= v->height - $TOL * @abs(v->height); }
static void @dz_point(@dz_vis *v, double z, double y) {
  if (y > v->height + $TOL * @abs(v->height)) {
    v->height = y;
    v->smallest = v->largest = NAN;
    v->length = v->moment = v->points = v->point_sum = 0.0;
    v->last = NAN;
  } else if (y > v->height) {
    v->height = y;
  }
  if (!@dz_at(v, y)) return;
  v->largest = v->largest != v->largest ? z : @max(v->largest, z);
  v->smallest = v->smallest != v->smallest ? z : @min(v->smallest, z);
  if (z == v->last) return;
  v->last = z;
  v->points += 1.0;
  v->point_sum += z;
}
static void @dz_flat(@dz_vis *v, double a, double b) {
  v->length += b - a;
  v->moment += 0.5 * (a + b) * (b - a);
}
static double @dz_max_mean(const @dz_vis *v) { return v->length > 0.0 ? v->moment / v->length : v->point_sum / v->points; }
)";
// AreaVisitor::linear, solved with the values scaled by a power of two towards 1.
constexpr const char* kAreaLinear =
    R"(static void @dz_area_linear(@dz_vis *v, double a, double b, double fa, double fb) {
  const double w = b - a;
  const double piece = 0.5 * w * (fa + fb);
  if (v->done) return;
  if (v->cum + piece >= v->target && piece > 0.0) {
    const double top = @max(fa, fb);
    const double sc = top > 0.0 ? ldexp(1.0, -ilogb(top)) : 1.0;
    const double ga = fa * sc, r = (v->target - v->cum) * sc;
    const double k = (fb * sc - ga) / (2.0 * w);
    const double disc = @max(0.0, ga * ga + 4.0 * k * r);
    const double u = (ga + sqrt(disc)) > 0.0 ? 2.0 * r / (ga + sqrt(disc)) : 0.0;
    v->result = a + @dz_clamp(u, 0.0, w);
    v->done = 1;
    return;
  }
  v->cum += piece;
}
)";
// The probabilistic sum's polynomial pieces: walk_exact's f and CentroidVisitor::poly's Gauss rule.
constexpr const char* kPoly = R"(typedef struct @dz_pf {
  const double *L, *R;
  size_t n;
  double p, w;
} @dz_pf;
static double @dz_pf_at(const @dz_pf *f, double z) {
  const double t = (z - f->p) / f->w;
  double sum = 0.0;
  size_t k;
  for (k = 0; k < f->n; ++k) {
    const double fk = f->L[k] + (f->R[k] - f->L[k]) * t;
    sum = sum + fk - sum * fk;
  }
  return sum;
}
static void @dz_gauss(double a, double b, int degree, const @dz_pf *f, double acc[2]) {
  const int n = (degree + 3) / 2 < $GMAX ? (degree + 3) / 2 : $GMAX;
  const double w = b - a;
  int i;
  for (i = 0; i < n; ++i) {
    const double z = a + w * @dz_gnode[n][i];
    const double y = @dz_pf_at(f, z);
    acc[0] += w * @dz_gweight[n][i] * y;
    acc[1] += w * @dz_gweight[n][i] * y * z;
  }
}
)";
constexpr const char* kAreaPoly =
    R"(static void @dz_area_poly(@dz_vis *v, double a, double b, int degree, const @dz_pf *f) {
  double whole[2] = {0.0, 0.0};
  if (v->done) return;
  @dz_gauss(a, b, degree, f, whole);
  if (v->cum + whole[0] >= v->target && whole[0] > 0.0) {
    double lo = a, hi = b;
    int it;
    for (it = 0; it < 200 && hi - lo > 0.0; ++it) {
      const double mid = @dz_mid(lo, hi);
      double part[2] = {0.0, 0.0};
      if (mid == lo || mid == hi) break;
      @dz_gauss(a, mid, degree, f, part);
      if (v->cum + part[0] < v->target) lo = mid; else hi = mid;
    }
    v->result = @dz_mid(lo, hi);
    v->done = 1;
    return;
  }
  v->cum += whole[0];
}
)";

bool uses(const std::string& text, const std::string& id) {
  for (std::size_t at = text.find(id); at != std::string::npos; at = text.find(id, at + 1)) {
    const std::size_t end = at + id.size();
    if (end >= text.size() || (std::isalnum(static_cast<unsigned char>(text[end])) == 0 && text[end] != '_'))
      return true;
  }
  return false;
}

bool mine(const Plan& plan, std::size_t o) {
  const Method m = plan.outputs[o].method;
  return m == Method::fast_centroid || m == Method::exact || m == Method::adaptive;
}

// The visitor dispatch for the walks: linear pieces always, polynomial ones (the probabilistic sum
// in the exact walk) when some output has them. Each kind only where an output's defuzzifier asks.
std::string vis_dispatch(bool area, bool max, bool poly) {
  std::string s = "static void @dz_linear(@dz_vis *v, double a, double b, double fa, double fb) {\n";
  s += "  if (v->kind == 0) {\n    double acc[2];\n    acc[0] = v->area;\n    acc[1] = v->moment;\n"
       "    @dz_centroid_linear(acc, a, b, fa, fb);\n    v->area = acc[0];\n    v->moment = acc[1];\n    "
       "return;\n  }\n";
  if (area) s += "  if (v->kind == 1) {\n    @dz_area_linear(v, a, b, fa, fb);\n    return;\n  }\n";
  if (max)
    s += "  @dz_point(v, a, fa);\n  @dz_point(v, b, fb);\n  if (b > a && @dz_at(v, fa) && @dz_at(v, fb)) "
         "@dz_flat(v, a, b);\n";
  s += "}\n";
  if (!poly) return s;
  s += "static void @dz_poly(@dz_vis *v, double a, double b, int degree, const @dz_pf *f) {\n";
  s += "  if (v->kind == 0) {\n    double acc[2];\n    acc[0] = v->area;\n    acc[1] = v->moment;\n"
       "    @dz_gauss(a, b, degree, f, acc);\n    v->area = acc[0];\n    v->moment = acc[1];\n    return;\n  "
       "}\n";
  if (area) s += "  if (v->kind == 1) {\n    @dz_area_poly(v, a, b, degree, f);\n    return;\n  }\n";
  if (max) {
    s += "  {\n    const double fa = @dz_pf_at(f, a), fm = @dz_pf_at(f, @dz_mid(a, b)), fb = @dz_pf_at(f, "
         "b);\n"
         "    @dz_point(v, a, fa);\n    @dz_point(v, b, fb);\n"
         "    if (b > a && @dz_at(v, fa) && @dz_at(v, fm) && @dz_at(v, fb)) @dz_flat(v, a, b);\n  }\n";
  }
  s += "}\n";
  return s;
}

// The Gauss-Legendre table (exact.cpp's GaussTable) up to the rule the outputs' degrees reach.
std::string gauss_table(int rows) {
  const GaussTable& g = gauss();
  std::string node =
      "static const double @dz_gnode[" + std::to_string(rows + 1) + "][" + std::to_string(rows) + "] = {\n";
  std::string weight =
      "static const double @dz_gweight[" + std::to_string(rows + 1) + "][" + std::to_string(rows) + "] = {\n";
  for (int n = 0; n <= rows; ++n) {
    node += "  {";
    weight += "  {";
    for (int i = 0; i < rows; ++i) {
      const double x = i < n ? g.node[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] : 0.0;
      const double w = i < n ? g.weight[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] : 0.0;
      node += (i ? ", " : "") + c_double(x);
      weight += (i ? ", " : "") + c_double(w);
    }
    node += n < rows ? "},\n" : "}\n";
    weight += n < rows ? "},\n" : "}\n";
  }
  return node + "};\n" + weight + "};\n";
}

// The fast centroid's function body (fast_centroid and fast_centroid_sum).
std::string emit_fast(const Context& c, std::size_t o) {
  const Plan& plan = c.plan;
  const FastOutput& f = plan.outputs[o].fast;
  const OutputVariable& ov = plan.spec.outputs[o];
  const bool clip = plan.outputs[o].implication == TNorm::minimum;
  const std::string d = "@f" + std::to_string(o) + "_";
  std::ostringstream s;
  s << "static const @dz_iv " << d << "iv[" << std::max<std::size_t>(f.intervals.size(), 1) << "] = {\n";
  for (const auto& iv : f.intervals) {
    s << "  {" << c_double(iv.p) << ", " << c_double(iv.q) << ", " << c_double(iv.w) << ", " << iv.begin
      << "u, " << iv.end << "u, " << (iv.pair ? 1 : 0) << "u, " << iv.falling << "u, " << iv.rising
      << "u},\n";
  }
  if (f.intervals.empty()) s << "  {0.0, 0.0, 0.0, 0u, 0u, 0u, 0u, 0u}\n";
  s << "};\n";
  s << "static const @dz_line " << d << "ln[" << std::max<std::size_t>(f.lines.size(), 1) << "] = {\n";
  for (const auto& ln : f.lines)
    s << "  {" << c_double(ln.gp) << ", " << c_double(ln.gq) << ", " << ln.slot << "u},\n";
  if (f.lines.empty()) s << "  {0.0, 0.0, 0u}\n";
  s << "};\n";
  s << "static double @defuzzify_" << o << "(size_t n, const size_t slot[], const double degree[]) {\n";
  s << "  const int clip = " << (clip ? 1 : 0) << ";\n";
  s << "  double deg[" << std::max<std::size_t>(plan.slots.size(), 1) << "];\n";
  s << "  double acc[2] = {0.0, 0.0};\n  size_t j, k;\n";
  s << "  for (k = 0; k < " << plan.slots.size() << "; ++k) deg[k] = 0.0;\n";
  s << "  for (k = 0; k < n; ++k) deg[slot[k]] = degree[k];\n";
  s << "  for (j = 0; j < " << f.intervals.size() << "; ++j) {\n";
  s << "    const @dz_iv *iv = &" << d << "iv[j];\n";
  s << "    double a0[8], a1[8], dd[8], p, q, w;\n    size_t m = 0;\n    unsigned l;\n";
  if (clip) {
    s << R"(    if (iv->pair) {
      const double A = deg[iv->falling], B = deg[iv->rising];
      double cs[2];
      if (!(A > 0.0) && !(B > 0.0)) continue;
      @dz_cell(A, B, cs);
      acc[0] += iv->w * cs[0];
      acc[1] += iv->w * (iv->p * cs[0] + iv->w * cs[1]);
      continue;
    }
)";
  }
  s << "    for (l = iv->begin; l < iv->end; ++l) {\n      const @dz_line *ln = &" << d << "ln[l];\n";
  s << R"(      const double dl = deg[ln->slot];
      if (dl > 0.0) {
        a0[m] = ln->gp;
        a1[m] = ln->gq;
        dd[m] = dl;
        ++m;
      }
    }
    if (m == 0) continue;
    p = iv->p;
    q = iv->q;
    w = iv->w;
    if (m == 1) {
      const double d0 = dd[0], g0 = a0[0], g1 = a1[0];
      if (clip && @dz_crosses(g0, g1, d0)) {
        const double t = (d0 - g0) / (g1 - g0);
        const double zt = @dz_z(p, q, w, t), vt = d0;
        @dz_centroid_linear(acc, p, zt, @dz_val(clip, a0, a1, dd, 0, 0.0), vt);
        @dz_centroid_linear(acc, zt, q, vt, @dz_val(clip, a0, a1, dd, 0, 1.0));
      } else {
        @dz_centroid_linear(acc, p, q, @dz_val(clip, a0, a1, dd, 0, 0.0), @dz_val(clip, a0, a1, dd, 0, 1.0));
      }
      continue;
    }
    if (m == 2) {
      double T[4], ta, za, va0, va1;
      int own[4] = {-1, -1, -1, -1};
      size_t nt = 0, s, kk;
      T[nt++] = 0.0;
      if (clip) {
        for (kk = 0; kk < 2; ++kk) {
          if (@dz_crosses(a0[kk], a1[kk], dd[kk])) {
            own[nt] = (int)kk;
            T[nt++] = (dd[kk] - a0[kk]) / (a1[kk] - a0[kk]);
          }
        }
        if (nt == 3 && T[1] > T[2]) {
          const double tt = T[1];
          const int to = own[1];
          T[1] = T[2];
          T[2] = tt;
          own[1] = own[2];
          own[2] = to;
        }
      }
      T[nt++] = 1.0;
      ta = T[0];
      za = p;
      va0 = @dz_val(clip, a0, a1, dd, 0, ta);
      va1 = @dz_val(clip, a0, a1, dd, 1, ta);
      for (s = 1; s < nt; ++s) {
        const double tb = T[s], zb = @dz_z(p, q, w, tb);
        const double vb0 = own[s] == 0 ? dd[0] : @dz_val(clip, a0, a1, dd, 0, tb);
        const double vb1 = own[s] == 1 ? dd[1] : @dz_val(clip, a0, a1, dd, 1, tb);
        const double fa = @max(@max(0.0, va0), va1);
        const double fb = @max(@max(0.0, vb0), vb1);
        const double da = va0 - va1, db = vb0 - vb1;
        int cross = 0;
        double u = 0.0;
        if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
          u = da / (da - db);
          cross = u > 0.0 && u < 1.0;
        }
        if (cross) {
          const double f1 = @max(@max(0.0, va0 + (vb0 - va0) * u), va1 + (vb1 - va1) * u);
          const double t1 = ta + (tb - ta) * u;
          const double z1 = @dz_z(p, q, w, t1);
          @dz_centroid_linear(acc, za, z1, fa, f1);
          @dz_centroid_linear(acc, z1, zb, f1, fb);
        } else {
          @dz_centroid_linear(acc, za, zb, fa, fb);
        }
        ta = tb;
        za = zb;
        va0 = vb0;
        va1 = vb1;
      }
      continue;
    }
    {
      double T[10];
      size_t own[10], nt = 0, i, s, kk;
      own[nt] = m;
      T[nt++] = 0.0;
      if (clip) {
        for (kk = 0; kk < m; ++kk) {
          if (@dz_crosses(a0[kk], a1[kk], dd[kk])) {
            own[nt] = kk;
            T[nt++] = (dd[kk] - a0[kk]) / (a1[kk] - a0[kk]);
          }
        }
      }
      own[nt] = m;
      T[nt++] = 1.0;
      for (i = 2; i < nt; ++i) {
        const double v = T[i - 1];
        const size_t w_own = own[i - 1];
        size_t r = i - 1;
        while (r > 0 && T[r - 1] > v) {
          T[r] = T[r - 1];
          own[r] = own[r - 1];
          --r;
        }
        T[r] = v;
        own[r] = w_own;
      }
      for (s = 0; s + 1 < nt; ++s) {
        const double ta = T[s], tb = T[s + 1];
        double va[8], vb[8], X[28], fa = 0.0, fb = 0.0, u0, f0;
        size_t nx, cc;
        for (kk = 0; kk < m; ++kk) {
          va[kk] = own[s] == kk ? dd[kk] : @dz_val(clip, a0, a1, dd, kk, ta);
          vb[kk] = own[s + 1] == kk ? dd[kk] : @dz_val(clip, a0, a1, dd, kk, tb);
          fa = @max(fa, va[kk]);
          fb = @max(fb, vb[kk]);
        }
        nx = @dz_crossings(va, vb, m, X);
        if (nx > 1) nx = @dz_sort_unique(X, nx);
        u0 = 0.0;
        f0 = fa;
        for (cc = 0; cc <= nx; ++cc) {
          double u1 = 1.0, f1 = fb, t0, t1;
          if (cc < nx) {
            u1 = X[cc];
            f1 = 0.0;
            for (kk = 0; kk < m; ++kk) f1 = @max(f1, va[kk] + (vb[kk] - va[kk]) * u1);
          }
          t0 = u0 == 0.0 ? ta : ta + (tb - ta) * u0;
          t1 = u1 == 1.0 ? tb : ta + (tb - ta) * u1;
          @dz_centroid_linear(acc, @dz_z(p, q, w, t0), @dz_z(p, q, w, t1), f0, f1);
          u0 = u1;
          f0 = f1;
        }
      }
    }
  }
)";
  s << "  if (!(acc[0] > 0.0)) return " << fallback_text(ov) << ";\n";
  s << "  return @dz_clamp(acc[1] / acc[0], " << c_double(ov.min) << ", " << c_double(ov.max) << ");\n}\n";
  return s.str();
}

// walk_exact of output o over its sets' shapes (static const tables indexed by the plan's slot).
std::string emit_walk_exact(const Context& c, std::size_t o) {
  const Plan& plan = c.plan;
  const OutputPlan& oi = plan.outputs[o];
  const OutputVariable& ov = plan.spec.outputs[o];
  const bool clip = oi.implication == TNorm::minimum;
  const std::string d = "@w" + std::to_string(o) + "_";
  const Bounds b = bounds_of(plan, o);
  std::ostringstream s;
  s << shape_tables(plan, o, d);
  s << "static void @walk_" << o << "(@dz_vis *v, size_t n, const size_t slot[], const double degree[]) {\n";
  s << "  double P[" << b.points << "], L[" << b.active << "], R[" << b.active << "];\n";
  s << "  size_t cursor[" << b.active << "], np = 0, j, k;\n";
  if (oi.aggregation == SNorm::maximum) s << "  double X[" << b.pairs << "];\n";
  s << "  P[np++] = " << c_double(ov.min) << ";\n  P[np++] = " << c_double(ov.max) << ";\n";
  s << "  for (k = 0; k < n; ++k) {\n";
  s << "    const size_t sl = slot[k], cnt = " << d << "cnt[sl], first = " << d << "first[sl], last = " << d
    << "last[sl];\n";
  s << "    const double *x = " << d << "x + " << d << "off[sl];\n    size_t i;\n";
  if (clip)
    s << "    const double *yl = " << d << "yl + " << d << "off[sl], *yr = " << d << "yr + " << d
      << "off[sl];\n"
         "    const double dk = degree[k];\n";
  s << "    for (i = first > 1 ? first : 1; i <= last && i + 1 < cnt; ++i) P[np++] = x[i];\n";
  if (clip) {
    s << "    for (i = first; i < last; ++i) {\n      const double y0 = yr[i], y1 = yl[i + 1];\n"
         "      if (@dz_crosses(y0, y1, dk)) P[np++] = x[i] + (dk - y0) / (y1 - y0) * (x[i + 1] - x[i]);\n   "
         " }\n";
  }
  s << "  }\n  np = @dz_sort_unique(P, np);\n  for (k = 0; k < n; ++k) cursor[k] = 0;\n";
  s << "  for (j = 0; j + 1 < np; ++j) {\n    const double p = P[j], q = P[j + 1];\n    double mid;\n";
  const bool poly = oi.aggregation == SNorm::probabilistic_sum;
  if (poly) s << "    int pieces = 0;\n";
  s << "    if (!(q > p)) continue;\n    mid = @dz_mid(p, q);\n";
  s << "    for (k = 0; k < n; ++k) {\n";
  s << "      const size_t sl = slot[k], cnt = " << d << "cnt[sl], first = " << d << "first[sl], last = " << d
    << "last[sl];\n";
  s << "      const double *x = " << d << "x + " << d << "off[sl], *yl = " << d << "yl + " << d
    << "off[sl], *yr = " << d << "yr + " << d << "off[sl];\n";
  s << "      const double dk = degree[k];\n      double gp, gq;\n      size_t i;\n";
  s << "      if (mid < x[first] || mid > x[last]) {\n        L[k] = R[k] = 0.0;\n        continue;\n      "
       "}\n";
  s << "      i = cursor[k];\n      while (i + 2 < cnt && x[i + 1] <= mid) ++i;\n      cursor[k] = i;\n";
  s << "      @dz_ends(x, yl, yr, i, p, q, &gp, &gq);\n";
  if (clip) {
    s << "      {\n        const double ulps = " << c_double(4.0 * DBL_EPSILON)
      << ";\n        const double y0 = yr[i];\n";
    s << "        if (@abs(gp - dk) <= ulps * (@abs(y0) + @abs(gp - y0))) gp = dk;\n";
    s << "        if (@abs(gq - dk) <= ulps * (@abs(y0) + @abs(gq - y0))) gq = dk;\n      }\n";
    s << "      L[k] = @min(dk, gp);\n      R[k] = @min(dk, gq);\n";
    s << "      if (@dz_crosses(gp, gq, dk)) {\n        if (@abs(dk - gp) >= @abs(gq - dk)) R[k] = dk; else "
         "L[k] = dk;\n      }\n";
  } else {
    s << "      L[k] = dk * gp;\n      R[k] = dk * gq;\n";
  }
  if (poly) s << "      if (L[k] > 0.0 || R[k] > 0.0) ++pieces;\n";
  s << "    }\n";
  switch (oi.aggregation) {
    case SNorm::maximum:
      s << R"(    {
      size_t nc, cc;
      double ta = 0.0, fa = 0.0;
      nc = @dz_sort_unique(X, @dz_crossings(L, R, n, X));
      for (k = 0; k < n; ++k) fa = @max(fa, L[k]);
      for (cc = 0; cc <= nc; ++cc) {
        const double tb = cc < nc ? X[cc] : 1.0;
        double fb = 0.0, za, zb;
        if (cc < nc) {
          for (k = 0; k < n; ++k) fb = @max(fb, L[k] + (R[k] - L[k]) * tb);
        } else {
          for (k = 0; k < n; ++k) fb = @max(fb, R[k]);
        }
        za = ta == 0.0 ? p : p + (q - p) * ta;
        zb = cc < nc ? p + (q - p) * tb : q;
        @dz_linear(v, za, zb, fa, fb);
        ta = tb;
        fa = fb;
      }
    }
)";
      break;
    case SNorm::unbounded_sum:
    case SNorm::bounded_sum:
      s << "    {\n      double s0 = 0.0, s1 = 0.0;\n      for (k = 0; k < n; ++k) {\n        s0 += L[k];\n  "
           "      s1 += R[k];\n      }\n";
      if (oi.aggregation == SNorm::bounded_sum) {
        s << R"(      if ((s0 - 1.0) * (s1 - 1.0) < 0.0) {
        const double z = p + (q - p) * (1.0 - s0) / (s1 - s0);
        @dz_linear(v, p, z, @min(1.0, s0), 1.0);
        @dz_linear(v, z, q, 1.0, @min(1.0, s1));
      } else {
        @dz_linear(v, p, q, @min(1.0, s0), @min(1.0, s1));
      }
)";
      } else {
        s << "      @dz_linear(v, p, q, s0, s1);\n";
      }
      s << "    }\n";
      break;
    default:
      s << "    {\n      @dz_pf f;\n      f.L = L;\n      f.R = R;\n      f.n = n;\n      f.p = p;\n      "
           "f.w = q - p;\n"
           "      @dz_poly(v, p, q, pieces > 1 ? pieces : 1, &f);\n    }\n";
      break;
  }
  s << "  }\n}\n";
  return s.str();
}

}  // namespace

std::string fallback_text(const OutputVariable& ov) {
  return ov.lock_previous ? std::string("NAN") : c_double(ov.fallback());
}

Bounds bounds_of(const Plan& plan, std::size_t o) {
  const OutputPlan& oi = plan.outputs[o];
  Bounds b;
  std::vector<std::size_t> seen;
  std::size_t active = 0, points = 2, split = 0;
  for (std::size_t cn : oi.conclusions) {
    const std::size_t sl = plan.concl_slot[cn];
    if (oi.merge && std::find(seen.begin(), seen.end(), sl) != seen.end()) continue;
    seen.push_back(sl);
    ++active;
    points += 2 * plan.slots[sl].shape.x.size() + 1;
    split += plan.slots[sl].split.size();
  }
  b.active = std::max<std::size_t>(active, 1);
  b.points = points;
  b.pairs = b.active * (b.active - 1) / 2 + 1;
  b.split = split + 2;
  return b;
}

std::string shape_tables(const Plan& plan, std::size_t o, const std::string& d) {
  std::string x, yl, yr, off, cnt, first, last;
  std::size_t at = 0;
  for (std::size_t s = 0; s < plan.slots.size(); ++s) {
    const Slot& sl = plan.slots[s];
    const bool here = sl.output == o && sl.linear;
    const char* sep = s ? ", " : "";
    off += sep + std::to_string(here ? at : 0);
    cnt += sep + std::to_string(here ? sl.shape.x.size() : 0);
    first += sep + std::to_string(here ? sl.shape.first : 0);
    last += sep + std::to_string(here ? sl.shape.last : 0);
    if (!here) continue;
    for (std::size_t i = 0; i < sl.shape.x.size(); ++i) {
      const char* sp = at + i ? ", " : "";
      x += sp + c_double(sl.shape.x[i]);
      yl += sp + c_double(sl.shape.yl[i]);
      yr += sp + c_double(sl.shape.yr[i]);
    }
    at += sl.shape.x.size();
  }
  if (at == 0) x = yl = yr = "0.0";
  const std::string n = std::to_string(std::max<std::size_t>(at, 1)), ns = std::to_string(plan.slots.size());
  return "static const double " + d + "x[" + n + "] = {" + x + "};\n" +           //
         "static const double " + d + "yl[" + n + "] = {" + yl + "};\n" +         //
         "static const double " + d + "yr[" + n + "] = {" + yr + "};\n" +         //
         "static const size_t " + d + "off[" + ns + "] = {" + off + "};\n" +      //
         "static const size_t " + d + "cnt[" + ns + "] = {" + cnt + "};\n" +      //
         "static const size_t " + d + "first[" + ns + "] = {" + first + "};\n" +  //
         "static const size_t " + d + "last[" + ns + "] = {" + last + "};\n";
}

std::string emit_integral(const Context& c, std::size_t o, const std::string& walk) {
  const OutputVariable& ov = c.plan.spec.outputs[o];
  const std::string fb = fallback_text(ov), lo = c_double(ov.min), hi = c_double(ov.max);
  std::ostringstream s;
  s << "static double @defuzzify_" << o << "(size_t n, const size_t slot[], const double degree[]) {\n";
  s << "  @dz_vis v;\n  if (n == 0) return " << fb << ";\n";
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid:
    case Defuzzifier::bisector:
      s << "  @dz_vis_init(&v, 0);\n  " << walk << "(&v, n, slot, degree);\n";
      s << "  if (!(v.area > 0.0)) return " << fb << ";\n";
      if (ov.defuzzifier == Defuzzifier::centroid) {
        s << "  return @dz_clamp(v.moment / v.area, " << lo << ", " << hi << ");\n";
      } else {
        s << "  {\n    const double half = 0.5 * v.area;\n    @dz_vis_init(&v, 1);\n    v.target = half;\n  "
             "}\n";
        s << "  " << walk << "(&v, n, slot, degree);\n";
        s << "  return v.result != v.result ? " << hi << " : @dz_clamp(v.result, " << lo << ", " << hi
          << ");\n";
      }
      break;
    default:
      s << "  @dz_vis_init(&v, 2);\n  " << walk << "(&v, n, slot, degree);\n";
      s << "  if (!(v.height > 0.0)) return " << fb << ";\n";
      if (ov.defuzzifier == Defuzzifier::smallest_of_maximum)
        s << "  return v.smallest;\n";
      else if (ov.defuzzifier == Defuzzifier::largest_of_maximum)
        s << "  return v.largest;\n";
      else
        s << "  return @dz_max_mean(&v);\n";
      break;
  }
  s << "}\n";
  return s.str();
}

std::string dz_text(const Context& c, std::string text) {
  // Every file-scope static is marked as general_terms.cpp marks its functions (NAME_MAYBE_UNUSED):
  // the chunks are kept whole, and a chunk's other functions may go unused.
  const std::string prefix = c.name + "_", unused = c.upper + "_MAYBE_UNUSED ";
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((i == 0 || text[i - 1] == '\n') && text.compare(i, 7, "static ") == 0) out += unused;
    if (text[i] == '@')
      out += prefix;
    else
      out += text[i];
  }
  return out;
}

std::string emit_output_body(const Context& c, std::size_t o) {
  switch (c.plan.outputs[o].method) {
    case Method::fast_centroid:
      return emit_fast(c, o);
    case Method::exact:
      return emit_walk_exact(c, o) + emit_integral(c, o, "@walk_" + std::to_string(o));
    case Method::adaptive:
      return emit_adaptive(c, o);
    default:
      break;
  }
  throw Error("cannot generate: output '" + c.plan.spec.outputs[o].name +
              "' is not defuzzified by an integral (" + std::string(name(c.plan.outputs[o].method)) + ")");
}

std::string emit_defuzzify(const Context& c, std::size_t o) {
  const Plan& plan = c.plan;
  std::string body = emit_output_body(c, o);
  std::size_t first = 0;
  while (first < plan.outputs.size() && !mine(plan, first)) ++first;
  if (o != first) return dz_text(c, body);
  // The first output writes the support every output needs: scan all their bodies.
  std::string all;
  bool area = false, max = false, poly = false, walk = false;
  int gauss_rows = 1;
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    if (!mine(plan, k)) continue;
    all += k == o ? body : emit_output_body(c, k);
    const Defuzzifier df = plan.spec.outputs[k].defuzzifier;
    if (plan.outputs[k].method == Method::fast_centroid) continue;
    walk = true;
    area = area || df == Defuzzifier::bisector;
    max = max || (df != Defuzzifier::centroid && df != Defuzzifier::bisector);
    if (plan.outputs[k].method == Method::exact && plan.outputs[k].aggregation == SNorm::probabilistic_sum) {
      poly = true;
      gauss_rows =
          std::max(gauss_rows, std::min(kMaxGauss, (static_cast<int>(bounds_of(plan, k).active) + 3) / 2));
    }
  }
  // Each chunk with the identifiers it defines, in dependency order (a chunk uses only earlier ones).
  std::vector<std::pair<std::string, std::string>> chunks = {{"@dz_clamp", kClamp},
                                                             {"@dz_mid", kMid},
                                                             {"@dz_crosses", kCrosses},
                                                             {"@dz_sort_unique", kSortUnique},
                                                             {"@dz_crossings", kCrossings},
                                                             {"@dz_centroid_linear", kCentroidLinear},
                                                             {"@dz_cell", kCell},
                                                             {"@dz_iv @dz_line @dz_z @dz_val", kFastTypes},
                                                             {"@dz_ends", kEnds}};
  if (walk) {
    chunks.emplace_back("@dz_vis @dz_vis_init", kVisType);
    if (max) chunks.emplace_back("@dz_at @dz_point @dz_flat @dz_max_mean", kMaxPieces);
    if (area) chunks.emplace_back("@dz_area_linear", kAreaLinear);
    if (poly) {
      chunks.emplace_back("@dz_gnode @dz_gweight", gauss_table(gauss_rows));
      chunks.emplace_back("@dz_pf @dz_pf_at @dz_gauss", kPoly);
      if (area) chunks.emplace_back("@dz_area_poly", kAreaPoly);
    }
    chunks.emplace_back("@dz_linear @dz_poly", vis_dispatch(area, max, poly));
  }
  for (auto& chunk : adaptive_support(c, area, max)) chunks.push_back(std::move(chunk));
  // A chunk is kept when the text after it (the bodies and the chunks kept after it) names one of
  // its identifiers; working backwards keeps the chunks that only kept chunks use.
  std::string tail = all;
  std::string support;
  for (auto it = chunks.rbegin(); it != chunks.rend(); ++it) {
    std::istringstream ids(it->first);
    bool used = false;
    for (std::string id; ids >> id;) used = used || uses(tail, id);
    if (!used) continue;
    std::string text = it->second;
    const auto put = [&](const std::string& key, const std::string& value) {
      for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at))
        text.replace(at, key.size(), value);
    };
    put("$SIXTH", c_double(1.0 / 6.0));
    put("$THIRD", c_double(1.0 / 3.0));
    put("$TOL", c_double(1e-12));
    put("$GMAX", std::to_string(kMaxGauss));
    support.insert(0, text);
    tail.insert(0, text);
  }
  return dz_text(c, "/* --- defuzzification --- */\n" + support + body);
}

}  // namespace fuzzy::detail::codegen
