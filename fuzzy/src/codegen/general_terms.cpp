// The general backend's terms, hedges and norms in C (codegen.hpp): static inline functions that
// compute what membership.cpp, hedge.cpp and norms.hpp compute, operation by operation, and the C
// expressions that call them. Every function is marked UPPER_MAYBE_UNUSED: the backends call only
// some of them, and an unused static function must not warn.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <variant>

#include "codegen.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy::detail::codegen {
namespace {

std::string str(std::string_view s) { return std::string(s); }

// The functions a type needs (itself and the helpers it calls).
void need_type(const Membership& mf, std::set<std::string>& need) {
  const std::string t = str(type_name(mf));
  need.insert(t);
  if (t == "pishape") need.insert({"sshape", "zshape"});
  if (t == "dsigmoid" || t == "psigmoid") need.insert("sigmoid");
}

std::string args(std::initializer_list<std::string> a) {
  std::string s;
  for (const std::string& v : a) s += ", " + v;
  return s;
}

// A function definition's head, marked maybe-unused.
std::string head(const Context& c, std::string_view ret, std::string_view fn, std::string_view params) {
  return c.upper + "_MAYBE_UNUSED static inline " + str(ret) + " " + c.name + "_" + str(fn) + "(" + str(params) +
         ")";
}

std::string points_name(const Context& c, std::size_t k) { return c.name + "_mf_points" + std::to_string(k); }

// The distinct PiecewiseLinear terms of the engine, in order of appearance (inputs, then outputs).
std::vector<const PiecewiseLinear*> all_points(const Plan& p) {
  std::vector<const PiecewiseLinear*> out;
  auto add = [&](const Membership& mf) {
    const auto* pl = std::get_if<PiecewiseLinear>(&mf);
    if (pl == nullptr) return;
    for (const PiecewiseLinear* q : out)
      if (*q == *pl) return;
    out.push_back(pl);
  };
  for (const InputVariable& v : p.spec.inputs)
    for (const Term& t : v.terms) add(t.mf);
  for (const OutputVariable& v : p.spec.outputs)
    for (const Term& t : v.terms) add(t.mf);
  return out;
}

std::string tsukamoto_support(const Context& c, const std::set<std::string>& types) {
  const std::string n = c.name + "_";
  const bool compat = c.plan.spec.integration == Integration::fuzzylite;
  std::string s;
  if (types.count("ramp") != 0) {
    s += head(c, "double", "tsu_ramp", "double w, double start, double end") +
         " {\n  return (end - start) * w + start;\n}\n";
  }
  if (types.count("sigmoid") != 0) {
    // fuzzylite's inverse: w within eps of 1 (0) is the end the sigmoid rises to (from); the
    // exact mode keeps the inverse inside the output range.
    s += head(c, "double", "tsu_sigmoid", "double w, double inflection, double slope, double lo, double hi") +
         " {\n  double v;\n"
         "  if (" + n + "eq(w, 1.0)) v = slope >= 0.0 ? hi : lo;\n"
         "  else if (" + n + "eq(w, 0.0)) v = slope >= 0.0 ? lo : hi;\n"
         "  else v = inflection + log(1.0 / w - 1.0) / -slope;\n" +
         (compat ? "  (void)lo;\n  (void)hi;\n  return v;\n}\n" : "  return v < lo ? lo : hi < v ? hi : v;\n}\n");
  }
  if (compat) {
    if (types.count("sshape") != 0) {
      s += head(c, "double", "tsu_sshape", "double w, double start, double end") +
           " {\n  const double d = end - start;\n"
           "  const double a = start + sqrt(0.5 * w * d * d);\n"
           "  const double b = end + sqrt(-0.5 * (w - 1.0) * d * d);\n"
           "  return fabs(w - " + n + "mf_sshape(a, start, end)) < fabs(w - " + n +
           "mf_sshape(b, start, end)) ? a : b;\n}\n";
    }
    if (types.count("zshape") != 0) {
      s += head(c, "double", "tsu_zshape", "double w, double start, double end") +
           " {\n  const double d = end - start;\n"
           "  const double a = start + sqrt(-0.5 * (w - 1.0) * d * d);\n"
           "  const double b = end + sqrt(0.5 * w * d * d);\n"
           "  return fabs(w - " + n + "mf_zshape(a, start, end)) < fabs(w - " + n +
           "mf_zshape(b, start, end)) ? a : b;\n}\n";
    }
    if (types.count("concave") != 0) {
      s += head(c, "double", "tsu_concave", "double w, double inflection, double end") +
           " {\n  return (inflection - end) / " + n + "mf_concave(w, inflection, end) + 2.0 * end - inflection;\n}\n";
    }
    return s;
  }
  if (types.count("sshape") != 0) {
    s += head(c, "double", "tsu_sshape", "double w, double start, double end") +
         " {\n  const double d = end - start;\n"
         "  return w <= 0.5 ? start + d * sqrt(0.5 * w) : end - d * sqrt(0.5 * (1.0 - w));\n}\n";
  }
  if (types.count("zshape") != 0) {
    s += head(c, "double", "tsu_zshape", "double w, double start, double end") +
         " {\n  const double d = end - start;\n"
         "  return w >= 0.5 ? start + d * sqrt(0.5 * (1.0 - w)) : end - d * sqrt(0.5 * w);\n}\n";
  }
  if (types.count("concave") != 0) {
    s += head(c, "double", "tsu_concave", "double w, double inflection, double end") +
         " {\n  return 2.0 * end - inflection + (inflection - end) / w;\n}\n";
  }
  return s;
}

}  // namespace

