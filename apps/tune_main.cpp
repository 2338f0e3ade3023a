// tune: automatic tuning of the controllers over a training ensemble, validated on an ensemble of
// other seeds (docs/robustness.md).
//
//   tune rules/robustness/tune.ini --out out/tune     # tuned_<c>.ini per controller, validation table
//   track --scenario out/tune/tuned_fpid.ini          # the tuned F-PID, loaded unchanged
//
// Flags and I/O only; the tuner is robot/tuning.hpp.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fuzzy/error.hpp>
#include <fuzzy/io/file.hpp>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "report.hpp"
#include "robot/ensemble.hpp"
#include "robot/experiment.hpp"
#include "robot/scenario.hpp"
#include "robot/tuning.hpp"

namespace fs = std::filesystem;

namespace {

constexpr unsigned quick_evaluations = 21;  // tune --quick: 1 + 13 + 7 with the default 2:1 split

int run(int argc, char** argv) {
  CLI::App app{
      "tune: tunes each controller's parameters to minimise J = mean IAE_p + lambda * mean TV_w over the\n"
      "training ensemble of a tuning file (NLopt: a global derivative-free method, then a local one,\n"
      "with the same budget for every controller), writes tuned scenario files that `track` loads, and\n"
      "compares hand-tuned and tuned controllers on the validation ensemble (docs/robustness.md).",
      "tune"};
  app.set_version_flag("--version", std::string("tune (fuzzytrack) ") + FUZZYTRACK_VERSION);
  std::string file, out_dir;
  std::vector<std::string> only;
  unsigned threads = 0, evaluations = 0;
  bool no_plots = false, quiet = false, quick = false;
  app.add_option("FILE", file, "tuning file (INI: [tuning], [training], [validation])")
      ->required()
      ->type_name("INI");
  app.add_option("-o,--out", out_dir, "write tuned_<controller>.ini, rules/, tuning.json, validation.md here")
      ->required()
      ->type_name("DIR");
  app.add_option("--controller", only, "tune only this controller (repeatable)")
      ->type_name("NAME")
      ->take_first();
  app.add_option("-j,--threads", threads, "worker threads (default: all cores)")
      ->type_name("N")
      ->check(report::whole_number_in(1, 1024));
  app.add_option("--evaluations", evaluations,
                 "budget per controller: N evaluations of J, the start point included, shared by the two "
                 "stages in the tuning file's proportion (default: the file's 1 + global + local)")
      ->type_name("N")
      ->check(report::whole_number_in(1, 10'000'000));
  app.add_flag("--quick", quick,
               "a trial of the whole run in seconds, not a tuning: " + std::to_string(quick_evaluations) +
                   " evaluations per controller (unless --evaluations) and only the first seed of the "
                   "training and validation ensembles");
  app.add_flag("--no-plots", no_plots, "no gnuplot figure");
  app.add_flag("-q,--quiet", quiet, "no tables, no progress");
  if (const auto rc = report::parse_command_line(
          app, argc, argv,
          "failure (a bad tuning, scenario or rule file, a diverged validation run, an output that cannot be "
          "written)"))
    return *rc;

  try {
    robot::TuningFile tf = robot::load_tuning_file(file);
    if (quick) {
      tf.training.seeds = 1;
      tf.validation.seeds = 1;
      if (evaluations == 0) evaluations = quick_evaluations;
    }
    if (evaluations > 0) tf.settings = robot::with_budget(tf.settings, evaluations);
    robot::Scenario sc = robot::load_scenario(tf.scenario);
    std::vector<std::string> controllers = tf.controllers;
    if (!only.empty()) {
      for (const auto& c : only)
        if (std::find(controllers.begin(), controllers.end(), c) == controllers.end()) {
          std::cerr << "tune: error: --controller " << c << ": not among the tuning file's controllers"
                    << fuzzy::suggest(c, controllers) << '\n';
          return report::usage_status;
        }
      controllers = only;
    }
    sc.controllers = controllers;
    const robot::Experiment experiment(sc);
    for (const auto& w : experiment.warnings()) std::cerr << "tune: warning: " << w << '\n';
    for (const auto& c : controllers) try {  // setup errors first, before any run
        (void)robot::tunable_parameters(experiment, c, tf.settings);
      } catch (const robot::ConfigError& e) {
        std::cerr << tf.scenario.string() << ": error: cannot tune " << c << ": " << e.message() << '\n';
        return 1;
      }
    const auto training = robot::expand(tf.training, experiment.scenario());
    const auto validation = robot::expand(tf.validation, experiment.scenario());
    const fs::path out = out_dir;
    fuzzy::make_output_directory(out);
    robot::EnsembleOptions options;
    options.threads = threads;
    const auto& st = tf.settings;
    if (!quiet)
      std::cout << "tune " << fs::path(file).filename().string() << ": scenario " << sc.name
                << "\n  objective J = mean IAE_p + " << report::show(st.objective.lambda)
                << " * mean TV_w over the training ensemble (" << training.size() << " runs, case "
                << tf.training.case_name << ", seeds " << tf.training.first_seed << ".."
                << tf.training.first_seed + tf.training.seeds - 1 << ")\n  budget per controller: 1 + "
                << st.global_evaluations << " " << st.global_algorithm << " + " << st.local_evaluations << " "
                << st.local_algorithm << " evaluations; gains in [x0/" << report::show(st.range) << ", x0*"
                << report::show(st.range) << "]" << (st.tune_terms ? "; F-PID output-term peaks too" : "")
                << "\n  validation: " << validation.size() << " runs, seeds " << tf.validation.first_seed
                << ".." << tf.validation.first_seed + tf.validation.seeds - 1 << "\n\n";

    nlohmann::ordered_json j;
    j["scenario"] = sc.name;
    j["objective"] = {{"J", "mean IAE_p + lambda * mean TV_w"}, {"lambda", st.objective.lambda}};
    j["optimiser"] = {{"global", st.global_algorithm},
                      {"global_evaluations", st.global_evaluations},
                      {"local", st.local_algorithm},
                      {"local_evaluations", st.local_evaluations},
                      {"range", st.range},
                      {"seed", st.seed},
                      {"tune_terms", st.tune_terms}};
    j["training"] = report::spec_json(tf.training, training.size());
    j["validation"] = report::spec_json(tf.validation, validation.size());

    struct Row {
      std::string controller;
      double j_train_hand, j_train_tuned, j_val_hand, j_val_tuned;
      report::Summary hand, tuned;
      double seconds;
    };
    std::vector<Row> rows;
    robot::EnsembleResult val_all;  // hand then tuned per controller, for the box plots
    val_all.members = validation;
    for (const auto& c : controllers) {
      report::ProgressBar bar(!quiet, "tune " + c);
      const auto t0 = std::chrono::steady_clock::now();
      const robot::TuningResult r = robot::tune(
          experiment, tf, c, options,
          [&](unsigned e, unsigned n, double best) { bar(e, n, "  best J " + report::show(best, "%.6g")); });
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const fs::path written = robot::write_tuned(r, tf, experiment, out);

      // The written file, reloaded as `track` would, must give the tuned objective again.
      robot::Scenario tuned_sc = robot::load_scenario(written);
      const robot::Experiment tuned(tuned_sc);
      const double j_reload = tf.settings.objective(
          robot::run_ensemble(tuned, tuned.scenario(), {c}, training, tf.training.case_name, options).runs);
      if (j_reload != r.tuned_objective)
        throw std::runtime_error("the written " + written.string() + " gives J = " + report::exact(j_reload) +
                                 " on the training ensemble, not the tuned " +
                                 report::exact(r.tuned_objective));

      const auto hand_val = robot::run_ensemble(experiment, experiment.scenario(), {c}, validation,
                                                tf.validation.case_name, options);
      const auto tuned_val =
          robot::run_ensemble(tuned, tuned.scenario(), {c}, validation, tf.validation.case_name, options);
      if (report::report_diverged("tune", hand_val) || report::report_diverged("tune", tuned_val)) return 1;
      Row row{c,
              r.start_objective,
              r.tuned_objective,
              st.objective(hand_val.runs),
              st.objective(tuned_val.runs),
              robot::summarize(hand_val.of(0)),
              robot::summarize(tuned_val.of(0)),
              seconds};
      rows.push_back(row);
      val_all.controllers.push_back(c);
      val_all.controllers.push_back(c + "*");
      val_all.runs.insert(val_all.runs.end(), hand_val.runs.begin(), hand_val.runs.end());
      val_all.runs.insert(val_all.runs.end(), tuned_val.runs.begin(), tuned_val.runs.end());

      auto& jc = j["controllers"][c];
      jc["scenario_file"] = written.filename().string();
      jc["evaluations"] = r.evaluations;
      jc["seconds"] = seconds;
      jc["global_result"] = r.global_result;
      jc["global_evaluations_used"] = r.global_used;
      jc["local_result"] = r.local_result;
      jc["local_evaluations_used"] = r.local_used;
      jc["training_J"] = {
          {"start", r.start_objective}, {"after_global", r.global_objective}, {"tuned", r.tuned_objective}};
      jc["validation_J"] = {{"hand", row.j_val_hand}, {"tuned", row.j_val_tuned}};
      for (const auto& p : r.parameters)
        jc["parameters"][p.name] = {
            {"start", p.start}, {"tuned", p.value}, {"lower", p.lower}, {"upper", p.upper}};
      jc["validation"]["hand"] = report::summary_json(row.hand);
      jc["validation"]["tuned"] = report::summary_json(row.tuned);
      if (!quiet) {
        std::cout << c << ": J(train) " << report::show(r.start_objective, "%.5g") << " -> "
                  << report::show(r.tuned_objective, "%.5g") << " in " << r.evaluations << " evaluations ("
                  << report::show(seconds, "%.1f") << " s); wrote " << written.string()
                  << "\n  stopped: global " << st.global_algorithm << " after " << r.global_used << " of "
                  << st.global_evaluations << " evaluations: " << r.global_result << "; local "
                  << st.local_algorithm << " after " << r.local_used << " of " << st.local_evaluations << ": "
                  << r.local_result << "\n";
        for (const auto& p : r.parameters)
          std::cout << "    " << report::pad(p.name, 22, false)
                    << report::pad(report::show(p.start, "%.5g"), 10, true) << " -> "
                    << report::show(p.value, "%.5g") << '\n';
      }
    }

    // The validation table (markdown, as pasted in docs/robustness.md).
    std::ostringstream md;
    md << "| controller | gains | J train | J valid | IAE_p mean | IAE_p worst | RMS_p_lap2 mean [mm] | "
          "RMS_p_lap2 worst [mm] | MAX_p_lap2 worst [mm] | RMS_phi_lap2 mean [mrad] | TV_w mean | TV_w worst "
          "| E_fb mean |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : rows)
      for (int t = 0; t < 2; ++t) {
        const auto& s = t ? row.tuned : row.hand;
        auto f = [&](const char* m) { return report::find(s, m); };
        md << "| " << row.controller << " | " << (t ? "auto-tuned" : "hand (spec)") << " | "
           << report::show(t ? row.j_train_tuned : row.j_train_hand, "%.4f") << " | "
           << report::show(t ? row.j_val_tuned : row.j_val_hand, "%.4f") << " | "
           << report::show(f("IAE_p").mean, "%.4f") << " | " << report::show(f("IAE_p").max, "%.4f") << " | "
           << report::show(1e3 * f("RMS_p_lap2").mean, "%.3f") << " | "
           << report::show(1e3 * f("RMS_p_lap2").max, "%.3f") << " | "
           << report::show(1e3 * f("MAX_p_lap2").max, "%.3f") << " | "
           << report::show(1e3 * f("RMS_phi_lap2").mean, "%.3f") << " | "
           << report::show(f("TV_w").mean, "%.2f") << " | " << report::show(f("TV_w").max, "%.2f") << " | "
           << report::show(f("E_fb").mean, "%.3f") << " |\n";
      }
    report::write_text(out / "validation.md", md.str());
    report::write_text(out / "tuning.json", j.dump(2) + "\n");
    report::write_text(out / "validation_runs.csv", report::runs_csv(val_all));  // c = hand, c* = tuned
    if (!quiet)
      std::cout << "\nvalidation ensemble (" << validation.size() << " runs per controller):\n\n" << md.str();
    if (!no_plots && !val_all.controllers.empty()) {
      const std::string w = report::box_plots(
          val_all, out, "validation",
          "validation: hand-tuned c and auto-tuned c*, " + std::to_string(validation.size()) + " runs each");
      if (!w.empty()) std::cerr << "tune: warning: " << w << '\n';
    }
    return 0;
  } catch (const std::exception& e) {
    return report::print_error("tune", e);
  }
}
}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {  // setting up the options or writing an error message threw: still no abort
    std::fputs("tune: error: unexpected failure\n", stderr);
    return 1;
  }
}
