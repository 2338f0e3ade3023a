#include "robot/gain_scheduler.hpp"

#include <fuzzy/error.hpp>
#include <fuzzy/io/description.hpp>
#include <sstream>
#include <string>

#include "robot/error.hpp"

namespace robot {

namespace {

std::string engine_file(const fuzzy::Engine& e) {
  const auto& sources = e.spec().sources;
  return sources.empty() ? "engine '" + e.spec().name + "'" : sources.front();
}

std::size_t find_input(const fuzzy::Engine& e, const char* name) {
  const auto& inputs = e.spec().inputs;
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].name == name) return i;
  std::vector<std::string> known;
  known.reserve(inputs.size());
  for (const auto& v : inputs) known.push_back(v.name);
  throw ConfigError(engine_file(e) + ": a gain engine needs the input '" + name + "'" +
                    fuzzy::suggest(name, known));
}

std::size_t find_output(const fuzzy::Engine& e, const char* name) {
  const auto& outputs = e.spec().outputs;
  for (std::size_t i = 0; i < outputs.size(); ++i)
    if (outputs[i].name == name) return i;
  if (outputs.size() == 1) return 0;
  std::vector<std::string> known;
  known.reserve(outputs.size());
  for (const auto& v : outputs) known.push_back(v.name);
  throw ConfigError(engine_file(e) + ": expected one output, or one named '" + name + "'" +
                    fuzzy::suggest(name, known));
}

// "its default V whatever the inputs" for output `o`.
std::string constant_words(const fuzzy::OutputVariable& o) {
  std::ostringstream v;
  v << "its default " << o.fallback() << " whatever the inputs";
  return v.str();
}

}  // namespace

std::vector<std::string> constant_output_warnings(const fuzzy::Engine& e, std::size_t output) {
  const auto& spec = e.spec();
  const auto& o = spec.outputs.at(output);
  if (spec.rules.empty())
    return {engine_file(e) + ": the engine has no rules: output '" + o.name + "' is " + constant_words(o)};
  for (const auto& rule : spec.rules)
    for (const auto& c : rule.consequent)
      if (c.variable == output) return {};
  return {engine_file(e) + ": no rule concludes the output '" + o.name + "': it is " + constant_words(o)};
}

FuzzyGainScheduler::Gain::Gain(const fuzzy::Engine& e, const char* output)
    : engine(e),
      workspace(e.make_workspace()),
      e_index(find_input(e, "e")),
      de_index(find_input(e, "de")),
      output_index(find_output(e, output)),
      in(e.input_count(), 0.0),
      out(e.output_count(), 0.0) {}

double FuzzyGainScheduler::Gain::operator()(double E, double DE) noexcept {
  in[e_index] = E;
  in[de_index] = DE;
  engine.evaluate(in, out, workspace);
  return out[output_index];
}

FuzzyGainScheduler::FuzzyGainScheduler(const fuzzy::Engine& kp, const fuzzy::Engine& ki,
                                       const fuzzy::Engine& kd)
    : gains_{Gain(kp, "kp"), Gain(ki, "ki"), Gain(kd, "kd")} {}

std::vector<std::string> FuzzyGainScheduler::warnings() const {
  std::vector<std::string> out;
  for (const auto& g : gains_)
    for (auto& w : constant_output_warnings(g.engine, g.output_index)) out.push_back(std::move(w));
  return out;
}

FuzzyGainScheduler FuzzyGainScheduler::from_files(const std::filesystem::path& kp,
                                                  const std::filesystem::path& ki,
                                                  const std::filesystem::path& kd) {
  auto load = [](const std::filesystem::path& p) {
    return as_config_error([&] { return fuzzy::load_engine(p.string()); });
  };
  return FuzzyGainScheduler(load(kp), load(ki), load(kd));
}

GainFactors FuzzyGainScheduler::factors(double E, double DE) noexcept {
  // paper Eq. 11: F_KP = f_P(e, de/dt), F_KI = f_I(e, de/dt), F_KD = f_D(e, de/dt), on the
  // normalised inputs (docs/tracking.md, "PID channels")
  return {gains_[0](E, DE), gains_[1](E, DE), gains_[2](E, DE)};
}

GainFactors schedule(GainScheduler& s, double E, double DE) noexcept {
  // get_if, not std::visit: visit may throw bad_variant_access, which a noexcept function must not
  if (auto* fixed = std::get_if<FixedGainScheduler>(&s)) return fixed->factors(E, DE);
  return std::get_if<FuzzyGainScheduler>(&s)->factors(E, DE);
}

}  // namespace robot
