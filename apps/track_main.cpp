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
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <fuzzy/error.hpp>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

struct Units {
  const char* name;
  const char* unit;
};
const std::map<std::string_view, const char*> metric_units{
    {"IAE_p", "m s"},    {"ISE_p", "m² s"},   {"RMS_p", "m"},          {"MAX_p", "m"},
    {"RMS_p_lap2", "m"}, {"MAX_p_lap2", "m"}, {"IAE_phi", "rad s"},    {"ISE_phi", "rad² s"},
    {"RMS_phi", "rad"},  {"MAX_phi", "rad"},  {"RMS_phi_lap2", "rad"}, {"MAX_phi_lap2", "rad"},
    {"IAE_ex", "m s"},   {"IAE_ey", "m s"},   {"Ts_p", "s"},           {"Ts_phi", "s"},
    {"TV_v", "m/s"},     {"TV_w", "rad/s"},   {"E_u", "SI² s"},        {"E_fb", "SI² s"}};

// %-width column text; UTF-8 aware enough for the superscripts in the unit strings.
std::string pad(const std::string& s, std::size_t width, bool right) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  if (chars >= width) return s;
  const std::string fill(width - chars, ' ');
  return right ? fill + s : s + fill;
}

std::string show(double v, const char* fmt = "%.4g") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void print_table(std::ostream& os, const std::string& title, const std::vector<const robot::Run*>& runs) {
  os << title << '\n';
  std::ostringstream head;
  head << pad("metric", 14, false) << pad("unit", 8, false);
  for (const auto* r : runs) head << pad(r->controller, 11, true);
  os << head.str() << '\n' << std::string(22 + 11 * runs.size(), '-') << '\n';
  for (std::size_t i = 0; i < robot::metric_count; ++i) {
    const auto name = robot::named_metrics(runs.front()->metrics)[i].first;
    os << pad(std::string(name), 14, false) << pad(metric_units.at(name), 8, false);
    for (const auto* r : runs) os << pad(show(robot::named_metrics(r->metrics)[i].second), 11, true);
    os << '\n';
  }
  os << '\n';
}

