#include "robot/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fuzzy/error.hpp>

#include "robot/detail/ini_reader.hpp"
#include "robot/error.hpp"

namespace robot {

const CaseConfig* Scenario::find_case(std::string_view case_name) const noexcept {
  for (const auto& c : cases)
    if (c.name == case_name) return &c;
  return nullptr;
}

namespace {

using detail::Reader;
using detail::unknown_choice;

Trajectory read_trajectory(Reader& r) {
  const char* s = "trajectory";
  const std::string type = r.text(s, "type", "lemniscate");
  if (type == "lemniscate") {
    Lemniscate l;
    l.center_x = r.number(s, "center_x", l.center_x);
    l.center_y = r.number(s, "center_y", l.center_y);
    l.amplitude_x = r.positive(s, "amplitude_x", l.amplitude_x);
    l.amplitude_y = r.positive(s, "amplitude_y", l.amplitude_y);
    l.period = r.positive(s, "period", l.period);
    return l;
  }
  if (type == "circle") {
    Circle c;
    c.center_x = r.number(s, "center_x", c.center_x);
    c.center_y = r.number(s, "center_y", c.center_y);
    c.radius = r.positive(s, "radius", c.radius);
    c.period = r.number(s, "period", c.period);
    if (c.period == 0.0) r.fail(s, "period", "expected a non-zero period (negative = clockwise)");
    c.phase = r.number(s, "phase", c.phase);
    return c;
  }
  if (type == "line") {
    StraightLine l;
    l.x0 = r.number(s, "x0", l.x0);
    l.y0 = r.number(s, "y0", l.y0);
    l.heading = r.number(s, "heading", l.heading);
    l.speed = r.positive(s, "speed", l.speed);
    return l;
  }
  if (type == "waypoints") {
    if (!r.has(s, "file")) r.fail(s, "type", "type 'waypoints' needs the key 'file' (a CSV of t, x, y)");
    return WaypointSpline::from_csv(r.existing_file(s, "file", {}));
  }
  unknown_choice(r, s, "type", type, {"lemniscate", "circle", "line", "waypoints"});
}

DisturbanceConfig read_disturbance(Reader& r, const std::string& section) {
  const std::string type = r.text(section, "disturbance", "none");
  if (type == "none") return NoDisturbance{};
  if (type == "bias_noise") {
    BiasNoise d;
    d.bias = r.pair(section, "bias_v", "bias_w", d.bias);
    d.sigma = {r.non_negative(section, "sigma_v", d.sigma[0]),
               r.non_negative(section, "sigma_w", d.sigma[1])};
    d.bound = r.non_negative(section, "bound", d.bound);
    d.hold = static_cast<int>(r.integer(section, "hold", d.hold, 1, 1'000'000'000));
    d.seed = static_cast<std::uint32_t>(r.integer(section, "seed", d.seed, 0, 4294967295LL));
    return d;
  }
  if (type == "sinusoid") {
    Sinusoid d;
    d.bias = r.pair(section, "bias_v", "bias_w", d.bias);
    d.amplitude = r.pair(section, "amplitude_v", "amplitude_w", d.amplitude);
    d.frequency = r.non_negative(section, "frequency", d.frequency);
    d.phase = r.number(section, "phase", d.phase);
    d.bound = r.non_negative(section, "bound", d.bound);
    return d;
  }
  if (type == "step") {
    StepDisturbance d;
    d.time = r.non_negative(section, "time", d.time);
    d.before = r.pair(section, "before_v", "before_w", d.before);
    d.after = r.pair(section, "after_v", "after_w", d.after);
    d.bound = r.non_negative(section, "bound", d.bound);
    return d;
  }
  unknown_choice(r, section, "disturbance", type, {"none", "bias_noise", "sinusoid", "step"});
}

// A duration that must be a whole number of steps.
void check_multiple(Reader& r, const char* section, const char* key, double value, double step) {
  const double n = value / step;
  if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    r.fail(section, key,
           "expected a whole number of steps of " + Reader::show(step) + " s, found " + Reader::show(value));
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::filesystem::path& file) {
  Reader r(text, file);  // CRLF line ends and a UTF-8 byte order mark are read as LF text
  Scenario sc;
  sc.file = file;

  // [scenario]
  sc.name = r.text("scenario", "name", file.stem().string());
  std::vector<std::string> all_controllers(controller_names.begin(), controller_names.end());
  sc.controllers = r.words("scenario", "controllers", all_controllers);
  for (std::size_t i = 0; i < sc.controllers.size(); ++i) {
    const auto& c = sc.controllers[i];
    if (std::find(all_controllers.begin(), all_controllers.end(), c) == all_controllers.end())
      r.fail("scenario", "controllers",
             "unknown controller '" + c + "'" + fuzzy::suggest(c, all_controllers));
    if (std::find(sc.controllers.begin(), sc.controllers.begin() + static_cast<long>(i), c) !=
        sc.controllers.begin() + static_cast<long>(i))
      r.fail("scenario", "controllers", "controller '" + c + "' listed twice");
  }
  std::vector<std::string> defined_cases;
  for (const auto& s : r.sections())
    if (s.rfind("case ", 0) == 0) defined_cases.push_back(s.substr(5));
  const std::vector<std::string> case_names = r.words("scenario", "cases", defined_cases);
  if (case_names.empty())
    throw ConfigError("no cases: add a section [case NAME] (e.g. [case nominal] with disturbance = none)",
                      r.where(0, 0));

  // [simulation], [robot]
  SimulationConfig& sim = sc.simulation;
  sim.step = r.positive("simulation", "step", sim.step);
  sim.horizon = r.positive("simulation", "horizon", sim.horizon);
  check_multiple(r, "simulation", "horizon", sim.horizon, sim.step);
  sim.initial = {r.number("robot", "x0", sim.initial[0]), r.number("robot", "y0", sim.initial[1]),
                 r.number("robot", "phi0", sim.initial[2])};
  sim.v_max = r.positive("robot", "v_max", sim.v_max);
  sim.w_max = r.positive("robot", "w_max", sim.w_max);
  sim.max_position_error = r.positive("simulation", "max_position_error", sim.max_position_error);

  sc.trajectory = read_trajectory(r);
  if (const auto* w = std::get_if<WaypointSpline>(&sc.trajectory.shape());
      w && w->end_time() < sim.horizon - 1e-12)
    r.fail("trajectory", "file",
           "the waypoints end at t = " + Reader::show(w->end_time()) + " s, before the horizon " +
               Reader::show(sim.horizon) + " s");

  // [metrics]
  MetricsConfig& m = sc.metrics;
  m.steady_from = r.non_negative("metrics", "steady_from", m.steady_from);
  if (m.steady_from >= sim.horizon)
    r.fail("metrics", "steady_from",
           "expected a time before the horizon " + Reader::show(sim.horizon) + " s");
  check_multiple(r, "metrics", "steady_from", m.steady_from, sim.step);
  m.settle_position = r.positive("metrics", "settle_position", m.settle_position);
  m.settle_heading = r.positive("metrics", "settle_heading", m.settle_heading);

  // [case NAME]
  for (const auto& name : defined_cases) {
    CaseConfig c{name, read_disturbance(r, "case " + name)};
    if (std::find(case_names.begin(), case_names.end(), name) != case_names.end()) sc.cases.push_back(c);
  }
  for (const auto& name : case_names)
    if (std::find(defined_cases.begin(), defined_cases.end(), name) == defined_cases.end())
      r.fail("scenario", "cases", "no section [case " + name + "]" + fuzzy::suggest(name, defined_cases));
  std::vector<CaseConfig> ordered;  // in the order of `cases`
  ordered.reserve(case_names.size());
  for (const auto& name : case_names) ordered.push_back(*sc.find_case(name));
  sc.cases = std::move(ordered);

  const bool wants_pid =
      std::find(sc.controllers.begin(), sc.controllers.end(), "pid") != sc.controllers.end();
  const bool wants_fpid =
      std::find(sc.controllers.begin(), sc.controllers.end(), "fpid") != sc.controllers.end();
  const bool wants_flc =
      std::find(sc.controllers.begin(), sc.controllers.end(), "flc") != sc.controllers.end();

  // [pid], [pid x|y|phi]: shared by pid and fpid
  sc.pid.step = sim.step;
  sc.pid.derivative_tau = r.non_negative("pid", "derivative_tau", sc.pid.derivative_tau);
  sc.fixed_factors = {r.non_negative("pid", "fixed_kp", sc.fixed_factors.kp),
                      r.non_negative("pid", "fixed_ki", sc.fixed_factors.ki),
                      r.non_negative("pid", "fixed_kd", sc.fixed_factors.kd)};
  for (std::size_t c = 0; c < 3; ++c) {
    const std::string s = "pid " + std::string(channel_names[c]);
    PidChannelConfig& ch = sc.pid.channels[c];
    ch.gp = r.non_negative(s, "gp", ch.gp);
    ch.gi = r.non_negative(s, "gi", ch.gi);
    ch.gd = r.non_negative(s, "gd", ch.gd);
    ch.e_max = r.positive(s, "e_max", ch.e_max);
    ch.de_max = r.positive(s, "de_max", ch.de_max);
    ch.i_max = r.non_negative(s, "i_max", ch.i_max);
  }

  // [fpid], [fpid x|y|phi]: the rule files of the gain schedulers
  const std::filesystem::path rules = "../paper";
  const char* gain_keys[3] = {"kp", "ki", "kd"};
  std::array<std::filesystem::path, 3> shared{};
  for (std::size_t g = 0; g < 3; ++g) {
    const std::filesystem::path fallback = rules / (std::string(gain_keys[g]) + ".ini");
    shared[g] = wants_fpid || r.has("fpid", gain_keys[g]) ? r.existing_file("fpid", gain_keys[g], fallback)
                                                          : std::filesystem::path{};
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const std::string s = "fpid " + std::string(channel_names[c]);
    for (std::size_t g = 0; g < 3; ++g)
      sc.fpid_engines[c][g] = r.has(s, gain_keys[g]) ? r.existing_file(s, gain_keys[g], {}) : shared[g];
  }

  // [flc], [flc x|y|phi]
  sc.flc.step = sim.step;
  sc.flc.derivative_tau = r.non_negative("flc", "derivative_tau", sc.flc.derivative_tau);
  if (wants_flc || r.has("flc", "engine"))
    sc.flc_engine = r.existing_file("flc", "engine", rules / "flc.ini");
  for (std::size_t c = 0; c < 3; ++c) {
    const std::string s = "flc " + std::string(channel_names[c]);
    FlcChannelConfig& ch = sc.flc.channels[c];
    ch.gain = r.non_negative(s, "gain", ch.gain);
    ch.e_max = r.positive(s, "e_max", ch.e_max);
    ch.de_max = r.positive(s, "de_max", ch.de_max);
  }

  // [kanayama], [samson]
  sc.kanayama.kx = r.non_negative("kanayama", "kx", sc.kanayama.kx);
  sc.kanayama.ky = r.non_negative("kanayama", "ky", sc.kanayama.ky);
  sc.kanayama.ktheta = r.non_negative("kanayama", "ktheta", sc.kanayama.ktheta);
  sc.samson.zeta = r.positive("samson", "zeta", sc.samson.zeta);
  sc.samson.g = r.positive("samson", "g", sc.samson.g);

  (void)wants_pid;
  r.check_unknown();
  return sc;
}

Scenario load_scenario(const std::filesystem::path& file) {
  return parse_scenario(detail::read_text(file, "scenario"), file);
}

}  // namespace robot
