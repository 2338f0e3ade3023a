#pragma once
/// \file gain_scheduler.hpp
/// Where the gain factors F_KP, F_KI, F_KD of a PID channel come from: held fixed (the plain PID)
/// or inferred each step by three fuzzy engines K_P, K_I, K_D from (E, DE) (the F-PID, paper
/// Eq. 11, Tables 1-3). The engines are loaded from rule files, so editing them changes the result
/// without recompiling.
///
///     auto s = robot::FuzzyGainScheduler::from_files("rules/paper/kp.ini", "rules/paper/ki.ini",
///                                                    "rules/paper/kd.ini");
///     robot::GainFactors f = s.factors(0.0, 0.0);   // {2/3, 1/2, 1/2}
#include <array>
#include <filesystem>
#include <fuzzy/engine.hpp>
#include <string>
#include <variant>
#include <vector>

#include "robot/error.hpp"
#include "robot/pid_channel.hpp"

namespace robot {

/// The plain PID: the same factors at every step.
class FixedGainScheduler {
 public:
  explicit FixedGainScheduler(GainFactors f) noexcept : f_(f) {}
  GainFactors factors(double /*E*/, double /*DE*/) noexcept { return f_; }

 private:
  GainFactors f_;
};

/// Why output `output` of `engine` is its default value whatever the inputs, as warnings
/// "FILE: warning text": the engine has no rules, or no rule concludes that output. Empty when
/// some rule can set it.
std::vector<std::string> constant_output_warnings(const fuzzy::Engine& engine, std::size_t output);

/// Three Mamdani engines with inputs named `e` and `de` (normalised to [−1, 1]) and one output each
/// (the output named kp / ki / kd, or the engine's only output). Holds one fuzzy::Workspace per
/// engine, so factors() is noexcept and allocation-free; copies get their own workspaces.
class FuzzyGainScheduler {
 public:
  /// @throws ConfigError when an engine lacks the inputs `e`, `de` or the output, naming its file.
  FuzzyGainScheduler(const fuzzy::Engine& kp, const fuzzy::Engine& ki, const fuzzy::Engine& kd);
  /// fuzzy::load_engine on each file, then the constructor above. @throws ConfigError.
  static FuzzyGainScheduler from_files(const std::filesystem::path& kp, const std::filesystem::path& ki,
                                       const std::filesystem::path& kd);

  /// F = (F_KP(E, DE), F_KI(E, DE), F_KD(E, DE)): 3 inferences.
  GainFactors factors(double E, double DE) noexcept;

  /// What makes a factor constant: constant_output_warnings of each engine, K_P's first. The
  /// scheduler still runs (the factor is the output's default); the programs print these as
  /// "<program>: warning: ..." (robot::Experiment::warnings). Computed when asked, so that the
  /// schedulers built for every run of an ensemble do not pay for it.
  std::vector<std::string> warnings() const;

 private:
  struct Gain {
    Gain(const fuzzy::Engine& engine, const char* output);
    double operator()(double E, double DE) noexcept;
    fuzzy::Engine engine;
    fuzzy::Workspace workspace;
    std::size_t e_index, de_index, output_index;
    std::vector<double> in, out;  // sized once
  };
  std::array<Gain, 3> gains_;
};

/// Either scheduler, as a value.
using GainScheduler = std::variant<FixedGainScheduler, FuzzyGainScheduler>;

/// The factors of `s` at (E, DE).
GainFactors schedule(GainScheduler& s, double E, double DE) noexcept;

}  // namespace robot
