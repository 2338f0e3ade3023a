#pragma once
/// \file experiment.hpp
/// Builds the controllers a scenario names (loading the rule files once) and runs its cases.
///
///     robot::Scenario s = robot::load_scenario("rules/scenarios/paper.ini");
///     robot::Experiment ex{s};                               // loads the engines; throws here
///     robot::Run r = ex.run(s.cases[0], "fpid");             // r.metrics.RMS_p_lap2, r.log
///     if (r.status() == robot::SimulationStatus::diverged) std::cerr << robot::describe_divergence(r, s);
#include <cstdint>
#include <fuzzy/engine.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/controller.hpp"
#include "robot/error.hpp"
#include "robot/gain_scheduler.hpp"
#include "robot/metrics.hpp"
#include "robot/scenario.hpp"
#include "robot/simulation_log.hpp"
#include "robot/simulator.hpp"

namespace robot {

struct Run {
  std::string case_name;
  std::string controller;
  SimulationLog log;
  Metrics metrics{};  ///< diverged_metrics() (all NaN) when the run diverged
  SimulationStatus status() const noexcept { return log.status(); }
};

/// "the simulation diverged: case 'C', controller 'K': <reason> at t = T s (step k of N, value V,
/// bound B m); the run stopped there" for a diverged run of `scenario`; "" for a completed one.
std::string describe_divergence(const Run& run, const Scenario& scenario);

class Experiment {
 public:
  /// Loads every engine the scenario's controllers need and checks the reference (v_r > 0 on the
  /// horizon, so φ_r exists). @throws ConfigError naming the file at fault.
  explicit Experiment(Scenario scenario);
  /// The same, taking the engines of `preloaded` (by resolved file) instead of reading those files;
  /// the others are read. Used by the tuner to try edited output terms without writing files.
  Experiment(Scenario scenario, std::map<std::filesystem::path, fuzzy::Engine> preloaded);

  /// A fresh controller `name` (one of controller_names). @throws ConfigError otherwise.
  std::unique_ptr<TrackingController> make_controller(std::string_view name) const;
  /// A fresh controller `name` with the numbers of `variant` (gains, step, ...) and the engines of
  /// this experiment: `variant` must name the same rule files. @throws ConfigError.
  std::unique_ptr<TrackingController> make_controller(std::string_view name, const Scenario& variant) const;

  /// The engine loaded from `file` (resolved path). @throws std::out_of_range if none.
  const fuzzy::Engine& engine(const std::filesystem::path& file) const { return engines_.at(file); }
  const std::map<std::filesystem::path, fuzzy::Engine>& engines() const noexcept { return engines_; }

  /// One closed-loop run; `seed`, when given, replaces the case's noise seed. A run that diverges
  /// is returned with SimulationStatus::diverged (its log ends there), not thrown.
  Run run(const CaseConfig& c, std::string_view controller, std::optional<std::uint32_t> seed = {},
          const ProgressCallback& progress = {}) const;

  const Scenario& scenario() const noexcept { return scenario_; }

  /// What the loaded engines make suspicious but not wrong, each once: the F-PID's gain schedulers'
  /// FuzzyGainScheduler::warnings and constant_output_warnings of the FLC engine's outputs (an
  /// engine without rules, an output no rule concludes). The programs print them as "<program>:
  /// warning: ...".
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  /// The F-PID's scheduler of `channel` (x, y, φ) from the engines of `s`'s files.
  FuzzyGainScheduler gain_scheduler(const Scenario& s, std::size_t channel) const;

  Scenario scenario_;
  std::map<std::filesystem::path, fuzzy::Engine> engines_;  // by resolved file
  std::vector<std::string> warnings_;
};

/// A seeded variant of a disturbance (unchanged if it has no seed).
DisturbanceConfig with_seed(DisturbanceConfig d, std::uint32_t seed);
/// True when the disturbance draws random numbers.
bool is_random(const DisturbanceConfig& d) noexcept;

/// Mean, sample standard deviation, minimum and maximum of one metric over runs.
struct MetricSummary {
  double mean = 0.0, stddev = 0.0, min = 0.0, max = 0.0;
};
/// Per metric name, over `metrics` (non-empty).
std::vector<std::pair<std::string_view, MetricSummary>> summarize(const std::vector<Metrics>& metrics);

}  // namespace robot
