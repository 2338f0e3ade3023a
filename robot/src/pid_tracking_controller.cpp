#include "robot/pid_tracking_controller.hpp"

namespace robot {

PidTrackingController::PidTrackingController(const PidTrackingConfig& c,
                                             std::array<GainScheduler, 3> schedulers)
    : channels_{PidChannel(c.channels[0], c.step, c.derivative_tau, false),
                PidChannel(c.channels[1], c.step, c.derivative_tau, false),
                PidChannel(c.channels[2], c.step, c.derivative_tau, true)},
      schedulers_(std::move(schedulers)) {}

ControlOutput PidTrackingController::update(const ControlInput& in) noexcept {
  const Feedforward ff = feedforward(in);  // paper Eq. 8
  const double e[3] = {in.e.x, in.e.y, in.e.phi};
  double u[3];
  ControlOutput out;
  for (int c = 0; c < 3; ++c) {  // channels x, y, φ (docs/tracking.md, "Mapping three channels onto (v, w)")
    const PidSignals& s = channels_[c].advance(e[c]);
    // paper Eq. 11: each channel infers its own F_KP, F_KI, F_KD from its own (E, DE): 3 inferences
    out.factors[c] = schedule(schedulers_[c], s.E, s.DE);
    // paper Eqs. 12, 13; Eq. 12 as corrected in docs/tracking.md ("PID channels"): x_FPID acts on e_x
    u[c] = channels_[c].output(out.factors[c]);
  }
  // mapping onto (v, w) (docs/tracking.md, "Mapping three channels onto (v, w)");
  // paper Eq. 7 as corrected in docs/tracking.md ("PID channels"): u = u_ff + u_fb
  out.v_ff = ff.v;
  out.w_ff = ff.w;
  out.v = ff.v + u[0];
  out.w = ff.w + (u[1] + u[2]);
  return out;
}

void PidTrackingController::reset() noexcept {
  for (auto& c : channels_) c.reset();
}

}  // namespace robot
