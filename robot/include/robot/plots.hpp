#pragma once
/// \file plots.hpp
/// gnuplot scripts for the figures of one case, generated from the CSV layout of simulation_log.hpp:
/// trajectories against the reference (paper Fig. 8), the disturbance (Fig. 9), e_x, e_y, e_φ
/// against time (Figs. 10-12), v and w, and the F-PID gain factors; and the box plots of an
/// ensemble. Each script writes a PNG and an SVG next to itself: every path in it is relative to
/// the script's folder, so gnuplot runs from there and a results folder can be moved and replotted.
/// Text generation only; running gnuplot is the caller's job.
///
///     auto scripts = robot::plot_scripts(plot_case, {.png_terminal = "pngcairo"});
///     // scripts[0].name == "trajectory_dist", scripts[0].text == "... set output 'trajectory_dist.png' ..."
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
  std::string controller;     ///< controller name (controller_names), or a legend label
  std::filesystem::path csv;  ///< written by write_csv; relative to the script's folder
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
  /// The largest |e_x|, |e_y|, |e_φ| of any run over the whole run and over the lap-2 window
  /// [m, m, rad]: they choose the unit of each error panel (mm, mrad when small; NaN = m, rad).
  static constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> peak_whole{unknown, unknown, unknown}, peak_lap2{unknown, unknown, unknown};
  std::vector<PlotRun> runs;
};

/// The bounding box of the robots' and the reference's paths over t ≤ until, with a margin
/// (for PlotCase::transient_box).
std::vector<double> transient_box(const std::vector<const SimulationLog*>& logs, double until);

/// "<case>_<controller>.csv": the file of a run's log (write_csv) in an output directory.
std::string run_csv_name(const Run& run);

/// One PlotCase per case of `scenario` that has runs, in the scenario's order: its runs in the
/// order given, their CSVs `csv_dir / run_csv_name(run)` where `csv_dir` is the CSVs' folder as
/// seen from the scripts' folder (".." for `track --out`), the saturation lines, the disturbance's
/// bias and bound, the transient zoomed until the slowest run settles (Ts_p, 1 s to 10 s), and the
/// error peaks.
std::vector<PlotCase> plot_cases(const Scenario& scenario, const std::vector<Run>& runs,
                                 const std::filesystem::path& csv_dir);

/// The colour of a controller in every figure ("#d62728" for fpid); "" for a name not in
/// controller_names.
std::string controller_color(std::string_view controller);

/// How values up to `peak` (in `unit`, "m" or "rad") are drawn: in the unit itself, or in its
/// thousandth ("mm", "mrad") when peak < 0.1, its millionth ("µm", "µrad") when peak < 1e-4, so
/// that tick labels have few digits. Other units, and a NaN peak, are drawn as they are.
struct DisplayUnit {
  std::string unit;
  double factor = 1.0;  ///< value in the displayed unit = factor × value in `unit`
};
DisplayUnit display_unit(double peak, const std::string& unit);

struct PlotOptions {
  std::string png_terminal = "pngcairo";  ///< "pngcairo" or "png"; "" = no PNG
  bool svg = true;
};

struct PlotScript {
  std::string name;  ///< e.g. "errors_dist": the images are <name>.png and <name>.svg
  std::string text;  ///< the gnuplot script
};

/// The figures of one case, each drawing every run: the later runs in the legend dashed and thinner
/// (dt 2, 3, ...) so that coinciding curves all stay visible.
std::vector<PlotScript> plot_scripts(const PlotCase& c, const PlotOptions& options);

/// One box of a box plot: a controller, hand-set or tuned, and its data file (one row per run,
/// one column per metric, blank-separated, "#" header line), relative to the script's folder.
struct BoxSeries {
  std::string controller;
  bool tuned = false;  ///< a darker shade of the controller's colour, labelled "tuned"
  std::filesystem::path data;
};

/// One panel of a box plot: a metric, its unit, its 1-based column in the data files, and the
/// largest |value| (for display_unit; NaN = as is).
struct BoxPanel {
  std::string metric, unit;
  int column = 1;
  double peak = std::numeric_limits<double>::quiet_NaN();
};

/// Box plots (one panel per metric, one box per series, y axis labelled with the metric and its
/// unit), into `name`.png and .svg.
PlotScript box_plot_script(const std::string& name, const std::string& title,
                           const std::vector<BoxSeries>& series, const std::vector<BoxPanel>& panels,
                           const PlotOptions& options);

}  // namespace robot
