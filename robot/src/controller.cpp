#include "robot/controller.hpp"

#include <cmath>

namespace robot {

Feedforward feedforward(const ControlInput& in) noexcept {
  return {in.v_r * std::cos(in.e.phi), in.w_r};  // paper Eq. 8
}

}  // namespace robot
