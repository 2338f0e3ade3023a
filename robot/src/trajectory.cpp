#include "robot/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <fuzzy/error.hpp>
#include <fuzzy/io/file.hpp>
#include <fuzzy/number.hpp>
#include <sstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "robot/error.hpp"

namespace robot {

ReferenceState reference_from_path(const PathPoint& p) noexcept {
  const double dx = p.dp[0], dy = p.dp[1], ddx = p.ddp[0], ddy = p.ddp[1];
  const double speed2 = dx * dx + dy * dy;
  ReferenceState r;
  r.x = p.p[0];
  r.y = p.p[1];
  r.phi = std::atan2(dy, dx);
  r.v = std::sqrt(speed2);  // paper Eq. 6
  // paper Eq. 6 as corrected in docs/tracking.md ("Reference trajectory"): the curvature formula
  r.w = speed2 > 0.0 ? (dx * ddy - dy * ddx) / speed2 : 0.0;
  return r;
}

PathPoint Lemniscate::path(double t) const noexcept {
  const double om = 2.0 * std::numbers::pi / period;
  const double s1 = std::sin(om * t), c1 = std::cos(om * t);
  const double s2 = std::sin(2.0 * om * t), c2 = std::cos(2.0 * om * t);
  PathPoint p;
  p.p = {center_x + amplitude_x * s1, center_y + amplitude_y * s2};
  p.dp = {amplitude_x * om * c1, 2.0 * amplitude_y * om * c2};
  p.ddp = {-amplitude_x * om * om * s1, -4.0 * amplitude_y * om * om * s2};
  return p;
}

PathPoint Circle::path(double t) const noexcept {
  const double om = 2.0 * std::numbers::pi / period;  // signed: negative = clockwise
  const double a = phase + om * t;
  const double c = std::cos(a), s = std::sin(a);
  PathPoint p;
  p.p = {center_x + radius * c, center_y + radius * s};
  p.dp = {-radius * om * s, radius * om * c};
  p.ddp = {-radius * om * om * c, -radius * om * om * s};
  return p;
}

PathPoint StraightLine::path(double t) const noexcept {
  const Eigen::Vector2d dir{std::cos(heading), std::sin(heading)};
  PathPoint p;
  p.p = Eigen::Vector2d{x0, y0} + speed * t * dir;
  p.dp = speed * dir;
  p.ddp = Eigen::Vector2d::Zero();
  return p;
}

namespace {

// Second derivatives of the natural cubic spline through (t, y) (tridiagonal solve, Thomas).
std::vector<double> natural_spline_moments(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  std::vector<double> diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    diag[i] = (h0 + h1) / 3.0;
    upper[i] = h1 / 6.0;
    rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
  }
  // forward elimination on rows 1..n-2 (lower coefficient of row i is h_{i-1}/6)
  for (std::size_t i = 2; i + 1 < n; ++i) {
    const double lower = (t[i] - t[i - 1]) / 6.0;
    const double f = lower / diag[i - 1];
    diag[i] -= f * upper[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
    if (i == 1) break;
  }
  return m;
}

}  // namespace

WaypointSpline::WaypointSpline(std::vector<double> t, std::vector<double> x, std::vector<double> y)
    : t_(std::move(t)), x_(std::move(x)), y_(std::move(y)) {
  if (t_.size() < 2) throw ConfigError("waypoint trajectory: need at least 2 waypoints");
  if (x_.size() != t_.size() || y_.size() != t_.size())
    throw ConfigError("waypoint trajectory: t, x, y have different lengths");
  for (std::size_t i = 1; i < t_.size(); ++i)
    if (!(t_[i] > t_[i - 1]))
      throw ConfigError("waypoint trajectory: times must be strictly increasing (t[" + std::to_string(i) +
                        "] = " + std::to_string(t_[i]) + ")");
  mx_ = natural_spline_moments(t_, x_);
  my_ = natural_spline_moments(t_, y_);
}

PathPoint WaypointSpline::path(double t) const noexcept {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t i = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
  i = std::min(i, t_.size() - 2);
  const double h = t_[i + 1] - t_[i];
  const double b = (t - t_[i]) / h, a = 1.0 - b;
  auto eval = [&](const std::vector<double>& y, const std::vector<double>& m, double& s, double& ds,
                  double& dds) {
    s = a * y[i] + b * y[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0;
    ds = (y[i + 1] - y[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m[i] +
         (3.0 * b * b - 1.0) / 6.0 * h * m[i + 1];
    dds = a * m[i] + b * m[i + 1];
  };
  PathPoint p;
  eval(x_, mx_, p.p[0], p.dp[0], p.ddp[0]);
  eval(y_, my_, p.p[1], p.dp[1], p.ddp[1]);
  return p;
}

WaypointSpline WaypointSpline::from_csv(const std::filesystem::path& file) {
  std::istringstream in(as_config_error([&] { return fuzzy::read_text_file(file, "waypoint file"); }));
  std::vector<double> t, x, y;
  std::string line;
  int number = 0;
  bool seen_data = false;
  while (std::getline(in, line)) {
    ++number;
    std::string body = line.substr(0, line.find('#'));
    std::replace(body.begin(), body.end(), ',', ' ');
    std::replace(body.begin(), body.end(), '\t', ' ');
    std::replace(body.begin(), body.end(), '\r', ' ');
    std::vector<double> fields;
    bool numeric = true;
    int bad_column = 0;
    std::string too_big;  // the first number beyond a double's range
    std::size_t pos = 0;
    while (pos < body.size()) {
      pos = body.find_first_not_of(' ', pos);
      if (pos == std::string::npos) break;
      const std::size_t end = std::min(body.find(' ', pos), body.size());
      double v = 0.0;
      const std::string_view word(body.data() + pos, end - pos);
      const fuzzy::NumberText read = fuzzy::read_number(word, v);
      if (read != fuzzy::NumberText::ok || !std::isfinite(v)) {
        if (numeric) {
          bad_column = static_cast<int>(pos) + 1;
          if (read == fuzzy::NumberText::out_of_range) too_big = word;
        }
        numeric = false;
      }
      fields.push_back(v);
      pos = end;
    }
    if (fields.empty()) continue;
    if (!numeric && too_big.empty() && !seen_data && t.empty()) {  // one header line is allowed
      seen_data = true;
      continue;
    }
    seen_data = true;
    const fuzzy::SourceLocation where{file.string(), number, numeric ? 1 : bad_column, line};
    if (!too_big.empty()) throw ConfigError(fuzzy::out_of_range_message(too_big), where);
    if (!numeric) throw ConfigError("expected numbers 't, x, y'", where);
    if (fields.size() != 3)
      throw ConfigError("expected 3 values 't, x, y', found " + std::to_string(fields.size()), where);
    if (!t.empty() && !(fields[0] > t.back()))
      throw ConfigError("times must increase strictly (previous t = " + std::to_string(t.back()) + ")",
                        where);
    t.push_back(fields[0]);
    x.push_back(fields[1]);
    y.push_back(fields[2]);
  }
  if (t.size() < 2)
    throw ConfigError("need at least 2 waypoints, found " + std::to_string(t.size()),
                      {file.string(), 0, 0, {}});
  return WaypointSpline(std::move(t), std::move(x), std::move(y));
}

PathPoint Trajectory::path(double t) const noexcept {
  // get_if, not std::visit: visit may throw bad_variant_access, which a noexcept function must not
  if (const auto* s = std::get_if<Lemniscate>(&shape_)) return s->path(t);
  if (const auto* s = std::get_if<Circle>(&shape_)) return s->path(t);
  if (const auto* s = std::get_if<StraightLine>(&shape_)) return s->path(t);
  return std::get_if<WaypointSpline>(&shape_)->path(t);
}

std::string_view Trajectory::kind() const noexcept {
  switch (shape_.index()) {
    case 0:
      return "lemniscate";
    case 1:
      return "circle";
    case 2:
      return "line";
    default:
      return "waypoints";
  }
}

}  // namespace robot
