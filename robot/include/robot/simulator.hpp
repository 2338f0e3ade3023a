#pragma once
/// \file simulator.hpp
/// The closed loop (docs/tracking.md, "Decisions beyond the spec": Order of a step): sample the
/// reference, compute e_k, log, call the controller, saturate, integrate one RK4 step with u + d
/// held. The simulator owns time and state; controllers hold only their own filter and integral
/// states. A run that diverges stops early with SimulationStatus::diverged (not an error).
///
///     robot::SimulationLog log = robot::simulate(trajectory, controller, disturbance, config);
#include <cstddef>
#include <functional>

#include "robot/controller.hpp"
#include "robot/disturbance.hpp"
#include "robot/simulation_log.hpp"
#include "robot/trajectory.hpp"
#include "robot/unicycle.hpp"

namespace robot {

struct SimulationConfig {
  double step = 0.01;           ///< Ts [s] (control period = integration step)
  double horizon = 60.0;        ///< T_end [s]
  Pose initial{1.1, 0.8, 0.0};  ///< q0 [m, m, rad]
  double v_max = 1.0;           ///< |v| ≤ v_max [m/s]
  double w_max = 5.0;           ///< |w| ≤ w_max [rad/s]
  /// A run whose position error hypot(e_x, e_y) exceeds this, or whose state or command stops
  /// being finite, has diverged: it stops there (SimulationLog::divergence) [m].
  double max_position_error = 100.0;
};

/// N = round(horizon/step).
std::size_t step_count(const SimulationConfig& c) noexcept;

/// Called with the fraction done (0..1), at most ~100 times per run.
using ProgressCallback = std::function<void(double)>;

/// Runs N steps from c.initial; resets `controller` first. `disturbance` shorter than N is zero
/// past its end. Allocates the log before the loop; the loop itself does not allocate or throw.
/// A diverging run stops at the first bad sample k: the log then ends with record k (its command
/// columns NaN, as at k = N) and log.divergence says when and why; no NaN state is integrated.
SimulationLog simulate(const Trajectory& reference, TrackingController& controller,
                       const DisturbanceSignal& disturbance, const SimulationConfig& c,
                       const ProgressCallback& progress = {});

}  // namespace robot
