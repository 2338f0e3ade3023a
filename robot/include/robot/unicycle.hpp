#pragma once
/// \file unicycle.hpp
/// The plant: unicycle (differential-drive) kinematics with a matched input disturbance, and the
/// fixed-step classical RK4 integrator with zero-order-held inputs.
///
///     robot::Pose q{1.1, 0.8, 0.0};
///     q = robot::rk4_step(q, {0.2, 0.5}, {0.0, 0.0}, 0.01);   // one 10 ms step at v = 0.2, w = 0.5
#include <Eigen/Core>

namespace robot {

/// Configuration ζ = [x, y, φ]ᵀ [m, m, rad]. φ is not wrapped (it stays continuous).
using Pose = Eigen::Vector3d;
/// Input u = [v, w]ᵀ [m/s, rad/s]; also the shape of the disturbance d = [d1, d2]ᵀ.
using Velocity = Eigen::Vector2d;

/// S(ζ) of paper Eq. 1: maps [v, w] to [ẋ, ẏ, φ̇].
Eigen::Matrix<double, 3, 2> input_matrix(double phi) noexcept;

/// ζ̇ = S(ζ)(u + d): paper Eq. 1 with the disturbance entering with the inputs (the misprinted
/// dimensions of Eq. 1 are corrected as in docs/tracking.md, "Plant").
Pose unicycle_rate(const Pose& q, const Velocity& u, const Velocity& d) noexcept;

/// One classical Runge-Kutta 4 step of length `dt` [s] with u + d held constant over the step
/// (docs/tracking.md, "Plant").
Pose rk4_step(const Pose& q, const Velocity& u, const Velocity& d, double dt) noexcept;

}  // namespace robot
