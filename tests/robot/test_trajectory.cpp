// Tests of robot/trajectory.hpp: the reference velocities against finite differences of the path.
#include <catch2/catch.hpp>
#include <cmath>
#include <fuzzy/error.hpp>
#include <sstream>
#include <string>

#include "robot/tracking_error.hpp"
#include "robot/trajectory.hpp"
#include "temp_dir.hpp"

using robot::Trajectory;

namespace {

// max over t of |w_r − dφ_r/dt| and |v_r − |dp/dt||, derivatives by central differences.
void check_against_finite_differences(const Trajectory& ref, double t0, double t1, double tol) {
  const double h = 1e-5;
  double worst_w = 0.0, worst_v = 0.0;
  for (int i = 0; i <= 600; ++i) {
    const double t = t0 + (t1 - t0) * i / 600.0;
    const auto a = ref.at(t - h), b = ref.at(t + h), r = ref.at(t);
    const double dphi = robot::wrap_angle(b.phi - a.phi) / (2 * h);
    const double speed = std::hypot(b.x - a.x, b.y - a.y) / (2 * h);
    worst_w = std::max(worst_w, std::abs(r.w - dphi));
    worst_v = std::max(worst_v, std::abs(r.v - speed));
  }
  INFO(ref.kind() << ": max |w_r - dphi_r/dt| = " << worst_w << ", max |v_r - |dp/dt|| = " << worst_v);
  CHECK(worst_w < tol);
  CHECK(worst_v < tol);
}

}  // namespace

TEST_CASE("w_r equals the finite-difference derivative of phi_r (corrected Eq. 6)", "[robot][trajectory]") {
  check_against_finite_differences(robot::Lemniscate{}, 0.0, 30.0, 1e-7);
  check_against_finite_differences(robot::Circle{0.0, 0.0, 0.8, -12.0, 0.4}, 0.0, 24.0, 1e-7);
  check_against_finite_differences(robot::StraightLine{0.0, 1.0, 0.3, 0.25}, 0.0, 10.0, 1e-7);

  // A trajectory read from a CSV of 41 timestamped samples of the figure eight (a C² spline).
  robot_test::TempDir dir;
  std::ostringstream csv;
  csv.precision(17);
  csv << "t, x, y\n";
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.75 * i;
    const auto p = robot::Lemniscate{}.path(t);
    csv << t << ", " << p.p[0] << ", " << p.p[1] << '\n';
  }
  robot_test::write_text(dir / "eight.csv", csv.str());
  check_against_finite_differences(robot::WaypointSpline::from_csv(dir / "eight.csv"), 0.1, 29.9, 1e-6);

  // docs/tracking.md, "Reference trajectory", over one lap of the lemniscate: v_r ∈ [0.1020, 0.3278] m/s,
  // w_r ∈ [−1.2213, 1.2213] rad/s (the misprinted Eq. 6 would reach ±9.46 rad/s).
  double vmin = 1e9, vmax = 0, wmin = 1e9, wmax = -1e9;
  for (int i = 0; i <= 300000; ++i) {
    const auto r = Trajectory(robot::Lemniscate{}).at(30.0 * i / 300000.0);
    vmin = std::min(vmin, r.v);
    vmax = std::max(vmax, r.v);
    wmin = std::min(wmin, r.w);
    wmax = std::max(wmax, r.w);
  }
  CHECK(vmin == Approx(0.1020).margin(5e-5));
  CHECK(vmax == Approx(0.3278).margin(5e-5));
  CHECK(wmin == Approx(-1.2213).margin(5e-5));
  CHECK(wmax == Approx(1.2213).margin(5e-5));
}

TEST_CASE("a waypoint file's bad numbers are located, out-of-range ones said so", "[robot][trajectory]") {
  robot_test::TempDir dir;
  auto error_of = [&](const std::string& text) {
    robot_test::write_text(dir / "w.csv", text);
    try {
      (void)robot::WaypointSpline::from_csv(dir / "w.csv");
    } catch (const fuzzy::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("t, x, y\n0, 0, 0\n1, 1e400, 0\n2, 0, 0\n"),
             Catch::Contains("w.csv:3:4: error: '1e400' is out of range for a double (its magnitude is above 1.8e308)"));
  // not taken for the header line
  CHECK_THAT(error_of("0, 1e-400, 0\n1, 0, 0\n"), Catch::Contains("w.csv:1:4: error: '1e-400' is out of range"));
  CHECK_THAT(error_of("t, x, y\n0, 0, 0\n1, nan, 0\n"), Catch::Contains("w.csv:3:4: error: expected numbers 't, x, y'"));
  CHECK_THAT(error_of("t, x, y\n0, 0, 0\n1, 2, 0\n"), Catch::Equals("no error"));
}
