#include "robot/ensemble.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "robot/detail/ensemble_reader.hpp"
#include "robot/disturbance.hpp"
#include "robot/error.hpp"

namespace robot {

namespace {

bool whole_steps(double value, double step) {
  const double n = value / step;
  return std::abs(n - std::round(n)) <= 1e-9 * std::max(1.0, n);
}

template <class T>
std::vector<std::optional<T>> or_none(const std::vector<T>& v) {
  if (v.empty()) return {std::nullopt};
  return {v.begin(), v.end()};
}

}  // namespace

std::vector<EnsembleMember> expand(const EnsembleSpec& spec, const Scenario& scenario) {
  const CaseConfig* c = scenario.find_case(spec.case_name);
  if (!c) throw ConfigError("no case '" + spec.case_name + "' in the scenario");
  const bool random = is_random(c->disturbance);
  if (spec.seeds == 0) throw ConfigError("an ensemble needs at least one seed");
  if (!random && spec.seeds > 1)
    throw ConfigError("case '" + c->name + "' has no random disturbance, so only one seed");
  if (!random && (!spec.bias_v.empty() || !spec.bias_w.empty() || !spec.noise_scale.empty()))
    throw ConfigError("bias and noise perturbations need a bias_noise case");
  if (spec.offsets.empty()) throw ConfigError("an ensemble needs at least one pose offset");
  for (const double s : spec.noise_scale)
    if (!(s >= 0.0)) throw ConfigError("a noise scale must be >= 0");
  for (const double s : spec.steps)
    if (!(s > 0.0) || !whole_steps(scenario.simulation.horizon, s) ||
        !whole_steps(scenario.metrics.steady_from, s))
      throw ConfigError("the step " + std::to_string(s) +
                        " s must be positive and divide the horizon and the lap-2 start");
  const std::uint32_t own_seed = random ? std::get<BiasNoise>(c->disturbance).seed : 0;

  std::vector<EnsembleMember> out;
  for (const auto& step : or_none(spec.steps))
    for (const auto& bv : or_none(spec.bias_v))
      for (const auto& bw : or_none(spec.bias_w))
        for (const auto& ns : or_none(spec.noise_scale))
          for (const auto& offset : spec.offsets)
            for (unsigned i = 0; i < spec.seeds; ++i) {
              EnsembleMember m;
              m.seed = random ? spec.first_seed + i : own_seed;
              m.offset = offset;
              m.bias_v = bv;
              m.bias_w = bw;
              m.noise_scale = ns;
              m.step = step;
              out.push_back(m);
            }
  return out;
}

DisturbanceConfig member_disturbance(const CaseConfig& c, const EnsembleMember& m) {
  DisturbanceConfig d = c.disturbance;
  if (auto* b = std::get_if<BiasNoise>(&d)) {
    b->seed = m.seed;
    if (m.bias_v) b->bias[0] = *m.bias_v;
    if (m.bias_w) b->bias[1] = *m.bias_w;
    if (m.noise_scale) b->sigma *= *m.noise_scale;
  }
  return d;
}

Scenario member_scenario(const Scenario& base, const CaseConfig& c, const EnsembleMember& m) {
  Scenario s = base;
  s.simulation.initial += m.offset;
  if (m.step) s.simulation.step = s.pid.step = s.flc.step = *m.step;
  s.cases = {CaseConfig{c.name, member_disturbance(c, m)}};
  return s;
}

std::vector<Metrics> run_slots(const Experiment& experiment, const Scenario& scenario,
                               const std::vector<std::string>& controllers,
                               const std::vector<EnsembleMember>& members, const std::string& case_name,
                               std::size_t begin, std::size_t end, const EnsembleOptions& options) {
  const std::size_t total = controllers.size() * members.size();
  if (begin > end || end > total) throw ConfigError("run_slots: range outside the job list");
  const CaseConfig* c = scenario.find_case(case_name);
  if (!c) throw ConfigError("no case '" + case_name + "' in the scenario");
  for (const auto& name : controllers)
    if (std::find(controller_names.begin(), controller_names.end(), name) == controller_names.end())
      throw ConfigError("unknown controller '" + name + "'");

  // The distinct steps, each with its scenario variant (the controllers depend on Ts).
  std::vector<double> steps;
  for (const auto& m : members) {
    const double s = m.step.value_or(scenario.simulation.step);
    if (std::find(steps.begin(), steps.end(), s) == steps.end()) steps.push_back(s);
  }
  std::vector<Scenario> variants;
  for (const double s : steps) {
    Scenario v = scenario;
    v.simulation.step = v.pid.step = v.flc.step = s;
    variants.push_back(std::move(v));
  }
  for (const auto& name : controllers)
    (void)experiment.make_controller(name, variants.front());  // throws here

  std::vector<Metrics> out(end - begin);
  std::atomic<std::size_t> next{begin};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  std::exception_ptr failure;
  std::mutex failure_mutex;

  auto worker = [&] {
    try {
      // this thread's controllers: one per (controller, step), built on first use, reset by simulate
      std::vector<std::unique_ptr<TrackingController>> own(controllers.size() * steps.size());
      for (std::size_t slot; (slot = next++) < end;) {
        const std::size_t ci = slot / members.size();
        const EnsembleMember& m = members[slot % members.size()];
        const double s = m.step.value_or(scenario.simulation.step);
        const std::size_t si =
            static_cast<std::size_t>(std::find(steps.begin(), steps.end(), s) - steps.begin());
        auto& ctrl = own[ci * steps.size() + si];
        if (!ctrl) ctrl = experiment.make_controller(controllers[ci], variants[si]);
        SimulationConfig sim = variants[si].simulation;
        sim.initial += m.offset;
        const DisturbanceSignal d = make_disturbance(member_disturbance(*c, m), sim.step, step_count(sim));
        const SimulationLog log = simulate(scenario.trajectory, *ctrl, d, sim);
        out[slot - begin] = run_metrics(log, scenario.metrics);
        const std::size_t n = ++done;
        if (options.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          options.progress(n, end - begin);
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = end;
    }
  };
  unsigned n_threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  n_threads = static_cast<unsigned>(std::min<std::size_t>(n_threads, std::max<std::size_t>(1, end - begin)));
  if (n_threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < n_threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

EnsembleResult run_ensemble(const Experiment& experiment, const Scenario& scenario,
                            const std::vector<std::string>& controllers,
                            const std::vector<EnsembleMember>& members, const std::string& case_name,
                            const EnsembleOptions& options) {
  EnsembleResult r;
  r.controllers = controllers;
  r.members = members;
  r.runs = run_slots(experiment, scenario, controllers, members, case_name, 0,
                     controllers.size() * members.size(), options);
  return r;
}

std::size_t EnsembleResult::diverged() const noexcept {
  return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), is_diverged));
}

std::vector<std::pair<std::string_view, MetricSummary>> summarize(std::span<const Metrics> runs) {
  return summarize(std::vector<Metrics>(runs.begin(), runs.end()));
}

std::array<double, metric_count> metric_values(const Metrics& m) noexcept {
  std::array<double, metric_count> v{};
  const auto named = named_metrics(m);
  for (std::size_t i = 0; i < metric_count; ++i) v[i] = named[i].second;
  return v;
}

Metrics metrics_from_values(std::span<const double, metric_count> v) noexcept {
  // Metrics is 20 doubles in named_metrics order (checked by the test of metric_values)
  static_assert(sizeof(Metrics) == metric_count * sizeof(double));
  Metrics m{};
  double* fields[metric_count] = {&m.IAE_p,        &m.ISE_p,        &m.RMS_p,   &m.MAX_p,   &m.RMS_p_lap2,
                                  &m.MAX_p_lap2,   &m.IAE_phi,      &m.ISE_phi, &m.RMS_phi, &m.MAX_phi,
                                  &m.RMS_phi_lap2, &m.MAX_phi_lap2, &m.IAE_ex,  &m.IAE_ey,  &m.Ts_p,
                                  &m.Ts_phi,       &m.TV_v,         &m.TV_w,    &m.E_u,     &m.E_fb};
  for (std::size_t i = 0; i < metric_count; ++i) *fields[i] = v[i];
  return m;
}

// ---- ensemble files ------------------------------------------------------------------------------

namespace detail {

EnsembleSpec read_ensemble_spec(Reader& r, const std::string& s, const Scenario& scenario) {
  EnsembleSpec spec;
  std::vector<std::string> case_names;
  for (const auto& c : scenario.cases) case_names.push_back(c.name);
  // default case: the first random one, else the first
  std::string fallback = scenario.cases.empty() ? std::string() : scenario.cases.front().name;
  for (const auto& c : scenario.cases)
    if (is_random(c.disturbance)) {
      fallback = c.name;
      break;
    }
  spec.case_name = r.text(s, "case", fallback);
  const CaseConfig* c = scenario.find_case(spec.case_name);
  if (!c) unknown_choice(r, s, "case", spec.case_name, case_names);
  const bool random = is_random(c->disturbance);

  spec.first_seed = static_cast<std::uint32_t>(r.integer(s, "first_seed", spec.first_seed, 0, 4294967295LL));
  spec.seeds = static_cast<unsigned>(r.integer(s, "seeds", spec.seeds, 1, 1'000'000));
  if (!random && spec.seeds > 1)
    r.fail(s, "seeds",
           "case '" + c->name + "' has no random disturbance (" +
               std::string(disturbance_kind(c->disturbance)) + "), so it takes no seeds");
  if (static_cast<unsigned long long>(spec.first_seed) + spec.seeds - 1 > 4294967295ULL)
    r.fail(s, "seeds", "the seeds run past 4294967295");

  if (const auto v = r.value(s, "offsets")) {
    spec.offsets.clear();
    const std::string& text = *v;
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t bar = std::min(text.find('|', start), text.size());
      std::istringstream in(text.substr(start, bar - start));
      std::vector<double> xs;
      for (std::string w; in >> w;)
        xs.push_back(r.list_number(s, "offsets", w, "expected numbers 'dx dy dphi | dx dy dphi | ...'"));
      if (xs.size() != 3)
        r.fail(s, "offsets",
               "each offset is three numbers 'dx dy dphi' [m m rad], separated by '|'; found " +
                   std::to_string(xs.size()) + " in '" + detail::trim(text.substr(start, bar - start)) + "'");
      spec.offsets.push_back(Pose(xs[0], xs[1], xs[2]));
      start = bar + 1;
    }
  }
  const long long n_random = r.integer(s, "random_offsets", 0, 0, 100000);
  const std::vector<double> range = r.numbers(s, "offset_range", {0.0, 0.0, 0.0});
  if (range.size() != 3 || *std::min_element(range.begin(), range.end()) < 0.0)
    r.fail(s, "offset_range", "expected three numbers >= 0: 'dx dy dphi' [m m rad]");
  const auto offset_seed = static_cast<std::uint32_t>(r.integer(s, "offset_seed", 1, 0, 4294967295LL));
  if (n_random > 0) {
    NumpyUniform g(offset_seed);  // offsets uniform in ±range, drawn dx, dy, dphi per offset
    for (long long i = 0; i < n_random; ++i) {
      const double dx = g.uniform(-range[0], range[0]);
      const double dy = g.uniform(-range[1], range[1]);
      const double dp = g.uniform(-range[2], range[2]);
      spec.offsets.push_back(Pose(dx, dy, dp));
    }
  }
  for (const char* key : {"bias_v", "bias_w", "noise_scale"})
    if (r.has(s, key) && !random)
      r.fail(s, key,
             "a perturbation of the noise needs a bias_noise case; '" + c->name + "' is " +
                 std::string(disturbance_kind(c->disturbance)));
  spec.bias_v = r.numbers(s, "bias_v", {});
  spec.bias_w = r.numbers(s, "bias_w", {});
  spec.noise_scale = r.numbers(s, "noise_scale", {});
  for (const double x : spec.noise_scale)
    if (!(x >= 0.0)) r.fail(s, "noise_scale", "expected factors >= 0, found " + Reader::show(x));
  spec.steps = r.numbers(s, "step", {});
  for (const double x : spec.steps)
    if (!(x > 0.0) || !whole_steps(scenario.simulation.horizon, x) ||
        !whole_steps(scenario.metrics.steady_from, x))
      r.fail(s, "step",
             "expected steps > 0 that divide the horizon (" + Reader::show(scenario.simulation.horizon) +
                 " s) and the lap-2 start (" + Reader::show(scenario.metrics.steady_from) + " s), found " +
                 Reader::show(x));
  return spec;
}

std::vector<std::string> read_controllers(Reader& r, const std::string& s, const Scenario& scenario) {
  const std::vector<std::string>& all = scenario.controllers;
  std::vector<std::string> out = r.words(s, "controllers", scenario.controllers);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::find(all.begin(), all.end(), out[i]) == all.end())
      r.fail(s, "controllers",
             "unknown controller '" + out[i] + "' (the scenario's controllers are the choices)" +
                 fuzzy::suggest(out[i], all));
    if (std::find(out.begin(), out.begin() + static_cast<long>(i), out[i]) !=
        out.begin() + static_cast<long>(i))
      r.fail(s, "controllers", "controller '" + out[i] + "' listed twice");
  }
  return out;
}

Scenario read_scenario_key(Reader& r, const std::string& s, std::filesystem::path& resolved) {
  resolved = r.existing_file(s, "scenario", "../scenarios/paper.ini");
  return load_scenario(resolved);
}

}  // namespace detail

EnsembleFile parse_ensemble_file(std::string_view text, const std::filesystem::path& file) {
  detail::Reader r(text, file);
  EnsembleFile f;
  f.file = file;
  const std::string s = "ensemble";
  if (!r.has_section(s)) throw ConfigError("an ensemble file needs a section [ensemble]", r.where(0, 0));
  Scenario sc = detail::read_scenario_key(r, s, f.scenario);
  f.controllers = detail::read_controllers(r, s, sc);
  f.spec = detail::read_ensemble_spec(r, s, sc);
  r.check_unknown();
  return f;
}

EnsembleFile load_ensemble_file(const std::filesystem::path& file) {
  return parse_ensemble_file(detail::read_text(file, "ensemble"), file);
}

}  // namespace robot
