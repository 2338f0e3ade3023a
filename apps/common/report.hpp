#pragma once
// The outputs of the robot programs (`track`, `ensemble`, `tune`): progress on stderr, the metric
// tables, ensemble.json, runs.csv, and the box-plot figure through gnuplot (docs/robustness.md).
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "common.hpp"
#include "robot/ensemble.hpp"
#include "robot/experiment.hpp"
#include "robot/metrics.hpp"

namespace report {

/// "ETA 42 s", "ETA 3 min 05 s", "ETA 1 h 02 min": the time left when `fraction` (in (0, 1]) of
/// the work took `elapsed`, at the same pace; "" for no fraction done.
std::string eta_text(std::chrono::steady_clock::duration elapsed, double fraction);

/// A progress bar on stderr with the time left (eta_text, from the bar's construction): redrawn
/// at most 10 times a second on a terminal, else a line every 10 %.
class ProgressBar {
 public:
  ProgressBar(bool enabled, std::string label);
  void operator()(std::size_t done, std::size_t total, const std::string& extra = "");

 private:
  bool enabled_, tty_;
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_{};
  std::mutex mutex_;
};

/// `track`'s progress on a terminal: "[i/n] case / controller  p%  ETA ...", at most 10 updates a
/// second.
class RunProgress {
 public:
  RunProgress(bool enabled, std::size_t total) : enabled_(enabled), total_(total) {}
  void step(const std::string& what);
  /// Fraction done of the current run.
  void within(double fraction);
  void finish();

 private:
  bool enabled_;
  std::size_t total_, done_ = 0;
  std::string what_;
  std::chrono::steady_clock::time_point start_{}, last_{};
};

using Summary = std::vector<std::pair<std::string_view, robot::MetricSummary>>;

/// The summary of metric `name`. @throws std::out_of_range if none.
const robot::MetricSummary& find(const Summary& s, std::string_view name);

/// `track`'s table of one case: rows = the 20 metrics with their units, columns = the runs.
void print_runs_table(std::ostream& os, const std::string& title, const std::vector<const robot::Run*>& runs);

/// Rows = metrics, columns = controllers, each cell "mean ± std" and, with `worst`, " (max)"
/// (every metric is better lower); `width` characters a column.
void print_summary_table(std::ostream& os, const std::vector<std::string>& metrics,
                         const std::vector<std::string>& controllers, const std::vector<Summary>& summaries,
                         std::size_t width, bool worst);
/// The ensemble table: the metrics of shown_metrics, "mean ± std (worst)".
void print_table(std::ostream& os, const std::vector<std::string>& controllers,
                 const std::vector<Summary>& summaries);

/// {metric: {mean, std, min, max[, worst]}}.
nlohmann::ordered_json summary_json(const Summary& s, bool worst = true);
nlohmann::ordered_json spec_json(const robot::EnsembleSpec& spec, std::size_t members);
/// One row per run: controller, member, its perturbations and the 20 metrics (%.17g).
std::string runs_csv(const robot::EnsembleResult& r);

/// Prints "<program>: error: N of M runs diverged (c: k, ...)" when some did (their metrics are
/// NaN: no statistic describes them); returns whether any did.
bool report_diverged(std::string_view program, const robot::EnsembleResult& r);

/// Box plots (one panel per metric, one box per controller) of the runs in `dir/boxplot/<c>.dat`:
/// writes the data and `dir/<name>.gp`, runs gnuplot. Returns a warning, or "" on success.
std::string box_plots(const robot::EnsembleResult& r, const fs::path& dir, const std::string& name,
                      const std::string& title);

}  // namespace report