std::string emit_term_support(const Context& c) {
  const Plan& p = c.plan;
  const std::string n = c.name + "_";
  std::set<std::string> need;
  for (const InputVariable& v : p.spec.inputs)
    for (const Term& t : v.terms) need_type(t.mf, need);
  std::set<std::string> tsu;  // monotonic terms of weighted outputs (Tsukamoto's inverses)
  for (std::size_t o = 0; o < p.spec.outputs.size(); ++o) {
    for (const Term& t : p.spec.outputs[o].terms) {
      if (std::holds_alternative<Function>(t.mf)) {
        throw Error("cannot generate: output '" + p.spec.outputs[o].name + "' term '" + t.name +
                    "' is a Function (a formula evaluated at run time); the C generator admits no Function terms");
      }
      need_type(t.mf, need);
      if (p.outputs[o].method == Method::weighted && is_monotonic(t.mf)) tsu.insert(str(type_name(t.mf)));
    }
  }
  if (p.spec.integration == Integration::fuzzylite) {  // the fuzzylite inverses evaluate the terms
    for (const std::string& t : tsu)
      if (t != "ramp" && t != "sigmoid") need.insert(t);
  }
  auto has = [&](const char* t) { return need.count(t) != 0; };

  std::string s;
  s += "#if defined(__GNUC__)\n#define " + c.upper + "_MAYBE_UNUSED __attribute__((unused))\n#else\n#define " +
       c.upper + "_MAYBE_UNUSED\n#endif\n\n";
  // std::min, std::max and the comparisons of membership.cpp (eps the plan's tolerance).
  s += head(c, "double", "min", "double a, double b") + " { return b < a ? b : a; }\n";
  s += head(c, "double", "max", "double a, double b") + " { return a < b ? b : a; }\n";
  s += head(c, "double", "abs", "double a") + " { return a < 0.0 ? -a : a; }\n";
  if (p.eps == 0.0) {
    s += head(c, "int", "eq", "double a, double b") + " { return a == b; }\n";
  } else {
    s += head(c, "int", "eq", "double a, double b") + " { return a == b || " + n + "abs(a - b) < " +
         c_double(p.eps) + "; }\n";
  }
  s += head(c, "int", "lt", "double a, double b") + " { return !" + n + "eq(a, b) && a < b; }\n";
  s += head(c, "int", "le", "double a, double b") + " { return " + n + "eq(a, b) || a < b; }\n";
  s += head(c, "int", "gt", "double a, double b") + " { return !" + n + "eq(a, b) && a > b; }\n";
  s += head(c, "int", "ge", "double a, double b") + " { return " + n + "eq(a, b) || a > b; }\n";

  if (has("triangle")) {
    s += head(c, "double", "mf_triangle", "double x, double a, double b, double c") +
         " {\n  if (" + n + "lt(x, a) || " + n + "gt(x, c)) return 0.0;\n"
         "  if (" + n + "eq(x, b)) return 1.0;\n"
         "  if (" + n + "lt(x, b)) return a == -HUGE_VAL ? 1.0 : (x - a) / (b - a);\n"
         "  return c == HUGE_VAL ? 1.0 : (c - x) / (c - b);\n}\n";
  }
  if (has("trapezoid")) {
    s += head(c, "double", "mf_trapezoid", "double x, double a, double b, double c, double d") +
         " {\n  if (" + n + "lt(x, a) || " + n + "gt(x, d)) return 0.0;\n"
         "  if (" + n + "lt(x, b)) return a == -HUGE_VAL ? 1.0 : " + n + "min(1.0, (x - a) / (b - a));\n"
         "  if (" + n + "le(x, c)) return 1.0;\n"
         "  if (" + n + "lt(x, d)) return d == HUGE_VAL ? 1.0 : (d - x) / (d - c);\n"
         "  return d == HUGE_VAL ? 1.0 : 0.0;\n}\n";
  }
  if (has("rectangle")) {
    s += head(c, "double", "mf_rectangle", "double x, double start, double end") + " {\n  return " + n +
         "ge(x, start) && " + n + "le(x, end) ? 1.0 : 0.0;\n}\n";
  }
  if (has("gaussian")) {
    s += head(c, "double", "mf_gaussian", "double x, double mean, double sigma") +
         " {\n  const double t = x - mean;\n  return exp(-(t * t) / (2.0 * sigma * sigma));\n}\n";
  }
  if (has("gaussian2")) {
    s += head(c, "double", "mf_gaussian2", "double x, double mean1, double sigma1, double mean2, double sigma2") +
         " {\n  double a = 1.0, b = 1.0;\n"
         "  if (x < mean1) {\n    const double t = x - mean1;\n    a = exp(-(t * t) / (2.0 * sigma1 * sigma1));\n  }\n"
         "  if (x > mean2) {\n    const double t = x - mean2;\n    b = exp(-(t * t) / (2.0 * sigma2 * sigma2));\n  }\n"
         "  return a * b;\n}\n";
  }
  if (has("bell")) {
    s += head(c, "double", "mf_bell", "double x, double center, double width, double slope") +
         " {\n  return 1.0 / (1.0 + pow(fabs((x - center) / width), 2.0 * slope));\n}\n";
  }
  if (has("sigmoid")) {
    s += head(c, "double", "mf_sigmoid", "double x, double inflection, double slope") +
         " {\n  return 1.0 / (1.0 + exp(-slope * (x - inflection)));\n}\n";
  }
  if (has("dsigmoid")) {
    s += head(c, "double", "mf_dsigmoid", "double x, double left, double rising, double falling, double right") +
         " {\n  return fabs(" + n + "mf_sigmoid(x, left, rising) - " + n + "mf_sigmoid(x, right, falling));\n}\n";
  }
  if (has("psigmoid")) {
    s += head(c, "double", "mf_psigmoid", "double x, double left, double rising, double falling, double right") +
         " {\n  return " + n + "mf_sigmoid(x, left, rising) * " + n + "mf_sigmoid(x, right, falling);\n}\n";
  }
  // The S and Z splines: (lo_value, hi_value) 0 -> 1 for S, 1 -> 0 for Z.
  for (const char* t : {"sshape", "zshape"}) {
    if (!has(t)) continue;
    const bool sh = t[0] == 's';
    s += head(c, "double", std::string("mf_") + t, "double x, double start, double end") +
         " {\n  double t;\n"
         "  if (" + n + "le(x, start)) return " + (sh ? "0.0" : "1.0") + ";\n"
         "  if (" + n + "le(x, 0.5 * (start + end))) {\n    t = (x - start) / (end - start);\n    return " +
         (sh ? "2.0 * t * t" : "1.0 - 2.0 * t * t") + ";\n  }\n"
         "  if (" + n + "lt(x, end)) {\n    t = (x - end) / (end - start);\n    return " +
         (sh ? "1.0 - 2.0 * t * t" : "2.0 * t * t") + ";\n  }\n"
         "  return " + (sh ? "1.0" : "0.0") + ";\n}\n";
  }
  if (has("pishape")) {
    s += head(c, "double", "mf_pishape", "double x, double bl, double tl, double tr, double br") + " {\n  return " +
         n + "mf_sshape(x, bl, tl) * " + n + "mf_zshape(x, tr, br);\n}\n";
  }
  if (has("ramp")) {
    s += head(c, "double", "mf_ramp", "double x, double start, double end") +
         " {\n  if (" + n + "eq(start, end)) return 0.0;\n"
         "  if (start < end) {\n"
         "    if (" + n + "le(x, start)) return 0.0;\n"
         "    if (" + n + "ge(x, end)) return 1.0;\n"
         "    return (x - start) / (end - start);\n  }\n"
         "  if (" + n + "ge(x, start)) return 0.0;\n"
         "  if (" + n + "le(x, end)) return 1.0;\n"
         "  return (start - x) / (start - end);\n}\n";
  }
  if (has("cosine")) {
    s += head(c, "double", "mf_cosine", "double x, double center, double width") +
         " {\n  if (" + n + "lt(x, center - 0.5 * width) || " + n + "gt(x, center + 0.5 * width)) return 0.0;\n"
         "  return 0.5 * (1.0 + cos(2.0 / width * " + c_double(std::numbers::pi) + " * (x - center)));\n}\n";
  }
  if (has("concave")) {
    s += head(c, "double", "mf_concave", "double x, double inflection, double end") +
         " {\n  if (" + n + "le(inflection, end)) {\n"
         "    if (" + n + "lt(x, end)) return (end - inflection) / (2.0 * end - inflection - x);\n"
         "  } else if (" + n + "gt(x, end)) {\n"
         "    return (inflection - end) / (inflection - 2.0 * end + x);\n  }\n"
         "  return 1.0;\n}\n";
  }
  if (has("spike")) {
    s += head(c, "double", "mf_spike", "double x, double center, double width") +
         " {\n  return exp(-fabs(10.0 / width * (x - center)));\n}\n";
  }
  if (has("binary")) {
    s += head(c, "double", "mf_binary", "double x, double start, double direction") +
         " {\n  if (direction > start && " + n + "ge(x, start)) return 1.0;\n"
         "  if (direction < start && " + n + "le(x, start)) return 1.0;\n"
         "  return 0.0;\n}\n";
  }
  if (has("singleton")) {
    s += head(c, "double", "mf_singleton", "double x, double value") + " {\n  return " + n +
         "eq(x, value) ? 1.0 : 0.0;\n}\n";
  }
  const std::vector<const PiecewiseLinear*> pts = all_points(p);
  if (!pts.empty()) {
    // p: the points as x0 y0 x1 y1 ..., m >= 2 of them (x non-decreasing); the first point with
    // x < p.x is found by a scan, as upper_bound finds it.
    s += head(c, "double", "mf_points", "double x, const double *p, size_t m") +
         " {\n  size_t i = 1;\n"
         "  if (" + n + "le(x, p[0])) return p[1];\n"
         "  if (" + n + "ge(x, p[2 * (m - 1)])) return p[2 * m - 1];\n"
         "  while (!(x < p[2 * i])) ++i;\n"
         "  if (p[2 * i] == p[2 * i - 2]) return p[2 * i + 1];\n"
         "  return p[2 * i - 1] + (p[2 * i + 1] - p[2 * i - 1]) * (x - p[2 * i - 2]) / (p[2 * i] - p[2 * i - 2]);\n}\n";
    for (std::size_t k = 0; k < pts.size(); ++k) {
      std::string table;
      for (const auto& [x, y] : pts[k]->points) table += (table.empty() ? "" : ", ") + c_double(x) + ", " + c_double(y);
      s += head(c, "double", "mf_points" + std::to_string(k), "double x") + " {\n  static const double p[] = {" +
           table + "};\n  return " + n + "mf_points(x, p, " + std::to_string(pts[k]->points.size()) + ");\n}\n";
    }
  }
  s += tsukamoto_support(c, tsu);
  // The hedges (hedge.hpp's apply): not, any and power are written inline.
  s += head(c, "double", "h_very", "double mu") + " { return mu * mu; }\n";
  bool roots = false;
  for (const Hedge& h : p.hedges) roots = roots || h.kind() != Hedge::not_;
  for (const Slot& sl : p.slots)
    for (const Hedge& h : sl.hedges) roots = roots || h.kind() != Hedge::not_;
  if (roots) {  // sqrt: only when some hedge may need it
    s += head(c, "double", "h_somewhat", "double mu") + " { return sqrt(mu); }\n";
    s += head(c, "double", "h_seldom", "double mu") +
         " { return mu <= 0.5 ? sqrt(0.5 * mu) : 1.0 - sqrt(0.5 * (1.0 - mu)); }\n";
  }
  s += head(c, "double", "h_extremely", "double mu") +
       " { return mu <= 0.5 ? 2.0 * mu * mu : 1.0 - 2.0 * (1.0 - mu) * (1.0 - mu); }\n";
  // The t-norms and s-norms (norms.hpp) other than min, max, product and sum.
  s += head(c, "double", "t_bounded_difference", "double a, double b") + " { return " + n +
       "max(0.0, a + b - 1.0); }\n";
  s += head(c, "double", "t_drastic", "double a, double b") + " { return " + n + "max(a, b) == 1.0 ? " + n +
       "min(a, b) : 0.0; }\n";
  s += head(c, "double", "t_einstein", "double a, double b") + " { return (a * b) / (2.0 - (a + b - a * b)); }\n";
  s += head(c, "double", "t_hamacher", "double a, double b") +
       " { return a + b == 0.0 ? 0.0 : (a * b) / (a + b - a * b); }\n";
  s += head(c, "double", "t_nilpotent_minimum", "double a, double b") + " { return a + b > 1.0 ? " + n +
       "min(a, b) : 0.0; }\n";
  s += head(c, "double", "s_probabilistic_sum", "double a, double b") + " { return a + b - a * b; }\n";
  s += head(c, "double", "s_bounded_sum", "double a, double b") + " { return " + n + "min(1.0, a + b); }\n";
  s += head(c, "double", "s_drastic", "double a, double b") + " { return " + n + "min(a, b) == 0.0 ? " + n +
       "max(a, b) : 1.0; }\n";
  s += head(c, "double", "s_einstein", "double a, double b") + " { return (a + b) / (1.0 + a * b); }\n";
  s += head(c, "double", "s_hamacher", "double a, double b") +
       " { return a * b == 1.0 ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b); }\n";
  s += head(c, "double", "s_nilpotent_maximum", "double a, double b") + " { return a + b < 1.0 ? " + n +
       "max(a, b) : 1.0; }\n";
  s += head(c, "double", "s_normalized_sum", "double a, double b") + " { return (a + b) / " + n +
       "max(1.0, a + b); }\n";
  s += "\n";
  return s;
}

