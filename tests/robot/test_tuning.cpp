// Tests of robot/tuning.hpp (robot::tuning, built when NLopt is found): the objective against its
// definition, the tuned objective never above the start, the budget, a written tuned scenario (and
// tuned rule files) that reload and reproduce the tuned objective bit for bit, and the errors of
// tuning files.
#ifdef FUZZYTRACK_HAS_TUNING
#include <catch2/catch.hpp>
#include <cmath>
#include <fuzzy/error.hpp>
#include <fuzzy/io/description.hpp>
#include <string>
#include <vector>

#include "robot/ensemble.hpp"
#include "robot/experiment.hpp"
#include "robot/scenario.hpp"
#include "robot/tuning.hpp"
#include "temp_dir.hpp"

using robot_test::source_path;

namespace {

// The shipped scenario cut to 4 s (window from 2 s), written next to the shipped one's rule paths.
std::string short_scenario_text() {
  std::string text = robot_test::read_text(source_path("rules/scenarios/paper.ini"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"horizon = 60", "horizon = 4"}, {"steady_from = 30", "steady_from = 2"}}) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("paper.ini changed: no '" + from + "'");
    text.replace(at, from.size(), to);
  }
  // absolute rule paths, so the file may live anywhere
  for (const char* g : {"kp", "ki", "kd"}) {
    const std::string from = std::string(g) + " = ../paper/" + g + ".ini";
    text.replace(text.find(from), from.size(),
                 std::string(g) + " = " + source_path(std::string("rules/paper/") + g + ".ini").string());
  }
  const std::string flc = "engine = ../paper/flc.ini";
  text.replace(text.find(flc), flc.size(), "engine = " + source_path("rules/paper/flc.ini").string());
  return text;
}

std::string tuning_text(const std::string& controllers, int global, int local, bool terms) {
  return "[tuning]\nscenario = short.ini\ncontrollers = " + controllers +
         "\nlambda = 0.005\nglobal_evaluations = " + std::to_string(global) +
         "\nlocal_evaluations = " + std::to_string(local) + "\ntune_terms = " + (terms ? "true" : "false") +
         "\nseed = 3\n[training]\ncase = dist\nfirst_seed = 1\nseeds = 2\noffsets = 0 0 0 | 0.05 0 0.3\n"
         "[validation]\ncase = dist\nfirst_seed = 100\nseeds = 2\n";
}

struct Setup {
  robot_test::TempDir dir;
  robot::TuningFile file;
  robot::Experiment experiment;
  std::vector<robot::EnsembleMember> training;
  Setup(const std::string& controllers, int global, int local, bool terms)
      : file(make(dir, controllers, global, local, terms)),
        experiment(robot::load_scenario(file.scenario)),
        training(robot::expand(file.training, experiment.scenario())) {}
  static robot::TuningFile make(const robot_test::TempDir& d, const std::string& c, int g, int l, bool t) {
    robot_test::write_text(d / "short.ini", short_scenario_text());
    robot_test::write_text(d / "tune.ini", tuning_text(c, g, l, t));
    return robot::load_tuning_file(d / "tune.ini");
  }
};

/// The tuning objective J of controller `c` in `ex` over the ensemble `members` (case "dist").
double ensemble_j(const robot::TuningFile& tf, const std::string& c, const robot::Experiment& ex,
                  const std::vector<robot::EnsembleMember>& members) {
  return tf.settings.objective(robot::run_ensemble(ex, ex.scenario(), {c}, members, "dist", {}).runs);
}

}  // namespace

TEST_CASE("the objective is mean IAE_p + lambda mean TV_w", "[robot][tuning]") {
  std::vector<robot::Metrics> runs(3, robot::Metrics{});
  runs[0].IAE_p = 0.25, runs[1].IAE_p = 0.5, runs[2].IAE_p = 0.75;
  runs[0].TV_w = 10, runs[1].TV_w = 20, runs[2].TV_w = 60;
  const robot::Objective j{0.01};
  CHECK(j(runs) == Approx(0.5 + 0.01 * 30.0).epsilon(1e-15));
  runs[1].IAE_p = std::numeric_limits<double>::infinity();
  CHECK(j(runs) == 1e9);
}

