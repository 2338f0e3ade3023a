#pragma once
/// \file engine.hpp
/// The Mamdani engine: a description (EngineSpec, plain data), built once into an immutable Engine,
/// evaluated through a reusable Workspace.
///
///     fuzzy::Engine engine = fuzzy::load_engine("rules/paper/kp.ini");   // fuzzy/io/description.hpp
///     fuzzy::Workspace ws = engine.make_workspace();
///     double in[2] = {0.0, 0.0}, out[1];
///     engine.evaluate(in, out, ws);    // out[0] == 2/3 exactly; noexcept, no allocation
///
/// Thread safety: an Engine is immutable; any number of threads may evaluate it at once, each with
/// its own Workspace.
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/norms.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/variable.hpp"

namespace fuzzy {

/// A group of rules evaluated together with its own operators (fuzzylite's and FCL's RuleBlock).
/// Blocks run in order; a rule names its block by index (Rule::block).
struct RuleBlock {
  std::string name{};
  std::optional<TNorm> conjunction{};  ///< unset: the engine's
  std::optional<SNorm> disjunction{};
  std::optional<TNorm> implication{};
  SourceLocation where{};
  bool operator==(const RuleBlock&) const = default;
};

/// Takagi-Sugeno outputs (weighted_average / weighted_sum): which rule outputs are averaged.
enum class SugenoSemantics {
  rules,      ///< every fired rule's (degree, value) pair (fuzzylite, MATLAB's documentation)
  locations,  ///< pairs at the same value merged first with the aggregation (Octave's toolkit)
};
SugenoSemantics parse_sugeno_semantics(std::string_view name);  ///< "rules", "locations"
std::string_view name(SugenoSemantics s) noexcept;

/// How hedges on a conclusion ("then z is very HIGH") act.
enum class ConclusionHedges {
  /// On the output term (Zadeh; MATLAB and Octave): a Mamdani set becomes h(μ(z)); a Sugeno
  /// conclusion's degree w becomes h⁻¹(w) (the toolkit's w^(1/e) for its power hedges).
  reshape,
  /// On the rule's degree, carried into the rule's later conclusions (fuzzylite 6.0).
  degree,
};
ConclusionHedges parse_conclusion_hedges(std::string_view name);  ///< "reshape", "degree"
std::string_view name(ConclusionHedges c) noexcept;

/// A construct that a reader accepted and read as the file's home tool reads it, where another
/// tool (or this project's default mode) reads it differently or not at all (docs/formats.md,
/// "Dialects"). `fuzzy check` lists them as warnings [-Wreading]; `fuzzy eval` and `explain` print
/// them on standard error.
struct ReadingNote {
  std::string message;
  SourceLocation where{};
  bool operator==(const ReadingNote&) const = default;
};

/// Everything that defines an engine. Plain data: build it in code or load it from a file.
struct EngineSpec {
  std::string name = "engine";
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<Rule> rules;
  /// Rule blocks (Rule::block indexes them). Empty: one block with the engine's operators.
  std::vector<RuleBlock> blocks{};
  TNorm conjunction = TNorm::minimum;
  SNorm disjunction = SNorm::maximum;
  TNorm implication = TNorm::minimum;
  SNorm aggregation = SNorm::maximum;
  OutOfRange out_of_range = OutOfRange::clamp;
  Integration integration = Integration::exact;
  int resolution = 0;  ///< samples for the sampled modes; 0 = that mode's default (100 / 101)
  SugenoSemantics sugeno = SugenoSemantics::rules;
  ConclusionHedges conclusion_hedges = ConclusionHedges::reshape;
  std::vector<std::string> sources{};  ///< files it was read from (for messages)
  /// The dialect a reader recognised, e.g. "MATLAB .fis", "jFuzzyLogic FCL"; empty when the file
  /// holds only what its format's own definition has (and for engines built in code).
  std::string dialect{};
  std::vector<ReadingNote> notes{};  ///< what the reader read as the home tool does (ReadingNote)
  bool operator==(const EngineSpec&) const = default;
};

/// Result of one evaluation. Outputs are always written.
enum class Status {
  ok,
  nan_input,     ///< an input was NaN: every output is NaN
  out_of_range,  ///< OutOfRange::error and an input outside its range: every output is NaN
  wrong_workspace,  ///< the workspace was not made by this engine (or a copy): every output is NaN
};

class Engine;
namespace detail {
struct Plan;
struct WorkspaceData;
/// The engine's compiled plan, for the library's own backends (surface tables, explain).
const Plan& plan_of(const Engine& engine) noexcept;
}  // namespace detail

/// Scratch memory for one evaluation at a time. Made by Engine::make_workspace (allocates once);
/// reused across calls without allocating. One per thread. For engines with `lock_previous`
/// outputs (or Function terms reading outputs) it also carries the outputs' last values from one
/// call to the next, as fuzzylite's engine does. It belongs to the engine that made it (and to that
/// engine's copies): evaluating another engine with it, or with a default-constructed one, gives
/// Status::wrong_workspace.
class Workspace {
 public:
  Workspace() noexcept;
  ~Workspace();
  Workspace(const Workspace& other);
  Workspace& operator=(const Workspace& other);
  Workspace(Workspace&& other) noexcept;
  Workspace& operator=(Workspace&& other) noexcept;

