// Tests of robot/ensemble.hpp: the members, statistics against runs done one by one through
// robot::Experiment, thread-count independence (bit for bit), slot ranges (the MPI split), and the
// errors of ensemble files.
#include <catch2/catch.hpp>
#include <cmath>
#include <fuzzy/error.hpp>
#include <string>
#include <vector>

#include "robot/ensemble.hpp"
#include "robot/experiment.hpp"
#include "robot/scenario.hpp"
#include "temp_dir.hpp"

using robot_test::source_path;

namespace {

// The shipped scenario cut to 4 s with the window from 2 s, so a run takes a fraction of a ms.
robot::Scenario short_scenario() {
  std::string text = robot_test::read_text(source_path("rules/scenarios/paper.ini"));
  auto set = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("paper.ini changed: no '" + from + "'");
    text.replace(at, from.size(), to);
  };
  set("horizon = 60", "horizon = 4");
  set("steady_from = 30", "steady_from = 2");
  return robot::parse_scenario(text, source_path("rules/scenarios/short.ini"));
}

const robot::Experiment& short_experiment() {
  static const robot::Experiment ex(short_scenario());
  return ex;
}

bool same(const robot::Metrics& a, const robot::Metrics& b) {
  const auto va = robot::metric_values(a), vb = robot::metric_values(b);
  for (std::size_t i = 0; i < va.size(); ++i)
    if (!(va[i] == vb[i] || (std::isnan(va[i]) && std::isnan(vb[i])))) return false;
  return true;
}

robot::EnsembleSpec small_spec() {
  robot::EnsembleSpec spec;
  spec.case_name = "dist";
  spec.first_seed = 7;
  spec.seeds = 3;
  spec.offsets = {robot::Pose(0, 0, 0), robot::Pose(0.05, -0.05, 0.3)};
  return spec;
}

}  // namespace

TEST_CASE("members are the product of the lists, seeds fastest", "[robot][ensemble]") {
  const auto& ex = short_experiment();
  robot::EnsembleSpec spec = small_spec();
  spec.bias_v = {0.0, 0.04};
  spec.steps = {0.01, 0.02};
  const auto m = robot::expand(spec, ex.scenario());
  REQUIRE(m.size() == 2u * 2u * 2u * 3u);
  CHECK(m[0].seed == 7);
  CHECK(m[1].seed == 8);
  CHECK(m[2].seed == 9);
  CHECK(m[3].offset[0] == 0.05);  // next offset after the seeds
  CHECK(*m[6].bias_v == 0.04);    // next bias after seeds x offsets
  CHECK(*m[0].step == 0.01);
  CHECK(*m[12].step == 0.02);  // step slowest
  CHECK_FALSE(m[0].bias_w.has_value());

  // the member's disturbance: bias replaced, noise scaled, seed set
  robot::EnsembleMember one = m[6];
  one.noise_scale = 2.0;
  const auto d = std::get<robot::BiasNoise>(robot::member_disturbance(*ex.scenario().find_case("dist"), one));
  CHECK(d.bias[0] == 0.04);
  CHECK(d.bias[1] == -0.02);
  CHECK(d.sigma[0] == 0.06);
  CHECK(d.seed == 7);

  // a non-random case takes one seed and no noise perturbation
  robot::EnsembleSpec nominal;
  nominal.case_name = "nominal";
  nominal.seeds = 2;
  CHECK_THROWS_AS(robot::expand(nominal, ex.scenario()), robot::ConfigError);
  nominal.seeds = 1;
  nominal.bias_v = {0.01};
  CHECK_THROWS_AS(robot::expand(nominal, ex.scenario()), robot::ConfigError);
  spec.steps = {0.03};  // does not divide 4 s
  CHECK_THROWS_AS(robot::expand(spec, ex.scenario()), robot::ConfigError);
}

