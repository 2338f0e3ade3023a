// fuzzytrack._core.robot: the scenario files and the closed-loop runs of robot/ (robot::Experiment)
// for Python; the pure-Python half is python/fuzzytrack/robot.py (docs/python-robot.md).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "fuzzy/error.hpp"
#include "robot/experiment.hpp"
#include "robot/metrics.hpp"
#include "robot/scenario.hpp"
#include "robot_result.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

namespace {

/// A loaded scenario with its engines (robot::Experiment is immutable once built, so the runs of
/// several threads share it).
struct PyScenario {
  std::shared_ptr<const robot::Experiment> experiment;
  const robot::Scenario& get() const noexcept { return experiment->scenario(); }
};

PyScenario make_scenario(robot::Scenario s) {
  return PyScenario{std::make_shared<const robot::Experiment>(std::move(s))};
}

std::string describe(const robot::Scenario& s) {
  return "scenario '" + s.name + "'" + (s.file.empty() ? std::string{} : " (" + s.file.string() + ")");
}

std::vector<std::string> case_names(const robot::Scenario& s) {
  std::vector<std::string> out;
  for (const auto& c : s.cases) out.push_back(c.name);
  return out;
}

const robot::CaseConfig& find_case(const robot::Scenario& s, const std::string& name) {
  if (const auto* c = s.find_case(name)) return *c;
  throw py::value_error("no case '" + name + "' in " + describe(s) + fuzzy::suggest(name, case_names(s)));
}

void check_controller(const robot::Scenario& s, const std::string& name) {
  if (std::find(s.controllers.begin(), s.controllers.end(), name) != s.controllers.end()) return;
  const bool known = std::find(robot::controller_names.begin(), robot::controller_names.end(), name) !=
                     robot::controller_names.end();
  if (known) {
    std::string runs;
    for (const auto& c : s.controllers) runs += (runs.empty() ? "" : ", ") + c;
    throw py::value_error("controller '" + name + "' is not among the controllers of " + describe(s) +
                          " (it runs " + runs +
                          "; list it under [scenario] controllers to load its rule files)");
  }
  throw py::value_error("unknown controller '" + name + "' in " + describe(s) +
                        fuzzy::suggest(name, s.controllers));
}

/// None, or an int in [0, 2³² − 1] (the seeds a scenario file accepts).
std::optional<std::uint32_t> seed_from(const py::object& seed) {
  if (seed.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(seed) || !PyIndex_Check(seed.ptr()))
    throw py::type_error("seed: expected an int or None, found " +
                         py::str(py::type::handle_of(seed).attr("__name__")).cast<std::string>());
  const auto value = py::reinterpret_steal<py::int_>(PyNumber_Index(seed.ptr()));
  if (!value) throw py::error_already_set();
  if (value < py::int_(0) || value > py::int_(4294967295LL))
    throw py::value_error("seed: " + py::repr(value).cast<std::string>() + " is not in [0, 4294967295]");
  return value.cast<std::uint32_t>();
}

RobotResult simulate(const PyScenario& s, const std::string& controller, const std::string& case_name,
                     const py::object& seed_arg) {
  const robot::Scenario& sc = s.get();
  const robot::CaseConfig& c = find_case(sc, case_name);
  check_controller(sc, controller);
  const auto seed = seed_from(seed_arg);
  std::optional<std::uint32_t> used;
  if (const auto* b = std::get_if<robot::BiasNoise>(&c.disturbance)) used = seed.value_or(b->seed);
  py::gil_scoped_release release;
  return RobotResult::from_run(s.experiment->run(c, controller, used ? seed : std::nullopt), sc, used);
}

/// d[key] = value for each pair: the numbers of a section, by their keys in the scenario file.
void put(py::dict& d, std::initializer_list<std::pair<const char*, double>> numbers) {
  for (const auto& [key, value] : numbers) d[key] = value;
}

py::dict case_settings(const robot::CaseConfig& c) {
  py::dict d;
  d["name"] = c.name;
  d["disturbance"] = std::string(robot::disturbance_kind(c.disturbance));
  std::visit(
      [&d](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, robot::BiasNoise>) {
          put(d, {{"bias_v", x.bias[0]},
                  {"bias_w", x.bias[1]},
                  {"sigma_v", x.sigma[0]},
                  {"sigma_w", x.sigma[1]},
                  {"bound", x.bound}});
          d["hold"] = x.hold;
          d["seed"] = x.seed;
        } else if constexpr (std::is_same_v<T, robot::Sinusoid>) {
          put(d, {{"bias_v", x.bias[0]},
                  {"bias_w", x.bias[1]},
                  {"amplitude_v", x.amplitude[0]},
                  {"amplitude_w", x.amplitude[1]},
                  {"frequency", x.frequency},
                  {"phase", x.phase},
                  {"bound", x.bound}});
        } else if constexpr (std::is_same_v<T, robot::StepDisturbance>) {
          put(d, {{"time", x.time},
                  {"before_v", x.before[0]},
                  {"before_w", x.before[1]},
                  {"after_v", x.after[0]},
                  {"after_w", x.after[1]},
                  {"bound", x.bound}});
        }
      },
      c.disturbance);
  return d;
}

