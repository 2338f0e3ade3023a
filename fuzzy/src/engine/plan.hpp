#pragma once
// The compiled plan of an engine (docs/architecture.md, "Engine"): what compile() decides once,
// as plain data, for the backends to read. The evaluator (evaluator.hpp) runs it; the surface
// table compiler and explain read it. Nothing here evaluates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/expression.hpp"
#include "../rule_lowering.hpp"

namespace fuzzy::detail {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double fuzzylite_eps = 1e-6;  // fuzzylite 6.0's fl::fuzzylite::macheps
constexpr int kMaxGauss = 24;           // Gauss-Legendre rules of 1 .. kMaxGauss nodes

// A piecewise-linear term over the output range: nodes x_0 = lo < ... < x_n = hi with the left and
// right limits of μ at each node (jumps allowed). Hedges `not` and `any` keep it piecewise linear.
struct Shape {
  std::vector<double> x, yl, yr;
  std::size_t first = 0, last = 0;  // nodes bounding the support: μ = 0 outside [x[first], x[last]]

  /// The set's values at p and q (one-sided, towards the inside) for [p, q] inside segment i
  /// [x[i], x[i+1]]: the node values themselves at the segment's ends, the line in between.
  void ends(std::size_t i, double p, double q, double& gp, double& gq) const noexcept {
    const double x0 = x[i], x1 = x[i + 1], y0 = yr[i], y1 = yl[i + 1];
    const double slope = x1 > x0 ? (y1 - y0) / (x1 - x0) : 0.0;
    gp = p == x0 ? y0 : y0 + slope * (p - x0);
    gq = q == x1 ? y1 : y0 + slope * (q - x0);
  }
};

// One instruction of a lowered antecedent (postfix): a proposition pushes its (hedged) degree, a
// connective combines the top two.
struct Instr {
  Step::Kind kind;
  Connective connective;
  std::size_t degree = 0;  // index into the term degrees (or output degrees), or no_term for "any"
  std::size_t hedge_begin = 0, hedge_end = 0;  // its hedges in Plan::hedges
  bool output = false;     // a condition on an output: `degree` indexes the output degrees
};

// A rule as the plan runs it: its program, weight, operators and conclusions.
struct LoweredRule {
  std::size_t begin, end;           // program range
  double weight;
  std::size_t concl_begin, concl_end;
  bool simple = false;              // a plain conjunction of hedge-free propositions:
  std::size_t simple_begin = 0, simple_end = 0;  // their degree indices in `simple_index`
  TNorm conjunction = TNorm::minimum;  // its block's operators
  SNorm disjunction = SNorm::maximum;
  TNorm implication = TNorm::minimum;
  std::size_t spec_index = 0;       // its index in spec.rules (rules are lowered block by block)
};

struct Slot {  // a distinct (output, term, hedges) consequent set
  std::size_t output, term;
  std::vector<Hedge> hedges;
  bool linear = false;  // representable as a Shape
  Shape shape;
  std::vector<double> split;  // points where the adaptive integration should split
};

// The closed-form centroid for max aggregation of clipped (min) or scaled (product)
// piecewise-linear sets, with the elementary intervals of the output range and the line of
// every consequent set on each of them computed once, at compile time.
struct FastOutput {
  std::vector<std::size_t> slots;      // the output's consequent sets
  // Elementary intervals of the output range (between consecutive nodes of all its sets) and,
  // for each, the lines of the sets that are nonzero there.
  struct Interval {
    double p, q, w;                    // w = q - p
    std::uint32_t begin, end;          // its lines
    // A partition cell: exactly two sets, one falling 1 -> 0 and one rising 0 -> 1 across the
    // interval (adjacent triangles of a uniform output partition). Its clipped envelope has a
    // closed-form area and moment in the two degrees.
    bool pair = false;
    std::uint32_t falling = 0, rising = 0;  // their slots
  };
  struct Line {
    double gp, gq;        // the set's values at the interval's ends (one-sided)
    std::uint32_t slot;
  };
  std::vector<Interval> intervals;
  std::vector<Line> lines;
};

// How an output is defuzzified: the method compile() chose, and its data (FastOutput for
// fast_centroid, OutputPlan::resolution for the sampled ones).
enum class Method {
  fast_centroid,      // centroid in closed form over the precomputed intervals (exact.cpp)
  exact,              // the walk over the exact pieces, any integral defuzzifier (exact.cpp)
  adaptive,           // adaptive Gauss-Kronrod, any integral defuzzifier (adaptive.cpp)
  sampled_fuzzylite,  // fuzzylite 6.0's sampling (sampled.cpp)
  sampled_octave,     // Octave's toolkit's sampling (sampled.cpp)
  sampled_jfuzzylogic,  // jFuzzyLogic's sampling (sampled.cpp)
  weighted,           // weighted average / sum of the rules' values (Sugeno, Tsukamoto; sampled.cpp)
};
std::string_view name(Method m) noexcept;

struct OutputPlan {
  std::vector<std::size_t> conclusions;  // global conclusion indices
  Method method = Method::adaptive;
  bool merge = false;                    // max aggregation: merge activations per slot
  FastOutput fast;                       // Method::fast_centroid
  TNorm implication = TNorm::minimum;    // of the blocks concluding on it
  SNorm aggregation = SNorm::maximum;    // its own, or the engine's
  int resolution = 0;                    // samples in the sampled modes
};

// Rules that are plain conjunctions naming every input once form a table indexed by the tuple of
// their terms: only the rules of the nonzero terms are visited.
struct RuleTable {
  std::vector<std::size_t> stride;     // per input
  std::vector<std::uint32_t> begin;    // CSR over keys
  std::vector<std::uint32_t> rules;
  // The same, flattened to the conclusions of the key's rules, for the direct mode.
  struct Entry {
    double weight;
    std::uint32_t concl, slot;
  };
  std::vector<std::uint32_t> entry_begin;  // CSR over keys
  std::vector<Entry> entries;
  bool single = false;        // no key has more than one entry:
  std::vector<Entry> by_key;  // its entry, or concl == none
  static constexpr std::uint32_t none = 0xffffffffu;
};

struct FlatTriangle {  // input terms that are finite triangles, evaluated without std::visit
  bool is = false;
  double a = 0, b = 0, c = 0;
};

// An input as the fuzzification kernel reads it (evaluator.hpp, fuzzify): its range and rule, and
// for a partition input the data of its cell search.
struct InputPlan {
  double lo, hi;                   // its range
  double peak0, peak_inv;          // the search's guess (partition inputs)
  double a0, cl;                   // a of its first triangle, c of its last (partition inputs)
  std::size_t off, nt, stride;     // its first term, term count, rule-table stride
  OutOfRange oor;
  bool partition;
};

// The grid path: every input a partition, the rule table with at most one conclusion per key,
// conjunction min, and one output with the fast closed-form centroid. Each input lies in one cell
// [b_k, b_k+1] of its partition (terms k and k+1, either possibly 0), so only the 2^n keys of that
// block can fire: they are addressed directly, with no list of nonzero terms and nothing written
// to the workspace. Same arithmetic as the general path (fire.cpp), so the same results to the bit.
struct Grid {
  static constexpr std::size_t max_inputs = 6;  // 64 corners
  static constexpr std::size_t max_slots = 32;
  struct Entry {
    double weight;
    std::uint32_t slot;              // == slots (a scratch degree nobody reads): no rule
  };
  // The output's elementary intervals when every one is a partition cell and the implication is
  // min (`cells` true); otherwise fast_centroid_sum does the centroid.
  struct Cell {
    double p, w;
    std::uint32_t falling, rising;
  };
  // (Members ordered by size, the flags last: clang-tidy's padding check.)
  std::size_t n = 0;                 // inputs
  std::size_t slots = 0;             // the output's consequent sets (all of the engine's)
  double out_lo = 0.0, out_hi = 0.0; // the output's range
  std::vector<Entry> by_key;
  std::vector<Cell> cell;
  std::array<std::size_t, std::size_t{1} << max_inputs> corner{};  // key offset per corner of
                                     // the block (bit n-1-i set: input i at term k + 1)
  bool unit = true;                  // every weight 1 (the product is skipped: x * 1 == x)
  bool cells = false;
  bool clip = true;                  // implication min
  bool lock_range = false;
};

// How the rules are fired (one choice for the engine: firing is shared by its outputs).
enum class Path {
  grid,          // Grid: the block of the inputs' cells, no workspace writes
  table_direct,  // the rule table, degrees merged per consequent set while firing
  table,         // the rule table, a list of fired conclusions
  general,       // every rule's program
};
std::string_view name(Path p) noexcept;

struct Plan {
  EngineSpec spec;  // validated (the sampled modes' resolution filled in)
  Path path = Path::general;

