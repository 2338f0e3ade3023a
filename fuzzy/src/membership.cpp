#include "fuzzy/membership.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "fuzzy/error.hpp"
#include "text.hpp"

namespace fuzzy {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Comparisons with fuzzylite's absolute tolerance (eps = 0: plain comparisons).
struct Cmp {
  double eps;
  bool eq(double a, double b) const noexcept { return a == b || std::fabs(a - b) < eps; }
  bool lt(double a, double b) const noexcept { return !eq(a, b) && a < b; }
  bool le(double a, double b) const noexcept { return eq(a, b) || a < b; }
  bool gt(double a, double b) const noexcept { return !eq(a, b) && a > b; }
  bool ge(double a, double b) const noexcept { return eq(a, b) || a > b; }
};

double sigmoid(double x, double inflection, double slope) noexcept {
  return 1.0 / (1.0 + std::exp(-slope * (x - inflection)));
}

double s_shape(double x, double start, double end, Cmp c) noexcept {
  if (c.le(x, start)) return 0.0;
  if (c.le(x, 0.5 * (start + end))) {
    const double t = (x - start) / (end - start);
    return 2.0 * t * t;
  }
  if (c.lt(x, end)) {
    const double t = (x - end) / (end - start);
    return 1.0 - 2.0 * t * t;
  }
  return 1.0;
}

double z_shape(double x, double start, double end, Cmp c) noexcept {
  if (c.le(x, start)) return 1.0;
  if (c.le(x, 0.5 * (start + end))) {
    const double t = (x - start) / (end - start);
    return 1.0 - 2.0 * t * t;
  }
  if (c.lt(x, end)) {
    const double t = (x - end) / (end - start);
    return 2.0 * t * t;
  }
  return 0.0;
}

struct Evaluator {
  double x;
  Cmp c;