py::dict trajectory_settings(const robot::Trajectory& t) {
  py::dict d;
  d["type"] = std::string(t.kind());
  std::visit(
      [&d](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, robot::Lemniscate>) {
          put(d, {{"center_x", x.center_x},
                  {"center_y", x.center_y},
                  {"amplitude_x", x.amplitude_x},
                  {"amplitude_y", x.amplitude_y},
                  {"period", x.period}});
        } else if constexpr (std::is_same_v<T, robot::Circle>) {
          put(d, {{"center_x", x.center_x},
                  {"center_y", x.center_y},
                  {"radius", x.radius},
                  {"period", x.period},
                  {"phase", x.phase}});
        } else if constexpr (std::is_same_v<T, robot::StraightLine>) {
          put(d, {{"x0", x.x0}, {"y0", x.y0}, {"heading", x.heading}, {"speed", x.speed}});
        } else {
          put(d, {{"start_time", x.start_time()}, {"end_time", x.end_time()}});
        }
      },
      t.shape());
  return d;
}

/// The reference at the times `t` (any shape): {"x", "y", "phi", "v", "w"} arrays of t's shape.
py::dict reference(const PyScenario& s,
                   const py::array_t<double, py::array::c_style | py::array::forcecast>& t) {
  const std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
  std::array<py::array_t<double>, 5> out{py::array_t<double>(shape), py::array_t<double>(shape),
                                         py::array_t<double>(shape), py::array_t<double>(shape),
                                         py::array_t<double>(shape)};
  std::array<double*, 5> p{};
  for (std::size_t i = 0; i < out.size(); ++i) p[i] = out[i].mutable_data();
  const double* in = t.data();
  const auto n = static_cast<std::size_t>(t.size());
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const robot::ReferenceState r = s.get().trajectory.at(in[k]);
      p[0][k] = r.x;
      p[1][k] = r.y;
      p[2][k] = r.phi;
      p[3][k] = r.v;
      p[4][k] = r.w;
    }
  }
  py::dict d;
  const char* names[] = {"x", "y", "phi", "v", "w"};
  for (std::size_t i = 0; i < out.size(); ++i) d[names[i]] = out[i];
  return d;
}

}  // namespace

