#include "robot/scenario.hpp"

#include <algorithm>
#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <charconv>
#include <cmath>
#include <fstream>
#include <fuzzy/error.hpp>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace robot {

const CaseConfig* Scenario::find_case(std::string_view case_name) const noexcept {
  for (const auto& c : cases)
    if (c.name == case_name) return &c;
  return nullptr;
}

namespace {

namespace pt = boost::property_tree;

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

// A value without its trailing comment: ';' or '#' at the start or after whitespace ends it.
std::string strip_comment(const std::string& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if ((v[i] == ';' || v[i] == '#') && (i == 0 || v[i - 1] == ' ' || v[i - 1] == '\t'))
      return trim(std::string_view(v).substr(0, i));
  return v;
}

// Where each section and key is in the text. Boost's INI parser keeps no positions, so the text
// is scanned with the same rules (trimmed lines, full-line comments, '[name]', 'key = value').
struct Positions {
  struct Key {
    int line = 0, key_column = 0, value_column = 0;
  };
  struct Section {
    std::string name;
    int line = 0;
    std::map<std::string, Key, std::less<>> keys;
  };
  std::vector<Section> sections;  // in file order
  std::vector<std::string> lines;

  const Section* find(std::string_view name) const {
    for (const auto& s : sections)
      if (s.name == name) return &s;
    return nullptr;
  }

  explicit Positions(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::string line;
    Section* current = nullptr;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      lines.push_back(line);
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == ';' || line[first] == '#') continue;
      if (line[first] == '[') {
        const auto close = line.find(']', first);
        sections.push_back({trim(line.substr(first + 1, close - first - 1)), number, {}});
        current = &sections.back();
        continue;
      }
      const auto eq = line.find('=');
      if (eq == std::string::npos || !current) continue;  // Boost reports these
      const auto value = line.find_first_not_of(" \t", eq + 1);
      current->keys[trim(line.substr(0, eq))] = {
          number, static_cast<int>(first) + 1,
          static_cast<int>(value == std::string::npos ? eq + 2 : value + 1)};
    }
  }
};

class Reader {
 public:
  Reader(std::string_view text, std::filesystem::path file) : file_(std::move(file)), pos_(text) {
    std::istringstream in{std::string(text)};
    try {
      pt::read_ini(in, tree_);
    } catch (const pt::ini_parser_error& e) {
      const int line = static_cast<int>(e.line());
      std::string what = e.message();
      for (const auto& sec : pos_.sections) {  // name the key or section of a duplicate
        if (sec.line == line) what += " [" + sec.name + "]";
        for (const auto& [key, p] : sec.keys)
          if (p.line == line) what += " '" + key + "' in [" + sec.name + "]";
      }
      throw fuzzy::Error(what, where(line, 1));
    }
    for (const auto& [key, child] : tree_)
      if (child.empty() && !child.data().empty())
        throw fuzzy::Error("key '" + key + "' outside any section", where(first_line_of(key), 1));
  }

  const std::filesystem::path& file() const { return file_; }

  fuzzy::SourceLocation where(int line, int column) const {
    std::string text = line >= 1 && line <= static_cast<int>(pos_.lines.size()) ? pos_.lines[line - 1] : "";
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return {file_.string(), line, line > 0 ? column : 0, text};
  }

  bool has_section(std::string_view s) const { return pos_.find(s) != nullptr; }
  std::vector<std::string> sections() const {
    std::vector<std::string> names;
    for (const auto& s : pos_.sections) names.push_back(s.name);
    return names;
  }

  /// Marks `section` as known (even when absent) and returns whether `key` is set in it.
  bool has(std::string_view section, std::string_view key) {
    known_[std::string(section)].insert(std::string(key));
    return raw(section, key) != nullptr;
  }

  [[noreturn]] void fail(std::string_view section, std::string_view key, const std::string& what,
                         bool at_value = true) const {
    int line = 0, column = 0;
    if (const auto* s = pos_.find(section)) {
      line = s->line;
      column = 1;
      if (auto k = s->keys.find(key); k != s->keys.end()) {
        line = k->second.line;
        column = at_value ? k->second.value_column : k->second.key_column;
      }
    }
    throw fuzzy::Error("[" + std::string(section) + "] " + std::string(key) + ": " + what,
                       where(line, column));
  }

  std::string text(std::string_view section, std::string_view key, std::string fallback) {
    if (!has(section, key)) return fallback;
    return strip_comment(*raw(section, key));
  }

  double number(std::string_view section, std::string_view key, double fallback) {
    if (!has(section, key)) return fallback;
    const std::string v = strip_comment(*raw(section, key));
    const auto parsed = parse_number(v);
    if (!parsed) fail(section, key, "expected a number, found '" + v + "'");
    if (!std::isfinite(*parsed)) fail(section, key, "expected a finite number, found '" + v + "'");
    return *parsed;
  }

  double positive(std::string_view section, std::string_view key, double fallback) {
    const double v = number(section, key, fallback);
    if (!(v > 0.0)) fail(section, key, "expected a positive number, found " + show(v));
    return v;
  }

