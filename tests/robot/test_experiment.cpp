// Tests of robot/experiment.hpp: the shipped scenario, closed loop, with the shipped rule files.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "robot/experiment.hpp"
#include "robot/scenario.hpp"
#include "temp_dir.hpp"

using robot_test::source_path;

namespace {

const robot::Experiment& shipped() {
  static const robot::Experiment ex(robot::load_scenario(source_path("rules/scenarios/paper.ini")));
  return ex;
}

}  // namespace

TEST_CASE("every controller drives the nominal error below the settling thresholds", "[robot][experiment]") {
  const auto& ex = shipped();
  const auto* nominal = ex.scenario().find_case("nominal");
  REQUIRE(nominal);
  REQUIRE(ex.scenario().controllers.size() == 5);
  const auto& m = ex.scenario().metrics;
  for (const auto& name : ex.scenario().controllers) {
    const robot::Run r = ex.run(*nominal, name);
    INFO(name << ": Ts_p = " << r.metrics.Ts_p << " s, Ts_phi = " << r.metrics.Ts_phi
              << " s, lap-2 max e_p = " << r.metrics.MAX_p_lap2
              << " m, lap-2 max |e_phi| = " << r.metrics.MAX_phi_lap2 << " rad");
    CHECK(r.metrics.Ts_p < m.steady_from);  // settles within lap 1 ...
    CHECK(r.metrics.Ts_phi < m.steady_from);
    CHECK(r.metrics.MAX_p_lap2 < m.settle_position);  // ... and stays below the thresholds
    CHECK(r.metrics.MAX_phi_lap2 < m.settle_heading);
  }
}

TEST_CASE("closed loop with the shipped rule files and an edited table changes the run",
          "[robot][experiment]") {
  const auto& ex = shipped();
  const auto* nominal = ex.scenario().find_case("nominal");
  const robot::Run r = ex.run(*nominal, "fpid");
  REQUIRE(r.log.has_gain_factors);
  // the fuzzy schedulers act: the factors move in the transient and return to (2/3, 1/2, 1/2)
  double kd_min = 1.0;
  for (const auto& rec : r.log.records)
    if (std::isfinite(rec.factors[1].kd)) kd_min = std::min(kd_min, rec.factors[1].kd);
  CHECK(kd_min < 0.25);
  const auto& last = r.log.records[r.log.records.size() - 2].factors;
  for (const auto& f : last) {
    CHECK(f.kp == Approx(2.0 / 3.0).margin(0.02));
    CHECK(f.ki == Approx(0.5).margin(0.02));
    CHECK(f.kd == Approx(0.5).margin(0.02));
  }

  // The same scenario with K_P's (Z, Z) cell edited to PL in a temporary rule file.
  robot_test::TempDir dir;
  robot_test::write_edited_kp(dir.path());
  std::string text = robot_test::read_text(source_path("rules/scenarios/paper.ini"));
  const std::string from = "../paper/", to = source_path("rules/paper/").string();
  for (std::size_t p = 0; (p = text.find(from, p)) != std::string::npos; p += to.size())
    text.replace(p, from.size(), to);
  const std::string key = "kp = " + to + "kp.ini";
  REQUIRE(text.find(key) != std::string::npos);
  text.replace(text.find(key), key.size(), "kp = kp.ini");  // relative to the scenario file
  const robot::Experiment edited(robot::parse_scenario(text, dir / "edited.ini"));
  const robot::Run e = edited.run(*edited.scenario().find_case("nominal"), "fpid");
  const auto& elast = e.log.records[e.log.records.size() - 2].factors;
  for (const auto& f : elast) CHECK(f.kp == Approx(8.0 / 9.0).margin(0.02));
  CHECK(std::abs(e.metrics.IAE_p - r.metrics.IAE_p) > 1e-3 * r.metrics.IAE_p);
}

TEST_CASE("in the dist case the F-PID's lap-2 position RMS is several times lower than the FLC's",
          "[robot][experiment]") {
  // Integral action against the bias: the FLC is a fuzzy PD (docs/tracking.md, "The FLC baseline").
  const auto& ex = shipped();
  const auto* dist = ex.scenario().find_case("dist");
  REQUIRE(dist);
  const robot::Run fpid = ex.run(*dist, "fpid"), flc = ex.run(*dist, "flc");
  const double ratio = flc.metrics.RMS_p_lap2 / fpid.metrics.RMS_p_lap2;
  INFO("RMS_p_lap2: F-PID " << fpid.metrics.RMS_p_lap2 << " m, FLC " << flc.metrics.RMS_p_lap2 << " m, ratio "
                            << ratio);
  CHECK(ratio > 3.0);
}

TEST_CASE("engines that answer their default whatever the inputs are warnings of the experiment",
          "[robot][experiment]") {
  robot_test::TempDir dir;
  for (const char* name : {"kp", "flc"}) {  // the shipped descriptions with an empty rule file
    std::string text = robot_test::read_text(source_path(std::string("rules/paper/") + name + ".ini"));
    const std::string rules = std::string("rules = ") + name + ".rules";
    text.replace(text.find(rules), rules.size(), "rules = empty.rules");
    robot_test::write_text(dir / (std::string(name) + ".ini"), text);
  }
  robot_test::write_text(dir / "empty.rules", "# no rules\n");
  std::string scenario = robot_test::read_text(source_path("rules/scenarios/paper.ini"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"kp = ../paper/kp.ini", "kp = " + (dir / "kp.ini").string()},
           {"ki = ../paper/ki.ini", "ki = " + source_path("rules/paper/ki.ini").string()},
           {"kd = ../paper/kd.ini", "kd = " + source_path("rules/paper/kd.ini").string()},
           {"engine = ../paper/flc.ini", "engine = " + (dir / "flc.ini").string()}}) {
    const auto at = scenario.find(from);
    REQUIRE(at != std::string::npos);
    scenario.replace(at, from.size(), to);
  }
  const robot::Experiment ex(robot::parse_scenario(scenario, dir / "s.ini"));
  // the K_P file once, although the three channels share it; then the FLC's
  REQUIRE(ex.warnings().size() == 2);
  CHECK(ex.warnings()[0] ==
        (dir / "kp.ini").string() +
            ": the engine has no rules: output 'kp' is its default 0.666667 whatever the inputs");
  CHECK(ex.warnings()[1] == (dir / "flc.ini").string() +
                                ": the engine has no rules: output 'u' is its default 0 whatever the inputs");
  CHECK(shipped().warnings().empty());
}
