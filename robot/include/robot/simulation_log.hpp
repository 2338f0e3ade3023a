#pragma once
/// \file simulation_log.hpp
/// The time series of one closed-loop run (docs/tracking.md, "Decisions beyond the spec": Order
/// of a step), one record per sample k = 0..N, its status, and its CSV form. At k = N only the
/// state, reference and error exist; the command and disturbance columns hold NaN there.
///
///     robot::write_csv(std::cout, log);   // header "t,x,y,phi,x_r,...", %.17g numbers
#include <array>
#include <cstddef>
#include <optional>
#include <ostream>
#include <span>
#include <string_view>
#include <vector>

#include "robot/pid_channel.hpp"
#include "robot/tracking_error.hpp"
#include "robot/trajectory.hpp"
#include "robot/unicycle.hpp"

namespace robot {

struct StepRecord {
  double t = 0.0;                        ///< t_k [s]
  Pose q = Pose::Zero();                 ///< robot pose ζ_k
  ReferenceState ref{};                  ///< ζ_r, v_r, w_r at t_k
  TrackingError e{};                     ///< e_k
  double v = 0.0, w = 0.0;               ///< applied (saturated) command [m/s, rad/s]
  double v_ff = 0.0, w_ff = 0.0;         ///< feedforward parts [m/s, rad/s]
  Velocity d = Velocity::Zero();         ///< disturbance over [t_k, t_k+1)
  std::array<GainFactors, 3> factors{};  ///< F-PID gain factors per channel (NaN otherwise)
};

/// How a run ended. A diverged run is a result, not an error: its log ends at the bad sample and
/// SimulationLog::divergence says when and why.
enum class SimulationStatus { completed, diverged };

/// Why and when a run stopped early (robot::simulate).
struct Divergence {
  enum class Reason { non_finite_state, non_finite_command, position_error } reason{};
  std::size_t step = 0;  ///< k of the last record
  double t = 0.0;        ///< t_k [s]
  double value = 0.0;    ///< the position error [m], or the offending value
};

/// "non-finite state", "non-finite command", "position error beyond the bound".
const char* describe(Divergence::Reason r) noexcept;

struct SimulationLog {
  std::vector<StepRecord> records;  ///< k = 0..N
  double step = 0.01;               ///< Ts [s]
  bool has_gain_factors = false;    ///< the factors columns are meaningful (PID family)
  std::optional<Divergence> divergence{};  ///< set when the run stopped early (records end there)
  std::size_t steps() const noexcept { return records.empty() ? 0 : records.size() - 1; }
  SimulationStatus status() const noexcept {
    return divergence ? SimulationStatus::diverged : SimulationStatus::completed;
  }
};

/// Column names of the CSV, in order; the 9 gain-factor columns (F_kp_x, F_ki_x, F_kd_x, F_kp_y,
/// ..., F_kd_phi) only when `with_factors`.
std::vector<std::string_view> csv_columns(bool with_factors);

/// Writes a header line then one line per record, every number with %.17g (round-trip exact, so
/// the same run gives byte-identical files); "nan" where a value does not exist.
void write_csv(std::ostream& os, const SimulationLog& log, bool with_factors);

}  // namespace robot