  double non_negative(std::string_view section, std::string_view key, double fallback) {
    const double v = number(section, key, fallback);
    if (!(v >= 0.0)) fail(section, key, "expected a number >= 0, found " + show(v));
    return v;
  }

  long long integer(std::string_view section, std::string_view key, long long fallback, long long lo,
                    long long hi) {
    if (!has(section, key)) return fallback;
    const std::string v = strip_comment(*raw(section, key));
    long long n = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc{} || ptr != v.data() + v.size())
      fail(section, key, "expected an integer, found '" + v + "'");
    if (n < lo || n > hi)
      fail(section, key,
           "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " + v);
    return n;
  }

  Velocity pair(std::string_view section, std::string_view key_v, std::string_view key_w,
                const Velocity& fallback) {
    return {number(section, key_v, fallback[0]), number(section, key_w, fallback[1])};
  }

  std::vector<std::string> words(std::string_view section, std::string_view key,
                                 std::vector<std::string> fallback) {
    if (!has(section, key)) return fallback;
    std::string v = strip_comment(*raw(section, key));
    std::replace(v.begin(), v.end(), ',', ' ');
    std::istringstream in(v);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    if (out.empty()) fail(section, key, "expected a list of names, found nothing");
    return out;
  }

  /// A file relative to the scenario's directory; must exist.
  std::filesystem::path existing_file(std::string_view section, std::string_view key,
                                      const std::filesystem::path& fallback) {
    std::filesystem::path p = fallback;
    const bool given = has(section, key);
    if (given) p = strip_comment(*raw(section, key));
    if (p.empty()) fail(section, key, "expected a file name", false);
    if (p.is_relative()) p = file_.parent_path() / p;
    p = p.lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      fail(section, key, "no such file '" + p.string() + "'" + (given ? "" : " (the default)"));
    return p;
  }

  /// Unknown sections and keys are errors (a typo would otherwise be silently ignored).
  void check_unknown() const {
    std::vector<std::string> known_sections;
    for (const auto& [s, keys] : known_) known_sections.push_back(s);
    for (const auto& s : pos_.sections) {
      const auto k = known_.find(s.name);
      if (k == known_.end())
        throw fuzzy::Error("unknown section [" + s.name + "]" + fuzzy::suggest(s.name, known_sections),
                           where(s.line, 1));
      std::vector<std::string> known_keys(k->second.begin(), k->second.end());
      for (const auto& [key, p] : s.keys)
        if (!k->second.count(key))
          throw fuzzy::Error("[" + s.name + "] unknown key '" + key + "'" + fuzzy::suggest(key, known_keys),
                             where(p.line, p.key_column));
    }
  }

  static std::string show(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  static std::optional<double> parse_number(const std::string& s) {
    auto one = [](std::string_view t) -> std::optional<double> {
      double v = 0.0;
      if (!t.empty() && t.front() == '+') t.remove_prefix(1);
      const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || ec != std::errc{} || ptr != t.data() + t.size()) return std::nullopt;
      return v;
    };
    if (const auto slash = s.find('/'); slash != std::string::npos) {  // "2/3"
      const auto a = one(trim(std::string_view(s).substr(0, slash)));
      const auto b = one(trim(std::string_view(s).substr(slash + 1)));
      if (!a || !b || *b == 0.0) return std::nullopt;
      return *a / *b;
    }
    return one(s);
  }

  const std::string* raw(std::string_view section, std::string_view key) const {
    const auto s = tree_.find(std::string(section));
    if (s == tree_.not_found()) return nullptr;
    const auto k = s->second.find(std::string(key));
    if (k == s->second.not_found()) return nullptr;
    return &k->second.data();
  }

  int first_line_of(const std::string& key) const {
    for (std::size_t i = 0; i < pos_.lines.size(); ++i) {
      const auto eq = pos_.lines[i].find('=');
      if (eq != std::string::npos && trim(pos_.lines[i].substr(0, eq)) == key) return static_cast<int>(i) + 1;
    }
    return 0;
  }

  std::filesystem::path file_;
  Positions pos_;
  pt::ptree tree_;
  std::map<std::string, std::set<std::string>, std::less<>> known_;
};

[[noreturn]] void unknown_choice(Reader& r, std::string_view section, std::string_view key,
                                 const std::string& value, const std::vector<std::string>& choices) {
  r.fail(section, key, "unknown value '" + value + "'" + fuzzy::suggest(value, choices));
}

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
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte order mark
  Reader r(text, file);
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
    if (s.rfind("case ", 0) == 0) defined_cases.push_back(trim(s.substr(5)));
  const std::vector<std::string> case_names = r.words("scenario", "cases", defined_cases);
  if (case_names.empty())
    throw fuzzy::Error("no cases: add a section [case NAME] (e.g. [case nominal] with disturbance = none)",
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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fuzzy::Error("cannot open the scenario file", {file.string(), 0, 0, {}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), file);
}

}  // namespace robot
