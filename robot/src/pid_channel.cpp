#include "robot/pid_channel.hpp"

#include <algorithm>

#include "robot/tracking_error.hpp"

namespace robot {

DerivativeFilter::DerivativeFilter(double step, double tau, bool angular) noexcept
    : step_(step), alpha_(tau / (tau + step)), angular_(angular) {}

double DerivativeFilter::update(double e) noexcept {
  // docs/tracking.md, "PID channels": r_k = 0 at k = 0, else the backward difference (wrapped on
  // the φ channel)
  double r = 0.0;
  if (!first_) r = (angular_ ? wrap_angle(e - previous_) : e - previous_) / step_;
  first_ = false;
  previous_ = e;
  d_ = alpha_ * d_ + (1.0 - alpha_) * r;  // D_k = α D_{k−1} + (1 − α) r_k
  return d_;
}

void DerivativeFilter::reset() noexcept {
  first_ = true;
  previous_ = 0.0;
  d_ = 0.0;
}

PidChannel::PidChannel(const PidChannelConfig& config, double step, double tau, bool angular) noexcept
    : config_(config), step_(step), derivative_(step, tau, angular) {}

const PidSignals& PidChannel::advance(double e) noexcept {
  s_.e = e;
  // anti-windup clamp of the accumulated integral ∫₀ᵗ e (paper Eq. 10; docs/tracking.md, "PID
  // channels")
  s_.integral = std::clamp(s_.integral + step_ * e, -config_.i_max, config_.i_max);
  s_.derivative = derivative_.update(e);
  s_.E = std::clamp(e / config_.e_max, -1.0, 1.0);
  s_.DE = std::clamp(s_.derivative / config_.de_max, -1.0, 1.0);
  return s_;
}

double PidChannel::output(const GainFactors& f) const noexcept {
  // paper Eqs. 10, 12, 13: F_KP·G_P·e + F_KI·G_I·∫e + F_KD·G_D·de/dt (the factor multiplies the
  // accumulated integral, as written)
  return f.kp * config_.gp * s_.e + f.ki * config_.gi * s_.integral + f.kd * config_.gd * s_.derivative;
}

void PidChannel::reset() noexcept {
  derivative_.reset();
  s_ = PidSignals{};
}

}  // namespace robot
