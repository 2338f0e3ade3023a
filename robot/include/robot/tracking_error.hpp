#pragma once
/// \file tracking_error.hpp
/// The tracking error in the robot frame (paper Eq. 4, corrected) and its dynamics (paper Eq. 5).
///
///     robot::TrackingError e = robot::tracking_error({1.1, 0.8, 0.0}, {1.1, 0.9, 1.10715});
///     // e.x == 0, e.y == 0.1 [m], e.phi == 1.10715 [rad]
#include <Eigen/Core>

#include "robot/unicycle.hpp"

namespace robot {

/// e = [e_x, e_y, e_φ]ᵀ: the reference pose seen from the robot.
struct TrackingError {
  double x = 0.0;    ///< along the robot's heading [m]
  double y = 0.0;    ///< to the robot's left [m]
  double phi = 0.0;  ///< heading error, wrapped to [−π, π] [rad]

  Eigen::Vector3d vector() const noexcept { return {x, y, phi}; }
};

/// wrap(a) = atan2(sin a, cos a) ∈ [−π, π].
double wrap_angle(double a) noexcept;

/// T(φ) of paper Eq. 4: world frame to robot frame (a rotation about z by −φ).
Eigen::Matrix3d world_to_robot(double phi) noexcept;

/// e = T(φ)(ζ_r − ζ) with wrapped e_φ. Paper Eq. 4 as corrected in docs/tracking.md
/// ("Tracking error": the left side is ζ_e, not ζ̇_e, and x_r(t) − x(t) replaces x_r(t − x(t))).
TrackingError tracking_error(const Pose& robot, const Pose& reference) noexcept;

/// ė along the plant with input u, disturbance d and reference velocities v_r, w_r (paper Eq. 5
/// with the disturbance terms, docs/tracking.md, "Tracking error"):
/// ė_x = (w + d2) e_y − (v + d1) + v_r cos e_φ,  ė_y = −(w + d2) e_x + v_r sin e_φ,
/// ė_φ = w_r − (w + d2).
Eigen::Vector3d error_rate(const TrackingError& e, const Velocity& u, const Velocity& d, double v_r,
                           double w_r) noexcept;

}  // namespace robot
