// Tests of robot/gain_scheduler.hpp: the paper's K_P, K_I, K_D engines, loaded from the rule files.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "../fuzzy/csv_reader.hpp"
#include "robot/gain_scheduler.hpp"
#include "temp_dir.hpp"

using robot_test::source_path;

namespace {

robot::FuzzyGainScheduler shipped() {
  return robot::FuzzyGainScheduler::from_files(source_path("rules/paper/kp.ini"),
                                               source_path("rules/paper/ki.ini"),
                                               source_path("rules/paper/kd.ini"));
}

}  // namespace

TEST_CASE("the gain factors at zero error are 2/3 1/2 1/2", "[robot][gain_scheduler]") {
  // docs/tracking.md, "The experiment in one paragraph": rule (Z, Z) gives K_P = PM, K_I = PS,
  // K_D = PS alone, whose exact centroids are 2/3 and 1/2; at (NB, NB) K_P = ZE truncated to
  // [0, 1]/3 gives 1/9.
  auto s = shipped();
  const robot::GainFactors f = s.factors(0.0, 0.0);
  CHECK(f.kp == Approx(2.0 / 3.0).margin(1e-12));
  CHECK(f.ki == Approx(0.5).margin(1e-12));
  CHECK(f.kd == Approx(0.5).margin(1e-12));
  CHECK(s.factors(-1.0, -1.0).kp == Approx(1.0 / 9.0).margin(1e-12));
}

TEST_CASE("editing the rule table changes the gain factor without recompiling", "[robot][gain_scheduler]") {
  // Copy K_P's description, write a table whose (Z, Z) cell says PL instead of PM: the factor at zero
  // error becomes the centroid of PL truncated to [2/3, 1], i.e. 8/9.
  robot_test::TempDir dir;
  robot_test::write_edited_kp(dir.path());

  auto edited = robot::FuzzyGainScheduler::from_files(dir / "kp.ini", source_path("rules/paper/ki.ini"),
                                                      source_path("rules/paper/kd.ini"));
  CHECK(edited.factors(0.0, 0.0).kp == Approx(8.0 / 9.0).margin(1e-12));
  CHECK(shipped().factors(0.0, 0.0).kp == Approx(2.0 / 3.0).margin(1e-12));
  // away from the edited cell's support nothing changes
  CHECK(edited.factors(1.0, 1.0).kp == Approx(shipped().factors(1.0, 1.0).kp).margin(1e-15));
}

TEST_CASE("the gain factors at points with E != DE are the exact centroids of tests/data/paper_exact.csv",
          "[robot][gain_scheduler]") {
  // paper_exact.csv (tests/data/generate/paper_reference.py, exact rational arithmetic): the centroid
  // of K_P, K_I, K_D at the 11x11 grid and 200 random points of [-1, 1]^2. Only the points with
  // e != de are used here, so that the scheduler passing E to `de` and DE to `e` fails.
  const auto table = fuzzytrack::test::read_csv(fuzzytrack::test::data_path("paper_exact.csv"));
  std::map<std::pair<double, double>, robot::GainFactors> exact;  // (e, de) -> (kp, ki, kd)
  for (const auto& row : table.rows) {
    if (table.text(row, "defuzzifier") != "centroid") continue;
    const std::string& engine = table.text(row, "engine");
    const double e = table.number(row, "e"), de = table.number(row, "de"), value = table.number(row, "value");
    if (e == de) continue;
    robot::GainFactors& f = exact[{e, de}];
    if (engine == "kp") f.kp = value;
    else if (engine == "ki") f.ki = value;
    else if (engine == "kd") f.kd = value;
  }
  REQUIRE(exact.size() == 310);  // 321 points, 11 of them on the diagonal
  // The table tells E from DE: at 102 of its points some factor differs from the mirrored point's.
  std::size_t asymmetric = 0;
  for (const auto& [point, f] : exact) {
    const auto mirror = exact.find({point.second, point.first});
    if (mirror != exact.end() && (std::abs(mirror->second.kp - f.kp) > 1e-3 ||
                                  std::abs(mirror->second.ki - f.ki) > 1e-3 ||
                                  std::abs(mirror->second.kd - f.kd) > 1e-3))
      ++asymmetric;
  }
  CHECK(asymmetric == 102);

  auto s = shipped();
  for (const auto& [point, f] : exact) {
    INFO("E = " << point.first << ", DE = " << point.second);
    const robot::GainFactors got = s.factors(point.first, point.second);
    CHECK(got.kp == Approx(f.kp).margin(1e-12));
    CHECK(got.ki == Approx(f.ki).margin(1e-12));
    CHECK(got.kd == Approx(f.kd).margin(1e-12));
  }
}

TEST_CASE("a gain engine without rules, or whose output no rule concludes, gives a warning",
          "[robot][gain_scheduler]") {
  robot_test::TempDir dir;
  const std::string kp = robot_test::read_text(source_path("rules/paper/kp.ini"));
  // no rules: the factor is the output's default 2/3 at every step
  robot_test::write_text(dir / "kp.ini", kp);
  robot_test::write_text(dir / "kp.rules", "# emptied\n");
  auto empty = robot::FuzzyGainScheduler::from_files(dir / "kp.ini", source_path("rules/paper/ki.ini"),
                                                     source_path("rules/paper/kd.ini"));
  REQUIRE(empty.warnings().size() == 1);
  CHECK_THAT(empty.warnings()[0],
             Catch::EndsWith("kp.ini: the engine has no rules: output 'kp' is its default "
                             "0.666667 whatever the inputs"));
  CHECK(empty.factors(0.3, -0.7).kp == Approx(2.0 / 3.0).margin(1e-15));

  // a second output 'other' that every rule concludes, and none concludes kp
  std::string two = kp + "\n[output other]\nrange = 0 1\nterm LO = triangle 0 0 1\n";
  robot_test::write_text(dir / "kp2.ini", two.replace(two.find("rules = kp.rules"), 16, "rules = kp2.rules"));
  robot_test::write_text(dir / "kp2.rules", "if e is Z then other is LO\n");
  auto unconcluded = robot::FuzzyGainScheduler::from_files(dir / "kp2.ini", source_path("rules/paper/ki.ini"),
                                                           source_path("rules/paper/kd.ini"));
  REQUIRE(unconcluded.warnings().size() == 1);
  CHECK_THAT(
      unconcluded.warnings()[0],
      Catch::EndsWith(
          "kp2.ini: no rule concludes the output 'kp': it is its default 0.666667 whatever the inputs"));

  // the shipped engines: no warning
  CHECK(shipped().warnings().empty());
}
