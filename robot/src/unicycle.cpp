#include "robot/unicycle.hpp"

#include <cmath>

namespace robot {

Eigen::Matrix<double, 3, 2> input_matrix(double phi) noexcept {
  Eigen::Matrix<double, 3, 2> s;  // paper Eq. 1
  s << std::cos(phi), 0.0, std::sin(phi), 0.0, 0.0, 1.0;
  return s;
}

Pose unicycle_rate(const Pose& q, const Velocity& u, const Velocity& d) noexcept {
  // paper Eq. 1 with an input-channel disturbance: ζ̇ = S(ζ)(u + d) (docs/tracking.md, "Plant")
  return input_matrix(q[2]) * (u + d);
}

Pose rk4_step(const Pose& q, const Velocity& u, const Velocity& d, double dt) noexcept {
  // classical RK4, u + d zero-order held over the step (docs/tracking.md, "Plant")
  const Pose k1 = unicycle_rate(q, u, d);
  const Pose k2 = unicycle_rate(q + 0.5 * dt * k1, u, d);
  const Pose k3 = unicycle_rate(q + 0.5 * dt * k2, u, d);
  const Pose k4 = unicycle_rate(q + dt * k3, u, d);
  return q + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace robot
