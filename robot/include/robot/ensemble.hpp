#pragma once
/// \file ensemble.hpp
/// Monte Carlo robustness ensembles (docs/robustness.md): one case of a scenario run over
/// noise seeds × initial-pose offsets × optional perturbations (wheel-speed bias, noise level,
/// control step), for a set of controllers, on a thread pool. Every run writes its own slot and
/// the statistics are taken from the slots in index order, so the results are bit-for-bit the same
/// whatever the number of threads (or MPI ranks, apps/ensemble_main.cpp).
///
///     robot::Experiment ex{robot::load_scenario("rules/scenarios/paper.ini")};
///     robot::EnsembleSpec spec;  spec.case_name = "dist";  spec.seeds = 100;
///     auto members = robot::expand(spec, ex.scenario());                 // 100 runs
///     robot::EnsembleResult r = robot::run_ensemble(ex, ex.scenario(), {"pid", "fpid"}, members, {});
///     robot::summarize(r.of(1));                                          // F-PID: mean, std, min, max
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "robot/error.hpp"
#include "robot/experiment.hpp"
#include "robot/metrics.hpp"
#include "robot/scenario.hpp"
#include "robot/unicycle.hpp"

namespace robot {

/// What an ensemble varies. The members are the Cartesian product of the lists; a list left empty
/// keeps the scenario's value.
struct EnsembleSpec {
  std::string case_name;                    ///< the case run (its disturbance is the one perturbed)
  std::uint32_t first_seed = 1;             ///< noise seeds first_seed .. first_seed + seeds − 1
  unsigned seeds = 1;                       ///< > 1 needs a random (bias_noise) case
  std::vector<Pose> offsets{Pose::Zero()};  ///< added to the initial pose q0 [m, m, rad]
  std::vector<double> bias_v;               ///< bias b_1 on v (wheel-speed bias) [m/s]; bias_noise only
  std::vector<double> bias_w;               ///< bias b_2 on w [rad/s]; bias_noise only
  std::vector<double> noise_scale;          ///< factor on σ (noise level); bias_noise only
  std::vector<double> steps;                ///< control period Ts [s]; horizon and window must be multiples
};

/// One run of the ensemble.
struct EnsembleMember {
  std::uint32_t seed = 0;  ///< the noise seed (the case's own when the case is not random)
  Pose offset = Pose::Zero();
  std::optional<double> bias_v, bias_w, noise_scale, step;
};

/// The members in index order: step (slowest), bias_v, bias_w, noise_scale, offset, seed (fastest).
/// @throws ConfigError when the spec does not fit the scenario (unknown case, seeds or
/// bias / noise lists on a case that is not bias_noise, a step that does not divide the horizon).
std::vector<EnsembleMember> expand(const EnsembleSpec& spec, const Scenario& scenario);

/// The scenario of one member: q0 + offset, the case's disturbance with the member's seed, bias
/// and noise, and the member's step in the simulation and the controllers.
Scenario member_scenario(const Scenario& base, const CaseConfig& c, const EnsembleMember& m);
/// The member's disturbance (the case's, with seed, bias and noise applied).
DisturbanceConfig member_disturbance(const CaseConfig& c, const EnsembleMember& m);

struct EnsembleOptions {
  unsigned threads = 0;  ///< worker threads; 0 = std::thread::hardware_concurrency()
  /// Called from the workers (serialised) after each run with (runs done, runs in this call).
  std::function<void(std::size_t, std::size_t)> progress{};
};

/// Runs slots [begin, end) of the job list `controllers × members` (slot = c·members.size() + m)
/// and returns their metrics in slot order; a run that diverged has diverged_metrics() (all NaN,
/// is_diverged). `scenario` gives the numbers (gains, ...) and must name the rule files
/// `experiment` loaded. Each worker builds its controllers once (one workspace per engine per
/// thread, the engines shared) and reuses them across its runs.
/// @throws ConfigError for an unknown controller or a bad range (before any run).
std::vector<Metrics> run_slots(const Experiment& experiment, const Scenario& scenario,
                               const std::vector<std::string>& controllers,
                               const std::vector<EnsembleMember>& members, const std::string& case_name,
                               std::size_t begin, std::size_t end, const EnsembleOptions& options);

struct EnsembleResult {
  std::vector<std::string> controllers;
  std::vector<EnsembleMember> members;
  std::vector<Metrics> runs;  ///< runs[c · members.size() + m]; is_diverged() for a run that diverged
  /// The runs of controller c, in member order.
  std::span<const Metrics> of(std::size_t c) const {
    return std::span<const Metrics>(runs).subspan(c * members.size(), members.size());
  }
  /// The number of runs that diverged.
  std::size_t diverged() const noexcept;
};

/// All slots (run_slots over [0, controllers × members)).
EnsembleResult run_ensemble(const Experiment& experiment, const Scenario& scenario,
                            const std::vector<std::string>& controllers,
                            const std::vector<EnsembleMember>& members, const std::string& case_name,
                            const EnsembleOptions& options);

/// summarize() over a span (the runs in order).
std::vector<std::pair<std::string_view, MetricSummary>> summarize(std::span<const Metrics> runs);

/// The 20 metrics of a run as numbers, in named_metrics order, and back (for MPI transport and
/// CSV): from_values(values(m)) == m bit for bit.
std::array<double, metric_count> metric_values(const Metrics& m) noexcept;
Metrics metrics_from_values(std::span<const double, metric_count> v) noexcept;

/// An ensemble file: [ensemble] with `scenario`, `case`, `controllers`, and the EnsembleSpec keys
/// (docs/robustness.md documents them; rules/robustness/ensemble.ini is an example).
struct EnsembleFile {
  std::filesystem::path file;
  std::filesystem::path scenario;        ///< resolved
  std::vector<std::string> controllers;  ///< from controller_names; default: the scenario's
  EnsembleSpec spec;
};

/// Reads an ensemble file and checks it against its scenario. @throws ConfigError naming
/// file:line:column and the key.
EnsembleFile load_ensemble_file(const std::filesystem::path& file);
EnsembleFile parse_ensemble_file(std::string_view text, const std::filesystem::path& file);

}  // namespace robot
