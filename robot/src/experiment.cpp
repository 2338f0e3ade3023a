#include "robot/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <fuzzy/error.hpp>
#include <fuzzy/io/description.hpp>

#include "robot/flc_controller.hpp"
#include "robot/kanayama.hpp"
#include "robot/pid_tracking_controller.hpp"
#include "robot/samson.hpp"

namespace robot {

namespace {

bool wants(const Scenario& s, std::string_view name) {
  return std::find(s.controllers.begin(), s.controllers.end(), name) != s.controllers.end();
}

}  // namespace

Experiment::Experiment(Scenario scenario) : Experiment(std::move(scenario), {}) {}

Experiment::Experiment(Scenario scenario, std::map<std::filesystem::path, fuzzy::Engine> preloaded)
    : scenario_(std::move(scenario)), engines_(std::move(preloaded)) {
  auto load = [this](const std::filesystem::path& p) {
    if (!p.empty() && !engines_.count(p))
      engines_.emplace(p, as_config_error([&] { return fuzzy::load_engine(p.string()); }));
  };
  if (wants(scenario_, "fpid"))
    for (const auto& channel : scenario_.fpid_engines)
      for (const auto& p : channel) load(p);
  if (wants(scenario_, "flc")) load(scenario_.flc_engine);
  // Build each controller once, so that engines of the wrong shape are reported here.
  for (const auto& name : scenario_.controllers) (void)make_controller(name);
  auto warn = [this](const std::vector<std::string>& ws) {
    for (const auto& w : ws)
      if (std::find(warnings_.begin(), warnings_.end(), w) == warnings_.end()) warnings_.push_back(w);
  };
  if (wants(scenario_, "fpid"))
    for (std::size_t c = 0; c < scenario_.fpid_engines.size(); ++c)
      warn(gain_scheduler(scenario_, c).warnings());
  if (wants(scenario_, "flc")) {
    const fuzzy::Engine& flc = engines_.at(scenario_.flc_engine);
    for (std::size_t o = 0; o < flc.output_count(); ++o) warn(constant_output_warnings(flc, o));
  }

  // φ_r = atan2(ẏ_r, ẋ_r) needs v_r > 0 at every sample.
  const SimulationConfig& sim = scenario_.simulation;
  const std::size_t n = step_count(sim);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * sim.step;
    const double v = scenario_.trajectory.at(t).v;
    if (!(v > 1e-9))
      throw ConfigError(
          "the reference stops at t = " + std::to_string(t) + " s (v_r = 0), where its heading is undefined",
          {scenario_.file.string(), 0, 0, {}});
  }
}

FuzzyGainScheduler Experiment::gain_scheduler(const Scenario& s, std::size_t channel) const {
  const auto& files = s.fpid_engines[channel];
  return FuzzyGainScheduler(engines_.at(files[0]), engines_.at(files[1]), engines_.at(files[2]));
}

std::unique_ptr<TrackingController> Experiment::make_controller(std::string_view name) const {
  return make_controller(name, scenario_);
}

std::unique_ptr<TrackingController> Experiment::make_controller(std::string_view name,
                                                                const Scenario& s) const {
  if (name == "kanayama") return std::make_unique<KanayamaController>(s.kanayama);
  if (name == "samson") return std::make_unique<SamsonController>(s.samson);
  if (name == "pid") {
    // the plain PID: the F-PID loop with the factors held at their zero-error values
    const FixedGainScheduler f{s.fixed_factors};
    return std::make_unique<PidTrackingController>(s.pid, std::array<GainScheduler, 3>{f, f, f});
  }
  if (name == "fpid")
    return std::make_unique<PidTrackingController>(
        s.pid,
        std::array<GainScheduler, 3>{gain_scheduler(s, 0), gain_scheduler(s, 1), gain_scheduler(s, 2)});
  if (name == "flc") return std::make_unique<FuzzyPdController>(s.flc, engines_.at(s.flc_engine));
  const std::vector<std::string> known(controller_names.begin(), controller_names.end());
  throw ConfigError("unknown controller '" + std::string(name) + "'" + fuzzy::suggest(name, known));
}

DisturbanceConfig with_seed(DisturbanceConfig d, std::uint32_t seed) {
  if (auto* b = std::get_if<BiasNoise>(&d)) b->seed = seed;
  return d;
}

bool is_random(const DisturbanceConfig& d) noexcept {
  return std::holds_alternative<BiasNoise>(d);
}

Run Experiment::run(const CaseConfig& c, std::string_view controller, std::optional<std::uint32_t> seed,
                    const ProgressCallback& progress) const {
  const SimulationConfig& sim = scenario_.simulation;
  const DisturbanceConfig d = seed ? with_seed(c.disturbance, *seed) : c.disturbance;
  const DisturbanceSignal signal = make_disturbance(d, sim.step, step_count(sim));
  auto ctrl = make_controller(controller);
  Run r;
  r.case_name = c.name;
  r.controller = std::string(controller);
  r.log = simulate(scenario_.trajectory, *ctrl, signal, sim, progress);
  r.metrics = run_metrics(r.log, scenario_.metrics);
  return r;
}

std::string describe_divergence(const Run& r, const Scenario& s) {
  const auto& div = r.log.divergence;
  if (!div) return {};
  return "the simulation diverged: case '" + r.case_name + "', controller '" + r.controller + "': " +
         describe(div->reason) + " at t = " + std::to_string(div->t) + " s (step " +
         std::to_string(div->step) + " of " + std::to_string(step_count(s.simulation)) + ", value " +
         std::to_string(div->value) +
         ", bound " + std::to_string(s.simulation.max_position_error) + " m); the run stopped there";
}

std::vector<std::pair<std::string_view, MetricSummary>> summarize(const std::vector<Metrics>& metrics) {
  std::vector<std::pair<std::string_view, MetricSummary>> out;
  if (metrics.empty()) return out;
  const auto first = named_metrics(metrics.front());
  for (std::size_t i = 0; i < metric_count; ++i) {
    MetricSummary s;
    s.min = std::numeric_limits<double>::infinity();
    s.max = -s.min;
    double sum = 0.0;
    for (const auto& m : metrics) {
      const double v = named_metrics(m)[i].second;
      sum += v;
      s.min = std::min(s.min, v);
      s.max = std::max(s.max, v);
    }
    s.mean = sum / static_cast<double>(metrics.size());
    double ss = 0.0;
    for (const auto& m : metrics) {
      const double dv = named_metrics(m)[i].second - s.mean;
      ss += dv * dv;
    }
    s.stddev = metrics.size() > 1 ? std::sqrt(ss / static_cast<double>(metrics.size() - 1)) : 0.0;
    out.emplace_back(first[i].first, s);
  }
  return out;
}

}  // namespace robot
