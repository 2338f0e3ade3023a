// track: the paper's tracking experiment from a scenario file (docs/tracking.md).
//
//   track                                   # the shipped scenario: metrics tables of both cases
//   track --scenario my.ini --out out/      # + metrics.json, one CSV per run, gnuplot figures
//   track --seeds 50                        # + an ensemble over 50 noise seeds of the random cases
//
// Flags and I/O only; the experiment is robot::Experiment.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fuzzy/error.hpp>
#include <fuzzy/io/file.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "report.hpp"
#include "robot/ensemble.hpp"
#include "robot/experiment.hpp"
#include "robot/metrics.hpp"
#include "robot/plots.hpp"
#include "robot/scenario.hpp"
#include "robot/simulation_log.hpp"

namespace fs = std::filesystem;

namespace {

constexpr const char* default_scenario_rel = "rules/scenarios/paper.ini";

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

// The shipped scenario: next to the executable in a build tree (build/apps/../../rules), in the
// install tree (bin/../share/fuzzytrack/rules), then the source tree the program was built from.
std::optional<fs::path> find_default_scenario(std::vector<fs::path>& tried) {
  const fs::path exe = executable_dir();
  std::vector<fs::path> candidates;
  if (!exe.empty()) {
    candidates.push_back(exe / "../.." / default_scenario_rel);
    candidates.push_back(exe / "../share/fuzzytrack/rules/scenarios/paper.ini");
  }
  candidates.push_back(fs::path(FUZZYTRACK_SOURCE_DIR) / default_scenario_rel);
  for (const auto& c : candidates) {
    tried.push_back(c.lexically_normal());
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.lexically_normal();
  }
  return std::nullopt;
}

}  // namespace

