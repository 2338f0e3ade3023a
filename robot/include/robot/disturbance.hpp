#pragma once
/// \file disturbance.hpp
/// Input-channel disturbances d = [d1, d2]ᵀ [m/s, rad/s], tabulated per control step before the
/// loop, and the seeded generator that reproduces numpy's legacy RandomState(seed).uniform stream
/// bit for bit (docs/tracking.md, "Decisions beyond the spec": Disturbance table).
///
///     robot::NumpyUniform rng{2016};
///     rng.uniform(-1.0, 1.0);   // 0.7934107129886905, then 0.4604784287125929, ...
///     robot::DisturbanceSignal d = robot::make_disturbance(robot::BiasNoise{}, 0.01, 6000);
///     d.at(0);                  // {0.02 + 0.03·0.79341..., −0.02 + 0.03·0.46047...}
#include <cstddef>
#include <cstdint>
#include <random>
#include <string_view>
#include <variant>
#include <vector>

#include "robot/unicycle.hpp"

namespace robot {

/// numpy.random.RandomState(seed) (MT19937, init_genrand) drawing random_sample() in 53-bit
/// resolution: a = g()>>5, b = g()>>6, u = (a·2²⁶ + b)/2⁵³.
class NumpyUniform {
 public:
  explicit NumpyUniform(std::uint32_t seed) : generator_(seed) {}
  double sample() noexcept;  ///< u ∈ [0, 1)
  double uniform(double low, double high) noexcept { return low + (high - low) * sample(); }

 private:
  std::mt19937 generator_;
};

/// d ≡ 0.
struct NoDisturbance {};

/// d_i[k] = clamp(b_i + σ_i·n[k / hold, i], ±ε), n = RandomState(seed).uniform(−1, 1) drawn row by
/// row (n[0,0], n[0,1], n[1,0], ...), each row held for `hold` steps (docs/tracking.md, "The
/// experiment in one paragraph").
struct BiasNoise {
  Velocity bias{0.02, -0.02};  ///< b [m/s, rad/s]
  Velocity sigma{0.03, 0.03};  ///< σ: half-width of the uniform noise
  double bound = 0.05;         ///< ε: |d_i| ≤ ε
  int hold = 10;               ///< steps each noise row is held (zero-order hold)
  std::uint32_t seed = 2016;
};

/// d_i(t) = clamp(b_i + a_i sin(2π f t + phase), ±ε), sampled at t_k.
struct Sinusoid {
  Velocity bias{0.0, 0.0};
  Velocity amplitude{0.02, 0.02};
  double frequency = 0.2;  ///< [Hz]
  double phase = 0.0;      ///< [rad]
  double bound = 0.05;
};

/// d(t) = before for t < time, after for t ≥ time, clamped to ±ε.
struct StepDisturbance {
  double time = 10.0;
  Velocity before{0.0, 0.0};
  Velocity after{0.02, -0.02};
  double bound = 0.05;
};

using DisturbanceConfig = std::variant<NoDisturbance, BiasNoise, Sinusoid, StepDisturbance>;
/// "none", "bias_noise", "sinusoid", "step".
std::string_view disturbance_kind(const DisturbanceConfig& c) noexcept;

/// d at every control step k = 0..steps−1 (held over each step).
class DisturbanceSignal {
 public:
  DisturbanceSignal() = default;
  explicit DisturbanceSignal(std::vector<Velocity> table) : table_(std::move(table)) {}
  /// d[k]; zero past the end of the table.
  Velocity at(std::size_t k) const noexcept { return k < table_.size() ? table_[k] : Velocity::Zero(); }
  std::size_t size() const noexcept { return table_.size(); }

 private:
  std::vector<Velocity> table_;
};

/// Tabulates `config` for `steps` control steps of length `step` [s].
DisturbanceSignal make_disturbance(const DisturbanceConfig& config, double step, std::size_t steps);

}  // namespace robot
