#pragma once
/// \file kanayama.hpp
/// Kanayama, Kimura, Miyazaki, Noguchi, "A stable tracking control method for an autonomous mobile
/// robot", ICRA 1990: v = v_r cos e_φ + K_x e_x, w = w_r + v_r (K_y e_y + K_θ sin e_φ).
///
///     robot::KanayamaController c{{.kx = 10, .ky = 64, .ktheta = 16}};
#include "robot/controller.hpp"

namespace robot {

struct KanayamaConfig {
  double kx = 10.0;      ///< [1/s]
  double ky = 64.0;      ///< [1/m²]
  double ktheta = 16.0;  ///< [1/m] (2√K_y: critical damping)
};

class KanayamaController final : public TrackingController {
 public:
  explicit KanayamaController(const KanayamaConfig& config) noexcept : config_(config) {}
  ControlOutput update(const ControlInput& in) noexcept override;
  void reset() noexcept override {}

 private:
  KanayamaConfig config_;
};

}  // namespace robot
