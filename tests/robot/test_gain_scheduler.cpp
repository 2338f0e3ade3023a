// Tests of robot/gain_scheduler.hpp: the paper's K_P, K_I, K_D engines, loaded from the rule files.
#include <catch2/catch.hpp>
#include <string>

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
  // spec Sec. 5/6: rule (Z, Z) gives K_P = PM, K_I = PS, K_D = PS alone, whose exact centroids are
  // 2/3 and 1/2; at (NB, NB) K_P = ZE truncated to [0, 1]/3 gives 1/9.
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