static int run(int argc, char** argv) {  // main without its last catch
  CLI::App app{
      "track: trajectory tracking of a unicycle robot with the paper's fuzzy-PID, a fixed PID, a\n"
      "fuzzy PD (FLC), Kanayama and Samson, on the cases of a scenario file (docs/tracking.md).\n"
      "With no arguments: runs the shipped scenario (rules/scenarios/paper.ini) and prints the\n"
      "metrics of every case, controllers side by side.",
      "track"};
  app.set_version_flag("--version", std::string("track (fuzzytrack) ") + FUZZYTRACK_VERSION);
  std::string scenario_file, out_dir;
  std::vector<std::string> only_cases, only_controllers;
  std::optional<std::uint32_t> seed;
  unsigned seeds = 0;
  bool no_plots = false, quiet = false;
  app.add_option("-s,--scenario", scenario_file, "scenario file (INI); default: the shipped paper.ini")
      ->type_name("FILE");
  app.add_option("-o,--out", out_dir,
                 "write metrics.json, <case>_<controller>.csv and plots/ (PNG, SVG, gnuplot scripts) here")
      ->type_name("DIR");
  app.add_option("--case", only_cases, "run only this case (repeatable)")->type_name("NAME")->take_first();
  app.add_option("--controller", only_controllers,
                 "run only this controller: kanayama, samson, pid, fpid, flc (repeatable)")
      ->type_name("NAME")
      ->take_first();
  app.add_option("--seed", seed, "noise seed for every random case (replaces the scenario's)")
      ->type_name("SEED")
      ->check(report::whole_number_in(0, 4294967295LL));
  app.add_option("--seeds", seeds,
                 "also run an ensemble of N noise seeds (seed, seed+1, ...) of every random case and print "
                 "mean ± std; with --out, writes ensemble.json")
      ->type_name("N")
      ->check(report::whole_number_in(1, 100000));
  app.add_flag("--no-plots", no_plots, "with --out: write data only, no gnuplot figures");
  app.add_flag("-q,--quiet", quiet, "no tables, no progress (errors still go to stderr)");
  if (const auto rc = report::parse_command_line(
          app, argc, argv,
          "failure (a bad scenario or rule file, a diverged run, an output that cannot be written)"))
    return *rc;

  try {
    fs::path scenario_path = scenario_file;
    if (scenario_file.empty()) {
      std::vector<fs::path> tried;
      const auto found = find_default_scenario(tried);
      if (!found) {
        std::cerr << "track: error: cannot find the shipped scenario; looked in:\n";
        for (const auto& t : tried) std::cerr << "  " << t.string() << '\n';
        std::cerr << "give one with --scenario FILE\n";
        return 1;
      }
      scenario_path = *found;
    }
    robot::Scenario scenario = robot::load_scenario(scenario_path);

    // --case / --controller filters
    if (!only_cases.empty()) {
      std::vector<robot::CaseConfig> kept;
      for (const auto& name : only_cases) {
        const auto* c = scenario.find_case(name);
        if (!c) {
          std::vector<std::string> known;
          for (const auto& k : scenario.cases) known.push_back(k.name);
          std::cerr << "track: error: --case " << name << ": no such case in " << scenario_path.string()
                    << fuzzy::suggest(name, known) << '\n';
          return report::usage_status;
        }
        kept.push_back(*c);
      }
      scenario.cases = kept;
    }
    if (!only_controllers.empty()) {
      for (const auto& name : only_controllers)
        if (std::find(scenario.controllers.begin(), scenario.controllers.end(), name) ==
            scenario.controllers.end()) {
          std::cerr << "track: error: --controller " << name << ": not in the scenario's controllers"
                    << fuzzy::suggest(name, scenario.controllers) << '\n';
          return report::usage_status;
        }
      std::vector<std::string> kept;
      for (const auto& c : scenario.controllers)
        if (std::find(only_controllers.begin(), only_controllers.end(), c) != only_controllers.end())
          kept.push_back(c);
      scenario.controllers = kept;
    }

    const robot::Experiment experiment(scenario);  // loads the rule files; throws on errors
    for (const auto& w : experiment.warnings()) std::cerr << "track: warning: " << w << '\n';
    const robot::Scenario& sc = experiment.scenario();
    const fs::path out = out_dir;
    if (!out.empty()) fuzzy::make_output_directory(out);  // before the runs: a bad --out fails fast
    const bool tty = ::isatty(STDERR_FILENO) != 0;

    // The runs, case by case; a diverged run stops the program before any file is written.
    std::vector<robot::Run> runs;
    runs.reserve(sc.cases.size() * sc.controllers.size());
    report::RunProgress progress(tty && !quiet, sc.cases.size() * sc.controllers.size());
    for (const auto& c : sc.cases)
      for (const auto& ctrl : sc.controllers) {
        progress.step(c.name + " / " + ctrl);
        runs.push_back(experiment.run(c, ctrl, robot::is_random(c.disturbance) ? seed : std::nullopt,
                                      [&progress](double f) { progress.within(f); }));
        if (runs.back().status() == robot::SimulationStatus::diverged) {
          progress.finish();
          std::cerr << sc.file.string() << ": error: " << robot::describe_divergence(runs.back(), sc) << '\n';
          return 1;
        }
      }
    progress.finish();

    if (!quiet) {
      std::cout << "scenario " << sc.name << " (" << scenario_path.string() << "): " << sc.trajectory.kind()
                << ", Ts = " << sc.simulation.step << " s, T_end = " << sc.simulation.horizon
                << " s, lap-2 window from " << sc.metrics.steady_from << " s\n\n";
      for (const auto& c : sc.cases) {
        std::vector<const robot::Run*> row;
        for (const auto& r : runs)
          if (r.case_name == c.name) row.push_back(&r);
        std::string title =
            "case " + c.name + " (disturbance: " + std::string(robot::disturbance_kind(c.disturbance));
        if (const auto* b = std::get_if<robot::BiasNoise>(&c.disturbance))
          title += ", seed " + std::to_string(seed.value_or(b->seed));
        report::print_runs_table(std::cout, title + ")", row);
      }
    }

    // Ensemble over seeds (random cases only): robot::run_ensemble per case.
    nlohmann::ordered_json ensemble_json;
    if (seeds > 0) {
      bool any = false;
      for (const auto& c : sc.cases) {
        const auto* b = std::get_if<robot::BiasNoise>(&c.disturbance);
        if (!b) continue;
        any = true;
        robot::EnsembleSpec spec;
        spec.case_name = c.name;
        spec.first_seed = seed.value_or(b->seed);
        spec.seeds = seeds;
        report::ProgressBar bar(!quiet, "track: ensemble " + c.name);
        robot::EnsembleOptions options;
        options.progress = [&](std::size_t d, std::size_t n) { bar(d, n); };
        const robot::EnsembleResult r = robot::run_ensemble(experiment, sc, sc.controllers,
                                                            robot::expand(spec, sc), c.name, options);
        if (report::report_diverged("track", r)) return 1;
        std::vector<report::Summary> summaries;
        for (std::size_t i = 0; i < sc.controllers.size(); ++i) {
          summaries.push_back(robot::summarize(r.of(i)));
          ensemble_json[c.name][sc.controllers[i]] = report::summary_json(summaries.back(), false);
        }
        if (quiet) continue;
        std::cout << "ensemble: case " << c.name << ", " << seeds << " seeds " << spec.first_seed << ".."
                  << spec.first_seed + seeds - 1 << " (mean ± sample std)\n";
        report::print_summary_table(
            std::cout, {"RMS_p_lap2", "MAX_p_lap2", "RMS_phi_lap2", "IAE_p", "Ts_p", "TV_w", "E_fb"},
            sc.controllers, summaries, 20, false);
        std::cout << '\n';
      }
      if (!any) std::cerr << "track: warning: --seeds: the scenario has no random case; no ensemble run\n";
    }

    if (out_dir.empty()) return 0;

    // --out: metrics.json, CSVs, plots
    nlohmann::ordered_json metrics_json = nlohmann::ordered_json::object();
    for (const auto& r : runs) {
      auto& j = metrics_json[r.case_name][r.controller];
      for (const auto& [name, value] : robot::named_metrics(r.metrics))
        j[std::string(name)] = report::json_number(value);
    }
    report::write_text(out / "metrics.json", metrics_json.dump(2) + "\n");
    if (!ensemble_json.is_null()) report::write_text(out / "ensemble.json", ensemble_json.dump(2) + "\n");
    for (const auto& r : runs) {
      std::ostringstream csv;
      robot::write_csv(csv, r.log, r.log.has_gain_factors);
      report::write_text(out / robot::run_csv_name(r), csv.str());
    }
    if (!quiet)
      std::cerr << "track: wrote " << (out / "metrics.json").string() << " and " << runs.size()
                << " CSV files\n";

    if (no_plots) return 0;
    bool has_svg = false;
    const auto png = report::gnuplot_png_terminal(has_svg);
    if (!png) {
      std::cerr
          << "track: warning: gnuplot not found (or it failed); skipping the plots (the data is written)\n";
      return 0;
    }
    if (png->empty() && !has_svg) {
      std::cerr << "track: warning: gnuplot has neither a png nor an svg terminal; skipping the plots\n";
      return 0;
    }
    const fs::path plots = out / "plots";
    fuzzy::make_output_directory(plots);
    const robot::PlotOptions options{*png, has_svg};
    std::size_t images = 0;
    for (const auto& plot_case : robot::plot_cases(sc, runs, ".."))
      for (const auto& script : robot::plot_scripts(plot_case, options)) {
        const fs::path gp = plots / (script.name + ".gp");
        report::write_text(gp, script.text);
        std::string log;
        if (!report::run_gnuplot(gp, log)) {
          std::cerr << "track: warning: gnuplot failed on " << gp.string() << ":\n" << log;
          continue;
        }
        images += (png->empty() ? 0 : 1) + (has_svg ? 1 : 0);
      }
    if (!quiet)
      std::cerr << "track: wrote " << images << " images to " << plots.string() << " (terminal "
                << (png->empty() ? "svg only" : *png) << ")\n";
    return 0;
  } catch (const std::exception& e) {
    return report::print_error("track", e);
  }
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {  // setting up the options or writing an error message threw: still no abort
    std::fputs("track: error: unexpected failure\n", stderr);
    return 1;
  }
}
