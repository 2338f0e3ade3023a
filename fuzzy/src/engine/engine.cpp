// The facade: Engine's public calls over the compiled plan (compile.cpp) and its evaluator
// (evaluator.hpp). Workspaces belong to the plan that sized them.
#include "fuzzy/engine.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <string>
#include <thread>
#include <utility>

#include "evaluator.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/rule_parser.hpp"

namespace fuzzy {
using detail::nan;

std::string_view name(OutOfRange o) noexcept {
  switch (o) {
    case OutOfRange::clamp: return "clamp";
    case OutOfRange::extrapolate: return "extrapolate";
    case OutOfRange::error: return "error";
  }
  return "clamp";
}

OutOfRange parse_out_of_range(std::string_view n) {
  if (n == "clamp") return OutOfRange::clamp;
  if (n == "extrapolate") return OutOfRange::extrapolate;
  if (n == "error") return OutOfRange::error;
  const std::vector<std::string> known{"clamp", "extrapolate", "error"};
  throw Error("unknown out-of-range policy '" + std::string(n) + "'" + suggest(n, known));
}

SugenoSemantics parse_sugeno_semantics(std::string_view n) {
  if (n == "rules") return SugenoSemantics::rules;
  if (n == "locations") return SugenoSemantics::locations;
  static const std::vector<std::string> names{"rules", "locations"};
  throw Error("unknown Sugeno semantics '" + std::string(n) + "' (rules or locations)" + suggest(n, names));
}
std::string_view name(SugenoSemantics s) noexcept { return s == SugenoSemantics::rules ? "rules" : "locations"; }

ConclusionHedges parse_conclusion_hedges(std::string_view n) {
  if (n == "reshape") return ConclusionHedges::reshape;
  if (n == "degree") return ConclusionHedges::degree;
  static const std::vector<std::string> names{"reshape", "degree"};
  throw Error("unknown conclusion-hedge semantics '" + std::string(n) + "' (reshape or degree)" +
              suggest(n, names));
}
std::string_view name(ConclusionHedges c) noexcept {
  return c == ConclusionHedges::reshape ? "reshape" : "degree";
}

// ---------------------------------------------------------------------------------------------
// Workspace

Workspace::Workspace() noexcept = default;
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&& other) noexcept = default;
Workspace& Workspace::operator=(Workspace&& other) noexcept = default;
Workspace::Workspace(const Workspace& other)
    : owner_(other.owner_), data_(other.data_ ? std::make_unique<detail::WorkspaceData>(*other.data_) : nullptr) {}
Workspace& Workspace::operator=(const Workspace& other) {
  if (this != &other) *this = Workspace(other);
  return *this;
}

// ---------------------------------------------------------------------------------------------
// Engine

Engine::Engine(EngineSpec spec) : impl_(std::make_shared<const Impl>(detail::compile(std::move(spec)))) {}

const detail::Plan& detail::plan_of(const Engine& engine) noexcept { return *engine.impl_; }

const EngineSpec& Engine::spec() const noexcept { return impl_->spec; }
std::size_t Engine::input_count() const noexcept { return impl_->spec.inputs.size(); }
std::size_t Engine::output_count() const noexcept { return impl_->spec.outputs.size(); }

std::size_t Engine::input_index(std::string_view n) const {
  const auto& in = impl_->spec.inputs;
  std::vector<std::string> known;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i].name == n) return i;
    known.push_back(in[i].name);
  }
  throw Error("unknown input '" + std::string(n) + "'" + suggest(n, known));
}

std::size_t Engine::output_index(std::string_view n) const {
  const auto& out = impl_->spec.outputs;
  std::vector<std::string> known;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].name == n) return i;
    known.push_back(out[i].name);
  }
  throw Error("unknown output '" + std::string(n) + "'" + suggest(n, known));
}

Workspace Engine::make_workspace() const {
  Workspace ws;
  ws.data_ = std::make_unique<detail::WorkspaceData>();
  impl_->size(*ws.data_);
  ws.owner_ = impl_.get();
  return ws;
}

