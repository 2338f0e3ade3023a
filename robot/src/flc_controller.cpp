#include "robot/flc_controller.hpp"

#include <algorithm>
#include <fuzzy/error.hpp>
#include <string>

#include "robot/error.hpp"

namespace robot {

namespace {

std::size_t index_of(const std::vector<fuzzy::InputVariable>& vars, const std::string& name,
                     const fuzzy::Engine& e) {
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].name == name) return i;
  std::vector<std::string> known;
  known.reserve(vars.size());
  for (const auto& v : vars) known.push_back(v.name);
  const std::string file = e.spec().sources.empty() ? e.spec().name : e.spec().sources.front();
  throw ConfigError(file + ": the FLC engine needs the input '" + name + "'" + fuzzy::suggest(name, known));
}

std::size_t output_of(const fuzzy::Engine& e) {
  const auto& outs = e.spec().outputs;
  for (std::size_t i = 0; i < outs.size(); ++i)
    if (outs[i].name == "u") return i;
  if (outs.size() == 1) return 0;
  const std::string file = e.spec().sources.empty() ? e.spec().name : e.spec().sources.front();
  throw ConfigError(file + ": the FLC engine needs one output, or one named 'u'");
}

}  // namespace

FuzzyPdController::FuzzyPdController(const FlcConfig& c, const fuzzy::Engine& engine)
    : config_(c),
      engine_(engine),
      workspaces_{engine.make_workspace(), engine.make_workspace(), engine.make_workspace()},
      derivatives_{DerivativeFilter(c.step, c.derivative_tau, false),
                   DerivativeFilter(c.step, c.derivative_tau, false),
                   DerivativeFilter(c.step, c.derivative_tau, true)},
      e_index_(index_of(engine.spec().inputs, "e", engine)),
      de_index_(index_of(engine.spec().inputs, "de", engine)),
      output_index_(output_of(engine)),
      in_(engine.input_count(), 0.0),
      out_(engine.output_count(), 0.0) {}

double FuzzyPdController::channel_output(int c, double e) noexcept {
  const FlcChannelConfig& ch = config_.channels[c];
  // the same filtered derivative as the PID (docs/tracking.md, "The FLC baseline")
  const double d = derivatives_[c].update(e);
  in_[e_index_] = std::clamp(e / ch.e_max, -1.0, 1.0);
  in_[de_index_] = std::clamp(d / ch.de_max, -1.0, 1.0);
  engine_.evaluate(in_, out_, workspaces_[c]);
  return ch.gain * out_[output_index_];
}

ControlOutput FuzzyPdController::update(const ControlInput& in) noexcept {
  // docs/tracking.md, "The FLC baseline": feedforward (paper Eq. 8) + fuzzy PD per channel
  const Feedforward ff = feedforward(in);
  const double ux = channel_output(0, in.e.x);
  const double uy = channel_output(1, in.e.y);
  const double uphi = channel_output(2, in.e.phi);
  ControlOutput out;
  out.v_ff = ff.v;
  out.w_ff = ff.w;
  out.v = ff.v + ux;
  out.w = ff.w + (uy + uphi);
  return out;
}

void FuzzyPdController::reset() noexcept {
  for (auto& d : derivatives_) d.reset();
}

}  // namespace robot