  // Inputs.
  std::vector<std::size_t> input_offset;  // per input: its first term in the term degrees
  std::size_t term_count = 0;
  std::vector<FlatTriangle> flat;         // per input term
  std::vector<double> peak;               // per input term: b of its triangle (partition inputs)
  // Per input. A partition input's terms are finite triangles forming a partition (peaks strictly
  // increasing, each peak at its neighbours' feet: a_{k+1} = b_k, c_k = b_{k+1}), so at most the
  // two terms around x are nonzero, found by a search over the peaks.
  std::vector<InputPlan> input;           // per input, for the fuzzification kernel

  // Rules, lowered.
  std::vector<Instr> program;
  std::vector<Hedge> hedges;
  std::vector<LoweredRule> rules;
  std::vector<std::size_t> simple_index;
  RuleTable table;                        // Path::table, table_direct and grid
  Grid grid;                              // Path::grid

  // Conclusions and consequent sets.
  std::vector<std::size_t> concl_slot;    // per conclusion
  std::vector<std::size_t> concl_output;
  // Per conclusion: hedges that act on the rule's degree (ConclusionHedges::degree, and Sugeno
  // conclusions under reshape, which take the inverse), as a range of `hedges`.
  std::vector<std::size_t> concl_hedge_begin, concl_hedge_end;
  std::vector<unsigned char> concl_inverse;   // 1: apply the inverse hedges (Sugeno, reshape)
  std::vector<Slot> slots;
  bool degree_hedges = false;                 // some conclusion has degree hedges
  bool cumulative = false;                    // ConclusionHedges::degree: they carry over
  bool chained = false;                       // some condition names an output
  TNorm table_conjunction = TNorm::minimum;   // the rule table's: every rule's (one block's or the engine's)
  bool stateful = false;                      // lock_previous: the workspace carries values