TEST_CASE("parameters per controller, applied to the scenario", "[robot][tuning]") {
  const Setup s("kanayama samson pid fpid flc", 0, 0, true);
  robot::TuningSettings st;
  CHECK(robot::tunable_parameters(s.experiment, "pid", st).size() == 9);
  CHECK(robot::tunable_parameters(s.experiment, "fpid", st).size() == 15);
  CHECK(robot::tunable_parameters(s.experiment, "flc", st).size() == 9);
  CHECK(robot::tunable_parameters(s.experiment, "kanayama", st).size() == 3);
  CHECK(robot::tunable_parameters(s.experiment, "samson", st).size() == 2);
  st.tune_terms = true;
  auto p = robot::tunable_parameters(s.experiment, "fpid", st);
  REQUIRE(p.size() == 15 + 4);  // K_P: PS, PM; K_I: PS; K_D: PS
  CHECK(p[15].name == "kp.PS");
  CHECK(p[15].start == Approx(1.0 / 3.0).epsilon(1e-15));
  CHECK(p[15].lower > 0.0);
  CHECK(p[15].upper < p[16].lower);  // peaks stay ordered
  CHECK(p[0].name == "pid x.gp");
  CHECK(p[0].lower == 6.0 / 4.0);
  CHECK(p[0].upper == 6.0 * 4.0);
  p[0].value = 12.5;
  p[14].value = 3.25;  // pid phi.de_max
  const robot::Scenario changed = robot::apply_parameters(s.experiment.scenario(), p);
  CHECK(changed.pid.channels[0].gp == 12.5);
  CHECK(changed.pid.channels[2].de_max == 3.25);
  CHECK(changed.pid.channels[1].gp == 67.5);
  // the terms at their start: the edited engines give the shipped factors
  const auto engines = robot::tuned_engines(s.experiment, p);
  REQUIRE(engines.size() == 3);
  const auto& kp = engines.at(s.experiment.scenario().fpid_engines[0][0]);
  std::vector<double> in{0.3, -0.7}, a(1), b(1);
  auto ws = kp.make_workspace();
  kp.evaluate(in, a, ws);
  const auto& original = s.experiment.engine(s.experiment.scenario().fpid_engines[0][0]);
  auto ws2 = original.make_workspace();
  original.evaluate(in, b, ws2);
  CHECK(a[0] == Approx(b[0]).epsilon(1e-12));
  CHECK_THROWS_AS(robot::tunable_parameters(s.experiment, "lqr", st), robot::ConfigError);
}

TEST_CASE("tuning lowers the training objective within the budget, and the written files reproduce it",
          "[robot][tuning]") {
  for (const bool terms : {false, true}) {
    const std::string controller = terms ? "fpid" : "samson";
    const Setup s(controller, 12, 8, terms);
    robot::EnsembleOptions o;
    o.threads = 2;
    unsigned calls = 0;
    const robot::TuningResult r =
        robot::tune(s.experiment, s.file, controller, o, [&](unsigned e, unsigned n, double) {
          ++calls;
          CHECK(e <= n);
        });
    INFO(controller << ": J " << r.start_objective << " -> " << r.tuned_objective);
    // the start objective is J of the scenario as it stands, computed here from its ensemble
    const auto start_runs =
        robot::run_ensemble(s.experiment, s.experiment.scenario(), {controller}, s.training, "dist", {}).runs;
    double iae = 0, tv = 0;
    for (const auto& m : start_runs) iae += m.IAE_p, tv += m.TV_w;
    CHECK(r.start_objective == Approx(iae / 4 + 0.005 * tv / 4).epsilon(1e-14));
    CHECK(r.tuned_objective <= r.start_objective);
    CHECK(r.global_objective <= r.start_objective);
    CHECK(r.tuned_objective <= r.global_objective);
    CHECK(r.evaluations <= 1 + 12 + 8);
    CHECK(calls == r.evaluations);
    // each stage's count, within its budget, and how it stopped in words
    CHECK(r.global_used <= 12);
    CHECK(r.local_used <= 8);
    CHECK(1 + r.global_used + r.local_used == r.evaluations);
    for (const std::string* stop : {&r.global_result, &r.local_result})
      CHECK_THAT(*stop, Catch::StartsWith("max evaluations reached") || Catch::StartsWith("xtol reached") ||
                            Catch::StartsWith("ftol reached") || Catch::StartsWith("roundoff limited") ||
                            Catch::Equals("success"));
    if (r.global_result.rfind("max evaluations reached", 0) == 0) CHECK(r.global_used == 12);
    for (const auto& p : r.parameters) {
      CHECK(p.value >= p.lower * (1 - 1e-12));
      CHECK(p.value <= p.upper * (1 + 1e-12));
    }
    // J at the tuned values, evaluated again, serially
    robot::EnsembleOptions serial;
    serial.threads = 1;
    CHECK(robot::evaluate_objective(s.experiment, controller, r.parameters, s.training, "dist",
                                    s.file.settings.objective, serial) == r.tuned_objective);

    // the written scenario (and tuned rule files) reload and give the tuned J bit for bit
    robot_test::TempDir out;
    const auto written = robot::write_tuned(r, s.file, s.experiment, out.path() / "tuned");
    const robot::Experiment reloaded(robot::load_scenario(written));
    CHECK(reloaded.scenario().controllers == std::vector<std::string>{controller});
    const auto runs =
        robot::run_ensemble(reloaded, reloaded.scenario(), {controller}, s.training, "dist", serial).runs;
    CHECK(s.file.settings.objective(runs) == r.tuned_objective);
    if (terms) {
      const auto kp = fuzzy::load_engine((out.path() / "tuned/rules/fpid_kp.ini").string());
      const auto& terms_kp = kp.spec().outputs[0].terms;
      REQUIRE(terms_kp.size() == 4);
      for (const auto& p : r.parameters)
        if (p.name == "kp.PS") CHECK(std::get<fuzzy::Triangle>(terms_kp[1].mf).b == p.value);
    }
    // and the same tuning again is the same (deterministic for a seed)
    robot::EnsembleOptions one;
    one.threads = 1;
    const robot::TuningResult again = robot::tune(s.experiment, s.file, controller, one);
    CHECK(again.tuned_objective == r.tuned_objective);
  }
}

