#pragma once
/// \file samson.hpp
/// Samson / Canudas de Wit nonlinear tracking law as coded in Klančar et al., Wheeled Mobile
/// Robotics (2017), example_tracking_nonlinear_control.m (the same law as WPILib's Ramsete):
/// K_x = K_φ = 2ζ√(w_r² + g v_r²), K_y = g,
/// v = v_r cos e_φ + K_x e_x,  w = w_r + K_y v_r sinc(e_φ) e_y + K_φ e_φ.
///
///     robot::SamsonController c{{.zeta = 0.9, .g = 85}};
#include "robot/controller.hpp"

namespace robot {

struct SamsonConfig {
  double zeta = 0.9;  ///< damping ζ [-]
  double g = 85.0;    ///< gain g [1/m²]
};

class SamsonController final : public TrackingController {
 public:
  explicit SamsonController(const SamsonConfig& config) noexcept : config_(config) {}
  ControlOutput update(const ControlInput& in) noexcept override;
  void reset() noexcept override {}

 private:
  SamsonConfig config_;
};

/// sin(x)/x, 1 at 0.
double sinc(double x) noexcept;

}  // namespace robot
