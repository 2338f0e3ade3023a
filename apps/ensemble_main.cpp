// ensemble: a Monte Carlo robustness ensemble of the tracking experiment (docs/robustness.md).
//
//   ensemble rules/robustness/ensemble.ini                 # table of mean ± std (worst) per controller
//   ensemble rules/robustness/ensemble.ini --out out/      # + ensemble.json, runs.csv, box plots
//   ensemble FILE --threads 1                              # the same numbers, bit for bit
//   mpirun -np 2 ensemble_mpi FILE --out out/              # split over MPI ranks, gathered on rank 0
//
// Compiled twice from this file: `ensemble` and, when MPI is found, `ensemble_mpi`
// (FUZZYTRACK_MPI). Flags and I/O only; the ensemble is robot/ensemble.hpp.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fuzzy/io/file.hpp>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "report.hpp"
#include "robot/ensemble.hpp"
#include "robot/experiment.hpp"
#include "robot/scenario.hpp"

#ifdef FUZZYTRACK_MPI
#include <mpi.h>
#endif

namespace fs = std::filesystem;

namespace {

struct Ranks {
  int rank = 0, size = 1;
};

// Gathers every rank's block of metrics (20 doubles per run) on rank 0, in slot order.
std::vector<robot::Metrics> gather(const std::vector<robot::Metrics>& mine, std::size_t total,
                                   const Ranks& r) {
#ifdef FUZZYTRACK_MPI
  constexpr int w = static_cast<int>(robot::metric_count);
  std::vector<double> send;
  for (const auto& m : mine)
    for (const double v : robot::metric_values(m)) send.push_back(v);
  std::vector<int> counts(static_cast<std::size_t>(r.size)), displs(static_cast<std::size_t>(r.size));
  for (int k = 0; k < r.size; ++k) {
    const std::size_t b = total * static_cast<std::size_t>(k) / static_cast<std::size_t>(r.size);
    const std::size_t e = total * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(r.size);
    counts[static_cast<std::size_t>(k)] = static_cast<int>(e - b) * w;
    displs[static_cast<std::size_t>(k)] = static_cast<int>(b) * w;
  }
  std::vector<double> all(r.rank == 0 ? total * robot::metric_count : 0);
  MPI_Gatherv(send.data(), static_cast<int>(send.size()), MPI_DOUBLE, all.data(), counts.data(),
              displs.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::vector<robot::Metrics> out;
  for (std::size_t i = 0; r.rank == 0 && i < total; ++i)
    out.push_back(robot::metrics_from_values(std::span<const double, robot::metric_count>(
        all.data() + i * robot::metric_count, robot::metric_count)));
  return out;
#else
  (void)total;
  (void)r;
  return mine;
#endif
}

int run(int argc, char** argv, const Ranks& ranks) {
  const bool root = ranks.rank == 0;
  const std::string program = FUZZYTRACK_IS_MPI ? "ensemble_mpi" : "ensemble";
  CLI::App app{
      program +
          ": a Monte Carlo robustness ensemble (noise seeds x initial-pose offsets x perturbations) of\n"
          "the tracking experiment for a set of controllers; prints mean ± std (worst case) per controller\n"
          "(docs/robustness.md)." +
          std::string(FUZZYTRACK_IS_MPI ? "\nThe MPI build of `ensemble`: the runs are split over the ranks "
                                          "(mpirun -np N ensemble_mpi FILE)."
                                        : ""),
      program};
  app.set_version_flag("--version", program + " (fuzzytrack) " + FUZZYTRACK_VERSION);
  std::string file, out_dir;
  unsigned threads = 0;
  bool no_plots = false, quiet = false;
  app.add_option("FILE", file,
                 "ensemble file (INI, section [ensemble]); e.g. rules/robustness/ensemble.ini")
      ->required()
      ->type_name("INI");
  app.add_option("-o,--out", out_dir, "write ensemble.json, runs.csv and box plots (ensemble.png/.svg) here")
      ->type_name("DIR");
  app.add_option(
         "-j,--threads", threads,
         FUZZYTRACK_IS_MPI ? "worker threads per rank (default 1)" : "worker threads (default: all cores)")
      ->type_name("N")
      ->check(report::whole_number_in(1, 1024));
  app.add_flag("--no-plots", no_plots, "with --out: no gnuplot figure");
  app.add_flag("-q,--quiet", quiet, "no table, no progress");
  if (const auto rc = report::parse_command_line(
          app, argc, argv,
          "failure (a bad ensemble, scenario or rule file, a diverged run, an output that cannot be written)",
          root))
    return *rc;
  if (FUZZYTRACK_IS_MPI && threads == 0) threads = 1;

  try {
    const robot::EnsembleFile ef = robot::load_ensemble_file(file);
    robot::Scenario sc = robot::load_scenario(ef.scenario);
    sc.controllers = ef.controllers;
    const robot::Experiment experiment(sc);
    for (const auto& w : experiment.warnings())
      if (root) std::cerr << program << ": warning: " << w << '\n';
    const fs::path out = out_dir;
    // before the runs, on every rank (an error on rank 0 alone would leave the others waiting in
    // the gather): a bad --out fails fast
    if (!out.empty()) fuzzy::make_output_directory(out);
    const auto members = robot::expand(ef.spec, experiment.scenario());
    const std::size_t total = members.size() * ef.controllers.size();
    const std::size_t begin =
        total * static_cast<std::size_t>(ranks.rank) / static_cast<std::size_t>(ranks.size);
    const std::size_t end =
        total * static_cast<std::size_t>(ranks.rank + 1) / static_cast<std::size_t>(ranks.size);

    report::ProgressBar bar(root && !quiet, program);
    robot::EnsembleOptions options;
    options.threads = threads;
    options.progress = [&](std::size_t d, std::size_t n) { bar(d, n); };
    const auto t0 = std::chrono::steady_clock::now();
    const auto mine = robot::run_slots(experiment, experiment.scenario(), ef.controllers, members,
                                       ef.spec.case_name, begin, end, options);
    robot::EnsembleResult result;
    result.controllers = ef.controllers;
    result.members = members;
    result.runs = gather(mine, total, ranks);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!root) return 0;
    if (report::report_diverged(program, result)) return 1;

    const unsigned used = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    if (!quiet)
      std::fprintf(stderr, "%s: %zu runs in %.3f s (%d rank%s x %u thread%s)\n", program.c_str(), total,
                   seconds, ranks.size, ranks.size > 1 ? "s" : "", used, used > 1 ? "s" : "");
    std::vector<report::Summary> summaries;
    for (std::size_t c = 0; c < ef.controllers.size(); ++c)
      summaries.push_back(robot::summarize(result.of(c)));
    if (!quiet) {
      std::cout << "ensemble " << fs::path(file).filename().string() << ": scenario " << sc.name << ", case "
                << ef.spec.case_name << ", " << members.size() << " runs per controller (" << ef.spec.seeds
                << " seeds from " << ef.spec.first_seed << " x " << ef.spec.offsets.size()
                << " pose offsets x "
                << members.size() / (std::size_t{ef.spec.seeds} * ef.spec.offsets.size())
                << " perturbations)\nmean ± sample std (worst = max over the runs)\n\n";
      report::print_table(std::cout, ef.controllers, summaries);
    }
    if (out.empty()) return 0;
    nlohmann::ordered_json j;
    j["scenario"] = sc.name;
    j["ensemble"] = report::spec_json(ef.spec, members.size());
    for (std::size_t c = 0; c < ef.controllers.size(); ++c)
      j["controllers"][ef.controllers[c]] = report::summary_json(summaries[c]);
    report::write_text(out / "ensemble.json", j.dump(2) + "\n");
    report::write_text(out / "runs.csv", report::runs_csv(result));
    if (!no_plots) {
      const std::string warning =
          report::box_plots(result, out, "ensemble",
                            "ensemble: " + sc.name + ", case " + ef.spec.case_name + ", " +
                                std::to_string(members.size()) + " runs per controller");
      if (!warning.empty()) std::cerr << program << ": warning: " << warning << '\n';
    }
    if (!quiet) std::cerr << program << ": wrote " << (out / "ensemble.json").string() << ", runs.csv\n";
    return 0;
  } catch (const std::exception& e) {
    return root ? report::print_error(program, e) : 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Ranks ranks;
#ifdef FUZZYTRACK_MPI
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &ranks.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks.size);
#endif
  int rc = 1;
  try {
    rc = run(argc, argv, ranks);
  } catch (...) {  // setting up the options or writing an error message threw: still no abort
    std::fputs(FUZZYTRACK_IS_MPI ? "ensemble_mpi: error: unexpected failure\n"
                                 : "ensemble: error: unexpected failure\n",
               stderr);
  }
#ifdef FUZZYTRACK_MPI
  int worst = 0;  // every rank reads the same file, so they agree; take the max to be safe
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
#else
  return rc;
#endif
}