// A number for metrics.json: +inf (never settled) has no JSON form and is written as null.
nlohmann::ordered_json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs a command, capturing stdout and stderr; returns the exit status (-1 if it could not start).
int run_command(const std::string& cmd, std::string& output) {
  output.clear();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// "pngcairo", else "png"; "" when gnuplot cannot be run.
std::optional<std::string> gnuplot_png_terminal(bool& has_svg) {
  std::string out;
  const int rc = run_command("gnuplot -e 'set terminal'", out);
  if (rc != 0) return std::nullopt;
  auto has = [&](const char* t) {
    return out.find(std::string("\n") + t + " ") != std::string::npos ||
           out.find(std::string(" ") + t + " ") != std::string::npos;
  };
  has_svg = has("svg");
  if (has("pngcairo")) return std::string("pngcairo");
  if (has("png")) return std::string("png");
  return std::string();
}

class Progress {
 public:
  Progress(bool enabled, std::size_t total) : enabled_(enabled), total_(total) {}
  void step(const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    what_ = what;
    if (!enabled_) return;
    std::fprintf(stderr, "\r\033[K[%zu/%zu] %s", done_, total_, what.c_str());
    std::fflush(stderr);
  }
  /// Fraction done of the current run (single-threaded use).
  void within(double fraction) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();  // at most 10 updates a second
    if (now - last_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
    last_ = now;
    std::fprintf(stderr, "\r\033[K[%zu/%zu] %s %3.0f%%", done_, total_, what_.c_str(), 100.0 * fraction);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && done_ > 0) std::fprintf(stderr, "\r\033[K");
  }

 private:
  bool enabled_;
  std::size_t total_, done_ = 0;
  std::string what_;
  std::chrono::steady_clock::time_point last_{};
  std::mutex mutex_;
};

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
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
      ->type_name("SEED");
  app.add_option("--seeds", seeds,
                 "also run an ensemble of N noise seeds (seed, seed+1, ...) of every random case and print "
                 "mean ± std; with --out, writes ensemble.json")
      ->type_name("N")
      ->check(CLI::Range(1u, 100000u));
  app.add_flag("--no-plots", no_plots, "with --out: write data only, no gnuplot figures");
  app.add_flag("-q,--quiet", quiet, "no tables, no progress (errors still go to stderr)");
  CLI11_PARSE(app, argc, argv);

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
          return 1;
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
          return 1;
        }
      std::vector<std::string> kept;
      for (const auto& c : scenario.controllers)
        if (std::find(only_controllers.begin(), only_controllers.end(), c) != only_controllers.end())
          kept.push_back(c);
      scenario.controllers = kept;
    }

    const robot::Experiment experiment(scenario);  // loads the rule files; throws on errors
    const robot::Scenario& sc = experiment.scenario();
    const bool tty = ::isatty(STDERR_FILENO) != 0;

    // The runs, case by case.
    std::vector<robot::Run> runs;
    runs.reserve(sc.cases.size() * sc.controllers.size());
    Progress progress(tty && !quiet, sc.cases.size() * sc.controllers.size());
    for (const auto& c : sc.cases)
      for (const auto& ctrl : sc.controllers) {
        progress.step(c.name + " / " + ctrl);
        runs.push_back(experiment.run(c, ctrl, robot::is_random(c.disturbance) ? seed : std::nullopt,
                                      [&progress](double f) { progress.within(f); }));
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
        print_table(std::cout, title + ")", row);
      }
    }

    // Ensemble over seeds (random cases only).
    nlohmann::ordered_json ensemble_json;
    if (seeds > 0) {
      struct Job {
        const robot::CaseConfig* c;
        std::string controller;
        std::uint32_t seed;
      };
      std::vector<Job> jobs;
      for (const auto& c : sc.cases) {
        const auto* b = std::get_if<robot::BiasNoise>(&c.disturbance);
        if (!b) continue;
        const std::uint32_t s0 = seed.value_or(b->seed);
        for (const auto& ctrl : sc.controllers)
          for (unsigned i = 0; i < seeds; ++i) jobs.push_back({&c, ctrl, s0 + i});
      }
      if (jobs.empty()) {
        std::cerr << "track: warning: --seeds: the scenario has no random case; no ensemble run\n";
      } else {
        std::vector<robot::Metrics> results(jobs.size());
        std::atomic<std::size_t> next{0};
        Progress ep(!quiet && tty, jobs.size());
        std::atomic<std::size_t> done{0};
        auto worker = [&] {
          for (std::size_t j; (j = next++) < jobs.size();) {
            results[j] = experiment.run(*jobs[j].c, jobs[j].controller, jobs[j].seed).metrics;
            ep.step("ensemble " + jobs[j].c->name + " / " + jobs[j].controller);
            const std::size_t d = ++done;
            if (!quiet && !tty && d % std::max<std::size_t>(1, jobs.size() / 10) == 0)
              std::fprintf(stderr, "track: ensemble %zu/%zu runs\n", d, jobs.size());
          }
        };
        const unsigned n_threads = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < n_threads; ++t) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
        ep.finish();

        const char* shown[] = {"RMS_p_lap2", "MAX_p_lap2", "RMS_phi_lap2", "IAE_p", "Ts_p", "TV_w", "E_fb"};
        for (const auto& c : sc.cases) {
          if (!robot::is_random(c.disturbance)) continue;
          std::map<std::string, std::vector<std::pair<std::string_view, robot::MetricSummary>>> per;
          for (const auto& ctrl : sc.controllers) {
            std::vector<robot::Metrics> ms;
            for (std::size_t j = 0; j < jobs.size(); ++j)
              if (jobs[j].c == &c && jobs[j].controller == ctrl) ms.push_back(results[j]);
            per[ctrl] = robot::summarize(ms);
            auto& jc = ensemble_json[c.name][ctrl];
            for (const auto& [name, s] : per[ctrl])
              jc[std::string(name)] = {{"mean", json_number(s.mean)},
                                       {"std", json_number(s.stddev)},
                                       {"min", json_number(s.min)},
                                       {"max", json_number(s.max)}};
          }
          if (quiet) continue;
          const auto* b = std::get_if<robot::BiasNoise>(&c.disturbance);
          const std::uint32_t s0 = seed.value_or(b->seed);
          std::cout << "ensemble: case " << c.name << ", " << seeds << " seeds " << s0 << ".."
                    << s0 + seeds - 1 << " (mean ± sample std)\n";
          std::ostringstream head;
          head << pad("metric", 14, false);
          for (const auto& ctrl : sc.controllers) head << pad(ctrl, 20, true);
          std::cout << head.str() << '\n' << std::string(14 + 20 * sc.controllers.size(), '-') << '\n';
          for (const char* m : shown) {
            std::cout << pad(m, 14, false);
            for (const auto& ctrl : sc.controllers)
              for (const auto& [name, s] : per[ctrl])
                if (name == m) std::cout << pad(show(s.mean) + " ± " + show(s.stddev, "%.2g"), 20, true);
            std::cout << '\n';
          }
          std::cout << '\n';
        }
      }
    }

    if (out_dir.empty()) return 0;

    // --out: metrics.json, CSVs, plots
    const fs::path out = out_dir;
    fs::create_directories(out);
    nlohmann::ordered_json metrics_json = nlohmann::ordered_json::object();
    for (const auto& r : runs) {
      auto& j = metrics_json[r.case_name][r.controller];
      for (const auto& [name, value] : robot::named_metrics(r.metrics))
        j[std::string(name)] = json_number(value);
    }
    write_text(out / "metrics.json", metrics_json.dump(2) + "\n");
    if (!ensemble_json.is_null()) write_text(out / "ensemble.json", ensemble_json.dump(2) + "\n");

    std::map<std::string, robot::PlotCase> plot_cases;
    for (const auto& r : runs) {
      const fs::path csv = out / (r.case_name + "_" + r.controller + ".csv");
      std::ofstream f(csv, std::ios::binary);
      robot::write_csv(f, r.log, r.log.has_gain_factors);
      if (!f) throw std::runtime_error("cannot write " + csv.string());
      auto& pc = plot_cases[r.case_name];
      pc.name = r.case_name;
      pc.scenario = sc.name;
      pc.steady_from = sc.metrics.steady_from;
      const robot::DisturbanceConfig& d = sc.find_case(r.case_name)->disturbance;
      pc.disturbed = !std::holds_alternative<robot::NoDisturbance>(d);
      pc.v_max = sc.simulation.v_max;
      pc.w_max = sc.simulation.w_max;
      if (const auto* b = std::get_if<robot::BiasNoise>(&d)) {
        pc.bias_v = b->bias[0];
        pc.bias_w = b->bias[1];
        pc.bound = b->bound;
      }
      pc.runs.push_back({r.controller, fs::absolute(csv), r.log.has_gain_factors});
    }
    for (auto& [name, pc] : plot_cases) {  // zoom on the transient: until the slowest settles
      std::vector<const robot::SimulationLog*> logs;
      double until = 1.0;
      for (const auto& r : runs)
        if (r.case_name == name) {
          logs.push_back(&r.log);
          if (std::isfinite(r.metrics.Ts_p)) until = std::max(until, r.metrics.Ts_p);
        }
      pc.transient_box = robot::transient_box(logs, std::min(until, 10.0));
    }
    if (!quiet)
      std::cerr << "track: wrote " << (out / "metrics.json").string() << " and " << runs.size()
                << " CSV files\n";

    if (no_plots) return 0;
    bool has_svg = false;
    const auto png = gnuplot_png_terminal(has_svg);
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
    fs::create_directories(plots);
    robot::PlotOptions options{*png, has_svg, fs::absolute(plots)};
    std::size_t images = 0;
    for (const auto& c : sc.cases) {
      for (const auto& script : robot::plot_scripts(plot_cases.at(c.name), options)) {
        const fs::path gp = plots / (script.name + ".gp");
        write_text(gp, script.text);
        std::string log;
        if (run_command("gnuplot " + shell_quote(gp.string()), log) != 0) {
          std::cerr << "track: warning: gnuplot failed on " << gp.string() << ":\n" << log;
          continue;
        }
        images += (png->empty() ? 0 : 1) + (has_svg ? 1 : 0);
      }
    }
    if (!quiet)
      std::cerr << "track: wrote " << images << " images to " << plots.string() << " (terminal "
                << (png->empty() ? "svg only" : *png) << ")\n";
    return 0;
  } catch (const fuzzy::Error& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "track: error: " << e.what() << '\n';
    return 1;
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