void Engine::Impl::size(Ws& ws) const {
  const Impl& m = *this;
  ws.degrees_.assign(std::max<std::size_t>(m.term_count, 1), 0.0);
  ws.stack_.assign(m.max_stack + 1, 0.0);
  ws.activation_.assign(std::max<std::size_t>(m.concl_slot.size(), 1), 0.0);
  const std::size_t act = std::max<std::size_t>(m.concl_slot.size(), 1);
  ws.act_degree_.assign(act, 0.0);
  ws.act_slot_.assign(act, 0);
  std::size_t points = m.max_points;
  if (!m.spec.outputs.empty()) {
    // Non-merged outputs may activate every conclusion: bound by all of them.
    std::size_t all = 2;
    for (const auto& s : m.slots) all += 3 * s.shape.x.size() + s.split.size() + 2;
    all += 3 * m.concl_slot.size();
    for (std::size_t c = 0; c < m.concl_slot.size(); ++c) {
      all += 3 * m.slots[m.concl_slot[c]].shape.x.size() + m.slots[m.concl_slot[c]].split.size();
    }
    points = std::max(points, all);
  }
  const bool nonlinear = std::any_of(m.slots.begin(), m.slots.end(), [](const Slot& s) { return !s.linear; });
  if (nonlinear) points += 4096;  // kinks found by the adaptive integration
  ws.points_.assign(points, 0.0);
  ws.line_l_.assign(act, 0.0);
  ws.cursor_.assign(act, 0);
  ws.fired_.assign(act, 0);
  ws.nonzero_.assign(std::max<std::size_t>(m.term_count, 1), 0);
  ws.window_.assign(std::max<std::size_t>(m.spec.inputs.size(), 1), 0);  // degrees_ is all zero
  ws.odometer_.assign(2 * m.spec.inputs.size() + 1, 0);
  ws.slot_degree_.assign(std::max<std::size_t>(m.slots.size(), 1), 0.0);
  ws.line_r_.assign(act, 0.0);
  const std::size_t sets = std::max<std::size_t>(m.slots.size(), 1);
  ws.cross_.assign(sets * (sets + 1) / 2 + 2, 0.0);
  ws.stack2_.assign(2 * (points + 200), 0.0);
  ws.out_degree_.assign(std::max<std::size_t>(m.output_term_count, 1), 0.0);
  ws.x_.assign(m.spec.inputs.size(), 0.0);
  ws.values_.assign(m.spec.outputs.size(), nan);
  ws.previous_.assign(m.spec.outputs.size(), nan);
  ws.act_value_.assign(act, 0.0);
  ws.vars_.assign(m.spec.inputs.size() + m.spec.outputs.size(), 0.0);
}

Engine Engine::with_integration(Integration mode, int resolution) const {
  EngineSpec s = impl_->spec;
  s.integration = mode;
  s.resolution = resolution;
  if (resolution != 0) {  // an explicit resolution applies to every output
    for (auto& o : s.outputs) o.resolution = 0;
  }
  return Engine(std::move(s));
}

Engine Engine::emulating(Integration peer, int resolution) const {
  if (peer == Integration::exact) return with_integration(peer, resolution);
  EngineSpec s = impl_->spec;
  if (peer == Integration::fuzzylite) {
    s.sugeno = SugenoSemantics::rules;
    s.conclusion_hedges = ConclusionHedges::degree;
    s.out_of_range = OutOfRange::extrapolate;
  } else if (peer == Integration::jfuzzylogic) {
    // COGS accumulates rules that conclude the same value; inputs outside the range are
    // evaluated (jFuzzyLogic only warns); jFuzzyLogic has no hedges.
    s.sugeno = SugenoSemantics::locations;
    s.out_of_range = OutOfRange::extrapolate;
  } else {
    s.sugeno = SugenoSemantics::locations;
    s.conclusion_hedges = ConclusionHedges::reshape;
    s.out_of_range = OutOfRange::error;
  }
  return Engine(std::move(s)).with_integration(peer, resolution);
}

// ---------------------------------------------------------------------------------------------
// Evaluation

Status Engine::evaluate(std::span<const double> inputs, std::span<double> outputs,
                        Workspace& ws) const noexcept {
  const Impl& m = *impl_;
  assert(inputs.size() >= m.spec.inputs.size());
  assert(outputs.size() >= m.spec.outputs.size());
  if (ws.owner_ != &m) {  // another engine's workspace, or a default-constructed one
    for (std::size_t o = 0; o < m.spec.outputs.size(); ++o) outputs[o] = nan;
    return Status::wrong_workspace;
  }
  return m.run(inputs, outputs, *ws.data_);
}

std::size_t Engine::evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                                   Workspace& ws) const noexcept {
  const std::size_t ni = input_count(), no = output_count();
  const std::size_t rows = std::min(inputs.size() / ni, outputs.size() / no);
  if (ws.owner_ != impl_.get()) {
    for (std::size_t k = 0; k < rows * no; ++k) outputs[k] = nan;
    return rows;
  }
  std::size_t bad = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    if (impl_->run(inputs.subspan(r * ni, ni), outputs.subspan(r * no, no), *ws.data_) != Status::ok) ++bad;
  }
  return bad;
}