TEST_CASE("ensemble runs and statistics equal runs done one by one", "[robot][ensemble]") {
  const auto& ex = short_experiment();
  robot::EnsembleSpec spec = small_spec();
  spec.bias_v = {0.0, 0.04};
  const auto members = robot::expand(spec, ex.scenario());
  const std::vector<std::string> controllers{"pid", "fpid", "samson"};
  const auto r = robot::run_ensemble(ex, ex.scenario(), controllers, members, "dist", {});
  REQUIRE(r.runs.size() == controllers.size() * members.size());

  for (std::size_t c = 0; c < controllers.size(); ++c) {
    std::vector<robot::Metrics> one_by_one;
    for (const auto& m : members) {
      // independently: a scenario file's numbers edited, a new Experiment, Experiment::run
      robot::Scenario s = ex.scenario();
      s.simulation.initial += m.offset;
      auto& d = std::get<robot::BiasNoise>(s.cases[1].disturbance);
      if (m.bias_v) d.bias[0] = *m.bias_v;
      const robot::Experiment single(s);
      one_by_one.push_back(single.run(s.cases[1], controllers[c], m.seed).metrics);
    }
    for (std::size_t i = 0; i < members.size(); ++i) CHECK(same(r.of(c)[i], one_by_one[i]));

    // mean, sample std, min and max of each metric, computed here from the single runs
    const auto summary = robot::summarize(r.of(c));
    for (std::size_t k = 0; k < robot::metric_count; ++k) {
      std::vector<double> v;
      for (const auto& m : one_by_one) v.push_back(robot::metric_values(m)[k]);
      bool finite = true;
      for (double x : v) finite = finite && std::isfinite(x);
      if (!finite) {  // a settling time of +inf (never settled in 4 s): the mean is inf too
        CHECK(std::isinf(summary[k].second.mean));
        continue;
      }
      double sum = 0, lo = v[0], hi = v[0];
      for (double x : v) sum += x, lo = std::min(lo, x), hi = std::max(hi, x);
      const double mean = sum / static_cast<double>(v.size());
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
      INFO(controllers[c] << " " << summary[k].first);
      CHECK(summary[k].second.mean == Approx(mean).epsilon(1e-14));
      CHECK(summary[k].second.stddev == Approx(sd).epsilon(1e-10).margin(1e-300));
      CHECK(summary[k].second.min == lo);
      CHECK(summary[k].second.max == hi);
    }
  }
  // the bias matters: a different run with the other bias (same seed and offset)
  CHECK_FALSE(same(r.of(0)[0], r.of(0)[6]));
}

TEST_CASE("threaded ensembles equal the serial one bit for bit; slot ranges concatenate",
          "[robot][ensemble]") {
  const auto& ex = short_experiment();
  const auto members = robot::expand(small_spec(), ex.scenario());
  const std::vector<std::string> controllers{"kanayama", "fpid", "flc"};
  robot::EnsembleOptions serial;
  serial.threads = 1;
  const auto ref = robot::run_ensemble(ex, ex.scenario(), controllers, members, "dist", serial);
  for (unsigned threads : {2u, 3u, 7u}) {
    robot::EnsembleOptions o;
    o.threads = threads;
    std::size_t calls = 0;
    o.progress = [&](std::size_t done, std::size_t total) {
      ++calls;
      CHECK(done <= total);
    };
    const auto r = robot::run_ensemble(ex, ex.scenario(), controllers, members, "dist", o);
    CHECK(calls == ref.runs.size());
    for (std::size_t i = 0; i < ref.runs.size(); ++i) CHECK(same(r.runs[i], ref.runs[i]));
  }
  // the MPI split: rank blocks [total·k/n, total·(k+1)/n) put together give the whole list
  const std::size_t total = ref.runs.size();
  for (std::size_t ranks : {2u, 5u}) {
    std::vector<robot::Metrics> joined;
    for (std::size_t k = 0; k < ranks; ++k) {
      const auto part = robot::run_slots(ex, ex.scenario(), controllers, members, "dist", total * k / ranks,
                                         total * (k + 1) / ranks, serial);
      joined.insert(joined.end(), part.begin(), part.end());
    }
    REQUIRE(joined.size() == total);
    for (std::size_t i = 0; i < total; ++i) CHECK(same(joined[i], ref.runs[i]));
  }
  CHECK_THROWS_AS(robot::run_slots(ex, ex.scenario(), controllers, members, "dist", 0, total + 1, serial),
                  robot::ConfigError);
  CHECK_THROWS_AS(robot::run_ensemble(ex, ex.scenario(), {"pdi"}, members, "dist", serial),
                  robot::ConfigError);
}

