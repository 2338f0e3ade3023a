// The simulator's defined behaviour on a diverging run (robot/simulator.hpp): it stops at the
// first sample whose state, error or command is not finite, or whose position error passes the
// bound, keeps the records up to there (no NaN state integrated) and says why; Experiment::run
// returns that as the run's status (SimulationStatus::diverged, NaN metrics) and
// describe_divergence names the case and controller. Controllers on NaN and infinite errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "fuzzy/error.hpp"
#include "robot/experiment.hpp"
#include "robot/scenario.hpp"
#include "robot/simulator.hpp"
#include "temp_dir.hpp"

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

/// Follows the feedforward, then from step `bad_from` returns `bad` as the linear velocity.
class Faulty : public robot::TrackingController {
 public:
  Faulty(std::size_t bad_from, double bad) : bad_from_(bad_from), bad_(bad) {}
  robot::ControlOutput update(const robot::ControlInput& in) noexcept override {
    robot::ControlOutput u;
    u.v = k_++ >= bad_from_ ? bad_ : in.v_r;
    u.w = in.w_r;
    return u;
  }
  void reset() noexcept override { k_ = 0; }

 private:
  std::size_t bad_from_;
  double bad_;
  std::size_t k_ = 0;
};

const robot::Scenario& shipped() {
  static const robot::Scenario s = robot::load_scenario(robot_test::source_path("rules/scenarios/paper.ini"));
  return s;
}

void check_finite_records(const robot::SimulationLog& log) {
  for (const robot::StepRecord& r : log.records) {
    REQUIRE(r.q.allFinite());
    REQUIRE(std::isfinite(r.e.x));
    REQUIRE(std::isfinite(r.e.y));
  }
}

}  // namespace

TEST_CASE("a run that stays bounded is not marked diverged", "[robot][simulator]") {
  const robot::Scenario& s = shipped();
  Faulty follow(std::numeric_limits<std::size_t>::max(), 0.0);
  const robot::SimulationLog log = robot::simulate(s.trajectory, follow, {}, s.simulation);
  CHECK_FALSE(log.divergence.has_value());
  CHECK(log.records.size() == robot::step_count(s.simulation) + 1);
}

TEST_CASE("a NaN or infinite command stops the run at that step", "[robot][simulator][divergence]") {
  const robot::Scenario& s = shipped();
  for (const double bad : {not_a_number, infinity, -infinity}) {
    INFO(bad);
    Faulty c(250, bad);
    const robot::SimulationLog log = robot::simulate(s.trajectory, c, {}, s.simulation);
    REQUIRE(log.divergence.has_value());
    CHECK(log.divergence->reason == robot::Divergence::Reason::non_finite_command);
    CHECK(log.divergence->step == 250);
    CHECK(log.divergence->t == Approx(2.5));
    REQUIRE(log.records.size() == 251);
    check_finite_records(log);
    CHECK(std::isnan(log.records.back().v));  // the last record has no command, as at k = N
  }
}

TEST_CASE("a position error beyond the bound stops the run", "[robot][simulator][divergence]") {
  robot::Scenario s = shipped();
  s.simulation.max_position_error = 0.5;
  Faulty backwards(0, -1.0);  // drives away from the reference at 1 m/s
  const robot::SimulationLog log = robot::simulate(s.trajectory, backwards, {}, s.simulation);
  REQUIRE(log.divergence.has_value());
  CHECK(log.divergence->reason == robot::Divergence::Reason::position_error);
  CHECK(log.divergence->value > 0.5);
  CHECK(log.divergence->step > 0);
  REQUIRE(log.records.size() == log.divergence->step + 1);
  check_finite_records(log);
  const robot::StepRecord& before = log.records[log.records.size() - 2];
  CHECK(std::hypot(before.e.x, before.e.y) <= 0.5);
}

TEST_CASE("a non-finite initial state stops the run at step 0", "[robot][simulator][divergence]") {
  robot::Scenario s = shipped();
  s.simulation.initial[2] = not_a_number;
  Faulty c(std::numeric_limits<std::size_t>::max(), 0.0);
  const robot::SimulationLog log = robot::simulate(s.trajectory, c, {}, s.simulation);
  REQUIRE(log.divergence.has_value());
  CHECK(log.divergence->reason == robot::Divergence::Reason::non_finite_state);
  CHECK(log.divergence->step == 0);
  CHECK(log.records.size() == 1);
}

TEST_CASE("Experiment::run returns a diverged run with its status, described with case and controller", "[robot][simulator][divergence]") {
  std::string text = robot_test::read_text(robot_test::source_path("rules/scenarios/paper.ini"));
  const std::string from = "max_position_error = 100";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "max_position_error = 0.05");  // q0 is 0.1 m off
  const robot::Experiment ex(robot::parse_scenario(text, robot_test::source_path("rules/scenarios/paper.ini")));
  for (const char* controller : {"kanayama", "fpid"}) {
    const robot::Run r = ex.run(*ex.scenario().find_case("nominal"), controller, std::nullopt);
    REQUIRE(r.status() == robot::SimulationStatus::diverged);
    CHECK(r.log.divergence->step == 0);
    CHECK(robot::is_diverged(r.metrics));
    for (const auto& [name, value] : robot::named_metrics(r.metrics)) CHECK(std::isnan(value));
    const std::string what = robot::describe_divergence(r, ex.scenario());
    CHECK_THAT(what, Catch::Contains("the simulation diverged: case 'nominal', controller '" + std::string(controller) + "'"));
    CHECK_THAT(what, Catch::Contains("position error beyond the bound at t = 0.000000 s (step 0 of 6000"));
  }
  const robot::Run ok = robot::Experiment(shipped()).run(*shipped().find_case("nominal"), "kanayama");
  CHECK(ok.status() == robot::SimulationStatus::completed);
  CHECK_FALSE(robot::is_diverged(ok.metrics));
  CHECK(robot::describe_divergence(ok, shipped()).empty());
}

TEST_CASE("controllers on NaN and infinite errors: no finite command from a NaN, infinity saturates or stops", "[robot][simulator][behaviour]") {
  const robot::Experiment ex(shipped());
  for (const auto& name : robot::controller_names) {
    INFO(name);
    auto c = ex.make_controller(name);
    c->reset();
    const robot::ControlOutput u = c->update({{not_a_number, 0.0, 0.0}, 0.3, 0.1});
    CHECK_FALSE((std::isfinite(u.v) && std::isfinite(u.w)));  // the simulator then stops the run
    c->reset();
    const robot::ControlOutput w = c->update({{infinity, -infinity, 0.0}, 0.3, 0.1});
    if (name == "flc") {
      // the fuzzy PD clamps E = e/e_max to [-1, 1]: a finite command, feedforward + at most the gain
      REQUIRE(std::isfinite(w.v));
      REQUIRE(std::isfinite(w.w));
      CHECK(std::abs(w.v - w.v_ff) <= ex.scenario().flc.channels[0].gain + 1e-12);
    } else {
      // the linear feedback terms (gain times error) are infinite: the simulator stops the run
      CHECK_FALSE((std::isfinite(w.v) && std::isfinite(w.w)));
    }
  }
}
