// Tests of robot/pid_tracking_controller.hpp: the F-PID reduces to the plain PID, and integral action.
#include <catch2/catch.hpp>
#include <cmath>
#include <fuzzy/io/description.hpp>
#include <string>

#include "robot/experiment.hpp"
#include "robot/pid_tracking_controller.hpp"
#include "robot/scenario.hpp"
#include "robot/simulator.hpp"
#include "temp_dir.hpp"

using robot_test::source_path;

namespace {

// The shipped scenario with absolute rule paths, so that a copy can live in a temporary directory.
std::string shipped_scenario_text() {
  std::string text = robot_test::read_text(source_path("rules/scenarios/paper.ini"));
  const std::string from = "../paper/", to = source_path("rules/paper/").string();
  for (std::size_t p = 0; (p = text.find(from, p)) != std::string::npos; p += to.size())
    text.replace(p, from.size(), to);
  return text;
}

std::string constant_table(const std::string& output, const std::string& term) {
  std::string t = "table e \\ de -> " + output + "\n        NB  NS  Z   PS  PB\n";
  for (const char* row : {"NB", "NS", "Z", "PS", "PB"})
    t += std::string("  ") + row + "    " + term + " " + term + " " + term + " " + term + " " + term + "\n";
  return t + "end\n";
}

}  // namespace

TEST_CASE("the F-PID with every gain factor held at the fixed values reproduces the plain PID",
          "[robot][pid_tracking_controller]") {
  // Rule files whose every cell is the zero-error consequent (K_P = PM, K_I = K_D = PS): the fuzzy
  // schedulers then output (2/3, 1/2, 1/2) whatever (E, DE) is, i.e. the factors are held.
  robot_test::TempDir dir;
  for (const auto& [gain, term] : {std::pair{"kp", "PM"}, {"ki", "PS"}, {"kd", "PS"}}) {
    robot_test::write_text(dir / (std::string(gain) + ".ini"),
                           robot_test::read_text(source_path("rules/paper/" + std::string(gain) + ".ini")));
    robot_test::write_text(dir / (std::string(gain) + ".rules"), constant_table(gain, term));
  }
  std::string text = shipped_scenario_text();
  for (const char* gain : {"kp", "ki", "kd"}) {
    const std::string key = std::string(gain) + " = " + source_path("rules/paper/").string() + gain + ".ini";
    REQUIRE(text.find(key) != std::string::npos);
    text.replace(text.find(key), key.size(), std::string(gain) + " = " + (dir / gain).string() + ".ini");
  }
  const robot::Experiment ex(robot::parse_scenario(text, dir / "held.ini"));
  for (const auto& c : ex.scenario().cases) {
    const robot::Run fpid = ex.run(c, "fpid"), pid = ex.run(c, "pid");
    REQUIRE(fpid.log.records.size() == pid.log.records.size());
    double worst = 0.0, worst_factor = 0.0;
    for (std::size_t k = 0; k + 1 < pid.log.records.size(); ++k) {
      const auto &a = fpid.log.records[k], &b = pid.log.records[k];
      worst = std::max({worst, (a.q - b.q).cwiseAbs().maxCoeff(), std::abs(a.v - b.v), std::abs(a.w - b.w)});
      for (int ch = 0; ch < 3; ++ch)
        worst_factor = std::max({worst_factor, std::abs(a.factors[ch].kp - b.factors[ch].kp),
                                 std::abs(a.factors[ch].ki - b.factors[ch].ki),
                                 std::abs(a.factors[ch].kd - b.factors[ch].kd)});
    }
    INFO("case " << c.name << ": max |F-PID - PID| = " << worst << " (factors " << worst_factor << ")");
    // The exact centroid of a clipped symmetric term is 2/3 (1/2) up to the last bit of a double, so
    // "exactly" is checked at the level of rounding: nothing else differs between the two loops.
    CHECK(worst_factor < 1e-15);
    CHECK(worst < 1e-12);
    CHECK(fpid.metrics.RMS_p == Approx(pid.metrics.RMS_p).epsilon(1e-12));
  }
}

