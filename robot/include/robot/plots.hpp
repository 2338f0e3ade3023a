#pragma once
/// \file plots.hpp
/// gnuplot scripts for the figures of one case, generated from the CSV layout of simulation_log.hpp:
/// trajectories against the reference (paper Fig. 8), the disturbance (Fig. 9), e_x, e_y, e_φ
/// against time (Figs. 10-12), v and w, and the F-PID gain factors. Each script writes a PNG and an
/// SVG. Text generation only; running gnuplot is the caller's job.
///
///     auto scripts = robot::plot_scripts(plot_case, {.png_terminal = "pngcairo"});
///     // scripts[0].name == "trajectory_dist", scripts[0].text == "set terminal pngcairo ..."
#include <array>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "robot/experiment.hpp"
#include "robot/scenario.hpp"
#include "robot/simulation_log.hpp"

namespace robot {

struct PlotRun {
  std::string controller;     ///< legend label
  std::filesystem::path csv;  ///< written by write_csv
  bool has_factors = false;   ///< the CSV has the F_* columns
};

struct PlotCase {
  std::string name;                                         ///< case name, used in titles and file names
  std::string scenario;                                     ///< scenario name, used in titles
  bool disturbed = false;                                   ///< draw the disturbance figure
  double steady_from = 30.0;                                ///< start of the lap-2 window [s] (zoom panels)
  double v_max = std::numeric_limits<double>::quiet_NaN();  ///< drawn as saturation lines
  double w_max = std::numeric_limits<double>::quiet_NaN();
  /// Bias and bound ε of the disturbance, drawn on its figure (NaN = not drawn).
  double bias_v = std::numeric_limits<double>::quiet_NaN(), bias_w = bias_v, bound = bias_v;
  /// [x_min, x_max, y_min, y_max] of the transient, for the zoomed trajectory panel (empty = none).
  std::vector<double> transient_box;
  std::vector<PlotRun> runs;
};

/// The bounding box of the robots' and the reference's paths over t ≤ until, with a margin
/// (for PlotCase::transient_box).
std::vector<double> transient_box(const std::vector<const SimulationLog*>& logs, double until);

/// "<case>_<controller>.csv": the file of a run's log (write_csv) in an output directory.
std::string run_csv_name(const Run& run);

/// One PlotCase per case of `scenario` that has runs, in the scenario's order: its runs in the
/// order given, their CSVs `csv_dir / run_csv_name(run)` (made absolute), the saturation lines, the
/// disturbance's bias and bound, and the transient zoomed until the slowest run settles (Ts_p,
/// 1 s to 10 s).
std::vector<PlotCase> plot_cases(const Scenario& scenario, const std::vector<Run>& runs,
                                 const std::filesystem::path& csv_dir);

/// The colour of a controller in every figure ("#d62728" for fpid); "" for a name not in
/// controller_names.
std::string controller_color(std::string_view controller);

struct PlotOptions {
  std::string png_terminal = "pngcairo";  ///< "pngcairo" or "png"; "" = no PNG
  bool svg = true;
  std::filesystem::path out_dir = ".";  ///< where the images go
};

struct PlotScript {
  std::string name;  ///< e.g. "errors_dist": the images are <name>.png and <name>.svg
  std::string text;  ///< the gnuplot script
};

std::vector<PlotScript> plot_scripts(const PlotCase& c, const PlotOptions& options);

}  // namespace robot