void bind_robot(py::module_& robot) {
  robot.doc() = "The trajectory-tracking experiment of fuzzytrack's robot part (import fuzzytrack.robot).";
  bind_result(robot);
  robot.attr("controller_names") = py::tuple(
      py::cast(std::vector<std::string>(robot::controller_names.begin(), robot::controller_names.end())));
  py::list metric_names;
  for (const auto& [name, value] : robot::named_metrics(robot::diverged_metrics()))
    metric_names.append(std::string(name));
  robot.attr("metric_names") = py::tuple(metric_names);

  py::class_<PyScenario>(robot, "Scenario", R"doc(
A scenario file (INI, e.g. rules/scenarios/paper.ini; docs/tracking.md): the trajectory, the
robot, the cases (disturbances) and the controllers of a tracking experiment, with the rule files
of the fuzzy controllers loaded.

    s = fuzzytrack.robot.Scenario("rules/scenarios/paper.ini")
    r = s.simulate("fpid", "dist")      # a Result: r.t, r.x, r.y, ..., r.metrics["RMS_p_lap2"]

A bad file raises fuzzytrack.Error with .file, .line, .column (the position of the bad key or
value) and .message, like the track program's "paper.ini:67:6: error: ..." messages.
)doc")
      .def(py::init(
               [](const std::filesystem::path& path) { return make_scenario(robot::load_scenario(path)); }),
           py::arg("path"),
           "Reads and validates the scenario file `path` (str or os.PathLike) and loads the rule files it "
           "names (relative to its folder). Raises fuzzytrack.Error on a bad scenario or rule file.")
      .def_static(
          "from_string",
          [](const std::string& text, const std::filesystem::path& file) {
            return make_scenario(robot::parse_scenario(text, file));
          },
          py::arg("text"), py::arg("file") = std::filesystem::path("scenario.ini"),
          "A scenario from the text of a scenario file; `file` names it in error messages, gives the "
          "default name (its stem) and is the folder relative paths (rule files) are resolved against "
          "(default 'scenario.ini': the current directory).")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.get().name; },
          "[scenario] name (default: the file's stem).")
      .def_property_readonly(
          "path", [](const PyScenario& s) { return s.get().file.string(); }, "The file it was read from.")
      .def_property_readonly(
          "controllers", [](const PyScenario& s) { return s.get().controllers; },
          "The controllers the scenario runs, in its order (a subset of controller_names).")
      .def_property_readonly(
          "cases", [](const PyScenario& s) { return case_names(s.get()); }, "The case names, in run order.")
      .def(
          "case",
          [](const PyScenario& s, const std::string& name) {
            return case_settings(find_case(s.get(), name));
          },
          py::arg("name"),
          "The settings of case `name` as a dict with the keys of its [case NAME] section: 'name', "
          "'disturbance' (none, bias_noise, sinusoid, step) and that disturbance's numbers (bias_v, "
          "bias_w, sigma_v, ... seed). ValueError for an unknown name.")
      .def_property_readonly(
          "step", [](const PyScenario& s) { return s.get().simulation.step; }, "Ts: the time step [s].")
      .def_property_readonly(
          "horizon", [](const PyScenario& s) { return s.get().simulation.horizon; },
          "T_end: the duration [s].")
      .def_property_readonly(
          "steps", [](const PyScenario& s) { return robot::step_count(s.get().simulation); },
          "N = round(horizon/step): a completed run has N + 1 samples.")
      .def_property_readonly(
          "trajectory", [](const PyScenario& s) { return std::string(s.get().trajectory.kind()); },
          "The reference's type: 'lemniscate', 'circle', 'line' or 'waypoints'.")
      .def_property_readonly(
          "trajectory_settings", [](const PyScenario& s) { return trajectory_settings(s.get().trajectory); },
          "The [trajectory] numbers as a dict: 'type' and its keys (lemniscate: center_x, center_y, "
          "amplitude_x, amplitude_y, period; circle: center_x, center_y, radius, period, phase; line: x0, "
          "y0, heading, speed; waypoints: start_time, end_time of the waypoint file).")
      .def_property_readonly(
          "simulation",
          [](const PyScenario& s) {
            const auto& c = s.get().simulation;
            py::dict d;
            put(d, {{"step", c.step},
                    {"horizon", c.horizon},
                    {"max_position_error", c.max_position_error},
                    {"x0", c.initial[0]},
                    {"y0", c.initial[1]},
                    {"phi0", c.initial[2]},
                    {"v_max", c.v_max},
                    {"w_max", c.w_max}});
            return d;
          },
          "The [simulation] and [robot] numbers as a dict: step, horizon, max_position_error, x0, y0, "
          "phi0, v_max, w_max.")
      .def_property_readonly(
          "metrics_settings",
          [](const PyScenario& s) {
            const auto& m = s.get().metrics;
            py::dict d;
            put(d, {{"steady_from", m.steady_from},
                    {"settle_position", m.settle_position},
                    {"settle_heading", m.settle_heading}});
            return d;
          },
          "The [metrics] numbers as a dict: steady_from (start of the lap-2 window) [s], "
          "settle_position [m], settle_heading [rad].")
      .def_property_readonly(
          "warnings", [](const PyScenario& s) { return s.experiment->warnings(); },
          "What the loaded rule files make suspicious but not wrong (an engine without rules, an "
          "output no rule concludes), as track prints them after 'track: warning: '.")
      .def("reference", &reference, py::arg("t"),
           "The reference trajectory at the times `t` (float or array of any shape) [s]: a dict of "
           "float64 arrays of t's shape, 'x', 'y' [m], 'phi' = atan2(ẏ_r, ẋ_r) [rad], 'v' [m/s], 'w' "
           "[rad/s] (docs/tracking.md, \"Reference trajectory\"). Releases the GIL.")
      .def("simulate", &simulate, py::arg("controller"), py::arg("case"), py::arg("seed") = py::none(),
           R"doc(
Runs `controller` (one of .controllers) on case `case` (one of .cases) and returns a Result.

seed: for a random case (disturbance = bias_noise), the noise seed in [0, 2**32 - 1] replacing the
case's, as track --seed does; ignored by the other cases (Result.seed is then None). Unknown
names raise ValueError with a suggestion. A run that diverges is returned with status
'diverged', not raised. The run releases the GIL, so threads can simulate in parallel.
)doc")
      .def(
          "_check_controller",
          [](const PyScenario& s, const std::string& name) { check_controller(s.get(), name); },
          py::arg("name"), "Raises the ValueError of simulate when `name` is not among .controllers.")
      .def("__repr__", [](const PyScenario& s) {
        const auto& sc = s.get();
        auto count = [](std::size_t n, const char* what) {
          return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
        };
        return "<fuzzytrack.robot.Scenario " + describe(sc) + ": " + count(sc.cases.size(), "case") + ", " +
               count(sc.controllers.size(), "controller") + ">";
      });
}

}  // namespace fuzzytrack_python
