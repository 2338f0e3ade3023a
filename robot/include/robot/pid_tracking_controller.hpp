#pragma once
/// \file pid_tracking_controller.hpp
/// Feedforward (paper Eq. 8) plus PID feedback per channel (paper Eqs. 9-13), with the channels
/// mapped onto the two inputs as v_fb = x_PID(e_x), w_fb = y_PID(e_y) + φ_PID(e_φ) (docs/tracking.md,
/// "Mapping three channels onto (v, w)"). With FixedGainScheduler in every channel this is the plain
/// PID; with FuzzyGainScheduler it is the paper's F-PID (9 inferences per step).
///
///     robot::PidTrackingController c{config, {robot::FixedGainScheduler{{2.0 / 3, 0.5, 0.5}}, ...}};
///     robot::ControlOutput u = c.update({e, v_r, w_r});
#include <array>

#include "robot/controller.hpp"
#include "robot/gain_scheduler.hpp"
#include "robot/pid_channel.hpp"

namespace robot {

struct PidTrackingConfig {
  /// Channels x (→ v), y (→ w), φ (→ w); defaults: rules/scenarios/paper.ini.
  std::array<PidChannelConfig, 3> channels{PidChannelConfig{6.0, 8.0, 0.1, 0.10, 0.20, 0.10},
                                           PidChannelConfig{67.5, 62.5, 1.0, 0.10, 0.20, 0.10},
                                           PidChannelConfig{7.875, 0.4, 0.1, 1.00, 2.00, 0.50}};
  double step = 0.01;            ///< control period Ts [s]
  double derivative_tau = 0.05;  ///< derivative filter time constant τ [s]
};

class PidTrackingController final : public TrackingController {
 public:
  PidTrackingController(const PidTrackingConfig& config, std::array<GainScheduler, 3> schedulers);

  ControlOutput update(const ControlInput& in) noexcept override;
  void reset() noexcept override;
  bool reports_gain_factors() const noexcept override { return true; }

  const PidChannel& channel(Channel c) const noexcept { return channels_[static_cast<int>(c)]; }

 private:
  std::array<PidChannel, 3> channels_;
  std::array<GainScheduler, 3> schedulers_;
};

}  // namespace robot