TEST_CASE("a step perturbation runs the loop at that step", "[robot][ensemble]") {
  const auto& ex = short_experiment();
  robot::EnsembleSpec spec;
  spec.case_name = "dist";
  spec.steps = {0.02};
  const auto members = robot::expand(spec, ex.scenario());
  const auto r = robot::run_ensemble(ex, ex.scenario(), {"fpid"}, members, "dist", {});
  robot::Scenario s = ex.scenario();  // the same with Ts = 0.02 written into the scenario
  s.simulation.step = s.pid.step = s.flc.step = 0.02;
  const robot::Experiment at_02(s);
  CHECK(same(r.runs[0], at_02.run(s.cases[1], "fpid", 1).metrics));
  CHECK_FALSE(same(r.runs[0], ex.run(s.cases[1], "fpid", 1).metrics));
}

TEST_CASE("metric values round-trip in named_metrics order", "[robot][ensemble]") {
  robot::Metrics m{};
  auto v = robot::metric_values(m);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 + static_cast<double>(i) / 7.0;
  const robot::Metrics back = robot::metrics_from_values(v);
  const auto named = robot::named_metrics(back);
  for (std::size_t i = 0; i < v.size(); ++i) CHECK(named[i].second == v[i]);
  CHECK(back.IAE_p == v[0]);
  CHECK(back.E_fb == v[19]);
}

