#pragma once
/// \file controller.hpp
/// The one small interface every tracking controller implements, and the feedforward of paper
/// Eq. 8 that they share. Controllers are built (and validated, and may throw) before the loop;
/// update() is noexcept and does not allocate. Saturation is the simulator's (docs/tracking.md,
/// "Decisions beyond the spec": Saturation).
///
///     std::unique_ptr<robot::TrackingController> c = ...;
///     c->reset();
///     robot::ControlOutput u = c->update({e, v_r, w_r});   // u.v, u.w before saturation
#include <array>
#include <limits>
#include <string_view>

#include "robot/pid_channel.hpp"
#include "robot/tracking_error.hpp"

namespace robot {

/// The three feedback channels of the F-PID, in update order (docs/tracking.md, "Mapping three
/// channels onto (v, w)").
enum class Channel { x = 0, y = 1, phi = 2 };
inline constexpr std::array<std::string_view, 3> channel_names{"x", "y", "phi"};

/// What a controller sees at step k.
struct ControlInput {
  TrackingError e{};  ///< tracking error e_k (robot frame)
  double v_r = 0.0;   ///< reference linear velocity [m/s]
  double w_r = 0.0;   ///< reference angular velocity [rad/s]
};

/// What it commands, before saturation.
struct ControlOutput {
  double v = 0.0;     ///< v = v_ff + v_fb [m/s]
  double w = 0.0;     ///< w = w_ff + w_fb [rad/s]
  double v_ff = 0.0;  ///< feedforward part [m/s]
  double w_ff = 0.0;  ///< feedforward part [rad/s]
  /// Gain factors per channel (x, y, φ) for the PID family; NaN for the others.
  std::array<GainFactors, 3> factors{nan_factors(), nan_factors(), nan_factors()};

  static constexpr GainFactors nan_factors() noexcept {
    constexpr double n = std::numeric_limits<double>::quiet_NaN();
    return {n, n, n};
  }
};

/// v_ff = v_r cos e_φ, w_ff = w_r (paper Eq. 8, after Fierro & Lewis).
struct Feedforward {
  double v = 0.0;
  double w = 0.0;
};
Feedforward feedforward(const ControlInput& in) noexcept;

class TrackingController {
 public:
  virtual ~TrackingController() = default;
  /// One control step (paper Eq. 7: u = u_ff + u_fb). Never throws, never allocates.
  virtual ControlOutput update(const ControlInput& in) noexcept = 0;
  /// Back to the state before the first step (integrals, filters, previous errors).
  virtual void reset() noexcept = 0;
  /// True when update() reports gain factors (the PID family).
  virtual bool reports_gain_factors() const noexcept { return false; }
};

}  // namespace robot
