#pragma once
/// \file tuning.hpp
/// Automatic gain tuning over a training ensemble (docs/robustness.md): NLopt's derivative-free
/// global method, then a local one, on the objective
///
///     J(θ) = (1/N) Σ_r [ IAE_p,r(θ) + λ · TV_w,r(θ) ]        (r over the N training runs)
///
/// in the log of each gain (a box [θ0/R, θ0·R] around the scenario's value θ0), and for the F-PID
/// optionally the interior peaks of the schedulers' output terms. The same budget (evaluations of
/// J) for every controller. Separate library (robot::tuning, NLopt linked privately), so the robot
/// library needs no optimiser.
///
///     robot::TuningFile f = robot::load_tuning_file("rules/robustness/tune.ini");
///     robot::Experiment ex{...};
///     robot::TuningResult r = robot::tune(ex, f, "fpid", {});
///     robot::write_tuned(r, f, "out/");   // out/tuned_fpid.ini (+ out/rules/fpid_kp.ini ...)
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "robot/ensemble.hpp"
#include "robot/error.hpp"
#include "robot/experiment.hpp"
#include "robot/metrics.hpp"
#include "robot/scenario.hpp"

namespace robot {

/// J = mean IAE_p + λ · mean TV_w over `runs`; +1e9 when it is not finite (a diverged run).
struct Objective {
  double lambda = 0.005;  ///< weight of TV_w [m s / (rad/s)]
  double operator()(std::span<const Metrics> runs) const noexcept;
};

/// One tuned number: a scenario key, or the peak of an output term of a scheduler engine.
struct TunedParameter {
  std::string name;     ///< "pid x.gp", "fpid.kp.PS" ...
  std::string section;  ///< scenario section ("pid x"), or the engine ("kp", "ki", "kd") for a term
  std::string key;      ///< scenario key ("gp"), or the term name ("PS")
  bool term = false;    ///< an output-term peak (linear), else a scenario number (log scale)
  double start = 0.0, lower = 0.0, upper = 0.0, value = 0.0;
};

struct TuningSettings {
  Objective objective{};
  std::string global_algorithm = "GN_CRS2_LM";  ///< an NLopt name, derivative-free, bounded
  std::string local_algorithm = "LN_BOBYQA";
  unsigned global_evaluations = 400;
  unsigned local_evaluations = 200;
  double range = 4.0;       ///< gains searched in [θ0/range, θ0·range]
  unsigned seed = 1;        ///< NLopt's random seed (the global method is stochastic)
  bool tune_terms = false;  ///< F-PID: also the interior output-term peaks of K_P, K_I, K_D
};

/// A tuning file: [tuning] (scenario, controllers, objective and optimiser keys), [training] and
/// [validation] (ensemble keys, as in an ensemble file; their seeds must not overlap).
struct TuningFile {
  std::filesystem::path file;
  std::filesystem::path scenario;  ///< resolved
  std::vector<std::string> controllers;
  TuningSettings settings;
  EnsembleSpec training, validation;
};

/// @throws ConfigError naming file:line:column and the key.
TuningFile load_tuning_file(const std::filesystem::path& file);
TuningFile parse_tuning_file(std::string_view text, const std::filesystem::path& file);

/// The parameters tuned for `controller`, at the scenario's values (start = value).
/// @throws ConfigError for an unknown controller, a zero start value (no log box), or
/// tune_terms on engines whose output terms are not a triangle partition.
std::vector<TunedParameter> tunable_parameters(const Experiment& experiment, std::string_view controller,
                                               const TuningSettings& settings);

/// The scenario with the scenario-key parameters set to their `value`.
Scenario apply_parameters(Scenario s, const std::vector<TunedParameter>& params);
/// The F-PID engines with the term parameters applied (by resolved file); empty without terms.
std::map<std::filesystem::path, fuzzy::Engine> tuned_engines(const Experiment& experiment,
                                                             const std::vector<TunedParameter>& params);

/// J of `params` (their values) on `members` of the case, with `controller`.
double evaluate_objective(const Experiment& experiment, std::string_view controller,
                          const std::vector<TunedParameter>& params,
                          const std::vector<EnsembleMember>& members, const std::string& case_name,
                          const Objective& objective, const EnsembleOptions& options);

struct TuningResult {
  std::string controller;
  std::vector<TunedParameter> parameters;   ///< value = the tuned value
  double start_objective = 0.0;             ///< J at the scenario's values (training)
  double global_objective = 0.0;            ///< best J after the global stage
  double tuned_objective = 0.0;             ///< best J overall (≤ start_objective)
  unsigned evaluations = 0;                 ///< evaluations of J, the start included
  unsigned global_used = 0, local_used = 0;  ///< evaluations of J of each stage
  /// How each stage stopped, in words: NLopt's return code ("max evaluations reached", "xtol
  /// reached (...)", "roundoff limited (...)", ...), "max evaluations reached (stopped at the
  /// budget)" when the objective stopped a method that would overrun it, "skipped (no budget)".
  std::string global_result, local_result;
};

/// `settings` with a budget of `evaluations` evaluations of J per controller, the start point
/// included: the global and local stages share the rest in the proportion of their settings
/// (all global when both are 0). `tune --evaluations N` and `--quick`.
TuningSettings with_budget(TuningSettings settings, unsigned evaluations);

/// Called after each evaluation with (evaluations so far, budget, best J so far).
using TuningProgress = std::function<void(unsigned, unsigned, double)>;

/// Tunes `controller` on the training ensemble of `file`. Deterministic for a given seed, whatever
/// the thread count. A run that diverges counts as J = 1e9 (its metrics are NaN): a status of the
/// search, not an error. @throws ConfigError for a bad algorithm name or controller.
TuningResult tune(const Experiment& experiment, const TuningFile& file, std::string_view controller,
                  const EnsembleOptions& options, const TuningProgress& progress = {});

/// Writes `out/tuned_<controller>.ini`: the scenario file of `file` with the tuned numbers, its
/// file paths made relative to `out`, `controllers = <controller>`; with tuned terms also
/// `out/rules/<controller>_<kp|ki|kd>.ini` (and the rule tables they name). `track --scenario`
/// loads it unchanged. Returns the scenario file written. @throws ConfigError naming a file that
/// cannot be read or written.
std::filesystem::path write_tuned(const TuningResult& result, const TuningFile& file,
                                  const Experiment& experiment, const std::filesystem::path& out);

/// INI text with `key = value` set in `[section]` (the line replaced, else added after the
/// section's last key, else a new section at the end), at the positions fuzzy::ini reads. Comments
/// and other lines are kept; line ends become LF. @throws ConfigError when `text` is not valid INI.
std::string set_ini_value(const std::string& text, const std::string& section, const std::string& key,
                          const std::string& value);

/// %.17g: reads back to the same double.
std::string exact(double v);

}  // namespace robot