  double operator()(const Triangle& m) const noexcept {
    if (c.lt(x, m.a) || c.gt(x, m.c)) return 0.0;
    if (c.eq(x, m.b)) return 1.0;
    if (c.lt(x, m.b)) return m.a == -inf ? 1.0 : (x - m.a) / (m.b - m.a);
    return m.c == inf ? 1.0 : (m.c - x) / (m.c - m.b);
  }
  double operator()(const Trapezoid& m) const noexcept {
    if (c.lt(x, m.a) || c.gt(x, m.d)) return 0.0;
    if (c.lt(x, m.b)) return m.a == -inf ? 1.0 : std::min(1.0, (x - m.a) / (m.b - m.a));
    if (c.le(x, m.c)) return 1.0;
    if (c.lt(x, m.d)) return m.d == inf ? 1.0 : (m.d - x) / (m.d - m.c);
    return m.d == inf ? 1.0 : 0.0;
  }
  double operator()(const Rectangle& m) const noexcept {
    return c.ge(x, m.start) && c.le(x, m.end) ? 1.0 : 0.0;
  }
  double operator()(const Gaussian& m) const noexcept {
    const double t = x - m.mean;
    return std::exp(-(t * t) / (2.0 * m.sigma * m.sigma));
  }
  double operator()(const Gaussian2& m) const noexcept {
    double a = 1.0, b = 1.0;
    if (x < m.mean1) {
      const double t = x - m.mean1;
      a = std::exp(-(t * t) / (2.0 * m.sigma1 * m.sigma1));
    }
    if (x > m.mean2) {
      const double t = x - m.mean2;
      b = std::exp(-(t * t) / (2.0 * m.sigma2 * m.sigma2));
    }
    return a * b;
  }
  double operator()(const Bell& m) const noexcept {
    return 1.0 / (1.0 + std::pow(std::fabs((x - m.center) / m.width), 2.0 * m.slope));
  }
  double operator()(const Sigmoid& m) const noexcept { return sigmoid(x, m.inflection, m.slope); }
  double operator()(const SigmoidDifference& m) const noexcept {
    return std::fabs(sigmoid(x, m.left, m.rising) - sigmoid(x, m.right, m.falling));
  }
  double operator()(const SigmoidProduct& m) const noexcept {
    return sigmoid(x, m.left, m.rising) * sigmoid(x, m.right, m.falling);
  }
  double operator()(const SShape& m) const noexcept { return s_shape(x, m.start, m.end, c); }
  double operator()(const ZShape& m) const noexcept { return z_shape(x, m.start, m.end, c); }
  double operator()(const PiShape& m) const noexcept {
    return s_shape(x, m.bottom_left, m.top_left, c) * z_shape(x, m.top_right, m.bottom_right, c);
  }
  double operator()(const Ramp& m) const noexcept {
    if (c.eq(m.start, m.end)) return 0.0;
    if (m.start < m.end) {
      if (c.le(x, m.start)) return 0.0;
      if (c.ge(x, m.end)) return 1.0;
      return (x - m.start) / (m.end - m.start);
    }
    if (c.ge(x, m.start)) return 0.0;
    if (c.le(x, m.end)) return 1.0;
    return (m.start - x) / (m.start - m.end);
  }
  double operator()(const Cosine& m) const noexcept {
    if (c.lt(x, m.center - 0.5 * m.width) || c.gt(x, m.center + 0.5 * m.width)) return 0.0;
    return 0.5 * (1.0 + std::cos(2.0 / m.width * std::numbers::pi * (x - m.center)));
  }
  double operator()(const Concave& m) const noexcept {
    if (c.le(m.inflection, m.end)) {
      if (c.lt(x, m.end)) return (m.end - m.inflection) / (2.0 * m.end - m.inflection - x);
    } else if (c.gt(x, m.end)) {
      return (m.inflection - m.end) / (m.inflection - 2.0 * m.end + x);
    }
    return 1.0;
  }
  double operator()(const Spike& m) const noexcept {
    return std::exp(-std::fabs(10.0 / m.width * (x - m.center)));
  }
  double operator()(const Binary& m) const noexcept {
    if (m.direction > m.start && c.ge(x, m.start)) return 1.0;
    if (m.direction < m.start && c.le(x, m.start)) return 1.0;
    return 0.0;
  }
  double operator()(const PiecewiseLinear& m) const noexcept {
    const auto& p = m.points;
    if (p.empty()) return 0.0;
    if (c.le(x, p.front().first)) return p.front().second;
    if (c.ge(x, p.back().first)) return p.back().second;
    // first point with p.x > x
    auto it = std::upper_bound(p.begin(), p.end(), x,
                               [](double v, const std::pair<double, double>& q) { return v < q.first; });
    const auto& hi = *it;
    const auto& lo = *(it - 1);
    if (hi.first == lo.first) return hi.second;
    return lo.second + (hi.second - lo.second) * (x - lo.first) / (hi.first - lo.first);
  }
  double operator()(const Singleton& m) const noexcept { return c.eq(x, m.value) ? 1.0 : 0.0; }
  // Engine-evaluated terms: their value depends on the engine's variables.
  double operator()(const Linear&) const noexcept { return std::numeric_limits<double>::quiet_NaN(); }
  double operator()(const Function&) const noexcept { return std::numeric_limits<double>::quiet_NaN(); }
};

[[noreturn]] void fail(std::string_view type, const std::string& what) {
  throw Error("membership function '" + std::string(type) + "': " + what);
}

void need_count(std::string_view type, std::span<const double> p, std::size_t n, const char* names) {
  if (p.size() != n) {
    fail(type, "expected " + std::to_string(n) + " parameters (" + names + "), got " +
                   std::to_string(p.size()));
  }
}

void need_finite(std::string_view type, std::span<const double> p, std::size_t from = 0) {
  for (std::size_t i = from; i < p.size(); ++i) {
    if (std::isnan(p[i])) fail(type, "parameter " + std::to_string(i + 1) + " is NaN");
  }
}


std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

double membership(const Membership& mf, double x, double eps) noexcept {
  if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
  return std::visit(Evaluator{x, Cmp{eps}}, mf);
}

Membership make_membership(std::string_view type_in, std::span<const double> p) {
  const std::string type = detail::lowercase(type_in);
  need_finite(type, p);
  auto ordered = [&](std::initializer_list<double> v, const char* what) {
    if (!std::is_sorted(v.begin(), v.end())) fail(type, std::string("parameters must satisfy ") + what);
  };
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0)) fail(type, std::string(name) + " must be > 0, got " + num(v));
  };
  if (type == "triangle" || type == "trimf") {
    need_count(type, p, 3, "a b c");
    ordered({p[0], p[1], p[2]}, "a <= b <= c");
    if (!(p[0] < p[2])) fail(type, "a < c required (the triangle is empty)");
    return Triangle{p[0], p[1], p[2]};
  }
  if (type == "trapezoid" || type == "trapmf") {
    need_count(type, p, 4, "a b c d");
    ordered({p[0], p[1], p[2], p[3]}, "a <= b <= c <= d");
    if (!(p[0] < p[3])) fail(type, "a < d required (the trapezoid is empty)");
    return Trapezoid{p[0], p[1], p[2], p[3]};
  }
  if (type == "rectangle") {
    need_count(type, p, 2, "start end");
    if (!(p[0] <= p[1])) fail(type, "start <= end required");
    return Rectangle{p[0], p[1]};
  }
  if (type == "gaussian") {
    need_count(type, p, 2, "mean sigma");
    positive(p[1], "sigma");
    return Gaussian{p[0], p[1]};
  }
  if (type == "gaussmf") {
    need_count(type, p, 2, "sigma mean");
    positive(p[0], "sigma");
    return Gaussian{p[1], p[0]};
  }
  if (type == "gaussian2") {
    need_count(type, p, 4, "mean1 sigma1 mean2 sigma2");
    positive(p[1], "sigma1");
    positive(p[3], "sigma2");
    return Gaussian2{p[0], p[1], p[2], p[3]};
  }
  if (type == "gauss2mf") {
    need_count(type, p, 4, "sigma1 mean1 sigma2 mean2");
    positive(p[0], "sigma1");
    positive(p[2], "sigma2");
    return Gaussian2{p[1], p[0], p[3], p[2]};
  }
  if (type == "bell") {
    need_count(type, p, 3, "center width slope");
    if (p[1] == 0.0) fail(type, "width must not be 0");
    return Bell{p[0], p[1], p[2]};
  }
  if (type == "gbellmf") {
    need_count(type, p, 3, "a b c");
    if (p[0] == 0.0) fail(type, "a (width) must not be 0");
    return Bell{p[2], p[0], p[1]};
  }
  if (type == "sigmoid") {
    need_count(type, p, 2, "inflection slope");
    return Sigmoid{p[0], p[1]};
  }
  if (type == "sigmf") {
    need_count(type, p, 2, "a c");
    return Sigmoid{p[1], p[0]};
  }
  if (type == "dsigmoid" || type == "psigmoid") {
    need_count(type, p, 4, "left rising falling right");
    if (type == "dsigmoid") return SigmoidDifference{p[0], p[1], p[2], p[3]};
    return SigmoidProduct{p[0], p[1], p[2], p[3]};
  }
  if (type == "dsigmf" || type == "psigmf") {
    need_count(type, p, 4, "a1 c1 a2 c2");
    if (type == "dsigmf") return SigmoidDifference{p[1], p[0], p[2], p[3]};
    return SigmoidProduct{p[1], p[0], p[2], p[3]};
  }
  if (type == "sshape" || type == "smf" || type == "zshape" || type == "zmf") {
    need_count(type, p, 2, "start end");
    if (!(p[0] < p[1])) fail(type, "start < end required");
    if (type == "sshape" || type == "smf") return SShape{p[0], p[1]};
    return ZShape{p[0], p[1]};
  }
  if (type == "pishape" || type == "pimf") {
    need_count(type, p, 4, "bottom_left top_left top_right bottom_right");
    ordered({p[0], p[1], p[2], p[3]}, "a <= b <= c <= d");
    if (!(p[0] < p[1]) || !(p[2] < p[3])) fail(type, "a < b and c < d required");
    return PiShape{p[0], p[1], p[2], p[3]};
  }
  if (type == "ramp") {
    need_count(type, p, 2, "start end");
    if (p[0] == p[1]) fail(type, "start and end must differ");
    return Ramp{p[0], p[1]};
  }
  if (type == "cosine") {
    need_count(type, p, 2, "center width");
    positive(p[1], "width");
    return Cosine{p[0], p[1]};
  }
  if (type == "concave") {
    need_count(type, p, 2, "inflection end");
    if (p[0] == p[1]) fail(type, "inflection and end must differ");
    return Concave{p[0], p[1]};
  }
  if (type == "spike") {
    need_count(type, p, 2, "center width");
    positive(p[1], "width");
    return Spike{p[0], p[1]};
  }
  if (type == "binary") {
    need_count(type, p, 2, "start direction");
    if (p[0] == p[1]) fail(type, "direction must differ from start (use inf or -inf)");
    return Binary{p[0], p[1]};
  }
  if (type == "points" || type == "discrete" || type == "piecewise_linear") {
    if (p.size() < 4 || p.size() % 2 != 0) {
      fail(type, "expected pairs x y (at least two points), got " + std::to_string(p.size()) +
                     " numbers");
    }
    PiecewiseLinear pl;
    for (std::size_t i = 0; i < p.size(); i += 2) {
      if (!std::isfinite(p[i])) fail(type, "x of point " + std::to_string(i / 2 + 1) + " is not finite");
      if (p[i + 1] < 0.0 || p[i + 1] > 1.0) {
        fail(type, "y of point " + std::to_string(i / 2 + 1) + " must be in [0, 1], got " + num(p[i + 1]));
      }
      if (!pl.points.empty() && p[i] < pl.points.back().first) {
        fail(type, "x of the points must be non-decreasing (point " + std::to_string(i / 2 + 1) + ")");
      }
      pl.points.emplace_back(p[i], p[i + 1]);
    }
    return pl;
  }
  if (type == "linear") {
    if (p.empty()) fail(type, "expected coefficients c1 ... cn c0");
    for (double v : p)
      if (!std::isfinite(v)) fail(type, "coefficients must be finite, got " + num(v));
    return Linear{std::vector<double>(p.begin(), p.end())};
  }
  if (type == "singleton" || type == "constant") {
    need_count(type, p, 1, "value");
    if (!std::isfinite(p[0])) fail(type, "value must be finite");
    return Singleton{p[0]};
  }
  const auto& known = membership_type_names();
  throw Error("unknown membership function type '" + std::string(type_in) + "'" +
              suggest(type_in, known));
}

