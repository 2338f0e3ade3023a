#pragma once
/// \file pid_channel.hpp
/// One discrete PID channel (docs/tracking.md, "PID channels"): filtered derivative, clamped
/// integral, the normalised fuzzy inputs (E, DE), and the F-PID law
/// u = F_KP·G_P·e + F_KI·G_I·∫e + F_KD·G_D·ė (paper Eqs. 9-13). Shared by the fixed PID and the
/// fuzzy PID; the FLC uses its derivative filter.
///
///     robot::PidChannel ch{{.gp = 6, .gi = 8, .gd = 0.1, .e_max = 0.1, .de_max = 0.2, .i_max = 0.1},
///                          0.01, 0.05, false};
///     const robot::PidSignals& s = ch.advance(0.05);   // s.E == 0.5, s.derivative == 0 at k = 0
///     double u = ch.output({2.0 / 3, 0.5, 0.5});          // 2/3·6·0.05 + 0.5·8·0.0005
namespace robot {

/// Gain factors F_KP, F_KI, F_KD (paper Eq. 11), dimensionless, in [0, 1] for the paper's engines.
struct GainFactors {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
};

/// The settings of one channel (defaults: rules/scenarios/paper.ini).
struct PidChannelConfig {
  double gp = 0.0;      ///< G_P [u/e]
  double gi = 0.0;      ///< G_I [u/(e·s)]
  double gd = 0.0;      ///< G_D [u·s/e]
  double e_max = 1.0;   ///< E = clamp(e/e_max, ±1) [e]
  double de_max = 1.0;  ///< DE = clamp(D/de_max, ±1) [e/s]
  double i_max = 1.0;   ///< integral clamp |I| ≤ i_max [e·s]
};

/// First-order filtered backward difference (docs/tracking.md, "PID channels"):
/// r_k = 0 at k = 0, else (e_k − e_{k−1})/Ts (wrapped difference on angular channels);
/// D_k = α D_{k−1} + (1 − α) r_k, α = τ/(τ + Ts).
class DerivativeFilter {
 public:
  /// @param step Ts [s] (> 0); @param tau filter time constant τ [s] (≥ 0; 0 = no filter);
  /// @param angular wrap the difference to [−π, π].
  DerivativeFilter(double step, double tau, bool angular) noexcept;
  double update(double e) noexcept;  ///< returns D_k
  void reset() noexcept;
  double value() const noexcept { return d_; }

 private:
  double step_, alpha_;
  bool angular_;
  bool first_ = true;
  double previous_ = 0.0, d_ = 0.0;
};

/// The signals of one channel at step k.
struct PidSignals {
  double e = 0.0;           ///< e_k
  double integral = 0.0;    ///< I_k = clamp(I_{k−1} + Ts e_k, ±I_max)
  double derivative = 0.0;  ///< D_k (filtered)
  double E = 0.0;           ///< clamp(e_k/e_max, ±1), the fuzzy input "e"
  double DE = 0.0;          ///< clamp(D_k/de_max, ±1), the fuzzy input "de"
};

class PidChannel {
 public:
  PidChannel(const PidChannelConfig& config, double step, double tau, bool angular) noexcept;

  /// Advances the integral and the derivative filter with e_k and returns the signals of step k.
  const PidSignals& advance(double e) noexcept;
  /// F_KP·G_P·e_k + F_KI·G_I·I_k + F_KD·G_D·D_k for the current step (paper Eqs. 10, 12, 13).
  double output(const GainFactors& f) const noexcept;
  void reset() noexcept;

  const PidSignals& signals() const noexcept { return s_; }
  const PidChannelConfig& config() const noexcept { return config_; }

 private:
  PidChannelConfig config_;
  double step_;
  DerivativeFilter derivative_;
  PidSignals s_{};
};

}  // namespace robot
