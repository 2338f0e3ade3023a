#include "robot/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace robot {

double NumpyUniform::sample() noexcept {
  // numpy legacy random_sample (rk_double): 27 + 26 bits of two MT19937 outputs (docs/tracking.md,
  // "The experiment in one paragraph")
  const auto a = static_cast<double>(generator_() >> 5);
  const auto b = static_cast<double>(generator_() >> 6);
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

std::string_view disturbance_kind(const DisturbanceConfig& c) noexcept {
  switch (c.index()) {
    case 0:
      return "none";
    case 1:
      return "bias_noise";
    case 2:
      return "sinusoid";
    default:
      return "step";
  }
}

namespace {

Velocity clamp_both(const Velocity& d, double bound) {
  return {std::clamp(d[0], -bound, bound), std::clamp(d[1], -bound, bound)};
}

struct Tabulate {
  double step;
  std::size_t steps;

  std::vector<Velocity> operator()(const NoDisturbance&) const {
    return std::vector<Velocity>(steps, Velocity::Zero());
  }
  std::vector<Velocity> operator()(const BiasNoise& c) const {
    std::vector<Velocity> table(steps);
    NumpyUniform rng(c.seed);
    const auto hold = static_cast<std::size_t>(std::max(1, c.hold));
    Velocity n = Velocity::Zero();
    for (std::size_t k = 0; k < steps; ++k) {
      if (k % hold == 0) {  // the next row n[k / hold, 0..1], drawn row-major
        n[0] = rng.uniform(-1.0, 1.0);
        n[1] = rng.uniform(-1.0, 1.0);
      }
      table[k] = clamp_both(c.bias + c.sigma.cwiseProduct(n), c.bound);
    }
    return table;
  }
  std::vector<Velocity> operator()(const Sinusoid& c) const {
    std::vector<Velocity> table(steps);
    for (std::size_t k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * step;
      const double s = std::sin(2.0 * std::numbers::pi * c.frequency * t + c.phase);
      table[k] = clamp_both(c.bias + s * c.amplitude, c.bound);
    }
    return table;
  }
  std::vector<Velocity> operator()(const StepDisturbance& c) const {
    std::vector<Velocity> table(steps);
    for (std::size_t k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * step;
      table[k] = clamp_both(t < c.time ? c.before : c.after, c.bound);
    }
    return table;
  }
};

}  // namespace

DisturbanceSignal make_disturbance(const DisturbanceConfig& config, double step, std::size_t steps) {
  return DisturbanceSignal(std::visit(Tabulate{step, steps}, config));
}

}  // namespace robot
