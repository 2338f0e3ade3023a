#pragma once
// Private to robot::robot and robot::tuning: the ensemble keys of a section (shared by ensemble
// files and the [training] / [validation] sections of tuning files). Errors are robot::ConfigError
// naming file:line:column and the key.
#include <filesystem>
#include <string>
#include <vector>

#include "robot/detail/ini_reader.hpp"
#include "robot/ensemble.hpp"
#include "robot/scenario.hpp"

namespace robot::detail {

/// case, first_seed, seeds, offsets, random_offsets, offset_range, offset_seed, bias_v, bias_w,
/// noise_scale, step: checked against `scenario`.
EnsembleSpec read_ensemble_spec(Reader& r, const std::string& section, const Scenario& scenario);
/// `controllers`: a subset of the scenario's, no repeats; default: the scenario's.
std::vector<std::string> read_controllers(Reader& r, const std::string& section, const Scenario& scenario);
/// `scenario` (default ../scenarios/paper.ini, relative to the file): loaded; `resolved` gets the path.
Scenario read_scenario_key(Reader& r, const std::string& section, std::filesystem::path& resolved);

}  // namespace robot::detail
