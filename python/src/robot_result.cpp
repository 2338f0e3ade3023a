// fuzzytrack.robot.Result (robot_result.hpp): the columns of one run's log as read-only NumPy
// views of one buffer, its metrics, its status.
#include "robot_result.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fuzzy/error.hpp"
#include "robot/metrics.hpp"
#include "robot/simulation_log.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

namespace {

/// The columns every log has, with their meaning (docs/tracking.md, "Decisions beyond the spec":
/// Order of a step); bind_result checks the names against robot::csv_columns.
struct ColumnDoc {
  const char* name;
  const char* doc;
};
constexpr std::array<ColumnDoc, 18> base_columns{{
    {"t", "Sample times t_k = k·Ts, k = 0..N [s] (float64 array, read-only)."},
    {"x", "Robot position x_k [m]."},
    {"y", "Robot position y_k [m]."},
    {"phi", "Robot heading φ_k [rad], continuous (not wrapped)."},
    {"x_r", "Reference position x_r(t_k) [m]."},
    {"y_r", "Reference position y_r(t_k) [m]."},
    {"phi_r", "Reference heading φ_r(t_k) = atan2(ẏ_r, ẋ_r) [rad], in [−π, π]."},
    {"v_r", "Reference linear velocity v_r(t_k) [m/s]."},
    {"w_r", "Reference angular velocity w_r(t_k) [rad/s]."},
    {"e_x", "Tracking error along the robot's heading [m] (robot frame)."},
    {"e_y", "Tracking error to the robot's left [m] (robot frame)."},
    {"e_phi", "Heading error, wrapped to [−π, π] [rad]."},
    {"v", "Applied (saturated) linear velocity over [t_k, t_k+1) [m/s]; NaN at the last sample."},
    {"w", "Applied (saturated) angular velocity over [t_k, t_k+1) [rad/s]; NaN at the last sample."},
    {"v_ff", "Feedforward part of v [m/s]; NaN at the last sample."},
    {"w_ff", "Feedforward part of w [rad/s]; NaN at the last sample."},
    {"d_v", "Input disturbance on v over [t_k, t_k+1) [m/s]; NaN at the last sample."},
    {"d_w", "Input disturbance on w over [t_k, t_k+1) [rad/s]; NaN at the last sample."},
}};
constexpr std::size_t factor_column_count = 9;

/// One record in robot::csv_columns(true) order.
std::array<double, base_columns.size() + factor_column_count> record_values(const robot::StepRecord& r) {
  const auto& f = r.factors;
  return {r.t,     r.q[0],  r.q[1],  r.q[2],  r.ref.x, r.ref.y, r.ref.phi, r.ref.v, r.ref.w,
          r.e.x,   r.e.y,   r.e.phi, r.v,     r.w,     r.v_ff,  r.w_ff,    r.d[0],  r.d[1],
          f[0].kp, f[0].ki, f[0].kd, f[1].kp, f[1].ki, f[1].kd, f[2].kp,   f[2].ki, f[2].kd};
}

py::array read_only(py::array a) {
  a.attr("setflags")(false);
  return a;
}

/// Column `c` of the Result `self` as a read-only view that keeps `self` alive.
py::array column(const py::object& self, std::size_t c) {
  const auto& r = self.cast<const RobotResult&>();
  const auto n = static_cast<py::ssize_t>(r.samples);
  return read_only(py::array_t<double>({n}, {static_cast<py::ssize_t>(sizeof(double))},
                                       r.data.data() + c * r.samples, self));
}

std::vector<std::string> column_names(const RobotResult& r) {
  std::vector<std::string> out;
  for (const auto name : robot::csv_columns(r.has_factors)) out.emplace_back(name);
  return out;
}

std::size_t column_index(const RobotResult& r, const std::string& name) {
  const auto names = column_names(r);
  const auto at = std::find(names.begin(), names.end(), name);
  if (at == names.end()) {
    std::string hint = fuzzy::suggest(name, names);
    if (!r.has_factors && name.rfind("F_", 0) == 0)
      hint = " (the gain factors exist only for the PID family: pid, fpid)";
    throw py::key_error("no column '" + name + "' in the result of " + r.controller + hint);
  }
  return static_cast<std::size_t>(at - names.begin());
}

}  // namespace

RobotResult RobotResult::from_run(const robot::Run& run, const robot::Scenario& scenario,
                                  std::optional<std::uint32_t> seed) {
  RobotResult out;
  out.case_name = run.case_name;
  out.controller = run.controller;
  if (const auto* c = scenario.find_case(run.case_name))
    out.disturbance = std::string(robot::disturbance_kind(c->disturbance));
  out.seed = seed;
  out.step = run.log.step;
  out.samples = run.log.records.size();
  out.has_factors = run.log.has_gain_factors;
  const std::size_t columns = robot::csv_columns(out.has_factors).size();
  out.data.resize(columns * out.samples);
  for (std::size_t k = 0; k < out.samples; ++k) {
    const auto values = record_values(run.log.records[k]);
    for (std::size_t c = 0; c < columns; ++c) out.data[c * out.samples + k] = values[c];
  }
  for (const auto& [name, value] : robot::named_metrics(run.metrics)) out.metrics.emplace_back(name, value);
  out.diverged = run.status() == robot::SimulationStatus::diverged;
  out.message = robot::describe_divergence(run, scenario);
  return out;
}