TEST_CASE("a budget of N evaluations is shared by the stages in the file's proportion", "[robot][tuning]") {
  robot::TuningSettings st;  // 400 global + 200 local
  const auto quick = robot::with_budget(st, 21);
  CHECK(quick.global_evaluations == 13);  // 20 * 400/600 = 13.3
  CHECK(quick.local_evaluations == 7);
  CHECK(robot::with_budget(st, 901).global_evaluations == 600);
  CHECK(robot::with_budget(st, 901).local_evaluations == 300);
  CHECK(robot::with_budget(st, 1).global_evaluations + robot::with_budget(st, 1).local_evaluations == 0);
  st.global_evaluations = 0;
  st.local_evaluations = 0;
  CHECK(robot::with_budget(st, 11).global_evaluations == 10);
  CHECK(robot::with_budget(st, 11).local_evaluations == 0);
  // the rest of the settings is kept
  st.local_algorithm = "LN_SBPLX";
  CHECK(robot::with_budget(st, 5).local_algorithm == "LN_SBPLX");
}

TEST_CASE("set_ini_value replaces, adds to a section, or adds a section", "[robot][tuning]") {
  const std::string text = "; c\n[a]\nx = 1 ; old\ny = 2\n\n[b]\nx = 3\n";
  CHECK(robot::set_ini_value(text, "a", "x", "5") == "; c\n[a]\nx = 5\ny = 2\n\n[b]\nx = 3\n");
  CHECK(robot::set_ini_value(text, "b", "z", "6") == "; c\n[a]\nx = 1 ; old\ny = 2\n\n[b]\nx = 3\nz = 6\n");
  CHECK(robot::set_ini_value(text, "a", "z", "7") == "; c\n[a]\nx = 1 ; old\ny = 2\nz = 7\n\n[b]\nx = 3\n");
  CHECK(robot::set_ini_value(text, "c", "k", "8") == text + "\n[c]\nk = 8\n");
}

