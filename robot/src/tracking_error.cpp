#include "robot/tracking_error.hpp"

#include <cmath>

namespace robot {

double wrap_angle(double a) noexcept {
  return std::atan2(std::sin(a), std::cos(a));
}

Eigen::Matrix3d world_to_robot(double phi) noexcept {
  const double c = std::cos(phi), s = std::sin(phi);
  Eigen::Matrix3d t;  // T(φ) of paper Eq. 4
  t << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return t;
}

TrackingError tracking_error(const Pose& robot, const Pose& reference) noexcept {
  // paper Eq. 4, corrected (docs/tracking.md, "Tracking error"): e = T(φ)(ζ_r − ζ), e_φ wrapped
  const Eigen::Vector3d e = world_to_robot(robot[2]) * (reference - robot);
  return {e[0], e[1], wrap_angle(e[2])};
}

Eigen::Vector3d error_rate(const TrackingError& e, const Velocity& u, const Velocity& d, double v_r,
                           double w_r) noexcept {
  // paper Eq. 5 with the input disturbance (docs/tracking.md, "Tracking error")
  const double v = u[0] + d[0], w = u[1] + d[1];
  return {w * e.y - v + v_r * std::cos(e.phi), -w * e.x + v_r * std::sin(e.phi), w_r - w};
}

}  // namespace robot
