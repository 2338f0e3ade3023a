#include "robot/samson.hpp"

#include <cmath>

namespace robot {

double sinc(double x) noexcept {
  return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x;
}

ControlOutput SamsonController::update(const ControlInput& in) noexcept {
  const Feedforward ff = feedforward(in);  // paper Eq. 8
  const double k = 2.0 * config_.zeta * std::sqrt(in.w_r * in.w_r + config_.g * in.v_r * in.v_r);
  ControlOutput out;
  out.v_ff = ff.v;
  out.w_ff = ff.w;
  out.v = ff.v + k * in.e.x;
  out.w = ff.w + config_.g * in.v_r * sinc(in.e.phi) * in.e.y + k * in.e.phi;
  return out;
}

}  // namespace robot