TEST_CASE("tuning files: bad input named by file, line and key", "[robot][tuning]") {
  robot_test::TempDir dir;
  robot_test::write_text(dir / "short.ini", short_scenario_text());
  const std::string good = tuning_text("pid", 1, 1, false);
  auto error_of = [&](std::string text, const std::string& from, const std::string& to) {
    if (!from.empty()) {
      const auto at = text.find(from);
      REQUIRE(at != std::string::npos);
      text.replace(at, from.size(), to);
    }
    robot_test::write_text(dir / "t.ini", text);
    try {
      (void)robot::load_tuning_file(dir / "t.ini");
    } catch (const fuzzy::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error_of(good, "", "") == "no error");
  CHECK_THAT(error_of(good, "lambda = 0.005", "lambda = -1"),
             Catch::Contains("t.ini:4:10: error: [tuning] lambda"));
  CHECK_THAT(error_of(good, "seed = 3", "seed = 3\nglobal = LN_BOBYQA"),
             Catch::Contains(
                 "t.ini:9:10: error: [tuning] global: expected a derivative-free NLopt algorithm named GN_"));
  CHECK_THAT(error_of(good, "seed = 3", "seed = 3\nlocal = LN_BOBYQUA"),
             Catch::Contains("[tuning] local: expected a derivative-free NLopt algorithm named LN_"));
  CHECK_THAT(error_of(good, "tune_terms = false", "tune_terms = maybe"),
             Catch::Contains("[tuning] tune_terms: expected true or false"));
  CHECK_THAT(error_of(good, "controllers = pid", "controllers = pid lqr"),
             Catch::Contains("t.ini:3:15: error: [tuning] controllers: unknown controller 'lqr'"));
  CHECK_THAT(
      error_of(good, "first_seed = 100", "first_seed = 2"),
      Catch::Contains("[validation] first_seed: the validation seeds 2..3 overlap the training seeds 1..2"));
  CHECK_THAT(error_of(good, "global_evaluations = 1", "global_evaluations = lots"),
             Catch::Contains("t.ini:5:22: error: [tuning] global_evaluations: expected an integer"));
  CHECK_THAT(error_of(good, "[validation]\ncase = dist\nfirst_seed = 100\nseeds = 2\n", ""),
             Catch::Contains("needs a section [validation]"));
  CHECK_THAT(error_of(good, "seed = 3", "seed = 3\nrange = 0.5"),
             Catch::Contains("[tuning] range: expected a factor > 1"));
  CHECK_THAT(error_of(good, "lambda = 0.005", "lambda = 1e400"),
             Catch::Contains("t.ini:4:10: error: [tuning] lambda: '1e400' is out of range for a double"));
  CHECK_THAT(error_of(good, "scenario = short.ini", "scenario = ../copied/short.ini"),
             Catch::Contains("[tuning] scenario: no such file '../copied/short.ini' (relative to " +
                             std::filesystem::absolute(dir.path()).lexically_normal().string() + ")"));
  CHECK_THROWS_WITH(
      robot::load_tuning_file(dir.path()),
      Catch::Contains("cannot read tuning file '" + dir.path().string() + "': it is a directory"));
  // the shipped tuning file reads
  CHECK(robot::load_tuning_file(source_path("rules/robustness/tune.ini")).validation.seeds == 50);
}
TEST_CASE("the shipped tuned scenarios: inside the box, better on the training set", "[robot][tuning]") {
  const robot::TuningFile tf = robot::load_tuning_file(source_path("rules/robustness/tune.ini"));
  const robot::Experiment paper(robot::load_scenario(tf.scenario));
  const auto training = robot::expand(tf.training, paper.scenario());
  for (const std::string c : {"kanayama", "samson", "pid", "fpid", "flc"}) {
    INFO(c);
    const robot::Experiment tuned(robot::load_scenario(source_path("rules/tuned/tuned_" + c + ".ini")));
    // every tuned number lies in [x0/range, x0*range] around the paper scenario's value
    auto params = robot::tunable_parameters(paper, c, tf.settings);
    const auto tuned_values = robot::tunable_parameters(tuned, c, robot::TuningSettings{});
    for (std::size_t i = 0; i < tuned_values.size(); ++i) {
      CHECK(tuned_values[i].start >= params[i].lower * (1 - 1e-15));
      CHECK(tuned_values[i].start <= params[i].upper * (1 + 1e-15));
    }
    CHECK(ensemble_j(tf, c, tuned, training) < ensemble_j(tf, c, paper, training));
  }
}

TEST_CASE("regression guard: the tuned scenarios' validation J as rules/tuned/validation.md says",
          "[robot][tuning][regression-guard]") {
  // Not a reference: rules/tuned/validation.md is this tuner's own output (tests/data/README.md,
  // "Regression guards"). The check catches a change of the simulation, the metrics or the tuned
  // files that moves the validation objective of docs/robustness.md's table (4 decimals).
  const robot::TuningFile tf = robot::load_tuning_file(source_path("rules/robustness/tune.ini"));
  const robot::Experiment paper(robot::load_scenario(tf.scenario));
  const auto validation = robot::expand(tf.validation, paper.scenario());
  const std::string table = robot_test::read_text(source_path("rules/tuned/validation.md"));
  for (const std::string c : {"pid", "fpid"}) {
    INFO(c);
    const robot::Experiment tuned(robot::load_scenario(source_path("rules/tuned/tuned_" + c + ".ini")));
    const std::string row = "| " + c + " | auto-tuned | ";
    const auto at = table.find(row);
    REQUIRE(at != std::string::npos);
    const double j_valid = std::stod(table.substr(table.find(" | ", at + row.size()) + 3, 6));
    CHECK(ensemble_j(tf, c, tuned, validation) == Approx(j_valid).margin(5e-5));
  }
}
#else
#include <catch2/catch.hpp>

TEST_CASE("tuning (robot::tuning)", "[robot][tuning]") {
  WARN("skipped: NLopt not found at configure time (apt-get install libnlopt-cxx-dev), "
       "robot::tuning not built");
}
#endif