TEST_CASE("integral action removes the steady-state error of a constant bias where the PD controllers cannot",
          "[robot][pid_tracking_controller]") {
  // A straight line at v_r = 0.2 m/s (w_r = 0) under a constant input bias d = (0.02 m/s, -0.02 rad/s).
  // At a steady state of the error dynamics (docs/tracking.md, "Tracking error"), w + d2 = 0 and
  // v + d1 = v_r; a controller with only proportional action on (e_x, e_y) must then hold
  // e_x = -d1/K_x and e_y = -d2/K_y (K = its gain at the origin).
  robot::Scenario sc = robot::load_scenario(source_path("rules/scenarios/paper.ini"));
  const double vr = 0.2, d1 = 0.02, d2 = -0.02;
  sc.trajectory = robot::StraightLine{0.0, 0.0, 0.0, vr};
  sc.simulation.initial = {0.0, -0.05, 0.1};
  const robot::CaseConfig bias{"bias", robot::StepDisturbance{0.0, {d1, d2}, {d1, d2}, 0.05}};
  const robot::Experiment ex(sc);

  auto final_error = [&](robot::TrackingController& c) {
    const auto signal =
        robot::make_disturbance(bias.disturbance, sc.simulation.step, robot::step_count(sc.simulation));
    const auto log = robot::simulate(sc.trajectory, c, signal, sc.simulation);
    return log.records.back().e;
  };
  for (const char* name : {"pid", "fpid"}) {
    const auto e = final_error(*ex.make_controller(name));
    INFO(name << ": e_x = " << e.x << ", e_y = " << e.y);
    CHECK(std::hypot(e.x, e.y) < 1e-5);
  }

  // The PD variant of the same loop (G_I = 0), the FLC (a fuzzy PD), Kanayama and Samson.
  robot::PidTrackingConfig pd = sc.pid;
  for (auto& ch : pd.channels) ch.gi = 0.0;
  const robot::FixedGainScheduler f{sc.fixed_factors};
  robot::PidTrackingController pd_controller(pd, {f, f, f});
  const double fkp = sc.fixed_factors.kp;
  const double g = sc.samson.g, k_samson = 2.0 * sc.samson.zeta * std::sqrt(g * vr * vr);
  struct Expected {
    const char* name;
    robot::TrackingController* controller;
    double kx, ky;
  };
  auto kanayama = ex.make_controller("kanayama");
  auto samson = ex.make_controller("samson");
  const Expected linear[] = {{"PD", &pd_controller, fkp * sc.pid.channels[0].gp, fkp * sc.pid.channels[1].gp},
                             {"Kanayama", kanayama.get(), sc.kanayama.kx, vr * sc.kanayama.ky},
                             {"Samson", samson.get(), k_samson, g * vr}};
  for (const auto& c : linear) {
    const auto e = final_error(*c.controller);
    INFO(c.name << ": e_x = " << e.x << " (expected " << -d1 / c.kx << "), e_y = " << e.y << " (expected "
                << -d2 / c.ky << ")");
    CHECK(e.x == Approx(-d1 / c.kx).epsilon(0.01));
    CHECK(e.y == Approx(-d2 / c.ky).epsilon(0.01));
    CHECK(std::hypot(e.x, e.y) > 1e-4);  // at least 10x the integral controllers' bound
  }

  // The FLC (a fuzzy PD): its static surface must cancel the bias, U_x FLC(E_x, 0) = -d1 and
  // U_y FLC(E_y, 0) = -d2 (with e_phi -> 0), which needs a non-zero error.
  auto flc = ex.make_controller("flc");
  const auto e = final_error(*flc);
  const fuzzy::Engine surface = fuzzy::load_engine(sc.flc_engine.string());
  auto u = [&](int ch, double err) {
    const auto& c = sc.flc.channels[ch];
    return c.gain * surface.evaluate({{"e", err / c.e_max}, {"de", 0.0}}).at("u");
  };
  INFO("FLC: e_x = " << e.x << ", e_y = " << e.y << ", e_phi = " << e.phi);
  CHECK(u(0, e.x) == Approx(-d1).epsilon(0.01));
  CHECK(u(1, e.y) + u(2, e.phi) == Approx(-d2).epsilon(0.01));
  CHECK(std::hypot(e.x, e.y) > 1e-4);
}
