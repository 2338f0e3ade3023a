// Tests of robot/unicycle.hpp: the plant and its RK4 integrator.
#include <catch2/catch.hpp>
#include <cmath>

#include "robot/unicycle.hpp"

using robot::Pose;
using robot::Velocity;

namespace {

// Exact solution of ẋ = v cos φ, ẏ = v sin φ, φ̇ = w for constant v, w ≠ 0: a circular arc.
Pose arc(const Pose& q0, double v, double w, double t) {
  const double phi = q0[2] + w * t;
  return {q0[0] + v / w * (std::sin(phi) - std::sin(q0[2])),
          q0[1] - v / w * (std::cos(phi) - std::cos(q0[2])), phi};
}

double integrate_error(double h, double horizon) {
  const Pose q0{1.1, 0.8, 0.3};
  const Velocity u{0.3, 1.7};
  Pose q = q0;
  const int n = static_cast<int>(std::lround(horizon / h));
  for (int k = 0; k < n; ++k) q = robot::rk4_step(q, u, Velocity::Zero(), h);
  return (q - arc(q0, u[0], u[1], horizon)).norm();
}

}  // namespace

TEST_CASE("RK4 converges with order 4 on the nominal model", "[robot][unicycle]") {
  // Halving the step divides the global error by 2^4 = 16 (classical RK4).
  const double horizon = 4.0;
  double previous = integrate_error(0.2, horizon);
  for (double h : {0.1, 0.05, 0.025}) {
    const double e = integrate_error(h, horizon);
    const double order = std::log2(previous / e);
    INFO("h = " << h << ", error = " << e << ", observed order = " << order);
    CHECK(order == Approx(4.0).margin(0.15));
    previous = e;
  }
  CHECK(previous < 1e-8);
}
