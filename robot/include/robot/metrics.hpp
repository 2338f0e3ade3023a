#pragma once
/// \file metrics.hpp
/// The metrics of docs/tracking.md ("The experiment in one paragraph", "Decisions beyond the spec":
/// Metrics), computed from a log (trapezoid rule on the sample grid).
///
///     robot::Metrics m = robot::compute_metrics(log, {});
///     for (const auto& [name, value] : robot::named_metrics(m)) ...   // "IAE_p", 0.0721...
#include <array>
#include <string_view>
#include <utility>

#include "robot/simulation_log.hpp"

namespace robot {

struct MetricsConfig {
  double steady_from = 30.0;      ///< start of the steady-state window ("lap 2") [s]
  double settle_position = 0.02;  ///< settling threshold on e_p = hypot(e_x, e_y) [m]
  double settle_heading = 0.05;   ///< settling threshold on |e_φ| [rad]
};

/// Field names match the metric names of metrics.json. Settling times are +∞ when the error is
/// above the threshold at the last sample.
struct Metrics {
  double IAE_p, ISE_p, RMS_p, MAX_p, RMS_p_lap2, MAX_p_lap2;
  double IAE_phi, ISE_phi, RMS_phi, MAX_phi, RMS_phi_lap2, MAX_phi_lap2;
  double IAE_ex, IAE_ey;
  double Ts_p, Ts_phi;
  double TV_v, TV_w, E_u, E_fb;
};

inline constexpr std::size_t metric_count = 20;

/// The metrics in the order above, with their names.
std::array<std::pair<std::string_view, double>, metric_count> named_metrics(const Metrics& m);

/// e_p,k = hypot(e_x, e_y), e_h,k = |e_φ|; trap(f) = Ts(Σ f_k − (f_0 + f_N)/2); the window metrics use
/// k = round(steady_from/Ts)..N and divide by its length; TV, E_u, E_fb over the N applied commands.
Metrics compute_metrics(const SimulationLog& log, const MetricsConfig& c);

/// The metrics of a run that diverged: every one NaN, so that no mean, table or objective takes
/// the stopped run for a finished one (and the status travels with the numbers, e.g. over MPI).
Metrics diverged_metrics() noexcept;
/// True for diverged_metrics() (a finished run's metrics are finite or +inf, never NaN).
bool is_diverged(const Metrics& m) noexcept;
/// compute_metrics for a completed run, diverged_metrics() for a diverged one.
Metrics run_metrics(const SimulationLog& log, const MetricsConfig& c);

}  // namespace robot