std::size_t Engine::evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                                   unsigned threads) const {
  const std::size_t ni = input_count(), no = output_count();
  const std::size_t rows = std::min(inputs.size() / ni, outputs.size() / no);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (impl_->stateful) threads = 1;  // each row may read the previous row's values
  constexpr std::size_t min_rows_per_thread = 2048;
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, rows / min_rows_per_thread)));
  if (threads <= 1) {
    Workspace ws = make_workspace();
    return evaluate_batch(inputs, outputs, ws);
  }
  // Rows are handed out in blocks from a shared counter rather than in one fixed share per thread:
  // the cores of a virtual machine need not run at the same speed (docs/performance.md measured
  // one vCPU 1.5x slower than the other), and a fixed split waits for the slowest share.
  constexpr std::size_t block = 1024;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> bad{0};
  auto work = [&] {
    Workspace ws = make_workspace();
    std::size_t mine = 0;
    for (;;) {
      const std::size_t begin = next.fetch_add(block, std::memory_order_relaxed);
      if (begin >= rows) break;
      const std::size_t end = std::min(rows, begin + block);
      mine += evaluate_batch(inputs.subspan(begin * ni, (end - begin) * ni),
                             outputs.subspan(begin * no, (end - begin) * no), ws);
    }
    bad.fetch_add(mine, std::memory_order_relaxed);
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();  // the calling thread is one of the workers
  for (auto& th : pool) th.join();
  return bad.load();
}

std::map<std::string, double> Engine::evaluate(const std::map<std::string, double>& inputs) const {
  const Impl& m = *impl_;
  std::vector<double> in(m.spec.inputs.size(), nan);
  std::vector<bool> given(in.size(), false);
  for (const auto& [k, v] : inputs) {
    const std::size_t i = input_index(k);
    in[i] = v;
    given[i] = true;
  }
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!given[i]) throw Error("missing value for input '" + m.spec.inputs[i].name + "'");
  }
  std::vector<double> out(m.spec.outputs.size());
  Workspace ws = make_workspace();
  const Status st = evaluate(in, out, ws);
  if (st == Status::nan_input) throw Error("an input is NaN");
  assert(st != Status::wrong_workspace);
  if (st == Status::out_of_range) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto& v = m.spec.inputs[i];
      if (in[i] < v.min || in[i] > v.max) {
        throw Error("input '" + v.name + "' = " + std::to_string(in[i]) + " is outside its range [" +
                    std::to_string(v.min) + ", " + std::to_string(v.max) + "]");
      }
    }
  }
  std::map<std::string, double> result;
  for (std::size_t o = 0; o < out.size(); ++o) result[m.spec.outputs[o].name] = out[o];
  return result;
}

Trace Engine::trace(std::span<const double> inputs) const {
  const Impl& m = *impl_;
  detail::WorkspaceData ws;
  m.size(ws);
  Trace t;
  t.outputs.assign(m.spec.outputs.size(), nan);
  // The general path: it leaves the degrees and activations in the workspace (the grid path
  // does not write them). Same results.
  t.status = m.evaluate_general(inputs, t.outputs, ws);
  if (t.status != Status::ok) return t;
  for (std::size_t i = 0; i < m.spec.inputs.size(); ++i) {
    t.input_degrees.emplace_back(ws.degrees_.begin() + static_cast<std::ptrdiff_t>(m.input_offset[i]),
                                 ws.degrees_.begin() + static_cast<std::ptrdiff_t>(m.input_offset[i] +
                                                                                   m.spec.inputs[i].terms.size()));
  }
  t.rule_degrees.assign(m.rules.size(), 0.0);
  for (const auto& r : m.rules) {
    t.rule_degrees[r.spec_index] = r.concl_begin < r.concl_end ? ws.activation_[r.concl_begin] : 0.0;
  }
  for (std::size_t o = 0; o < m.spec.outputs.size(); ++o) {
    std::vector<double> levels(m.spec.outputs[o].terms.size(), 0.0);
    for (std::size_t c : m.outputs[o].conclusions) {
      const auto& s = m.slots[m.concl_slot[c]];
      levels[s.term] = apply(m.outputs[o].aggregation, levels[s.term], ws.activation_[c]);
    }
    t.term_activation.push_back(std::move(levels));
  }
  return t;
}

double Engine::aggregated_membership(std::span<const double> inputs, std::size_t output, double z) const {
  const Impl& m = *impl_;
  if (output >= m.spec.outputs.size()) throw Error("output index out of range");
  detail::WorkspaceData ws;
  m.size(ws);
  if (m.fuzzify_and_fire(inputs, ws) != Status::ok) return nan;
  const std::size_t n = m.gather(output, ws);
  return m.aggregated(output, ws, n, z);
}

}  // namespace fuzzy