std::span<const std::string> membership_type_names() {
  static const std::array<std::string, 33> names = {
      "triangle", "trapezoid", "rectangle", "gaussian", "gaussian2", "bell",     "sigmoid",
      "dsigmoid", "psigmoid",  "sshape",    "zshape",   "pishape",   "ramp",     "cosine",
      "concave",  "spike",     "binary",    "points",   "singleton", "trimf",    "trapmf",
      "gaussmf",  "gauss2mf",  "gbellmf",   "sigmf",    "dsigmf",    "psigmf",   "smf",
      "zmf",      "pimf",      "discrete",  "constant",  "linear"};
  return names;
}

std::string_view type_name(const Membership& mf) noexcept {
  static constexpr std::array<std::string_view, std::variant_size_v<Membership>> names = {
      "triangle", "trapezoid", "rectangle", "gaussian", "gaussian2", "bell",   "sigmoid",
      "dsigmoid", "psigmoid",  "sshape",    "zshape",   "pishape",   "ramp",   "cosine",
      "concave",  "spike",     "binary",    "points",   "singleton", "linear", "function"};
  return names[mf.index()];
}

std::vector<double> parameters(const Membership& mf) {
  struct V {
    std::vector<double> operator()(const Triangle& m) const { return {m.a, m.b, m.c}; }
    std::vector<double> operator()(const Trapezoid& m) const { return {m.a, m.b, m.c, m.d}; }
    std::vector<double> operator()(const Rectangle& m) const { return {m.start, m.end}; }
    std::vector<double> operator()(const Gaussian& m) const { return {m.mean, m.sigma}; }
    std::vector<double> operator()(const Gaussian2& m) const { return {m.mean1, m.sigma1, m.mean2, m.sigma2}; }
    std::vector<double> operator()(const Bell& m) const { return {m.center, m.width, m.slope}; }
    std::vector<double> operator()(const Sigmoid& m) const { return {m.inflection, m.slope}; }
    std::vector<double> operator()(const SigmoidDifference& m) const { return {m.left, m.rising, m.falling, m.right}; }
    std::vector<double> operator()(const SigmoidProduct& m) const { return {m.left, m.rising, m.falling, m.right}; }
    std::vector<double> operator()(const SShape& m) const { return {m.start, m.end}; }
    std::vector<double> operator()(const ZShape& m) const { return {m.start, m.end}; }
    std::vector<double> operator()(const PiShape& m) const { return {m.bottom_left, m.top_left, m.top_right, m.bottom_right}; }
    std::vector<double> operator()(const Ramp& m) const { return {m.start, m.end}; }
    std::vector<double> operator()(const Cosine& m) const { return {m.center, m.width}; }
    std::vector<double> operator()(const Concave& m) const { return {m.inflection, m.end}; }
    std::vector<double> operator()(const Spike& m) const { return {m.center, m.width}; }
    std::vector<double> operator()(const Binary& m) const { return {m.start, m.direction}; }
    std::vector<double> operator()(const PiecewiseLinear& m) const {
      std::vector<double> out;
      for (const auto& [x, y] : m.points) {
        out.push_back(x);
        out.push_back(y);
      }
      return out;
    }
    std::vector<double> operator()(const Singleton& m) const { return {m.value}; }
    std::vector<double> operator()(const Linear& m) const { return m.coefficients; }
    std::vector<double> operator()(const Function&) const { return {}; }
  };
  return std::visit(V{}, mf);
}

