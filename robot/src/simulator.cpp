#include "robot/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace robot {

std::size_t step_count(const SimulationConfig& c) noexcept {
  return static_cast<std::size_t>(std::llround(c.horizon / c.step));
}

SimulationLog simulate(const Trajectory& reference, TrackingController& controller,
                       const DisturbanceSignal& disturbance, const SimulationConfig& c,
                       const ProgressCallback& progress) {
  const std::size_t n = step_count(c);
  SimulationLog log;
  log.step = c.step;
  log.has_gain_factors = controller.reports_gain_factors();
  log.records.resize(n + 1);  // the only allocation; the loop below does none
  controller.reset();
  const std::size_t report_every = std::max<std::size_t>(1, n / 100);

  Pose q = c.initial;
  // docs/tracking.md, "Decisions beyond the spec": Order of a step
  for (std::size_t k = 0;; ++k) {
    StepRecord& r = log.records[k];
    r.t = static_cast<double>(k) * c.step;
    r.ref = reference.at(r.t);
    r.q = q;
    r.e = tracking_error(q, r.ref.pose());
    const double position_error = std::hypot(r.e.x, r.e.y);
    std::optional<Divergence> diverged;
    if (!q.allFinite() || !std::isfinite(r.e.phi) || !std::isfinite(position_error)) {
      diverged = Divergence{Divergence::Reason::non_finite_state, k, r.t, position_error};
    } else if (position_error > c.max_position_error) {
      diverged = Divergence{Divergence::Reason::position_error, k, r.t, position_error};
    }
    const ControlOutput u = k == n || diverged ? ControlOutput{} : controller.update({r.e, r.ref.v, r.ref.w});
    if (!diverged && k < n && !(std::isfinite(u.v) && std::isfinite(u.w)))
      diverged = Divergence{Divergence::Reason::non_finite_command, k, r.t, std::isfinite(u.v) ? u.w : u.v};
    if (k == n || diverged) {
      constexpr double nan = std::numeric_limits<double>::quiet_NaN();
      r.v = r.w = r.v_ff = r.w_ff = nan;
      r.d = Velocity::Constant(nan);
      r.factors = {ControlOutput::nan_factors(), ControlOutput::nan_factors(), ControlOutput::nan_factors()};
      if (diverged) {
        log.divergence = diverged;
        log.records.resize(k + 1);  // shrinking: no allocation
      }
      break;
    }
    // saturation (docs/tracking.md, "Decisions beyond the spec": Saturation)
    r.v = std::clamp(u.v, -c.v_max, c.v_max);
    r.w = std::clamp(u.w, -c.w_max, c.w_max);
    r.v_ff = u.v_ff;
    r.w_ff = u.w_ff;
    r.factors = u.factors;
    r.d = disturbance.at(k);
    q = rk4_step(q, {r.v, r.w}, r.d, c.step);
    if (progress && k % report_every == 0) progress(static_cast<double>(k) / static_cast<double>(n));
  }
  if (progress) progress(1.0);
  return log;
}

}  // namespace robot