 private:
  friend class Engine;
  const void* owner_ = nullptr;  // the plan that made it
  std::unique_ptr<detail::WorkspaceData> data_;
};

/// Per-output detail of one evaluation, for explain and tests (allocates).
struct Trace {
  std::vector<std::vector<double>> input_degrees;  ///< [input][term] μ of the (clamped) input
  std::vector<double> rule_degrees;                ///< per rule, after weight (0 if not fired)
  std::vector<std::vector<double>> term_activation;///< [output][term] aggregated activation level
  std::vector<double> outputs;
  Status status = Status::ok;
};

/// An immutable, validated engine. Copyable (value semantics).
class Engine {
 public:
  /// Validates and builds. @throws fuzzy::Error (unknown indices, empty ranges, duplicate terms,
  /// weights outside [0, 1], ...), pointing into the rule files when known.
  explicit Engine(EngineSpec spec);

  const EngineSpec& spec() const noexcept;
  std::size_t input_count() const noexcept;
  std::size_t output_count() const noexcept;
  /// @throws fuzzy::Error with a suggestion when the name is unknown.
  std::size_t input_index(std::string_view name) const;
  std::size_t output_index(std::string_view name) const;

  /// A workspace sized for this engine (allocates; do it once per thread).
  Workspace make_workspace() const;

  /// Evaluates inputs[i] (in the order of spec().inputs) into outputs[j] (order of spec().outputs).
  /// noexcept and allocation-free. `ws` must come from make_workspace() of this engine (or of a
  /// copy), else Status::wrong_workspace. Sizes must match input_count()/output_count() (checked
  /// with assert only).
  Status evaluate(std::span<const double> inputs, std::span<double> outputs,
                  Workspace& ws) const noexcept;

  /// Evaluates many rows at once: `inputs` holds rows of input_count() values (row-major),
  /// `outputs` receives rows of output_count() values. Uses the caller's workspace: noexcept and
  /// allocation-free. Returns the number of rows whose status was not ok (their outputs are NaN).
  ///
  ///     std::vector<double> in(2 * rows), out(rows);
  ///     engine.evaluate_batch(in, out, ws);
  std::size_t evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                             Workspace& ws) const noexcept;

  /// The same over `threads` threads (0: all cores, and one thread for batches too small to gain;
  /// the calling thread is one of them). Threads take blocks of 1024 rows from a shared counter,
  /// so a slower core does less of the work. Allocates one workspace per thread; results are
  /// identical to the single-threaded call whatever the thread count.
  std::size_t evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                             unsigned threads = 0) const;

  /// Convenience by name (allocates). Missing inputs are an error.
  /// @throws fuzzy::Error on unknown or missing names, or when evaluation reports a bad status.
  std::map<std::string, double> evaluate(const std::map<std::string, double>& inputs) const;

  /// Full detail of one evaluation (allocates).
  Trace trace(std::span<const double> inputs) const;

  /// The aggregated output set μ_agg(z) of output `output` after evaluating `inputs` (allocates;
  /// for explain, plots and tests).
  double aggregated_membership(std::span<const double> inputs, std::size_t output, double z) const;

  /// A copy that integrates with another mode (resolution 0 = the mode's default).
  Engine with_integration(Integration mode, int resolution = 0) const;

  /// A copy that computes as the peer would if it read this engine (`fuzzy eval --compat`):
  /// fuzzylite: its sampling and 1e-6 tolerances, every fired rule averaged, conclusion hedges on
  /// the degree, inputs not clamped (but inputs with their own out_of_range keep it: fuzzylite's
  /// lock-range); octave: its sampling, equal Sugeno locations merged, conclusion hedges
  /// reshaping, inputs out of range an error. Integration::exact gives with_integration(exact).
  Engine emulating(Integration peer, int resolution = 0) const;

 private:
  struct Impl;  // the plan and its evaluator (fuzzy/src/engine/evaluator.hpp)
  friend const detail::Plan& detail::plan_of(const Engine& engine) noexcept;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace fuzzy