void bind_result(py::module_& robot) {
  const auto log_columns = robot::csv_columns(true);
  if (log_columns.size() != base_columns.size() + factor_column_count)
    throw std::logic_error("fuzzytrack.robot: the log has columns the module does not know");
  for (std::size_t c = 0; c < base_columns.size(); ++c)
    if (log_columns[c] != base_columns[c].name)
      throw std::logic_error("fuzzytrack.robot: log column " + std::string(log_columns[c]) + " is not " +
                             base_columns[c].name);

  py::class_<RobotResult> cls(robot, "Result", R"doc(
One closed-loop run of a scenario (Scenario.simulate): the time series of its log as NumPy
float64 arrays of length ``len(result)`` (N + 1 samples, fewer when the run diverged), its
metrics and its status.

The arrays are read-only views of one buffer owned by the Result (no copy, no per-element Python
object). At the last sample only the state, the reference and the error exist: v, w, v_ff, w_ff,
d_v, d_w and the gain factors hold NaN there, as in the CSV files of ``track --out``.
)doc");
  for (std::size_t c = 0; c < base_columns.size(); ++c)
    cls.def_property_readonly(
        base_columns[c].name, [c](const py::object& self) { return column(self, c); }, base_columns[c].doc);
  cls.def_property_readonly(
         "e_p",
         [](const py::object& self) {
           const auto& r = self.cast<const RobotResult&>();
           py::array_t<double> out(static_cast<py::ssize_t>(r.samples));
           const double* ex = r.data.data() + column_index(r, "e_x") * r.samples;
           const double* ey = r.data.data() + column_index(r, "e_y") * r.samples;
           double* p = out.mutable_data();
           for (std::size_t k = 0; k < r.samples; ++k) p[k] = std::hypot(ex[k], ey[k]);
           return out;
         },
         "Position error hypot(e_x, e_y) [m] (a new array).")
      .def_property_readonly(
          "factors",
          [](const py::object& self) -> py::object {
            const auto& r = self.cast<const RobotResult&>();
            if (!r.has_factors) return py::none();
            const auto n = static_cast<py::ssize_t>(r.samples);
            constexpr auto d = static_cast<py::ssize_t>(sizeof(double));
            return read_only(py::array_t<double>({py::ssize_t{3}, py::ssize_t{3}, n}, {3 * n * d, n * d, d},
                                                 r.data.data() + base_columns.size() * r.samples, self));
          },
          "The gain factors of the PID family, shape (3, 3, len(result)): factors[channel, gain] with "
          "channel 0, 1, 2 = x, y, phi and gain 0, 1, 2 = F_KP, F_KI, F_KD (the columns F_kp_x .. "
          "F_kd_phi); None for kanayama, samson and flc. The plain PID's are its fixed factors.")
      .def_property_readonly("columns", &column_names,
                             "The column names in the order of the CSV files of track --out: t, x, y, phi, "
                             "x_r, y_r, phi_r, v_r, w_r, e_x, e_y, e_phi, v, w, v_ff, w_ff, d_v, d_w, then "
                             "F_kp_x, F_ki_x, F_kd_x, F_kp_y, ..., F_kd_phi when the run has gain factors.")
      .def(
          "__getitem__",
          [](const py::object& self, const std::string& name) {
            return column(self, column_index(self.cast<const RobotResult&>(), name));
          },
          py::arg("name"), "The column `name` (any of .columns, e.g. 'F_kp_x'); KeyError otherwise.")
      .def(
          "to_dict",
          [](const py::object& self) {
            py::dict out;
            const auto& r = self.cast<const RobotResult&>();
            const auto all = column_names(r);
            for (std::size_t c = 0; c < all.size(); ++c) out[py::str(all[c])] = column(self, c);
            return out;
          },
          "{column name: array} for every column, in .columns order (e.g. pandas.DataFrame(r.to_dict())).")
      .def(
          "__len__", [](const RobotResult& r) { return r.samples; }, "The number of samples.")
      .def_property_readonly(
          "metrics",
          [](const RobotResult& r) {
            py::dict out;
            for (const auto& [name, value] : r.metrics) out[py::str(std::string(name))] = value;
            return out;
          },
          "{metric name: float} in the order and with the names of track's tables and metrics.json "
          "(IAE_p, ISE_p, RMS_p, MAX_p, RMS_p_lap2, ..., E_fb; docs/tracking.md). A settling time is "
          "inf when the error is above its threshold at the last sample; every metric is NaN when "
          "the run diverged.")
      .def_property_readonly(
          "status", [](const RobotResult& r) { return r.diverged ? "diverged" : "ok"; },
          "'ok' for a completed run, 'diverged' for one that stopped early (see .message).")
      .def_readonly("message", &RobotResult::message,
                    "Why and when a diverged run stopped ('the simulation diverged: case ..., controller "
                    "...: <reason> at t = ... s (step k of N, ...)'); '' for a completed run.")
      .def_readonly("case", &RobotResult::case_name, "The case's name.")
      .def_readonly("controller", &RobotResult::controller, "The controller's name.")
      .def_readonly("disturbance", &RobotResult::disturbance,
                    "The case's disturbance type: 'none', 'bias_noise', 'sinusoid' or 'step'.")
      .def_readonly("seed", &RobotResult::seed,
                    "The noise seed of a random (bias_noise) case: the one given to simulate or the "
                    "case's; None for the other cases.")
      .def_readonly("step", &RobotResult::step, "The time step Ts [s].")
      .def("__repr__", [](const RobotResult& r) {
        return "<fuzzytrack.robot.Result case='" + r.case_name + "' controller='" + r.controller +
               "' status='" + (r.diverged ? "diverged" : "ok") + "' samples=" + std::to_string(r.samples) +
               ">";
      });
}

}  // namespace fuzzytrack_python