TEST_CASE("ensemble files: keys read, bad input named by file, line and key", "[robot][ensemble]") {
  const auto file = source_path("rules/robustness/test.ini");
  const std::string head = "[ensemble]\nscenario = ../scenarios/paper.ini\n";
  const auto ok = robot::parse_ensemble_file(
      head +
          "case = dist\ncontrollers = pid fpid\nseeds = 4\nfirst_seed = 10\n"
          "offsets = 0 0 0 | 0.1 0 0.5\nrandom_offsets = 2\noffset_range = 0.1 0.1 0.5\nnoise_scale = 1 2\n",
      file);
  CHECK(ok.controllers == std::vector<std::string>{"pid", "fpid"});
  CHECK(ok.spec.seeds == 4);
  CHECK(ok.spec.first_seed == 10);
  REQUIRE(ok.spec.offsets.size() == 4);
  CHECK(ok.spec.offsets[1][2] == 0.5);
  CHECK(std::abs(ok.spec.offsets[2][0]) <= 0.1);
  CHECK(std::abs(ok.spec.offsets[3][2]) <= 0.5);
  CHECK(ok.spec.noise_scale.size() == 2);

  auto error_of = [&](const std::string& text) {
    try {
      (void)robot::parse_ensemble_file(text, file);
    } catch (const fuzzy::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of(head + "seeds = many\n"),
             Catch::Contains("test.ini:3:9: error: [ensemble] seeds: expected an integer"));
  CHECK_THAT(error_of(head + "sedes = 3\n"),
             Catch::Contains("test.ini:3:1: error: [ensemble] unknown key 'sedes'") &&
                 Catch::Contains("did you mean 'seeds'"));
  CHECK_THAT(
      error_of(head + "case = nominal\nseeds = 3\n"),
      Catch::Contains("test.ini:4:9: error: [ensemble] seeds: case 'nominal' has no random disturbance"));
  CHECK_THAT(error_of(head + "case = dsit\n"),
             Catch::Contains("test.ini:3:8: error: [ensemble] case: unknown value 'dsit'") &&
                 Catch::Contains("did you mean 'dist'"));
  CHECK_THAT(error_of(head + "controllers = pid fpdi\n"),
             Catch::Contains("test.ini:3:15: error: [ensemble] controllers: unknown controller 'fpdi'"));
  CHECK_THAT(error_of(head + "offsets = 0 0 0 | 0.1 0.2\n"),
             Catch::Contains("test.ini:3:11: error: [ensemble] offsets: each offset is three numbers"));
  CHECK_THAT(error_of(head + "offsets = 0 0 x\n"), Catch::Contains("[ensemble] offsets: expected numbers"));
  CHECK_THAT(
      error_of(head + "step = 0.007\n"),
      Catch::Contains("test.ini:3:8: error: [ensemble] step: expected steps > 0 that divide the horizon"));
  CHECK_THAT(error_of(head + "noise_scale = 1 -1\n"),
             Catch::Contains("[ensemble] noise_scale: expected factors >= 0"));
  CHECK_THAT(
      error_of(head + "case = nominal\nbias_v = 0.1\n"),
      Catch::Contains(
          "test.ini:4:1: error: [ensemble] bias_v: a perturbation of the noise needs a bias_noise case") ||
          Catch::Contains("test.ini:4:10: error: [ensemble] bias_v: a perturbation of the noise needs a "
                          "bias_noise case"));
  CHECK_THAT(error_of("[ensemble]\nscenario = nowhere.ini\n"),
             Catch::Contains("test.ini:2:12: error: [ensemble] scenario: no such file"));
  CHECK_THAT(error_of("[ensembel]\n"), Catch::Contains("needs a section [ensemble]"));
  CHECK_THROWS_AS(robot::load_ensemble_file(source_path("rules/robustness/no_such.ini")), fuzzy::Error);
  // out of range for a double, in a list and in the offsets
  CHECK_THAT(
      error_of(head + "case = dist\nbias_v = 0.1 1e400\n"),
      Catch::Contains("test.ini:4:10: error: [ensemble] bias_v: '1e400' is out of range for a double"));
  CHECK_THAT(error_of(head + "offsets = 0 0 1e-400\n"),
             Catch::Contains("[ensemble] offsets: '1e-400' is out of range for a double"));
  // a folder or a missing file, as the ensemble file or its scenario
  CHECK_THROWS_WITH(robot::load_ensemble_file(source_path("rules/robustness")),
                    Catch::Contains("cannot read ensemble file '" + source_path("rules/robustness").string() +
                                    "': it is a directory"));
  CHECK_THROWS_WITH(robot::load_ensemble_file(source_path("rules/robustness/no_such.ini")),
                    Catch::Contains("no_such.ini': no such file"));
  CHECK_THAT(error_of("[ensemble]\nscenario = ../scenarios\n"),
             Catch::Contains("[ensemble] scenario: '../scenarios' is a directory (relative to " +
                             source_path("rules/robustness").lexically_normal().string() + ")"));
  CHECK_THAT(error_of("[ensemble]\nscenario = nowhere.ini\n"),
             Catch::Contains("[ensemble] scenario: no such file 'nowhere.ini' (relative to " +
                             source_path("rules/robustness").lexically_normal().string() + ")"));
  // the shipped example reads
  CHECK(robot::load_ensemble_file(source_path("rules/robustness/ensemble.ini")).spec.seeds == 25);
}

TEST_CASE("a run that diverges is a status of the ensemble, not an error: NaN metrics, counted",
          "[robot][ensemble][divergence]") {
  robot::Scenario s = short_scenario();
  const robot::Experiment bounded(s);
  s.simulation.max_position_error = 0.05;  // q0 is 0.1 m off the reference: every run stops at step 0
  const robot::Experiment tight(s);
  const auto members = robot::expand(small_spec(), tight.scenario());
  const std::vector<std::string> controllers{"pid", "kanayama"};
  const auto r = robot::run_ensemble(tight, tight.scenario(), controllers, members, "dist", {});
  CHECK(r.diverged() == controllers.size() * members.size());
  for (const auto& m : r.runs)
    for (const double v : robot::metric_values(m)) CHECK(std::isnan(v));
  // the same run through Experiment::run has the status and the same (NaN) metrics
  const robot::Run one = tight.run(*tight.scenario().find_case("dist"), "pid", members[0].seed);
  CHECK(one.status() == robot::SimulationStatus::diverged);
  CHECK(same(one.metrics, r.runs[0]));
  // with the shipped bound no run diverges
  CHECK(robot::run_ensemble(bounded, bounded.scenario(), controllers, members, "dist", {}).diverged() == 0);
}