bool is_piecewise_linear(const Membership& mf) noexcept {
  return std::holds_alternative<Triangle>(mf) || std::holds_alternative<Trapezoid>(mf) ||
         std::holds_alternative<Rectangle>(mf) || std::holds_alternative<Ramp>(mf) ||
         std::holds_alternative<PiecewiseLinear>(mf) || std::holds_alternative<Binary>(mf);
}

std::vector<double> vertices(const Membership& mf) {
  std::vector<double> v;
  if (const auto* t = std::get_if<Triangle>(&mf)) v = {t->a, t->b, t->c};
  else if (const auto* z = std::get_if<Trapezoid>(&mf)) v = {z->a, z->b, z->c, z->d};
  else if (const auto* r = std::get_if<Rectangle>(&mf)) v = {r->start, r->end};
  else if (const auto* ra = std::get_if<Ramp>(&mf)) v = {std::min(ra->start, ra->end), std::max(ra->start, ra->end)};
  else if (const auto* b = std::get_if<Binary>(&mf)) v = {b->start};
  else if (const auto* pl = std::get_if<PiecewiseLinear>(&mf)) {
    for (const auto& pt : pl->points) v.push_back(pt.first);
  }
  std::erase_if(v, [](double d) { return !std::isfinite(d); });
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

namespace {
struct SupportVisitor {
  std::pair<double, double> operator()(const Triangle& m) const { return {m.a, m.c}; }
  std::pair<double, double> operator()(const Trapezoid& m) const { return {m.a, m.d}; }
  std::pair<double, double> operator()(const Rectangle& m) const { return {m.start, m.end}; }
  std::pair<double, double> operator()(const Ramp& m) const {
    return m.start < m.end ? std::pair{m.start, inf} : std::pair{-inf, m.start};
  }
  std::pair<double, double> operator()(const SShape& m) const { return {m.start, inf}; }
  std::pair<double, double> operator()(const ZShape& m) const { return {-inf, m.end}; }
  std::pair<double, double> operator()(const PiShape& m) const { return {m.bottom_left, m.bottom_right}; }
  std::pair<double, double> operator()(const Cosine& m) const {
    return {m.center - 0.5 * m.width, m.center + 0.5 * m.width};
  }
  std::pair<double, double> operator()(const Binary& m) const {
    return m.direction > m.start ? std::pair{m.start, inf} : std::pair{-inf, m.start};
  }
  std::pair<double, double> operator()(const PiecewiseLinear& m) const {
    const auto& p = m.points;
    double lo = p.front().second > 0 ? -inf : p.front().first;
    double hi = p.back().second > 0 ? inf : p.back().first;
    for (std::size_t i = 0; i + 1 < p.size() && lo != -inf; ++i) {
      if (p[i + 1].second > 0) break;
      lo = p[i + 1].first;
    }
    for (std::size_t i = p.size() - 1; i > 0 && hi != inf; --i) {
      if (p[i - 1].second > 0) break;
      hi = p[i - 1].first;
    }
    return {lo, hi};
  }
  std::pair<double, double> operator()(const Singleton& m) const { return {m.value, m.value}; }
  std::pair<double, double> operator()(const auto&) const { return {-inf, inf}; }
};
}  // namespace

std::pair<double, double> support(const Membership& mf) noexcept {
  return std::visit(SupportVisitor{}, mf);
}

bool is_monotonic(const Membership& mf) noexcept {
  return std::holds_alternative<Ramp>(mf) || std::holds_alternative<Sigmoid>(mf) ||
         std::holds_alternative<SShape>(mf) || std::holds_alternative<ZShape>(mf) ||
         std::holds_alternative<Concave>(mf);
}

namespace {
// fuzzylite's: w within eps of 1 (0) is the end of the range the sigmoid rises to (from); else the
// inverse, wherever it falls.
double sigmoid_inverse(const Sigmoid& g, double w, double lo, double hi, double eps) noexcept {
  if (w == 1.0 || std::fabs(w - 1.0) < eps) return g.slope >= 0.0 ? hi : lo;
  if (w == 0.0 || std::fabs(w) < eps) return g.slope >= 0.0 ? lo : hi;
  return g.inflection + std::log(1.0 / w - 1.0) / -g.slope;
}
}  // namespace

double tsukamoto(const Membership& mf, double w, double lo, double hi) noexcept {
  if (const auto* r = std::get_if<Ramp>(&mf)) return (r->end - r->start) * w + r->start;
  // A sigmoid never reaches 0 or 1: its inverse is kept inside the output range.
  if (const auto* g = std::get_if<Sigmoid>(&mf)) return std::clamp(sigmoid_inverse(*g, w, lo, hi, 0.0), lo, hi);
  if (const auto* sh = std::get_if<SShape>(&mf)) {
    const double d = sh->end - sh->start;
    return w <= 0.5 ? sh->start + d * std::sqrt(0.5 * w) : sh->end - d * std::sqrt(0.5 * (1.0 - w));
  }
  if (const auto* zh = std::get_if<ZShape>(&mf)) {
    const double d = zh->end - zh->start;
    return w >= 0.5 ? zh->start + d * std::sqrt(0.5 * (1.0 - w)) : zh->end - d * std::sqrt(0.5 * w);
  }
  if (const auto* c = std::get_if<Concave>(&mf)) {
    return 2.0 * c->end - c->inflection + (c->inflection - c->end) / w;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double tsukamoto_fuzzylite(const Membership& mf, double w, double lo, double hi) noexcept {
  const double eps = 1e-6;  // fuzzylite's comparisons in membership()
  if (const auto* sh = std::get_if<SShape>(&mf)) {
    const double d = sh->end - sh->start;
    const double a = sh->start + std::sqrt(0.5 * w * d * d);
    const double b = sh->end + std::sqrt(-0.5 * (w - 1.0) * d * d);
    return std::fabs(w - membership(mf, a, eps)) < std::fabs(w - membership(mf, b, eps)) ? a : b;
  }
  if (const auto* zh = std::get_if<ZShape>(&mf)) {
    const double d = zh->end - zh->start;
    const double a = zh->start + std::sqrt(-0.5 * (w - 1.0) * d * d);
    const double b = zh->end + std::sqrt(0.5 * w * d * d);
    return std::fabs(w - membership(mf, a, eps)) < std::fabs(w - membership(mf, b, eps)) ? a : b;
  }
  if (const auto* c = std::get_if<Concave>(&mf)) {
    return (c->inflection - c->end) / membership(mf, w, eps) + 2.0 * c->end - c->inflection;
  }
  if (const auto* g = std::get_if<Sigmoid>(&mf)) return sigmoid_inverse(*g, w, lo, hi, eps);
  return tsukamoto(mf, w, lo, hi);
}

}  // namespace fuzzy
