#include "robot/kanayama.hpp"

#include <cmath>

namespace robot {

ControlOutput KanayamaController::update(const ControlInput& in) noexcept {
  const Feedforward ff = feedforward(in);  // paper Eq. 8 (Kanayama's law contains it)
  ControlOutput out;
  out.v_ff = ff.v;
  out.w_ff = ff.w;
  out.v = ff.v + config_.kx * in.e.x;
  out.w = ff.w + in.v_r * (config_.ky * in.e.y + config_.ktheta * std::sin(in.e.phi));
  return out;
}

}  // namespace robot