std::string c_membership(const Context& c, const Membership& mf, std::string_view xv) {
  const std::string x(xv);
  const std::string n = c.name + "_";
  auto fn_call = [&](std::string_view fn, std::initializer_list<double> ps) {
    std::string s = n + "mf_" + str(fn) + "(" + x;
    for (double v : ps) s += ", " + c_double(v);
    return s + ")";
  };
  struct V {
    const Context& c;
    const std::string& x;
    decltype(fn_call)& call;
    std::string operator()(const Triangle& m) const { return call("triangle", {m.a, m.b, m.c}); }
    std::string operator()(const Trapezoid& m) const { return call("trapezoid", {m.a, m.b, m.c, m.d}); }
    std::string operator()(const Rectangle& m) const { return call("rectangle", {m.start, m.end}); }
    std::string operator()(const Gaussian& m) const { return call("gaussian", {m.mean, m.sigma}); }
    std::string operator()(const Gaussian2& m) const { return call("gaussian2", {m.mean1, m.sigma1, m.mean2, m.sigma2}); }
    std::string operator()(const Bell& m) const { return call("bell", {m.center, m.width, m.slope}); }
    std::string operator()(const Sigmoid& m) const { return call("sigmoid", {m.inflection, m.slope}); }
    std::string operator()(const SigmoidDifference& m) const {
      return call("dsigmoid", {m.left, m.rising, m.falling, m.right});
    }
    std::string operator()(const SigmoidProduct& m) const {
      return call("psigmoid", {m.left, m.rising, m.falling, m.right});
    }
    std::string operator()(const SShape& m) const { return call("sshape", {m.start, m.end}); }
    std::string operator()(const ZShape& m) const { return call("zshape", {m.start, m.end}); }
    std::string operator()(const PiShape& m) const {
      return call("pishape", {m.bottom_left, m.top_left, m.top_right, m.bottom_right});
    }
    std::string operator()(const Ramp& m) const { return call("ramp", {m.start, m.end}); }
    std::string operator()(const Cosine& m) const { return call("cosine", {m.center, m.width}); }
    std::string operator()(const Concave& m) const { return call("concave", {m.inflection, m.end}); }
    std::string operator()(const Spike& m) const { return call("spike", {m.center, m.width}); }
    std::string operator()(const Binary& m) const { return call("binary", {m.start, m.direction}); }
    std::string operator()(const Singleton& m) const { return call("singleton", {m.value}); }
    std::string operator()(const PiecewiseLinear& m) const {
      const std::vector<const PiecewiseLinear*> pts = all_points(c.plan);
      for (std::size_t k = 0; k < pts.size(); ++k)
        if (*pts[k] == m) return points_name(c, k) + "(" + x + ")";
      throw Error("cannot generate: a points term that is not one of the engine's");
    }
    std::string operator()(const Linear&) const { return "NAN"; }  // membership() of a Linear term
    std::string operator()(const Function& f) const {
      throw Error("cannot generate: Function term '" + f.formula +
                  "' (a formula evaluated at run time); the C generator admits no Function terms");
    }
  };
  return std::visit(V{c, x, fn_call}, mf);
}