  // Outputs.
  std::vector<OutputPlan> outputs;
  std::vector<std::size_t> output_offset;     // per output: its first index in the output degrees
  std::size_t output_term_count = 0;
  std::vector<Expression> functions;          // compiled Function terms
  std::vector<std::size_t> term_function;     // per output term (output_offset): its function

  // Workspace sizes and tolerances.
  std::size_t max_stack = 1;
  std::size_t max_points = 2;
  std::size_t max_active = 1;
  double eps = 0.0;          // comparison tolerance in memberships
  double fire = 0.0;         // a rule fires when its degree exceeds this
};

/// Validates `spec` and plans its evaluation. @throws fuzzy::Error as Engine::Engine documents.
Plan compile(EngineSpec spec);

/// One line on how output `o` is evaluated: the firing path and the defuzzification (explain).
std::string describe_plan(const Plan& plan, std::size_t o);

/// The scratch memory behind a Workspace (sized by Engine::make_workspace).
struct WorkspaceData {
  std::vector<double> degrees_;      // per input term: membership of the input
  std::vector<double> stack_;        // antecedent evaluation
  std::vector<double> activation_;   // per conclusion: degree of its rule (0 = not fired)
  std::vector<double> act_degree_;   // per activated term of the output being defuzzified
  std::vector<std::size_t> act_slot_;// the conclusion slot (term, hedges) of each activated term
  std::vector<double> points_;       // breakpoints of the aggregated set
  std::vector<double> line_l_;       // per activated term: value at the left end of a piece
  std::vector<double> line_r_;       // ... and at its right end
  std::vector<std::size_t> cursor_;  // per activated term: current segment of its shape
  std::vector<std::size_t> fired_;   // conclusions whose rule fired in this evaluation
  std::size_t fired_count_ = 0;
  std::vector<std::size_t> nonzero_; // per input (at its term offset): the terms with μ > 0
  std::vector<std::size_t> odometer_;// rule-table walk over the nonzero terms
  std::vector<double> slot_degree_;  // per consequent set of one output: its activation
  std::vector<double> cross_;        // crossings inside one elementary interval
  std::vector<double> stack2_;       // adaptive integration work stack
  std::vector<std::size_t> window_;  // per partition input: the first of the two terms last written
  std::vector<double> out_degree_;   // per output term: activation so far (chained conditions)
  std::vector<double> x_;            // the inputs as evaluated (clamped), for linear terms
  std::vector<double> values_;       // per output: its value in this evaluation so far
  std::vector<double> previous_;     // per output: the last finite value (lock_previous)
  std::vector<double> act_value_;    // per activated Sugeno term: its value z
  std::vector<double> vars_;         // inputs then outputs, for Function terms
};

}  // namespace fuzzy::detail
