#pragma once
/// \file trajectory.hpp
/// Reference trajectories: each gives the planar path and its first two time derivatives, from which
/// the reference pose ζ_r, v_r and w_r follow (paper Eq. 6, corrected).
///
///     robot::Trajectory ref = robot::Lemniscate{};          // the paper's figure eight
///     robot::ReferenceState r = ref.at(0.0);
///     // r.x == 1.1, r.y == 0.9, r.phi == atan2(2, 1), r.v == 0.3278 [m/s], r.w == 0 [rad/s]
#include <Eigen/Core>
#include <filesystem>
#include <string_view>
#include <variant>
#include <vector>

#include "robot/error.hpp"
#include "robot/unicycle.hpp"

namespace robot {

/// Position p(t) = [x, y] of a planar path and its derivatives ṗ, p̈.
struct PathPoint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();    ///< [m]
  Eigen::Vector2d dp = Eigen::Vector2d::Zero();   ///< [m/s]
  Eigen::Vector2d ddp = Eigen::Vector2d::Zero();  ///< [m/s²]
};

/// Reference state at one instant.
struct ReferenceState {
  double x = 0.0;    ///< [m]
  double y = 0.0;    ///< [m]
  double phi = 0.0;  ///< φ_r = atan2(ẏ_r, ẋ_r) [rad], in [−π, π]
  double v = 0.0;    ///< v_r [m/s]
  double w = 0.0;    ///< w_r [rad/s]

  Pose pose() const noexcept { return {x, y, phi}; }
};

/// v_r = √(ẋ_r² + ẏ_r²) (paper Eq. 6), w_r = (ẋ_r ÿ_r − ẏ_r ẍ_r)/(ẋ_r² + ẏ_r²) (paper Eq. 6 as
/// corrected in docs/tracking.md: the printed numerator ẋ_r − ÿ_r ẍ_r is a misprint),
/// φ_r = atan2(ẏ_r, ẋ_r). Forward motion; w_r is 0 where v_r is 0.
ReferenceState reference_from_path(const PathPoint& p) noexcept;

/// Lemniscate of Gerono (docs/tracking.md, "The experiment in one paragraph"):
/// x = cx + ax sin Ωt, y = cy + ay sin 2Ωt, Ω = 2π/period.
struct Lemniscate {
  double center_x = 1.1;     ///< [m]
  double center_y = 0.9;     ///< [m]
  double amplitude_x = 0.7;  ///< [m]
  double amplitude_y = 0.7;  ///< [m]
  double period = 30.0;      ///< one lap [s]

  PathPoint path(double t) const noexcept;
};

/// Circle of `radius` about (center_x, center_y), one lap per |period|, counter-clockwise for
/// period > 0; starts at angle `phase` [rad] on the circle.
struct Circle {
  double center_x = 0.0;  ///< [m]
  double center_y = 0.0;  ///< [m]
  double radius = 1.0;    ///< [m]
  double period = 30.0;   ///< [s]; negative = clockwise
  double phase = 0.0;     ///< [rad]

  PathPoint path(double t) const noexcept;
};

/// Straight line from (x0, y0) along `heading` at constant `speed`.
struct StraightLine {
  double x0 = 0.0;       ///< [m]
  double y0 = 0.0;       ///< [m]
  double heading = 0.0;  ///< [rad]
  double speed = 0.2;    ///< [m/s], > 0

  PathPoint path(double t) const noexcept;
};

/// A C² interpolant through timestamped waypoints: a natural cubic spline in t for x and for y,
/// so that ṗ and p̈ (and so v_r, w_r) exist everywhere. Outside [t_first, t_last] the end cubics
/// are continued.
///
///     auto s = robot::WaypointSpline::from_csv("path.csv");   // lines "t, x, y"
class WaypointSpline {
 public:
  /// @throws ConfigError with fewer than 2 points, sizes that differ, or times that are
  /// not strictly increasing.
  WaypointSpline(std::vector<double> t, std::vector<double> x, std::vector<double> y);

  /// Reads "t, x, y" rows (comma or whitespace separated; '#' comments; one optional header line).
  /// @throws ConfigError naming the file and line of a malformed row.
  static WaypointSpline from_csv(const std::filesystem::path& file);

  PathPoint path(double t) const noexcept;
  double start_time() const noexcept { return t_.front(); }
  double end_time() const noexcept { return t_.back(); }

 private:
  std::vector<double> t_, x_, y_, mx_, my_;  // mx_, my_: second derivatives at the knots
};

/// One of the trajectories above (a value type).
class Trajectory {
 public:
  using Shape = std::variant<Lemniscate, Circle, StraightLine, WaypointSpline>;

  Trajectory(Shape shape) : shape_(std::move(shape)) {}   // NOLINT: implicit on purpose
  Trajectory(Lemniscate s) : shape_(s) {}                 // NOLINT
  Trajectory(Circle s) : shape_(s) {}                     // NOLINT
  Trajectory(StraightLine s) : shape_(s) {}               // NOLINT
  Trajectory(WaypointSpline s) : shape_(std::move(s)) {}  // NOLINT

  PathPoint path(double t) const noexcept;
  ReferenceState at(double t) const noexcept { return reference_from_path(path(t)); }
  const Shape& shape() const noexcept { return shape_; }
  /// "lemniscate", "circle", "line" or "waypoints".
  std::string_view kind() const noexcept;

 private:
  Shape shape_;
};

}  // namespace robot