std::string c_hedge(const Context& c, Hedge h, std::string_view mu, bool inverse) {
  const std::string m(mu);
  const std::string n = c.name + "_";
  switch (h.kind()) {
    case Hedge::not_: return "(1.0 - " + m + ")";
    case Hedge::very: return n + (inverse ? "h_somewhat(" : "h_very(") + m + ")";
    case Hedge::somewhat: return n + (inverse ? "h_very(" : "h_somewhat(") + m + ")";
    // The inverse of extremely is seldom's formula, and the inverse of seldom extremely's.
    case Hedge::extremely: return n + (inverse ? "h_seldom(" : "h_extremely(") + m + ")";
    case Hedge::seldom: return n + (inverse ? "h_extremely(" : "h_seldom(") + m + ")";
    case Hedge::any: return "1.0";
    case Hedge::pow_: return "pow(" + m + ", " + c_double(inverse ? 1.0 / h.exponent() : h.exponent()) + ")";
  }
  return m;
}

std::string c_hedged(const Context& c, const std::vector<Hedge>& hedges, std::string_view mu) {
  std::string e(mu);
  for (auto it = hedges.rbegin(); it != hedges.rend(); ++it) e = c_hedge(c, *it, e, false);
  return e;
}

std::string c_tnorm(const Context& c, TNorm t, std::string_view a, std::string_view b) {
  const std::string x(a), y(b);
  switch (t) {
    case TNorm::minimum: return c.name + "_min(" + x + ", " + y + ")";
    case TNorm::product: return "(" + x + " * " + y + ")";
    default: return c.name + "_t_" + str(name(t)) + "(" + x + ", " + y + ")";
  }
}

