#pragma once
// fuzzytrack.robot.Result: one closed-loop run (robot::Run) as NumPy columns and a metrics dict.
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "robot/experiment.hpp"

namespace fuzzytrack_python {

/// What Python sees of a run, built without the GIL (from_run) and read through NumPy views that
/// keep the Result alive.
struct RobotResult {
  std::string case_name, controller;
  std::string disturbance;            ///< the case's robot::disturbance_kind
  std::optional<std::uint32_t> seed;  ///< the noise seed of a random case; none otherwise
  double step = 0.0;                  ///< Ts [s]
  std::size_t samples = 0;            ///< N + 1 (fewer when the run diverged)
  bool has_factors = false;           ///< the F_* columns exist (the PID family)
  /// Column-major: column c is data[c * samples, (c + 1) * samples), columns in
  /// robot::csv_columns(has_factors) order.
  std::vector<double> data;
  std::vector<std::pair<std::string_view, double>> metrics;  ///< robot::named_metrics order
  bool diverged = false;
  std::string message;  ///< robot::describe_divergence; "" for a completed run

  /// The columns of `run`'s log and its metrics; `scenario` for the divergence message.
  static RobotResult from_run(const robot::Run& run, const robot::Scenario& scenario,
                              std::optional<std::uint32_t> seed);
  std::size_t column_count() const noexcept { return samples == 0 ? 0 : data.size() / samples; }
};

/// The class fuzzytrack._core.robot.Result.
void bind_result(pybind11::module_& robot);

}  // namespace fuzzytrack_python
