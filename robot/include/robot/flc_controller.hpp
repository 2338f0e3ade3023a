#pragma once
/// \file flc_controller.hpp
/// The "conventional fuzzy logic controller" the paper compares against, made precise in
/// docs/tracking.md ("The FLC baseline"): a Mamdani fuzzy PD per channel, the same feedforward and
/// channel mapping as the F-PID, no integral action:
/// v_fb = U_x·FLC(E_x, DE_x), w_fb = U_y·FLC(E_y, DE_y) + U_φ·FLC(E_φ, DE_φ).
///
///     robot::FuzzyPdController c{robot::FlcConfig{}, fuzzy::load_engine("rules/paper/flc.ini")};
#include <array>
#include <fuzzy/engine.hpp>
#include <vector>

#include "robot/controller.hpp"
#include "robot/error.hpp"
#include "robot/pid_channel.hpp"

namespace robot {

struct FlcChannelConfig {
  double gain = 1.0;    ///< output scale U [m/s or rad/s]
  double e_max = 1.0;   ///< E = clamp(e/e_max, ±1)
  double de_max = 1.0;  ///< DE = clamp(D/de_max, ±1)
};

struct FlcConfig {
  /// Channels x, y, φ; defaults of docs/tracking.md, "The FLC baseline".
  std::array<FlcChannelConfig, 3> channels{FlcChannelConfig{0.27, 0.10, 8.0},
                                           FlcChannelConfig{3.0, 0.10, 9.0},
                                           FlcChannelConfig{3.5, 1.00, 105.0}};
  double step = 0.01;            ///< Ts [s]
  double derivative_tau = 0.05;  ///< τ of the derivative filter [s]
};

class FuzzyPdController final : public TrackingController {
 public:
  /// `engine`: inputs `e`, `de`, one output (named `u`, or the only one).
  /// @throws ConfigError when the engine does not have that shape.
  FuzzyPdController(const FlcConfig& config, const fuzzy::Engine& engine);

  ControlOutput update(const ControlInput& in) noexcept override;
  void reset() noexcept override;

 private:
  double channel_output(int c, double e) noexcept;

  FlcConfig config_;
  fuzzy::Engine engine_;
  std::array<fuzzy::Workspace, 3> workspaces_;
  std::array<DerivativeFilter, 3> derivatives_;
  std::size_t e_index_, de_index_, output_index_;
  std::vector<double> in_, out_;
};

}  // namespace robot
