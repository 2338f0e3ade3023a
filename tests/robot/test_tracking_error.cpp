// Tests of robot/tracking_error.hpp: the error dynamics (paper Eq. 5) against finite differences.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "robot/tracking_error.hpp"
#include "robot/trajectory.hpp"
#include "robot/unicycle.hpp"

TEST_CASE("the error dynamics with disturbance match finite differences", "[robot][tracking_error]") {
  const robot::Trajectory ref = robot::Lemniscate{};
  std::mt19937 g(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = 1e-4;
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double t = 15.0 * (U(g) + 1.0);
    const auto r = ref.at(t);
    const robot::Pose q{r.x + 0.3 * U(g), r.y + 0.3 * U(g), r.phi + 2.0 * U(g) + 6.0 * (i % 2)};
    const robot::Velocity u{0.5 * U(g), 2.0 * U(g)};
    const robot::Velocity d{0.05 * U(g), 0.05 * U(g)};
    // the plant moved ±h with u + d held (RK4 error O(h⁵)), the reference sampled at t ± h
    const auto ep = robot::tracking_error(robot::rk4_step(q, u, d, h), ref.at(t + h).pose());
    const auto em = robot::tracking_error(robot::rk4_step(q, u, d, -h), ref.at(t - h).pose());
    const Eigen::Vector3d fd{(ep.x - em.x) / (2 * h), (ep.y - em.y) / (2 * h),
                             robot::wrap_angle(ep.phi - em.phi) / (2 * h)};
    const Eigen::Vector3d model = robot::error_rate(robot::tracking_error(q, r.pose()), u, d, r.v, r.w);
    worst = std::max(worst, (fd - model).cwiseAbs().maxCoeff());
  }
  INFO("max deviation " << worst);
  CHECK(worst < 1e-6);
}