std::string c_snorm(const Context& c, SNorm s, std::string_view a, std::string_view b) {
  const std::string x(a), y(b);
  switch (s) {
    case SNorm::maximum: return c.name + "_max(" + x + ", " + y + ")";
    case SNorm::unbounded_sum: return "(" + x + " + " + y + ")";
    default: return c.name + "_s_" + str(name(s)) + "(" + x + ", " + y + ")";
  }
}

std::string c_implicate(const Context& c, TNorm t, std::string_view mu, std::string_view degree) {
  if (t == TNorm::einstein) {
    const std::string d(degree);
    return c_tnorm(c, t, mu, "(" + d + " > 1.0 ? 1.0 : " + d + ")");
  }
  return c_tnorm(c, t, mu, degree);
}

std::string c_tsukamoto(const Context& c, const Membership& mf, std::string_view w, double lo, double hi) {
  const std::string n = c.name + "_";
  const std::string ws(w);
  if (const auto* r = std::get_if<Ramp>(&mf)) return n + "tsu_ramp(" + ws + args({c_double(r->start), c_double(r->end)}) + ")";
  if (const auto* g = std::get_if<Sigmoid>(&mf)) {
    return n + "tsu_sigmoid(" + ws + args({c_double(g->inflection), c_double(g->slope), c_double(lo), c_double(hi)}) + ")";
  }
  if (const auto* sh = std::get_if<SShape>(&mf)) return n + "tsu_sshape(" + ws + args({c_double(sh->start), c_double(sh->end)}) + ")";
  if (const auto* zh = std::get_if<ZShape>(&mf)) return n + "tsu_zshape(" + ws + args({c_double(zh->start), c_double(zh->end)}) + ")";
  if (const auto* cv = std::get_if<Concave>(&mf)) {
    return n + "tsu_concave(" + ws + args({c_double(cv->inflection), c_double(cv->end)}) + ")";
  }
  return "NAN";
}

}  // namespace fuzzy::detail::codegen
