#pragma once
/// \file scenario.hpp
/// The scenario file: every number of the experiment as a setting (INI, read with fuzzy/io/ini.hpp).
/// rules/scenarios/paper.ini is the paper's experiment and documents every key; a key left out
/// takes the default written in the config structs (docs/tracking.md).
///
///     robot::Scenario s = robot::load_scenario("rules/scenarios/paper.ini");
///     s.cases[1].name;        // "dist"
///     s.controllers;          // {"kanayama", "samson", "pid", "fpid", "flc"}
///
/// Errors (robot::ConfigError) point into the file like a compiler's, with the key:
///
///     paper.ini:41:6: error: [pid x] gp: expected a number, found 'six'
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "robot/disturbance.hpp"
#include "robot/error.hpp"
#include "robot/flc_controller.hpp"
#include "robot/kanayama.hpp"
#include "robot/metrics.hpp"
#include "robot/pid_tracking_controller.hpp"
#include "robot/samson.hpp"
#include "robot/simulator.hpp"
#include "robot/trajectory.hpp"

namespace robot {

/// The controller names a scenario may list.
inline constexpr std::array<std::string_view, 5> controller_names{"kanayama", "samson", "pid", "fpid", "flc"};

/// One case: a disturbance under which every controller runs.
struct CaseConfig {
  std::string name;
  DisturbanceConfig disturbance = NoDisturbance{};
};

struct Scenario {
  std::filesystem::path file;  ///< where it was read from ("" when built in code)
  std::string name = "scenario";
  SimulationConfig simulation{};
  Trajectory trajectory = Lemniscate{};
  MetricsConfig metrics{};
  std::vector<CaseConfig> cases;
  std::vector<std::string> controllers;  ///< in run order, from controller_names

  PidTrackingConfig pid{};  ///< shared by `pid` and `fpid`; pid.step follows simulation.step
  GainFactors fixed_factors{2.0 / 3.0, 0.5, 0.5};  ///< the plain PID's F_KP, F_KI, F_KD
  /// Rule files of the F-PID: [channel x, y, φ][engine K_P, K_I, K_D] (absolute or relative to
  /// the scenario file, resolved at load).
  std::array<std::array<std::filesystem::path, 3>, 3> fpid_engines{};
  FlcConfig flc{};
  std::filesystem::path flc_engine{};
  KanayamaConfig kanayama{};
  SamsonConfig samson{};

  /// The case called `name`, or nullptr.
  const CaseConfig* find_case(std::string_view case_name) const noexcept;
};

/// Reads and validates a scenario (unknown sections or keys, malformed or out-of-range numbers,
/// unknown controllers or disturbance types, missing rule or waypoint files).
/// Repeated sections or keys are errors too. @throws ConfigError naming the file, line, column and key.
Scenario load_scenario(const std::filesystem::path& file);

/// The same from text; `file` is used in messages and to resolve relative paths.
Scenario parse_scenario(std::string_view text, const std::filesystem::path& file);

}  // namespace robot
