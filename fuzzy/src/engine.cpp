#include "fuzzy/engine.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "fuzzy/error.hpp"
#include "fuzzy/expression.hpp"
#include "fuzzy/rule_parser.hpp"
#include "rule_lowering.hpp"

namespace fuzzy {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double fuzzylite_eps = 1e-6;  // fuzzylite 6.0's fl::fuzzylite::macheps

// ---------------------------------------------------------------------------------------------
// Gauss-Legendre nodes on [0, 1], computed once (Newton on P_n); n = 1 .. kMaxGauss.
constexpr int kMaxGauss = 24;
struct GaussTable {
  std::array<std::array<double, kMaxGauss>, kMaxGauss + 1> node{};
  std::array<std::array<double, kMaxGauss>, kMaxGauss + 1> weight{};
  GaussTable() {
    for (int n = 1; n <= kMaxGauss; ++n) {
      for (int i = 0; i < n; ++i) {
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; ++it) {
          double p0 = 1.0, p1 = x;
          for (int k = 2; k <= n; ++k) {
            const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
            p0 = p1;
            p1 = p2;
          }
          if (n == 1) p0 = 1.0;
          dp = n * (x * p1 - p0) / (x * x - 1.0);
          const double dx = p1 / dp;
          x -= dx;
          if (std::fabs(dx) < 1e-17) break;
        }
        node[n][i] = 0.5 * (1.0 - x);
        weight[n][i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2/((1-x²)P'²) scaled by 1/2
      }
    }
  }
};
const GaussTable& gauss() {
  static const GaussTable table;
  return table;
}

// Gauss-Kronrod 7-15 on [-1, 1].
constexpr std::array<double, 8> kXgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                        0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kWgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                       0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// ---------------------------------------------------------------------------------------------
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

Shape make_shape(const Membership& mf, const std::vector<Hedge>& hedges, double lo, double hi) {
  std::vector<double> nodes{lo, hi};
  for (double v : vertices(mf)) {
    if (v > lo && v < hi) nodes.push_back(v);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  auto h = [&](double mu) {
    for (auto it = hedges.rbegin(); it != hedges.rend(); ++it) mu = apply(*it, mu);
    return mu;
  };
  Shape s;
  s.x = nodes;
  s.yl.assign(nodes.size(), 0.0);
  s.yr.assign(nodes.size(), 0.0);
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    // The term is linear on the open segment: take two interior points, extrapolate to its ends,
    // and use the exact value at an end where the function is continuous there.
    const double a = nodes[i], b = nodes[i + 1], w = b - a;
    const double p = a + w / 3.0, q = a + 2.0 * w / 3.0;
    const double mp = h(membership(mf, p)), mq = h(membership(mf, q));
    const double slope = (mq - mp) / (q - p);
    double ya = mp - slope * (p - a), yb = mq + slope * (b - q);
    const double va = h(membership(mf, a)), vb = h(membership(mf, b));
    if (std::fabs(ya - va) < 1e-9) ya = va;
    if (std::fabs(yb - vb) < 1e-9) yb = vb;
    s.yr[i] = ya;
    s.yl[i + 1] = yb;
  }
  s.yl[0] = s.yr[0];
  s.yr.back() = s.yl.back();
  const std::size_t n = nodes.size();
  s.first = 0;
  while (s.first + 1 < n && s.yr[s.first] == 0.0 && s.yl[s.first + 1] == 0.0) ++s.first;
  s.last = n - 1;
  while (s.last > s.first && s.yl[s.last] == 0.0 && s.yr[s.last - 1] == 0.0) --s.last;
  return s;
}

bool shape_hedges_ok(const std::vector<Hedge>& hedges) {
  return std::all_of(hedges.begin(), hedges.end(),
                     [](Hedge h) { return h == Hedge::not_ || h == Hedge::any; });
}

bool is_singleton(const Membership& mf) { return std::holds_alternative<Singleton>(mf); }

// The number of peaks <= x of a partition input (peaks ascending, nt of them): a guess from the
// mean spacing (exact for equal spacing), then corrected against the peaks themselves, so it is
// exact whatever the spacing. The guess is written without branches: max(0, NaN) is 0 (a NaN
// from inf * 0), min/max/truncation give its value otherwise. Both evaluation paths use it.
[[gnu::always_inline]] inline std::size_t peaks_at_or_below(double x, const double* pk, std::size_t nt,
                                                            double peak0, double peak_inv) noexcept {
  const double guess = std::min(std::max(0.0, (x - peak0) * peak_inv + 1.0), static_cast<double>(nt));
  std::size_t hi = static_cast<std::size_t>(static_cast<std::int64_t>(guess));
  while (hi > 0 && x < pk[hi - 1]) --hi;
  while (hi < nt && !(x < pk[hi])) ++hi;
  return hi;
}

// One cell of an output partition with min implication: on s in [0, 1] (z = p + w s) the set is
// max(min(A, 1 - s), min(B, s)) = f + g - min(f, g), and min(min(A, 1 - s), min(B, s)) =
// min(m, s, 1 - s) with m = min(A, B). Its area and its moment in s, in closed form; the general
// path and the grid path both use this, so they agree to the bit. Always inlined: as a plain
// inline function GCC 12 left it out of line in the grid path (K_P 32 -> 42 ns, FLC 33 -> 46 ns).
struct CellSums {
  double area, moment;
};
[[gnu::always_inline]] inline CellSums partition_cell(double A, double B) noexcept {
  const double c = 1.0 - A;
  const double area_a = A - 0.5 * A * A;
  // ∫ s min(A, 1 - s) ds = A (1 - A)² / 2 + A² (3 - 2A) / 6, written so that A = 0 and A = 1
  // give 0 and 1/6 exactly.
  const double moment_a = 0.5 * A * c * c + A * A * (3.0 - 2.0 * A) * (1.0 / 6.0);
  const double area_b = B - 0.5 * B * B;
  const double moment_b = B * B * B * (1.0 / 3.0) + 0.5 * B * (1.0 - B * B);
  // min(A, B) >= 0.5 ? 0.25 : m - m², symmetric about s = 1/2, without a branch: t = min(A, B, 1/2)
  // gives 1/2 - 1/4 = 1/4 exactly at and above 1/2.
  const double t = std::min(std::min(A, B), 0.5);
  const double area_m = t - t * t;
  return {area_a + area_b - area_m, moment_a + moment_b - 0.5 * area_m};
}

}  // namespace

namespace {
struct CentroidVisitor;
}  // namespace

// ---------------------------------------------------------------------------------------------
struct Engine::Impl {
  EngineSpec spec;

  struct Instr {
    Step::Kind kind;
    Connective connective;
    std::size_t degree = 0;  // index into Workspace::degrees_ (or out_degree_), or no_term for "any"
    std::size_t hedge_begin = 0, hedge_end = 0;
    bool output = false;     // a condition on an output: `degree` indexes Workspace::out_degree_
  };
  struct CompiledRule {
    std::size_t begin, end;           // program range
    double weight;
    std::size_t concl_begin, concl_end;
    bool simple = false;              // a plain conjunction of hedge-free propositions:
    std::size_t simple_begin = 0, simple_end = 0;  // their degree indices in `simple_index`
    TNorm conjunction = TNorm::minimum;  // its block's operators
    SNorm disjunction = SNorm::maximum;
    std::size_t spec_index = 0;       // its index in spec.rules (rules are compiled block by block)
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
  // every consequent set on each of them computed once, at build time.
  struct FastOutput {
    bool enabled = false;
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
  struct OutputInfo {
    std::vector<std::size_t> conclusions;  // global conclusion indices
    bool exact = false;                    // closed-form path applies
    bool merge = false;                    // max aggregation: merge activations per slot
    FastOutput fast;
    TNorm implication = TNorm::minimum;    // of the blocks concluding on it
    SNorm aggregation = SNorm::maximum;    // its own, or the engine's
    int resolution = 0;                    // samples in the sampled modes
    bool weighted = false;                 // weighted average / sum (Sugeno, Tsukamoto)
  };
  // Per conclusion: hedges that act on the rule's degree (ConclusionHedges::degree, and Sugeno
  // conclusions under reshape, which take the inverse), as a range of `hedges`.
  std::vector<std::size_t> concl_hedge_begin, concl_hedge_end;
  std::vector<unsigned char> concl_inverse;   // 1: apply the inverse hedges (Sugeno, reshape)
  bool degree_hedges = false;                 // some conclusion has degree hedges
  bool cumulative = false;                    // ConclusionHedges::degree: they carry over
  std::vector<std::size_t> output_offset;     // per output: its first index in out_degree_
  std::size_t output_term_count = 0;
  bool chained = false;                       // some condition names an output
  bool stateful = false;                      // lock_previous: the workspace carries values
  std::vector<OutOfRange> input_oor;          // per input: its out-of-range rule
  std::vector<Expression> functions;          // compiled Function terms
  std::vector<std::size_t> term_function;     // per output term (output_offset): its function
  // Rules that are plain conjunctions naming every input once form a table indexed by the
  // tuple of their terms: only the rules of the nonzero terms are visited.
  struct RuleTable {
    bool enabled = false;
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

  std::vector<std::size_t> input_offset;
  std::size_t term_count = 0;
  struct FlatTriangle {  // input terms that are finite triangles, evaluated without std::visit
    bool is = false;
    double a = 0, b = 0, c = 0;
  };
  std::vector<FlatTriangle> flat;  // per input term
  // Per input: its terms are finite triangles forming a partition (peaks strictly increasing, each
  // peak at its neighbours' feet: a_{k+1} = b_k, c_k = b_{k+1}), so at most the two terms around x
  // are nonzero, found by a search over the peaks.
  std::vector<unsigned char> partition;
  std::vector<double> peak;  // per input term: b of its triangle (partition inputs)
  std::vector<double> peak0, peak_inv;  // per partition input: first peak, (n - 1) / peak span
  std::vector<Instr> program;
  std::vector<Hedge> hedges;
  std::vector<CompiledRule> rules;
  std::vector<std::size_t> simple_index;
  std::vector<std::size_t> concl_slot;  // per conclusion
  std::vector<std::size_t> concl_output;
  std::vector<Slot> slots;
  RuleTable table;
  // Table rules and fast outputs only: firing writes the merged (max) degree of each consequent
  // set directly, with no list of fired conclusions to gather.
  bool direct = false;
  // The whole evaluation in one pass for the common case: every input a partition, the rule
  // table with at most one conclusion per key, conjunction min, and one output with the fast
  // closed-form centroid. Each input lies in one cell [b_k, b_k+1] of its partition (terms k and
  // k+1, either possibly 0), so only the 2^n keys of that block can fire: they are addressed
  // directly, with no list of nonzero terms, no odometer and nothing written to the workspace
  // (trace() takes the general path, which fills degrees_ and activation_). Same arithmetic as
  // the general path, so the same results to the bit.
  struct Grid {
    static constexpr std::size_t max_inputs = 6;  // 64 corners
    static constexpr std::size_t max_slots = 32;
    struct In {
      double lo, hi;                   // its range
      double peak0, peak_inv;          // the search's guess (as in fuzzify_and_fire)
      double a0, cl;                   // a of its first triangle, c of its last
      std::size_t off, nt, stride;     // its peaks in `peak`, term count, table stride
      OutOfRange oor;
    };
    struct Entry {
      double weight;
      std::uint32_t slot;              // == slots (a scratch degree nobody reads): no rule
    };
    // The output's elementary intervals when every one is a partition cell and the
    // implication is min (`cells` true); otherwise fast_centroid_sum does the centroid.
    struct Cell {
      double p, w;
      std::uint32_t falling, rising;
    };
    // (Members ordered by size, the flags last: clang-tidy's padding check.)
    std::size_t n = 0;                 // inputs
    std::size_t slots = 0;             // the output's consequent sets (all of the engine's)
    double out_lo = 0.0, out_hi = 0.0; // the output's range
    std::vector<In> in;
    std::vector<Entry> by_key;
    std::vector<Cell> cell;
    std::array<std::size_t, std::size_t{1} << max_inputs> corner{};  // key offset per corner of
                                       // the block (bit n-1-i set: input i at term k + 1)
    bool enabled = false;
    bool unit = true;                  // every weight 1 (the product is skipped: x * 1 == x)
    bool cells = false;
    bool clip = true;                  // implication min
    bool lock_range = false;
  };
  Grid grid;
  template <std::size_t N>
  Status evaluate_grid(std::span<const double> in, double& value, const Workspace& ws) const noexcept;
  Status evaluate_general(std::span<const double> in, std::span<double> out, Workspace& ws) const noexcept;
  std::vector<OutputInfo> outputs;
  std::size_t max_stack = 1;
  std::size_t max_points = 2;
  std::size_t max_active = 1;
  double eps = 0.0;          // comparison tolerance in memberships
  double fire = 0.0;         // a rule fires when its degree exceeds this
  int resolution = 0;

  // --- evaluation pieces ---------------------------------------------------------------------
  double input_degree(std::span<const double> x, std::size_t input, std::size_t term) const noexcept {
    return membership(spec.inputs[input].terms[term].mf, x[input], eps);
  }

  double slot_membership(const Slot& s, double z) const noexcept {
    double mu = membership(spec.outputs[s.output].terms[s.term].mf, z, eps);
    for (auto it = s.hedges.rbegin(); it != s.hedges.rend(); ++it) mu = apply(*it, mu);
    return mu;
  }

  /// μ_agg(z) of output o from the activated list in the workspace.
  double aggregated(std::size_t o, const Workspace& ws, std::size_t n, double z) const noexcept {
    const OutputInfo& oi = outputs[o];
    double acc = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double mu = slot_membership(slots[ws.act_slot_[k]], z);
      acc = apply(oi.aggregation, acc, apply(oi.implication, mu, ws.act_degree_[k]));
    }
    return acc;
  }

  /// The value of output o when nothing fired: the last value (lock_previous) or the default.
  double fallback(std::size_t o, const Workspace& ws) const noexcept {
    const OutputVariable& ov = spec.outputs[o];
    if (ov.lock_previous && !std::isnan(ws.previous_[o])) return ws.previous_[o];
    return ov.fallback();
  }
  double weighted(std::size_t o, Workspace& ws, std::size_t n) const noexcept;

  Status fuzzify_and_fire(std::span<const double> in, Workspace& ws) const noexcept;
  double defuzzify(std::size_t o, Workspace& ws) const noexcept;
  std::size_t gather(std::size_t o, Workspace& ws) const noexcept;

  template <class Visitor>
  void walk_exact(std::size_t o, Workspace& ws, std::size_t n, Visitor& v) const noexcept;
  template <class Visitor>
  void walk_adaptive(std::size_t o, Workspace& ws, std::size_t n, Visitor& v) const noexcept;

  double exact_or_adaptive(std::size_t o, Workspace& ws, std::size_t n) const noexcept;
  double fast_centroid(std::size_t o, Workspace& ws, std::size_t n) const noexcept;
  template <bool clip>
  CentroidVisitor fast_centroid_sum(const FastOutput& f, const double* deg) const noexcept;
  void fire_rule(const CompiledRule& r, double degree, Workspace& ws) const noexcept {
    degree *= r.weight;
    if (!(degree > fire)) degree = 0.0;
    if (degree_hedges || chained) {
      fire_general(r, degree, ws);
      return;
    }
    for (std::size_t c = r.concl_begin; c < r.concl_end; ++c) {
      ws.activation_[c] = degree;
      if (degree > 0.0) {
        if (direct) {
          double& sd = ws.slot_degree_[concl_slot[c]];
          sd = std::max(sd, degree);
        } else {
          ws.fired_[ws.fired_count_++] = c;
        }
      }
    }
  }
  // Firing with conclusion hedges on the degree, and the activations that conditions on outputs read.
  void fire_general(const CompiledRule& r, double degree, Workspace& ws) const noexcept {
    double carried = degree;
    for (std::size_t c = r.concl_begin; c < r.concl_end; ++c) {
      double d = cumulative ? carried : degree;
      if (degree > 0.0) {
        // No firing threshold after the hedges: fuzzylite adds the hedged degree as it is.
        for (std::size_t h = concl_hedge_end[c]; h > concl_hedge_begin[c]; --h) {
          d = concl_inverse[c] ? apply_inverse(hedges[h - 1], d) : apply(hedges[h - 1], d);
        }
      }
      carried = d;
      ws.activation_[c] = d;
      if (d > 0.0) {
        ws.fired_[ws.fired_count_++] = c;
        if (chained) {
          const std::size_t o = concl_output[c];
          double& od = ws.out_degree_[output_offset[o] + slots[concl_slot[c]].term];
          od = apply(outputs[o].aggregation, od, d);
        }
      }
    }
  }
  // The conjunction as a functor, so that the rule loops can be specialised on it.
  struct ConjMin {
    double operator()(double a, double b) const noexcept { return std::min(a, b); }
  };
  struct ConjProd {
    double operator()(double a, double b) const noexcept { return a * b; }
  };
  struct ConjAny {
    TNorm t;
    double operator()(double a, double b) const noexcept { return apply(t, a, b); }
  };
  template <class Conj>
  double simple_degree_t(const CompiledRule& r, const double* deg, Conj conj) const noexcept {
    double degree = deg[simple_index[r.simple_begin]];
    for (std::size_t k = r.simple_begin + 1; k < r.simple_end && degree > 0.0; ++k) {
      degree = conj(degree, deg[simple_index[k]]);
    }
    return degree;
  }
  template <bool Direct>
  void fire_rule_t(const CompiledRule& r, double degree, Workspace& ws) const noexcept {
    degree *= r.weight;
    if (!(degree > fire)) degree = 0.0;
    double* act = ws.activation_.data();
    for (std::size_t c = r.concl_begin; c < r.concl_end; ++c) {
      act[c] = degree;
      if (degree > 0.0) {
        if constexpr (Direct) {
          double& sd = ws.slot_degree_[concl_slot[c]];
          sd = std::max(sd, degree);
        } else {
          ws.fired_[ws.fired_count_++] = c;
        }
      }
    }
  }
  template <bool Direct, class Conj>
  void walk_table(Workspace& ws, Conj conj) const noexcept;
  double simple_degree(const CompiledRule& r, const Workspace& ws) const noexcept {
    // Zero is absorbing for every t-norm: stop at the first proposition that does not hold.
    double degree = ws.degrees_[simple_index[r.simple_begin]];
    for (std::size_t k = r.simple_begin + 1; k < r.simple_end && degree > 0.0; ++k) {
      degree = apply(r.conjunction, degree, ws.degrees_[simple_index[k]]);
    }
    return degree;
  }
  double sampled_fuzzylite(std::size_t o, const Workspace& ws, std::size_t n) const noexcept;
  double sampled_octave(std::size_t o, const Workspace& ws, std::size_t n) const noexcept;
};

// ---------------------------------------------------------------------------------------------
// Building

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

namespace {
Error rule_error(const Rule& r, std::string msg) {
  if (r.where.line > 0 || !r.where.file.empty()) return Error(std::move(msg), r.where);
  return Error(std::move(msg));
}
}  // namespace

Engine::Engine(EngineSpec spec) {
  auto impl = std::make_shared<Impl>();
  Impl& m = *impl;
  if (spec.inputs.empty()) throw Error("engine '" + spec.name + "' has no input variable");
  if (spec.outputs.empty()) throw Error("engine '" + spec.name + "' has no output variable");
  std::vector<std::string> names;
  for (const auto& v : spec.inputs) {
    validate(v);
    names.push_back(v.name);
  }
  for (const auto& v : spec.outputs) {
    validate(v);
    names.push_back(v.name);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (names[i] == names[j]) {
        const SourceLocation& w =
            i < spec.inputs.size() ? spec.inputs[i].where : spec.outputs[i - spec.inputs.size()].where;
        Error e("duplicate variable name '" + names[i] + "'");
        throw (w.line > 0 ? e.at(w) : e);
      }
    }
  }
  if (spec.integration != Integration::exact) {
    if (spec.resolution == 0) spec.resolution = spec.integration == Integration::fuzzylite ? 100 : 101;
    if (spec.resolution < 2 || spec.resolution > 100000000) {
      throw Error("resolution must be between 2 and 1e8, got " + std::to_string(spec.resolution));
    }
  }
  m.resolution = spec.resolution;
  if (spec.integration == Integration::fuzzylite) {
    m.eps = fuzzylite_eps;
    m.fire = fuzzylite_eps;
  }

  auto term_error = [](const Term& t, const std::string& msg) {
    Error e(msg);
    return t.where.line > 0 ? e.at(t.where) : e;
  };
  for (const auto& v : spec.inputs) {
    for (const auto& t : v.terms) {
      if (std::holds_alternative<Linear>(t.mf) || std::holds_alternative<Function>(t.mf)) {
        throw term_error(t, "term '" + t.name + "' of input '" + v.name + "' is a " +
                                std::string(type_name(t.mf)) + ", which only output terms of a "
                                "weighted_average or weighted_sum output can be");
      }
    }
  }
  for (const auto& o : spec.outputs) {
    const bool weighted = o.defuzzifier == Defuzzifier::weighted_average ||
                          o.defuzzifier == Defuzzifier::weighted_sum;
    if (o.resolution < 0 || o.resolution == 1 || o.resolution > 100000000) {
      Error e("resolution of output '" + o.name + "' must be 0 or between 2 and 1e8, got " +
              std::to_string(o.resolution));
      throw (o.where.line > 0 ? e.at(o.where) : e);
    }
    for (const auto& t : o.terms) {
      const bool sugeno = is_singleton(t.mf) || std::holds_alternative<Linear>(t.mf) ||
                          std::holds_alternative<Function>(t.mf);
      if (weighted && !sugeno && !is_monotonic(t.mf)) {
        throw term_error(t, "output '" + o.name + "' uses " + std::string(name(o.defuzzifier)) +
                                ", which needs constant, linear or function terms (Takagi-Sugeno) or "
                                "monotonic ones (Tsukamoto: ramp, sigmoid, sshape, zshape, concave); "
                                "term '" + t.name + "' is a " + std::string(type_name(t.mf)));
      }
      if (!weighted && sugeno) {
        throw term_error(t, std::string(type_name(t.mf)) + " term '" + t.name + "' of output '" +
                                o.name + "' has no area: use defuzzifier = weighted_average or weighted_sum");
      }
      if (const auto* lin = std::get_if<Linear>(&t.mf)) {
        const std::size_t n = lin->coefficients.size(), ni = spec.inputs.size();
        if (n != ni && n != ni + 1) {
          throw term_error(t, "linear term '" + t.name + "' of output '" + o.name + "' has " +
                                  std::to_string(n) + " coefficients; the engine has " +
                                  std::to_string(ni) + " inputs, so it needs " + std::to_string(ni) +
                                  " (no constant) or " + std::to_string(ni + 1));
        }
      }
    }
  }
  // Function terms: formulas over the inputs, then the outputs (their latest values).
  std::vector<std::string> variable_names;
  for (const auto& v : spec.inputs) variable_names.push_back(v.name);
  for (const auto& v : spec.outputs) variable_names.push_back(v.name);
  for (const auto& o : spec.outputs) {
    for (const auto& t : o.terms) {
      const auto* f = std::get_if<Function>(&t.mf);
      if (f == nullptr) {
        m.term_function.push_back(no_term);
        continue;
      }
      try {
        m.functions.push_back(Expression::parse(f->formula, variable_names));
      } catch (const Error& e) {
        const int column = e.location() ? e.location()->column : 0;
        throw term_error(t, "in the formula of term '" + t.name + "' of output '" + o.name + "' (\"" +
                                f->formula + "\", column " + std::to_string(column) + "): " + e.message());
      }
      for (std::size_t u : m.functions.back().uses()) {
        if (u >= spec.inputs.size()) m.stateful = true;  // reads an output's latest value
      }
      m.term_function.push_back(m.functions.size() - 1);
    }
  }
  for (const auto& v : spec.inputs) m.input_oor.push_back(v.out_of_range.value_or(spec.out_of_range));
  for (const auto& o : spec.outputs) {
    m.output_offset.push_back(m.output_term_count);
    m.output_term_count += o.terms.size();
    if (o.lock_previous) m.stateful = true;
  }
  const std::size_t block_count = std::max<std::size_t>(spec.blocks.size(), 1);
  auto block_of = [&](const Rule& r) -> const RuleBlock* {
    return spec.blocks.empty() ? nullptr : &spec.blocks[r.block];
  };
  std::vector<std::size_t> order(spec.rules.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Rule& r = spec.rules[i];
    if (r.block >= block_count) {
      throw rule_error(r, "rule names block " + std::to_string(r.block) + " but the engine has " +
                              std::to_string(block_count) + " block(s)");
    }
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return spec.rules[a].block < spec.rules[b].block; });
  m.cumulative = spec.conclusion_hedges == ConclusionHedges::degree;
  // Per output: the implication of the blocks that conclude on it (one, or a clear error).
  std::vector<std::optional<TNorm>> output_implication(spec.outputs.size());

  m.input_offset.resize(spec.inputs.size());
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    m.input_offset[i] = m.term_count;
    m.term_count += spec.inputs[i].terms.size();
    for (const Term& t : spec.inputs[i].terms) {
      Impl::FlatTriangle f;
      const Triangle* tri = std::get_if<Triangle>(&t.mf);
      if (tri != nullptr && m.eps == 0.0 && std::isfinite(tri->a) && std::isfinite(tri->c)) {
        f = {true, tri->a, tri->b, tri->c};
      }
      m.flat.push_back(f);
      m.peak.push_back(f.b);
    }
    const std::size_t off = m.input_offset[i], nt = spec.inputs[i].terms.size();
    bool part = nt >= 2;
    for (std::size_t t = 0; part && t < nt; ++t) {
      const Impl::FlatTriangle& f = m.flat[off + t];
      if (!f.is) part = false;
      else if (t + 1 < nt) {
        const Impl::FlatTriangle& g = m.flat[off + t + 1];
        if (!(g.is && f.b < g.b && g.a == f.b && f.c == g.b)) part = false;
      }
    }
    m.partition.push_back(part ? 1 : 0);
    m.peak0.push_back(part ? m.flat[off].b : 0.0);
    double inv = part ? static_cast<double>(nt - 1) / (m.flat[off + nt - 1].b - m.flat[off].b) : 0.0;
    if (!std::isfinite(inv)) inv = 0.0;  // only a guess: the search corrects it
    m.peak_inv.push_back(inv);
  }
  m.outputs.resize(spec.outputs.size());

  for (const std::size_t rule_index : order) {
    const Rule& r = spec.rules[rule_index];
    const RuleBlock* block = block_of(r);
    if (!(r.weight >= 0.0 && r.weight <= 1.0)) {
      throw rule_error(r, "rule weight must be in [0, 1], got " + std::to_string(r.weight));
    }
    if (r.consequent.empty()) throw rule_error(r, "rule has no conclusion");
    Impl::CompiledRule cr{m.program.size(), 0, r.weight, m.concl_slot.size(), 0};
    cr.spec_index = rule_index;
    cr.conjunction = block && block->conjunction ? *block->conjunction : spec.conjunction;
    cr.disjunction = block && block->disjunction ? *block->disjunction : spec.disjunction;
    const TNorm implication = block && block->implication ? *block->implication : spec.implication;
    std::size_t depth = 0;
    for (const Step& s : lower(r.antecedent)) {
      Impl::Instr ins{s.kind, s.connective};
      if (s.kind == Step::Kind::proposition) {
        const Proposition& p = s.proposition;
        for (const Hedge& h : p.hedges) {
          if (h.kind() == Hedge::pow_ && !(std::isfinite(h.exponent()) && h.exponent() > 0.0))
            throw rule_error(r, "power hedge exponent must be finite and > 0");
        }
        const bool any = !p.hedges.empty() && p.hedges.back() == Hedge::any;
        if (p.output) {
          if (p.variable >= spec.outputs.size()) throw rule_error(r, "proposition on an unknown output index");
          if (p.term == no_term && !any) throw rule_error(r, "proposition without a term");
          if (p.term != no_term && p.term >= spec.outputs[p.variable].terms.size()) {
            throw rule_error(r, "proposition on an unknown term index of output '" +
                                    spec.outputs[p.variable].name + "'");
          }
          ins.output = true;
          ins.degree = any ? no_term : m.output_offset[p.variable] + p.term;
          m.chained = true;
        } else if (p.variable >= spec.inputs.size()) {
          throw rule_error(r, "proposition on an unknown input index");
        } else if (p.term == no_term) {
          if (!any) throw rule_error(r, "proposition without a term");
          ins.degree = no_term;
        } else {
          if (p.term >= spec.inputs[p.variable].terms.size()) {
            throw rule_error(r, "proposition on an unknown term index of input '" +
                                    spec.inputs[p.variable].name + "'");
          }
          ins.degree = any ? no_term : m.input_offset[p.variable] + p.term;
        }
        ins.hedge_begin = m.hedges.size();
        m.hedges.insert(m.hedges.end(), p.hedges.begin(), p.hedges.end());
        ins.hedge_end = m.hedges.size();
        ++depth;
        m.max_stack = std::max(m.max_stack, depth);
      } else {
        if (depth < 2) throw rule_error(r, "malformed antecedent: a connective needs two operands");
        --depth;
      }
      m.program.push_back(ins);
    }
    if (depth != 1) throw rule_error(r, "malformed antecedent: operands left without a connective");
    cr.end = m.program.size();
    cr.simple = true;
    cr.simple_begin = m.simple_index.size();
    for (std::size_t k = cr.begin; k < cr.end; ++k) {
      const Impl::Instr& ins = m.program[k];
      if (ins.kind == Step::Kind::proposition) {
        if (ins.hedge_begin != ins.hedge_end || ins.degree == no_term || ins.output) cr.simple = false;
        else m.simple_index.push_back(ins.degree);
      } else if (ins.connective != Connective::and_) {
        cr.simple = false;
      }
    }
    if (!cr.simple) m.simple_index.resize(cr.simple_begin);
    cr.simple_end = m.simple_index.size();
    for (const Conclusion& c : r.consequent) {
      if (c.variable >= spec.outputs.size()) throw rule_error(r, "conclusion on an unknown output index");
      if (c.term >= spec.outputs[c.variable].terms.size()) {
        throw rule_error(r, "conclusion on an unknown term index of output '" +
                                spec.outputs[c.variable].name + "'");
      }
      if (std::find(c.hedges.begin(), c.hedges.end(), Hedge::any) != c.hedges.end()) {
        throw rule_error(r, "'any' cannot be used in a conclusion");
      }
      for (const Hedge& h : c.hedges) {
        if (h.kind() == Hedge::pow_ && !(std::isfinite(h.exponent()) && h.exponent() > 0.0))
          throw rule_error(r, "power hedge exponent must be finite and > 0");
      }
      const OutputVariable& cov = spec.outputs[c.variable];
      const bool weighted_output = cov.defuzzifier == Defuzzifier::weighted_average ||
                                   cov.defuzzifier == Defuzzifier::weighted_sum;
      // Hedges act on the rule's degree (fuzzylite; and Sugeno conclusions under reshape, by the
      // inverse), or reshape the output term (the consequent set's hedges).
      const bool on_degree = m.cumulative || weighted_output;
      const std::vector<Hedge> set_hedges = on_degree ? std::vector<Hedge>{} : c.hedges;
      m.concl_hedge_begin.push_back(m.hedges.size());
      if (on_degree) m.hedges.insert(m.hedges.end(), c.hedges.begin(), c.hedges.end());
      m.concl_hedge_end.push_back(m.hedges.size());
      m.concl_inverse.push_back(on_degree && !m.cumulative ? 1 : 0);
      if (on_degree && !c.hedges.empty()) m.degree_hedges = true;
      if (!weighted_output) {
        if (output_implication[c.variable] && *output_implication[c.variable] != implication) {
          throw rule_error(r, "output '" + cov.name + "' is concluded on by rule blocks with different "
                              "implications (" + std::string(name(*output_implication[c.variable])) +
                              " and " + std::string(name(implication)) + "); one output takes one implication");
        }
        output_implication[c.variable] = implication;
      }
      std::size_t slot = m.slots.size();
      for (std::size_t s = 0; s < m.slots.size(); ++s) {
        if (m.slots[s].output == c.variable && m.slots[s].term == c.term && m.slots[s].hedges == set_hedges) {
          slot = s;
          break;
        }
      }
      if (slot == m.slots.size()) {
        Impl::Slot s{c.variable, c.term, set_hedges, false, {}, {}};
        const OutputVariable& ov = spec.outputs[c.variable];
        const Membership& mf = ov.terms[c.term].mf;
        s.linear = is_piecewise_linear(mf) && shape_hedges_ok(set_hedges);
        if (s.linear) s.shape = make_shape(mf, set_hedges, ov.min, ov.max);
        std::vector<double> pts = is_piecewise_linear(mf) ? vertices(mf) : parameters(mf);
        for (double p : pts) {
          if (p > ov.min && p < ov.max) s.split.push_back(p);
        }
        m.slots.push_back(std::move(s));
      }
      m.outputs[c.variable].conclusions.push_back(m.concl_slot.size());
      m.concl_slot.push_back(slot);
      m.concl_output.push_back(c.variable);
    }
    cr.concl_end = m.concl_slot.size();
    m.rules.push_back(cr);
  }

  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    auto& oi = m.outputs[o];
    const OutputVariable& ov = spec.outputs[o];
    const Defuzzifier d = ov.defuzzifier;
    const bool weighted = d == Defuzzifier::weighted_average || d == Defuzzifier::weighted_sum;
    oi.weighted = weighted;
    oi.implication = output_implication[o].value_or(spec.implication);
    oi.aggregation = ov.aggregation.value_or(spec.aggregation);
    oi.resolution = spec.integration == Integration::exact ? 0 : ov.resolution > 0 ? ov.resolution : spec.resolution;
    const bool exact_ops =
        (oi.implication == TNorm::minimum || oi.implication == TNorm::product) &&
        (oi.aggregation == SNorm::maximum || oi.aggregation == SNorm::probabilistic_sum ||
         oi.aggregation == SNorm::bounded_sum || oi.aggregation == SNorm::unbounded_sum);
    oi.merge = oi.aggregation == SNorm::maximum && !weighted;
    oi.exact = exact_ops;
    std::size_t points = 2, active = 0;
    std::vector<std::size_t> seen;
    for (std::size_t c : oi.conclusions) {
      const auto& s = m.slots[m.concl_slot[c]];
      if (!s.linear) oi.exact = false;
      const bool fresh = std::find(seen.begin(), seen.end(), m.concl_slot[c]) == seen.end();
      if (oi.merge && !fresh) continue;
      seen.push_back(m.concl_slot[c]);
      ++active;
      points += s.shape.x.size() + 2 * s.shape.x.size() + s.split.size() + 2;
    }
    m.max_points = std::max(m.max_points, points);
    m.max_active = std::max(m.max_active, std::max<std::size_t>(active, 1));
  }
  if (m.max_active > kMaxGauss * 2 - 3) {
    for (auto& oi : m.outputs) {  // polynomial degree too high for the table
      if (oi.aggregation == SNorm::probabilistic_sum) oi.exact = false;
    }
  }
  // Rule table: every rule a plain conjunction naming each input exactly once.
  {
    std::size_t keys = 1;
    bool ok = !m.rules.empty() && !m.chained && !m.degree_hedges &&
              std::all_of(m.rules.begin(), m.rules.end(), [&](const Impl::CompiledRule& cr) {
                return cr.conjunction == spec.conjunction;
              });
    m.table.stride.assign(spec.inputs.size(), 0);
    for (std::size_t i = spec.inputs.size(); i-- > 0;) {
      m.table.stride[i] = keys;
      keys *= spec.inputs[i].terms.size();
      if (keys > (1u << 20)) ok = false;
    }
    std::vector<std::size_t> key_of(m.rules.size(), 0);
    for (std::size_t r = 0; ok && r < m.rules.size(); ++r) {
      const auto& cr = m.rules[r];
      if (!cr.simple || cr.simple_end - cr.simple_begin != spec.inputs.size()) {
        ok = false;
        break;
      }
      std::vector<bool> seen(spec.inputs.size(), false);
      std::size_t key = 0;
      for (std::size_t k = cr.simple_begin; k < cr.simple_end; ++k) {
        const std::size_t deg = m.simple_index[k];
        std::size_t input = spec.inputs.size() - 1;
        while (m.input_offset[input] > deg) --input;
        if (seen[input]) ok = false;
        seen[input] = true;
        key += (deg - m.input_offset[input]) * m.table.stride[input];
      }
      key_of[r] = key;
    }
    if (ok) {
      m.table.enabled = true;
      m.table.begin.assign(keys + 1, 0);
      for (std::size_t r = 0; r < m.rules.size(); ++r) ++m.table.begin[key_of[r] + 1];
      for (std::size_t k = 0; k < keys; ++k) m.table.begin[k + 1] += m.table.begin[k];
      m.table.rules.assign(m.rules.size(), 0);
      std::vector<std::uint32_t> fill(m.table.begin.begin(), m.table.begin.end() - 1);
      for (std::size_t r = 0; r < m.rules.size(); ++r) m.table.rules[fill[key_of[r]]++] = static_cast<std::uint32_t>(r);
      m.table.entry_begin.assign(keys + 1, 0);
      for (std::size_t k = 0; k < keys; ++k) {
        for (std::uint32_t e = m.table.begin[k]; e < m.table.begin[k + 1]; ++e) {
          const Impl::CompiledRule& cr = m.rules[m.table.rules[e]];
          for (std::size_t c = cr.concl_begin; c < cr.concl_end; ++c) {
            m.table.entries.push_back({cr.weight, static_cast<std::uint32_t>(c),
                                       static_cast<std::uint32_t>(m.concl_slot[c])});
          }
        }
        m.table.entry_begin[k + 1] = static_cast<std::uint32_t>(m.table.entries.size());
      }
      m.table.single = m.concl_slot.size() < Impl::RuleTable::none;
      m.table.by_key.assign(keys, {0.0, Impl::RuleTable::none, 0});
      for (std::size_t k = 0; k < keys; ++k) {
        const std::uint32_t n = m.table.entry_begin[k + 1] - m.table.entry_begin[k];
        if (n > 1) m.table.single = false;
        if (n == 1) m.table.by_key[k] = m.table.entries[m.table.entry_begin[k]];
      }
      if (!m.table.single) m.table.by_key.clear();
    }
  }
  // Fast closed-form centroid outputs.
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    auto& oi = m.outputs[o];
    std::vector<std::size_t> local_slots;
    for (std::size_t s = 0; s < m.slots.size(); ++s) {
      if (m.slots[s].output == o) local_slots.push_back(s);
    }
    if (!(oi.exact && oi.merge && oi.aggregation == SNorm::maximum &&
          spec.outputs[o].defuzzifier == Defuzzifier::centroid && spec.integration == Integration::exact)) {
      continue;
    }
    Impl::FastOutput& f = oi.fast;
    std::vector<double> nodes;
    for (std::size_t s : local_slots) nodes.insert(nodes.end(), m.slots[s].shape.x.begin(), m.slots[s].shape.x.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    bool ok = true;
    using Line = Impl::FastOutput::Line;
    for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
      const double p = nodes[j], q = nodes[j + 1], mid = 0.5 * (p + q);
      Impl::FastOutput::Interval iv{p, q, q - p, static_cast<std::uint32_t>(f.lines.size()), 0};
      for (std::size_t s : local_slots) {
        const Shape& sh = m.slots[s].shape;
        std::size_t i = 0;
        while (i + 2 < sh.x.size() && sh.x[i + 1] <= mid) ++i;
        double gp, gq;
        sh.ends(i, p, q, gp, gq);
        if (gp == 0.0 && gq == 0.0) continue;
        f.lines.push_back({gp, gq, static_cast<std::uint32_t>(s)});
      }
      iv.end = static_cast<std::uint32_t>(f.lines.size());
      if (iv.end - iv.begin > 8) ok = false;  // the local buffers of fast_centroid hold 8
      if (iv.end - iv.begin == 2) {
        const Line& a = f.lines[iv.begin];
        const Line& b = f.lines[iv.begin + 1];
        auto falls = [](const Line& l) { return l.gp == 1.0 && l.gq == 0.0; };
        auto rises = [](const Line& l) { return l.gp == 0.0 && l.gq == 1.0; };
        if ((falls(a) && rises(b)) || (falls(b) && rises(a))) {
          iv.pair = true;
          iv.falling = falls(a) ? a.slot : b.slot;
          iv.rising = falls(a) ? b.slot : a.slot;
        }
      }
      f.intervals.push_back(iv);
    }
    f.enabled = ok;
    f.slots = std::move(local_slots);
  }
  m.direct = m.table.enabled && std::all_of(m.outputs.begin(), m.outputs.end(),
                                            [](const Impl::OutputInfo& oi) { return oi.fast.enabled; });
  // The grid path (see Impl::Grid).
  {
    Impl::Grid& g = m.grid;
    const std::size_t ni = spec.inputs.size();
    bool ok = m.direct && m.table.single && spec.conjunction == TNorm::minimum && m.fire == 0.0 &&
              m.eps == 0.0 && spec.outputs.size() == 1 && ni >= 1 && ni <= Impl::Grid::max_inputs &&
              m.slots.size() <= Impl::Grid::max_slots && !m.chained && !m.degree_hedges &&
              std::all_of(m.partition.begin(), m.partition.end(), [](unsigned char p) { return p != 0; });
    if (ok) {
      g.n = ni;
      for (std::size_t i = 0; i < ni; ++i) {
        const std::size_t off = m.input_offset[i], nt = spec.inputs[i].terms.size();
        g.in.push_back({spec.inputs[i].min, spec.inputs[i].max, m.peak0[i], m.peak_inv[i], m.flat[off].a,
                        m.flat[off + nt - 1].c, off, nt, m.table.stride[i],
                        m.input_oor[i]});
      }
      g.slots = m.slots.size();
      g.by_key.reserve(m.table.by_key.size());
      for (const auto& e : m.table.by_key) {
        if (e.concl == Impl::RuleTable::none) g.by_key.push_back({0.0, static_cast<std::uint32_t>(g.slots)});
        else g.by_key.push_back({e.weight, e.slot});
      }
      for (const auto& e : g.by_key) {
        if (e.slot != g.slots && e.weight != 1.0) g.unit = false;
      }
      for (std::size_t c = 0; c < (std::size_t{1} << ni); ++c) {
        for (std::size_t i = 0; i < ni; ++i) {
          if ((c >> (ni - 1 - i)) & 1u) g.corner[c] += m.table.stride[i];
        }
      }
      const Impl::OutputInfo& oi = m.outputs[0];
      g.clip = oi.implication == TNorm::minimum;
      g.cells = g.clip && std::all_of(oi.fast.intervals.begin(), oi.fast.intervals.end(),
                                      [](const Impl::FastOutput::Interval& iv) { return iv.pair; });
      if (g.cells) {
        for (const auto& iv : oi.fast.intervals) g.cell.push_back({iv.p, iv.w, iv.falling, iv.rising});
      }
      g.out_lo = spec.outputs[0].min;
      g.out_hi = spec.outputs[0].max;
      g.lock_range = spec.outputs[0].lock_range;
      g.enabled = true;
    }
  }
  m.spec = std::move(spec);
  impl_ = std::move(impl);
}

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
  const Impl& m = *impl_;
  Workspace ws;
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
  const bool nonlinear = std::any_of(m.slots.begin(), m.slots.end(), [](const Impl::Slot& s) { return !s.linear; });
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
  const std::size_t slots = std::max<std::size_t>(m.slots.size(), 1);
  ws.cross_.assign(slots * (slots + 1) / 2 + 2, 0.0);
  ws.stack2_.assign(2 * (points + 200), 0.0);
  ws.out_degree_.assign(std::max<std::size_t>(m.output_term_count, 1), 0.0);
  ws.x_.assign(m.spec.inputs.size(), 0.0);
  ws.values_.assign(m.spec.outputs.size(), nan);
  ws.previous_.assign(m.spec.outputs.size(), nan);
  ws.act_value_.assign(act, 0.0);
  ws.vars_.assign(m.spec.inputs.size() + m.spec.outputs.size(), 0.0);
  return ws;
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
  } else {
    s.sugeno = SugenoSemantics::locations;
    s.conclusion_hedges = ConclusionHedges::reshape;
    s.out_of_range = OutOfRange::error;
  }
  return Engine(std::move(s)).with_integration(peer, resolution);
}

// ---------------------------------------------------------------------------------------------
// Evaluation

namespace {
// Same arithmetic as membership(Triangle) for a finite triangle: the quotients, not the reciprocals.
inline double flat_triangle(double x, double a, double b, double c) noexcept {
  return x < a || x > c ? 0.0 : x == b ? 1.0 : x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}
}  // namespace

template <bool Direct, class Conj>
void Engine::Impl::walk_table(Workspace& ws, Conj conj) const noexcept {
  const std::size_t ni = spec.inputs.size();
  const std::size_t* nz = ws.nonzero_.data();
  std::size_t* odo = ws.odometer_.data();
  const std::size_t* count = odo + ni;
  const double* deg = ws.degrees_.data();
  const std::uint32_t* tb = table.begin.data();
  const std::uint32_t* tr = table.rules.data();
  auto fire_key = [&](std::size_t key) {
    for (std::uint32_t k = tb[key]; k < tb[key + 1]; ++k) {
      const CompiledRule& r = rules[tr[k]];
      fire_rule_t<Direct>(r, simple_degree_t(r, deg, conj), ws);
    }
  };
  // Direct mode, and a conjunction whose result does not depend on the order of its operands (min
  // always; product of two): every rule of a key is the conjunction of the degrees of the key's
  // terms, all > 0 and not NaN, so the degree is computed once per key (simple_degree never stops
  // early on them), and fire_rule is applied to the flattened conclusions of the key.
  constexpr bool is_min = std::is_same_v<Conj, ConjMin>;
  constexpr bool is_prod = std::is_same_v<Conj, ConjProd>;
  double* act = ws.activation_.data();
  double* sd = ws.slot_degree_.data();
  const std::uint32_t* eb = table.entry_begin.data();
  const RuleTable::Entry* en = table.entries.data();
  const double threshold = fire;
  const RuleTable::Entry* one = table.by_key.data();
  const bool single = table.single;
  auto fire_entries = [&](std::size_t key, double dg) {
    if (single) {
      const RuleTable::Entry e = one[key];
      if (e.concl == RuleTable::none) return;
      double degree = dg * e.weight;
      if (!(degree > threshold)) degree = 0.0;
      act[e.concl] = degree;
      if (degree > 0.0) sd[e.slot] = std::max(sd[e.slot], degree);
      return;
    }
    for (std::uint32_t k = eb[key]; k < eb[key + 1]; ++k) {
      double degree = dg * en[k].weight;
      if (!(degree > threshold)) degree = 0.0;
      act[en[k].concl] = degree;
      if (degree > 0.0) sd[en[k].slot] = std::max(sd[en[k].slot], degree);
    }
  };
  if (ni == 2) {  // the odometer below, unrolled: the last input varies fastest
    const std::size_t* nz0 = nz + input_offset[0];
    const std::size_t* nz1 = nz + input_offset[1];
    const double* d0 = deg + input_offset[0];
    const double* d1 = deg + input_offset[1];
    const std::size_t s0 = table.stride[0], s1 = table.stride[1];
    const std::size_t c0 = count[0], c1 = count[1];
    for (std::size_t i = 0; i < c0; ++i) {
      const std::size_t k0 = nz0[i] * s0;
      const double x0 = d0[nz0[i]];
      for (std::size_t j = 0; j < c1; ++j) {
        const std::size_t key = k0 + nz1[j] * s1;
        if constexpr (Direct && (is_min || is_prod)) {
          fire_entries(key, conj(x0, d1[nz1[j]]));
        } else {
          fire_key(key);
        }
      }
    }
    return;
  }
  for (std::size_t i = 0; i < ni; ++i) odo[i] = 0;
  while (true) {
    std::size_t key = 0;
    for (std::size_t i = 0; i < ni; ++i) key += nz[input_offset[i] + odo[i]] * table.stride[i];
    if constexpr (Direct && is_min) {
      double dg = deg[input_offset[0] + nz[input_offset[0] + odo[0]]];
      for (std::size_t i = 1; i < ni; ++i) dg = std::min(dg, deg[input_offset[i] + nz[input_offset[i] + odo[i]]]);
      fire_entries(key, dg);
    } else {
      fire_key(key);
    }
    std::size_t i = ni;
    while (i > 0) {
      --i;
      if (++odo[i] < count[i]) break;
      odo[i] = 0;
      if (i == 0) return;
    }
  }
}

Status Engine::Impl::fuzzify_and_fire(std::span<const double> in, Workspace& ws) const noexcept {
  const std::size_t ni = spec.inputs.size();
  std::size_t* nz = ws.nonzero_.data();
  std::size_t* count = ws.odometer_.data() + ni;
  bool none = false;  // some input has no nonzero term: no table rule fires
  for (std::size_t i = 0; i < ni; ++i) {
    double x = in[i];
    const InputVariable& v = spec.inputs[i];
    if (std::isnan(x)) return Status::nan_input;
    if (x < v.min || x > v.max) {
      if (input_oor[i] == OutOfRange::error) {
        for (std::size_t j = i + 1; j < ni; ++j)  // a NaN input anywhere takes precedence
          if (std::isnan(in[j])) return Status::nan_input;
        return Status::out_of_range;
      }
      if (input_oor[i] == OutOfRange::clamp) x = std::clamp(x, v.min, v.max);
    }
    ws.x_[i] = x;
    const std::size_t off = input_offset[i];
    const std::size_t nt = v.terms.size();
    double* d = ws.degrees_.data() + off;
    const FlatTriangle* ft = flat.data() + off;
    if (partition[i]) {
      // Terms below the last peak <= x end at or before x, terms above the next peak start after
      // it: only those two can be nonzero (the others are 0, as membership() gives).
      const double* pk = peak.data() + off;
      const std::size_t hi = peaks_at_or_below(x, pk, nt, peak0[i], peak_inv[i]);
      // The other terms are 0 already: only the two written last time can be nonzero.
      const std::size_t was = ws.window_[i];
      if (was > 0) d[was - 1] = 0.0;
      if (was < nt) d[was] = 0.0;
      ws.window_[i] = hi;
      std::size_t c = 0;
      // Where flat_triangle's tests are known from b_{hi-1} <= x < b_hi, its value is written
      // directly (the same quotient).
      if (hi > 0) {
        const FlatTriangle& tri = ft[hi - 1];
        d[hi - 1] = hi < nt ? (x == tri.b ? 1.0 : (tri.c - x) / (tri.c - tri.b))  // b <= x < c
                            : flat_triangle(x, tri.a, tri.b, tri.c);
        if (d[hi - 1] > 0.0) nz[off + c++] = hi - 1;
      }
      if (hi < nt) {
        const FlatTriangle& tri = ft[hi];
        d[hi] = hi > 0 ? (x - tri.a) / (tri.b - tri.a)  // a <= x < b
                       : flat_triangle(x, tri.a, tri.b, tri.c);
        if (d[hi] > 0.0) nz[off + c++] = hi;
      }
      count[i] = c;
      if (c == 0) none = true;
      continue;
    }
    for (std::size_t t = 0; t < nt; ++t) {
      const FlatTriangle& tri = ft[t];
      if (tri.is) {
        d[t] = flat_triangle(x, tri.a, tri.b, tri.c);
        continue;
      }
      const double mu = membership(v.terms[t].mf, x, eps);
      d[t] = std::isnan(mu) ? 0.0 : mu;
    }
    if (table.enabled) {
      std::size_t c = 0;
      for (std::size_t t = 0; t < nt; ++t) {
        if (d[t] > 0.0) nz[off + c++] = t;
      }
      count[i] = c;
      if (c == 0) none = true;
    }
  }
  ws.fired_count_ = 0;
  if (direct) std::fill(ws.slot_degree_.begin(), ws.slot_degree_.end(), 0.0);
  if (chained) std::fill(ws.out_degree_.begin(), ws.out_degree_.end(), 0.0);
  if (table.enabled) {
    // Only fired conclusions are written: gather() reads the fired list, and trace() starts from
    // a fresh workspace, so the others need no clearing.
    if (none) return Status::ok;
    auto run = [&](auto conj) {
      if (direct) walk_table<true>(ws, conj);
      else walk_table<false>(ws, conj);
    };
    switch (spec.conjunction) {
      case TNorm::minimum: run(ConjMin{}); break;
      case TNorm::product: run(ConjProd{}); break;
      default: run(ConjAny{spec.conjunction}); break;
    }
    return Status::ok;
  }
  double* stack = ws.stack_.data();
  for (const CompiledRule& r : rules) {
    if (r.simple) {
      fire_rule(r, simple_degree(r, ws), ws);
      continue;
    }
    std::size_t sp = 0;
    for (std::size_t k = r.begin; k < r.end; ++k) {
      const Instr& ins = program[k];
      if (ins.kind == Step::Kind::proposition) {
        double mu = ins.degree == no_term ? 1.0 : ins.output ? ws.out_degree_[ins.degree] : ws.degrees_[ins.degree];
        for (std::size_t h = ins.hedge_end; h > ins.hedge_begin; --h) mu = apply(hedges[h - 1], mu);
        stack[sp++] = mu;
      } else {
        const double b = stack[--sp];
        const double a = stack[sp - 1];
        stack[sp - 1] = ins.connective == Connective::and_ ? apply(r.conjunction, a, b)
                                                          : apply(r.disjunction, a, b);
      }
    }
    fire_rule(r, stack[0], ws);
  }
  return Status::ok;
}

std::size_t Engine::Impl::gather(std::size_t o, Workspace& ws) const noexcept {
  std::size_t n = 0;
  const OutputInfo& oi = outputs[o];
  if (direct) {  // firing merged the degrees per set already
    for (std::size_t s : oi.fast.slots) {
      if (ws.slot_degree_[s] > 0.0) {
        ws.act_slot_[n] = s;
        ws.act_degree_[n] = ws.slot_degree_[s];
        ++n;
      }
    }
    return n;
  }
  for (std::size_t f = 0; f < ws.fired_count_; ++f) {
    const std::size_t c = ws.fired_[f];
    if (concl_output[c] != o) continue;
    const double d = ws.activation_[c];
    const std::size_t s = concl_slot[c];
    if (oi.merge) {
      std::size_t k = 0;
      while (k < n && ws.act_slot_[k] != s) ++k;
      if (k < n) {
        ws.act_degree_[k] = std::max(ws.act_degree_[k], d);
        continue;
      }
    }
    ws.act_slot_[n] = s;
    ws.act_degree_[n] = d;
    ++n;
  }
  return n;
}

namespace {

// Sorts a small array in place (insertion sort is fastest for the sizes seen here) and removes
// duplicates; returns the new size.
std::size_t sort_unique(double* p, std::size_t n) noexcept {
  if (n > 64) {
    std::sort(p, p + n);
  } else {
    for (std::size_t i = 1; i < n; ++i) {
      const double v = p[i];
      std::size_t j = i;
      while (j > 0 && p[j - 1] > v) {
        p[j] = p[j - 1];
        --j;
      }
      p[j] = v;
    }
  }
  return static_cast<std::size_t>(std::unique(p, p + n) - p);
}

// Accumulates area and first moment of linear and polynomial pieces, exactly.
template <class F>
double kronrod_area(double a, double b, F&& f) noexcept;

struct CentroidVisitor {
  double area = 0.0, moment = 0.0;
  template <class F>
  void smooth(double, double, double piece_area, double piece_moment, F&&) noexcept {
    area += piece_area;
    moment += piece_moment;
  }
  void linear(double a, double b, double fa, double fb) noexcept {
    const double w = b - a;
    area += 0.5 * w * (fa + fb);
    moment += w * (a * (2.0 * fa + fb) + b * (fa + 2.0 * fb)) * (1.0 / 6.0);
  }
  template <class F>
  void poly(double a, double b, int degree, F&& f) noexcept {
    const int n = std::min(kMaxGauss, (degree + 3) / 2);
    const auto& g = gauss();
    const double w = b - a;
    for (int i = 0; i < n; ++i) {
      const double z = a + w * g.node[n][i];
      const double y = f(z);
      area += w * g.weight[n][i] * y;
      moment += w * g.weight[n][i] * y * z;
    }
  }
};

struct AreaVisitor {  // bisector, second pass: find where the cumulative area reaches `target`
  double target = 0.0, cum = 0.0, result = nan;
  bool done = false;
  template <class F>
  void smooth(double a, double b, double piece, double, F&& f) noexcept {
    if (done) return;
    if (cum + piece >= target && piece > 0.0) {
      double lo = a, hi = b;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) break;
        if (cum + kronrod_area(a, mid, f) < target) lo = mid; else hi = mid;
      }
      result = 0.5 * (lo + hi);
      done = true;
      return;
    }
    cum += piece;
  }
  void linear(double a, double b, double fa, double fb) noexcept {
    if (done) return;
    const double w = b - a;
    const double piece = 0.5 * w * (fa + fb);
    if (cum + piece >= target && piece > 0.0) {
      const double r = target - cum;
      const double k = (fb - fa) / (2.0 * w);
      const double disc = std::max(0.0, fa * fa + 4.0 * k * r);
      double u = (fa + std::sqrt(disc)) > 0.0 ? 2.0 * r / (fa + std::sqrt(disc)) : 0.0;
      result = a + std::clamp(u, 0.0, w);
      done = true;
      return;
    }
    cum += piece;
  }
  template <class F>
  void poly(double a, double b, int degree, F&& f) noexcept {
    if (done) return;
    auto integral = [&](double lo, double hi) {
      CentroidVisitor c;
      c.poly(lo, hi, degree, f);
      return c.area;
    };
    const double piece = integral(a, b);
    if (cum + piece >= target && piece > 0.0) {
      double lo = a, hi = b;
      for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        if (cum + integral(a, mid) < target) lo = mid; else hi = mid;
      }
      result = 0.5 * (lo + hi);
      done = true;
      return;
    }
    cum += piece;
  }
};

struct MaxVisitor {  // the set where μ is maximal; values compared with a relative 1e-12
  double height = -1.0, smallest = nan, largest = nan;
  double length = 0.0, moment = 0.0;    // of the flat pieces at the height (its measure)
  double points = 0.0, point_sum = 0.0; // of the isolated maximisers (when it has no length)
  bool at(double v) const noexcept { return v >= height - 1e-12 * std::max(1.0, std::fabs(height)); }
  void raise(double v) noexcept {
    if (v > height + 1e-12 * std::max(1.0, std::fabs(height))) {
      height = v;
      smallest = largest = nan;
      length = moment = points = point_sum = 0.0;
      last = nan;
    } else if (v > height) {
      height = v;
    }
  }
  double last = nan;  // the last point counted (consecutive pieces share their ends)
  void point(double z, double v) noexcept {
    raise(v);
    if (!at(v)) return;
    largest = std::isnan(largest) ? z : std::max(largest, z);
    smallest = std::isnan(smallest) ? z : std::min(smallest, z);
    if (z == last) return;
    last = z;
    points += 1.0;
    point_sum += z;
  }
  void flat(double a, double b) noexcept {  // [a, b] lies at the height
    length += b - a;
    moment += 0.5 * (a + b) * (b - a);
  }
  void linear(double a, double b, double fa, double fb) noexcept {
    point(a, fa);
    point(b, fb);
    if (b > a && at(fa) && at(fb)) flat(a, b);
  }
  template <class F>
  void smooth(double a, double b, double, double, F&& f) noexcept {
    // Accepted intervals are small near the kinks, where plateaus begin and end (the kinks
    // themselves are interval ends): sample the ends and the middle.
    const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
    point(a, fa);
    point(0.5 * (a + b), fm);
    point(b, fb);
    if (b > a && at(fa) && at(fm) && at(fb)) flat(a, b);
  }
  template <class F>
  void poly(double a, double b, int, F&& f) noexcept {
    // 1 − Π(1 − f_k) with f_k linear: Π of non-negative linear functions is log-concave, so the
    // maximum of the aggregate on a piece is at one of its ends; it is flat there when the middle
    // is at the height too.
    const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
    point(a, fa);
    point(b, fb);
    if (b > a && at(fa) && at(fm) && at(fb)) flat(a, b);
  }
  /// The mean of the maximising set: of its length where it has some, else of its points.
  double mean() const noexcept { return length > 0.0 ? moment / length : point_sum / points; }
};

}  // namespace

template <class Visitor>
void Engine::Impl::walk_exact(std::size_t o, Workspace& ws, std::size_t n, Visitor& v) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  double* P = ws.points_.data();
  std::size_t np = 0;
  P[np++] = lo;
  P[np++] = hi;
  const bool clip = outputs[o].implication == TNorm::minimum;
  for (std::size_t k = 0; k < n; ++k) {
    const Shape& s = slots[ws.act_slot_[k]].shape;
    const double d = ws.act_degree_[k];
    for (std::size_t i = std::max<std::size_t>(s.first, 1); i <= s.last && i + 1 < s.x.size(); ++i) {
      P[np++] = s.x[i];
    }
    if (clip) {
      for (std::size_t i = s.first; i < s.last; ++i) {
        const double y0 = s.yr[i], y1 = s.yl[i + 1];
        if ((y0 - d) * (y1 - d) < 0.0) {
          P[np++] = s.x[i] + (d - y0) / (y1 - y0) * (s.x[i + 1] - s.x[i]);
        }
      }
    }
  }
  np = sort_unique(P, np);

  double* L = ws.line_l_.data();
  double* R = ws.line_r_.data();
  double* X = ws.cross_.data();
  std::size_t* cursor = ws.cursor_.data();
  for (std::size_t k = 0; k < n; ++k) cursor[k] = 0;
  for (std::size_t j = 0; j + 1 < np; ++j) {
    const double p = P[j], q = P[j + 1];
    if (!(q > p)) continue;
    const double mid = 0.5 * (p + q);
    int degree = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Shape& s = slots[ws.act_slot_[k]].shape;
      if (mid < s.x[s.first] || mid > s.x[s.last]) {  // outside the support: zero here
        L[k] = R[k] = 0.0;
        continue;
      }
      // segment containing mid (the pieces are visited left to right: a cursor suffices)
      std::size_t i = cursor[k];
      while (i + 2 < s.x.size() && s.x[i + 1] <= mid) ++i;
      cursor[k] = i;
      double gp, gq;
      s.ends(i, p, q, gp, gq);
      const double d = ws.act_degree_[k];
      L[k] = clip ? std::min(d, gp) : d * gp;
      R[k] = clip ? std::min(d, gq) : d * gq;
      if (L[k] > 0.0 || R[k] > 0.0) ++degree;
    }
    switch (outputs[o].aggregation) {
      case SNorm::maximum: {
        std::size_t nc = 0;
        for (std::size_t a = 0; a < n; ++a) {
          for (std::size_t b = a + 1; b < n; ++b) {
            const double da = L[a] - L[b], db = R[a] - R[b];
            if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
              const double t = da / (da - db);
              if (t > 0.0 && t < 1.0) X[nc++] = t;
            }
          }
        }
        nc = sort_unique(X, nc);
        double ta = 0.0;
        auto env = [&](double t) {
          double m = 0.0;
          for (std::size_t k = 0; k < n; ++k) m = std::max(m, L[k] + (R[k] - L[k]) * t);
          return m;
        };
        double fa = 0.0;
        for (std::size_t k = 0; k < n; ++k) fa = std::max(fa, L[k]);
        for (std::size_t c = 0; c <= nc; ++c) {
          const double tb = c < nc ? X[c] : 1.0;
          double fb;
          if (c < nc) {
            fb = env(tb);
          } else {
            fb = 0.0;
            for (std::size_t k = 0; k < n; ++k) fb = std::max(fb, R[k]);
          }
          const double za = ta == 0.0 ? p : p + (q - p) * ta;
          const double zb = c < nc ? p + (q - p) * tb : q;
          v.linear(za, zb, fa, fb);
          ta = tb;
          fa = fb;
        }
        break;
      }
      case SNorm::unbounded_sum:
      case SNorm::bounded_sum: {
        double s0 = 0.0, s1 = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
          s0 += L[k];
          s1 += R[k];
        }
        if (outputs[o].aggregation == SNorm::bounded_sum && (s0 - 1.0) * (s1 - 1.0) < 0.0) {
          const double z = p + (q - p) * (1.0 - s0) / (s1 - s0);
          v.linear(p, z, std::min(1.0, s0), 1.0);
          v.linear(z, q, 1.0, std::min(1.0, s1));
        } else if (outputs[o].aggregation == SNorm::bounded_sum) {
          v.linear(p, q, std::min(1.0, s0), std::min(1.0, s1));
        } else {
          v.linear(p, q, s0, s1);
        }
        break;
      }
      default: {  // probabilistic sum: polynomial of degree <= number of non-zero pieces
        const double w = q - p;
        auto f = [&](double z) {
          const double t = (z - p) / w;
          double prod = 1.0;
          for (std::size_t k = 0; k < n; ++k) prod *= 1.0 - (L[k] + (R[k] - L[k]) * t);
          return 1.0 - prod;
        };
        v.poly(p, q, std::max(degree, 1), f);
        break;
      }
    }
  }
}

namespace {
struct GK {
  double area, moment, err_area, err_moment;
};

// QUADPACK's error estimate for a 15-point Kronrod result: the Gauss-Kronrod difference, scaled
// by the integrand's variation (resasc) so that smooth integrands are not refined needlessly.
inline double qk_error(double diff, double resasc) noexcept {
  double err = std::fabs(diff);
  if (resasc != 0.0 && err != 0.0) err = resasc * std::min(1.0, std::pow(200.0 * err / resasc, 1.5));
  return err;
}

template <class F>
GK gauss_kronrod(double a, double b, F&& f) noexcept {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double fv[15], xv[15];
  xv[7] = c;
  fv[7] = f(c);
  for (int j = 0; j < 7; ++j) {
    const double dx = h * kXgk[j];
    xv[j] = c - dx;
    xv[14 - j] = c + dx;
    fv[j] = f(xv[j]);
    fv[14 - j] = f(xv[14 - j]);
  }
  auto weight = [](int i) { return kWgk[i < 7 ? i : (i == 7 ? 7 : 14 - i)]; };
  double ka = 0.0, km = 0.0, ga = 0.0, gm = 0.0;
  for (int i = 0; i < 15; ++i) {
    ka += weight(i) * fv[i];
    km += weight(i) * fv[i] * xv[i];
  }
  for (int j = 1; j < 7; j += 2) {  // the Gauss points are the odd Kronrod points
    ga += kWg[j / 2] * (fv[j] + fv[14 - j]);
    gm += kWg[j / 2] * (fv[j] * xv[j] + fv[14 - j] * xv[14 - j]);
  }
  ga += kWg[3] * fv[7];
  gm += kWg[3] * fv[7] * xv[7];
  const double mean_a = 0.5 * ka, mean_m = 0.5 * km;
  double asc_a = 0.0, asc_m = 0.0;
  for (int i = 0; i < 15; ++i) {
    asc_a += weight(i) * std::fabs(fv[i] - mean_a);
    asc_m += weight(i) * std::fabs(fv[i] * xv[i] - mean_m);
  }
  return {ka * h, km * h, qk_error((ka - ga) * h, asc_a * h), qk_error((km - gm) * h, asc_m * h)};
}

template <class F>
double kronrod_area(double a, double b, F&& f) noexcept {
  return gauss_kronrod(a, b, f).area;
}

// Bisects a sign change of g on [a, b] (g(a)·g(b) < 0) to the last bit.
template <class G>
double bisect(double a, double b, double ga, G&& g) noexcept {
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    if (!(m > a && m < b)) break;
    const double gm = g(m);
    if (gm == 0.0) return m;
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}
}  // namespace

// Adaptive Gauss-Kronrod (7-15) over the output range. The range is split first at every vertex
// and parameter of the activated terms and at the kinks of the aggregated set that sampling
// brackets: where a set is clipped (μ_k = d_k, min implication) and where two sets cross (max
// aggregation); each kink is bisected to the last bit. Between kinks the integrand is smooth and
// the Kronrod results are accepted to 1e-14 of the totals; accepted intervals reach the visitor
// in ascending order.
template <class Visitor>
void Engine::Impl::walk_adaptive(std::size_t o, Workspace& ws, std::size_t n, Visitor& v) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  double* P = ws.points_.data();
  const std::size_t cap_points = ws.points_.size();
  std::size_t np = 0;
  P[np++] = lo;
  P[np++] = hi;
  for (std::size_t k = 0; k < n; ++k) {
    for (double s : slots[ws.act_slot_[k]].split) {
      if (np < cap_points) P[np++] = s;
    }
  }
  np = sort_unique(P, np);
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  auto set = [&](std::size_t k, double z) {
    return apply(outputs[o].implication, slot_membership(slots[ws.act_slot_[k]], z), ws.act_degree_[k]);
  };
  // Kinks: bracket sign changes on 16 samples per initial interval, then bisect.
  const bool clip = outputs[o].implication == TNorm::minimum;
  const bool pairs = outputs[o].aggregation == SNorm::maximum && n >= 2 && n <= 8;
  const std::size_t initial = np;
  constexpr int samples = 16;
  auto find_kinks = [&](auto&& g) {
    for (std::size_t j = 0; j + 1 < initial; ++j) {
      const double a = P[j], w = P[j + 1] - P[j];
      double za = a, ga = g(a);
      for (int s = 1; s <= samples; ++s) {
        const double zb = s == samples ? P[j + 1] : a + w * s / samples;
        const double gb = g(zb);
        if (((ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0)) && np < cap_points) {
          P[np++] = bisect(za, zb, ga, g);
        }
        za = zb;
        ga = gb;
      }
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (clip) {
      const double d = ws.act_degree_[k];
      find_kinks([&](double z) { return slot_membership(slots[ws.act_slot_[k]], z) - d; });
    }
    if (pairs) {
      for (std::size_t l = k + 1; l < n; ++l) find_kinks([&](double z) { return set(k, z) - set(l, z); });
    }
  }
  np = sort_unique(P, np);
  // First estimate of the totals sets the tolerance.
  double area0 = 0.0, moment0 = 0.0;
  for (std::size_t j = 0; j + 1 < np; ++j) {
    const GK g = gauss_kronrod(P[j], P[j + 1], f);
    area0 += g.area;
    moment0 += std::fabs(g.moment);
  }
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  const double tol_area = 1e-14 * std::max(area0, 1e-300);
  const double tol_moment = 1e-14 * std::max(moment0 + area0 * scale, 1e-300);
  const double width = hi - lo;
  double* S = ws.stack2_.data();
  const std::size_t cap = ws.stack2_.size() / 2;
  // A bound on the work: an integrand whose error estimate is not finite (NaN memberships) or never
  // meets the tolerance would otherwise be bisected down to the last bit everywhere.
  std::size_t budget = 1u << 13;
  for (std::size_t j = 0; j + 1 < np; ++j) {
    std::size_t sp = 0;
    S[0] = P[j];
    S[1] = P[j + 1];
    sp = 1;
    while (sp > 0) {
      --sp;
      const double a = S[2 * sp], b = S[2 * sp + 1];
      if (!(b > a)) continue;
      const GK g = gauss_kronrod(a, b, f);
      const double share = (b - a) / width;
      const double mid = 0.5 * (a + b);
      const bool tiny = !(mid > a && mid < b) || (b - a) < 1e-15 * std::max(1.0, scale);
      const bool estimable = std::isfinite(g.err_area) && std::isfinite(g.err_moment);
      if (tiny || !estimable || budget == 0 || sp + 2 >= cap ||
          (g.err_area <= tol_area * share && g.err_moment <= tol_moment * share)) {
        v.smooth(a, b, g.area, g.moment, f);
        continue;
      }
      --budget;
      // push right then left so the left half is processed first (ascending order)
      S[2 * sp] = mid;
      S[2 * sp + 1] = b;
      ++sp;
      S[2 * sp] = a;
      S[2 * sp + 1] = mid;
      ++sp;
    }
  }
}

double Engine::Impl::exact_or_adaptive(std::size_t o, Workspace& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const bool exact = outputs[o].exact;
  auto walk = [&](auto& vis) {
    if (exact) walk_exact(o, ws, n, vis);
    else walk_adaptive(o, ws, n, vis);
  };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {
      if (outputs[o].fast.enabled) return fast_centroid(o, ws, n);
      CentroidVisitor c;
      walk(c);
      if (!(c.area > 0.0)) return fallback(o, ws);
      return std::clamp(c.moment / c.area, ov.min, ov.max);
    }
    case Defuzzifier::bisector: {
      CentroidVisitor c;
      walk(c);
      if (!(c.area > 0.0)) return fallback(o, ws);
      AreaVisitor a;
      a.target = 0.5 * c.area;
      walk(a);
      return std::isnan(a.result) ? ov.max : a.result;
    }
    case Defuzzifier::mean_of_maximum:
    case Defuzzifier::smallest_of_maximum:
    case Defuzzifier::largest_of_maximum: {
      MaxVisitor m;
      walk(m);
      if (!(m.height > 0.0)) return fallback(o, ws);
      if (ov.defuzzifier == Defuzzifier::smallest_of_maximum) return m.smallest;
      if (ov.defuzzifier == Defuzzifier::largest_of_maximum) return m.largest;
      return m.mean();
    }
    default: return fallback(o, ws);
  }
}

double Engine::Impl::fast_centroid(std::size_t o, Workspace& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const FastOutput& f = outputs[o].fast;
  double* deg = ws.slot_degree_.data();
  if (!direct) {  // from the gathered list; in the direct mode firing wrote them already
    for (std::size_t s : f.slots) deg[s] = 0.0;
    for (std::size_t k = 0; k < n; ++k) deg[ws.act_slot_[k]] = ws.act_degree_[k];
  }
  const double* degc = deg;
  const CentroidVisitor acc = outputs[o].implication == TNorm::minimum ? fast_centroid_sum<true>(f, degc)
                                                                 : fast_centroid_sum<false>(f, degc);
  if (!(acc.area > 0.0)) return fallback(o, ws);
  return std::clamp(acc.moment / acc.area, ov.min, ov.max);
}

template <bool clip>
CentroidVisitor Engine::Impl::fast_centroid_sum(const FastOutput& f, const double* deg) const noexcept {
  CentroidVisitor acc;
  const FastOutput::Line* lines = f.lines.data();
  for (const FastOutput::Interval& iv : f.intervals) {
    if (clip && iv.pair) {
      // On s in [0, 1] (z = p + w s): max(min(A, 1 - s), min(B, s)) = f + g - min(f, g), and
      // min(min(A, 1 - s), min(B, s)) = min(m, s, 1 - s) with m = min(A, B).
      const double A = deg[iv.falling], B = deg[iv.rising];
      if (!(A > 0.0) && !(B > 0.0)) continue;
      const auto [area_s, moment_s] = partition_cell(A, B);
      acc.area += iv.w * area_s;
      acc.moment += iv.w * (iv.p * area_s + iv.w * moment_s);
      continue;
    }
    double a0[8], a1[8], dd[8];
    std::size_t m = 0;
    for (std::uint32_t l = iv.begin; l < iv.end; ++l) {
      const FastOutput::Line& ln = lines[l];
      const double d = deg[ln.slot];
      if (d > 0.0) {
        a0[m] = ln.gp;
        a1[m] = ln.gq;
        dd[m] = d;
        ++m;
      }
    }
    if (m == 0) continue;
    const double p = iv.p, q = iv.q, w = iv.w;
    auto z = [&](double t) { return t == 0.0 ? p : t == 1.0 ? q : p + w * t; };
    auto val = [&](std::size_t k, double t) {
      const double g = a0[k] + (a1[k] - a0[k]) * t;
      return clip ? std::min(dd[k], g) : dd[k] * g;
    };
    if (m == 1) {
      // The general code below for one set: at most one kink, no crossings.
      const double d0 = dd[0], g0 = a0[0], g1 = a1[0];
      if (clip && (g0 - d0) * (g1 - d0) < 0.0) {
        const double t = (d0 - g0) / (g1 - g0);
        const double zt = z(t), vt = val(0, t);
        acc.linear(p, zt, val(0, 0.0), vt);
        acc.linear(zt, q, vt, val(0, 1.0));
      } else {
        acc.linear(p, q, val(0, 0.0), val(0, 1.0));
      }
      continue;
    }
    if (m == 2) {
      // The general code below for two sets, unrolled: the same pieces, the same arithmetic.
      double T[4];
      std::size_t nt = 0;
      T[nt++] = 0.0;
      if (clip) {
        if ((a0[0] - dd[0]) * (a1[0] - dd[0]) < 0.0) T[nt++] = (dd[0] - a0[0]) / (a1[0] - a0[0]);
        if ((a0[1] - dd[1]) * (a1[1] - dd[1]) < 0.0) T[nt++] = (dd[1] - a0[1]) / (a1[1] - a0[1]);
        if (nt == 3 && T[1] > T[2]) std::swap(T[1], T[2]);
      }
      T[nt++] = 1.0;
      double ta = T[0], za = p;
      double va0 = val(0, ta), va1 = val(1, ta);
      for (std::size_t s = 1; s < nt; ++s) {
        const double tb = T[s], zb = z(tb);
        const double vb0 = val(0, tb), vb1 = val(1, tb);
        const double fa = std::max(std::max(0.0, va0), va1);
        const double fb = std::max(std::max(0.0, vb0), vb1);
        const double da = va0 - va1, db = vb0 - vb1;
        bool cross = false;
        double u = 0.0;
        if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
          u = da / (da - db);
          cross = u > 0.0 && u < 1.0;
        }
        if (cross) {
          const double f1 = std::max(std::max(0.0, va0 + (vb0 - va0) * u), va1 + (vb1 - va1) * u);
          const double t1 = ta + (tb - ta) * u;
          const double z1 = z(t1);
          acc.linear(za, z1, fa, f1);
          acc.linear(z1, zb, f1, fb);
        } else {
          acc.linear(za, zb, fa, fb);
        }
        ta = tb;
        za = zb;
        va0 = vb0;
        va1 = vb1;
      }
      continue;
    }
    // Kinks where a set is clipped: between them every set is linear on the interval.
    double T[10];
    std::size_t nt = 0;
    T[nt++] = 0.0;
    if (clip) {
      for (std::size_t k = 0; k < m; ++k) {
        if ((a0[k] - dd[k]) * (a1[k] - dd[k]) < 0.0) T[nt++] = (dd[k] - a0[k]) / (a1[k] - a0[k]);
      }
    }
    T[nt++] = 1.0;
    for (std::size_t i = 2; i < nt; ++i) {  // insertion sort of the few kinks; duplicates are harmless
      const double v = T[i - 1];
      std::size_t k = i - 1;
      while (k > 0 && T[k - 1] > v) {
        T[k] = T[k - 1];
        --k;
      }
      T[k] = v;
    }
    for (std::size_t s = 0; s + 1 < nt; ++s) {
      const double ta = T[s], tb = T[s + 1];
      if (m == 1) {
        acc.linear(z(ta), z(tb), val(0, ta), val(0, tb));
        continue;
      }
      double va[8], vb[8];
      double fa = 0.0, fb = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        va[k] = val(k, ta);
        vb[k] = val(k, tb);
        fa = std::max(fa, va[k]);
        fb = std::max(fb, vb[k]);
      }
      // Crossings of two sets inside the sub-interval: the envelope switches lines there.
      double X[28];
      std::size_t nx = 0;
      for (std::size_t a = 0; a < m; ++a) {
        for (std::size_t b = a + 1; b < m; ++b) {
          const double da = va[a] - va[b], db = vb[a] - vb[b];
          if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
            const double u = da / (da - db);
            if (u > 0.0 && u < 1.0) X[nx++] = u;
          }
        }
      }
      if (nx > 1) nx = sort_unique(X, nx);
      double u0 = 0.0, f0 = fa;
      for (std::size_t c = 0; c <= nx; ++c) {
        double u1 = 1.0, f1 = fb;
        if (c < nx) {
          u1 = X[c];
          f1 = 0.0;
          for (std::size_t k = 0; k < m; ++k) f1 = std::max(f1, va[k] + (vb[k] - va[k]) * u1);
        }
        const double t0 = u0 == 0.0 ? ta : ta + (tb - ta) * u0;
        const double t1 = u1 == 1.0 ? tb : ta + (tb - ta) * u1;
        acc.linear(z(t0), z(t1), f0, f1);
        u0 = u1;
        f0 = f1;
      }
    }
  }
  return acc;
}

// fuzzylite 6.0's integral defuzzifiers, sample for sample (midpoint rule, its 1e-6 comparisons).
double Engine::Impl::sampled_fuzzylite(std::size_t o, const Workspace& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  const int N = outputs[o].resolution;
  const double dx = (hi - lo) / N;
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  const double e = fuzzylite_eps;
  auto eq = [e](double a, double b) { return a == b || std::fabs(a - b) < e; };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {
      double area = 0.0, xc = 0.0;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        xc += y * x;
        area += y;
      }
      if (!(area > 0.0)) return fallback(o, ws);  // no sample saw the set
      return xc / area;
    }
    case Defuzzifier::bisector: {
      int counter = N, left = 0, right = 0;
      double left_area = 0.0, right_area = 0.0, x_left = lo, x_right = hi;
      while (counter-- > 0) {
        if (eq(left_area, right_area) || left_area < right_area) {
          x_left = lo + (left + 0.5) * dx;
          left_area += f(x_left);
          ++left;
        } else {
          x_right = hi - (right + 0.5) * dx;
          right_area += f(x_right);
          ++right;
        }
      }
      // No sample saw the set (a narrow term between samples): the default, as for the centroid.
      if (!(left_area + right_area > 0.0)) return fallback(o, ws);
      return (left_area * x_right + right_area * x_left) / (left_area + right_area);
    }
    case Defuzzifier::mean_of_maximum: {
      double ymax = -1.0, xs = lo, xl = hi;
      bool same = false;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        if (!eq(y, ymax) && y > ymax) {
          ymax = y;
          xs = xl = x;
          same = true;
        } else if (eq(y, ymax) && same) {
          xl = x;
        } else if (!eq(y, ymax) && y < ymax) {
          same = false;
        }
      }
      return 0.5 * (xl + xs);
    }
    case Defuzzifier::smallest_of_maximum: {
      double ymax = -1.0, xs = hi;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        if (!eq(y, ymax) && y > ymax) {
          xs = x;
          ymax = y;
        }
      }
      return xs;
    }
    case Defuzzifier::largest_of_maximum: {
      double ymax = -1.0, xl = lo;
      for (int i = 0; i < N; ++i) {
        const double x = lo + (i + 0.5) * dx;
        const double y = f(x);
        if (eq(y, ymax) || y > ymax) {
          ymax = y;
          xl = x;
        }
      }
      return xl;
    }
    default: return fallback(o, ws);
  }
}

// Octave fuzzy-logic-toolkit 0.4.6 (evalfis/defuzz): N samples linspace(lo, hi, N).
double Engine::Impl::sampled_octave(std::size_t o, const Workspace& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const double lo = ov.min, hi = ov.max;
  const int N = outputs[o].resolution;
  const double delta = (hi - lo) / (N - 1);
  auto xs = [&](int i) { return i == N - 1 ? hi : lo + i * delta; };
  auto f = [&](double z) { return aggregated(o, ws, n, z); };
  switch (ov.defuzzifier) {
    case Defuzzifier::centroid: {
      double num = 0.0, den = 0.0;
      double xp = xs(0), yp = f(xp);
      for (int i = 1; i < N; ++i) {
        const double x = xs(i), y = f(x);
        num += (x - xp) * (x * y + xp * yp);
        den += (x - xp) * (y + yp);
        xp = x;
        yp = y;
      }
      if (!(den > 0.0)) return fallback(o, ws);  // no sample saw the set
      return num / den;
    }
    case Defuzzifier::bisector: {
      // The toolkit's bisection over sample indices; it returns the index itself (a bug in 0.4.6),
      // here the sample at that index is returned.
      auto left_area = [&](int m) {  // trapz over the first m samples (others zeroed)
        double s = 0.0;
        double xp = xs(0), yp = m >= 1 ? f(xp) : 0.0;
        for (int i = 1; i < N; ++i) {
          const double x = xs(i), y = i < m ? f(x) : 0.0;
          s += (x - xp) * (y + yp);
          xp = x;
          yp = y;
        }
        return 0.5 * s;
      };
      const double half = 0.5 * left_area(N);
      int upper = N, lower = 1, count = 1, midpoint = 1;
      while (lower <= upper && count++ < N) {
        midpoint = static_cast<int>(std::round(0.5 * (lower + upper)));
        if (left_area(midpoint) - half > 0.0) upper = midpoint; else lower = midpoint;
      }
      return xs(midpoint - 1);
    }
    case Defuzzifier::mean_of_maximum:
    case Defuzzifier::smallest_of_maximum:
    case Defuzzifier::largest_of_maximum: {
      double ymax = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < N; ++i) ymax = std::max(ymax, f(xs(i)));
      double sum = 0.0, count = 0.0, smallest = nan, largest = nan;
      for (int i = 0; i < N; ++i) {
        const double x = xs(i);
        if (f(x) == ymax) {
          sum += x;
          count += 1.0;
          if (std::isnan(smallest)) smallest = x;
          largest = x;
        }
      }
      if (ov.defuzzifier == Defuzzifier::smallest_of_maximum) return smallest;
      if (ov.defuzzifier == Defuzzifier::largest_of_maximum) return largest;
      return sum / count;
    }
    default: return fallback(o, ws);
  }
}

double Engine::Impl::defuzzify(std::size_t o, Workspace& ws) const noexcept {
  if (direct) return fast_centroid(o, ws, 0);  // no fired set: zero area, the default
  const std::size_t n = gather(o, ws);
  if (n == 0) return fallback(o, ws);
  if (outputs[o].weighted) return weighted(o, ws, n);
  switch (spec.integration) {
    case Integration::fuzzylite: return sampled_fuzzylite(o, ws, n);
    case Integration::octave: return sampled_octave(o, ws, n);
    case Integration::exact: break;
  }
  return exact_or_adaptive(o, ws, n);
}

double Engine::Impl::weighted(std::size_t o, Workspace& ws, std::size_t n) const noexcept {
  const OutputVariable& ov = spec.outputs[o];
  const bool compat = spec.integration == Integration::fuzzylite;
  // Each fired conclusion gives a pair (w, z): z the Sugeno term's value at the inputs, or the
  // point where the (monotonic) Tsukamoto term reaches w.
  double* z = ws.act_value_.data();
  double* w = ws.act_degree_.data();
  for (std::size_t k = 0; k < n; ++k) {
    const Membership& mf = ov.terms[slots[ws.act_slot_[k]].term].mf;
    if (const auto* c = std::get_if<Singleton>(&mf)) {
      z[k] = c->value;
    } else if (const auto* lin = std::get_if<Linear>(&mf)) {
      const std::size_t ni = spec.inputs.size();
      double acc = lin->coefficients.size() > ni ? lin->coefficients[ni] : 0.0;
      for (std::size_t i = 0; i < ni; ++i) acc += lin->coefficients[i] * ws.x_[i];
      z[k] = acc;
    } else if (std::holds_alternative<Function>(mf)) {
      const std::size_t ni = spec.inputs.size();
      std::copy(ws.x_.begin(), ws.x_.end(), ws.vars_.begin());
      std::copy(ws.values_.begin(), ws.values_.end(), ws.vars_.begin() + static_cast<std::ptrdiff_t>(ni));
      z[k] = functions[term_function[output_offset[o] + slots[ws.act_slot_[k]].term]].evaluate(ws.vars_);
    } else {
      // A degree above 1 (an unbounded-sum disjunction) reaches the term's top: inverted at 1, not
      // into a NaN (fuzzylite's formulas give NaN there); the weight stays w.
      const double wk = std::min(w[k], 1.0);
      z[k] = compat ? tsukamoto_fuzzylite(mf, wk, ov.min, ov.max) : tsukamoto(mf, wk, ov.min, ov.max);
    }
  }
  if (spec.sugeno == SugenoSemantics::locations && n > 1) {
    // Octave's toolkit: sort the pairs by z, merge equal z with the aggregation, drop zeros.
    for (std::size_t i = 1; i < n; ++i) {  // stable insertion sort by z
      const double zi = z[i], wi = w[i];
      std::size_t j = i;
      while (j > 0 && z[j - 1] > zi) {
        z[j] = z[j - 1];
        w[j] = w[j - 1];
        --j;
      }
      z[j] = zi;
      w[j] = wi;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (z[i] == z[i + 1]) {
        w[i + 1] = apply(outputs[o].aggregation, w[i], w[i + 1]);
        w[i] = 0.0;
      }
    }
  }
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (w[k] == 0.0) continue;
    num += w[k] * z[k];
    den += w[k];
  }
  if (ov.defuzzifier == Defuzzifier::weighted_sum) return num;
  return num / den;  // den > 0: n > 0 pairs fired with w > 0
}

// The grid path (Impl::Grid): N inputs (0: grid.n, at run time). Computes what fuzzify_and_fire,
// walk_table<true, ConjMin> and fast_centroid compute, with the same operations on the same
// values, but only for the block of keys that can fire.
template <std::size_t N>
Status Engine::Impl::evaluate_grid(std::span<const double> in, double& value, const Workspace& ws) const noexcept {
  constexpr std::size_t cap = N != 0 ? N : Grid::max_inputs;
  const std::size_t n = N != 0 ? N : grid.n;
  const Grid::In* gin = grid.in.data();
  const double* peaks = peak.data();
  double dlo[cap] = {}, dhi[cap] = {};  // per input: the degrees of terms k and k + 1 of its cell
  std::size_t key = 0;        // the block's first key
#pragma GCC unroll 6
  for (std::size_t i = 0; i < n; ++i) {
    const Grid::In& g = gin[i];
    double x = in[i];
    if (std::isnan(x)) return Status::nan_input;
    if (x < g.lo || x > g.hi) {
      if (g.oor == OutOfRange::error) {
        for (std::size_t j = i + 1; j < n; ++j)  // a NaN input anywhere takes precedence
          if (std::isnan(in[j])) return Status::nan_input;
        return Status::out_of_range;
      }
      if (g.oor == OutOfRange::clamp) x = std::clamp(x, g.lo, g.hi);
    }
    const double* pk = peaks + g.off;
    const std::size_t nt = g.nt;
    const std::size_t hi = peaks_at_or_below(x, pk, nt, g.peak0, g.peak_inv);
    std::size_t k;
    if (hi > 0 && hi < nt) {
      // b_{hi-1} <= x < b_hi: the falling side of term hi - 1 ((c - x) / (c - b), which is 1 at
      // x = b) and the rising side of term hi ((x - a) / (b - a)), with c = b_hi, a = b_{hi-1}.
      k = hi - 1;
      const double w = pk[hi] - pk[hi - 1];
      dlo[i] = (pk[hi] - x) / w;
      dhi[i] = (x - pk[hi - 1]) / w;
    } else if (hi == 0) {  // x < b_0: only term 0 can be nonzero (flat_triangle, rising side)
      k = 0;
      dlo[i] = x < g.a0 ? 0.0 : (x - g.a0) / (pk[0] - g.a0);
      dhi[i] = 0.0;
    } else {  // x >= b_{nt-1}: only the last term can be nonzero (flat_triangle, falling side)
      k = nt - 2;
      const double b = pk[nt - 1];
      dlo[i] = 0.0;
      dhi[i] = x > g.cl ? 0.0 : x == b ? 1.0 : (g.cl - x) / (g.cl - b);
    }
    key += k * g.stride;
  }
  // The conjunction (min) of every corner of the block, input 0 the most significant bit. A
  // corner with a zero degree fires nothing: max with 0 leaves its set's degree as it is.
  double cd[std::size_t{1} << cap];
  cd[0] = dlo[0];
  cd[1] = dhi[0];
  std::size_t corners = 2;
  for (std::size_t i = 1; i < n; ++i) {
    for (std::size_t j = corners; j-- > 0;) {
      const double c = cd[j];
      cd[2 * j + 1] = std::min(c, dhi[i]);
      cd[2 * j] = std::min(c, dlo[i]);
    }
    corners *= 2;
  }
  // The sets' degrees (and the scratch one), cleared 4 at a time: no call to memset.
  double sd[Grid::max_slots + 4];
  for (std::size_t s = 0; s <= grid.slots; s += 4) {
    for (std::size_t t = 0; t < 4; ++t) sd[s + t] = 0.0;
  }
  const Grid::Entry* bk = grid.by_key.data() + key;
  if (grid.unit) {
    for (std::size_t c = 0; c < corners; ++c) {
      const std::uint32_t slot = bk[grid.corner[c]].slot;
      sd[slot] = std::max(sd[slot], cd[c]);
    }
  } else {
    for (std::size_t c = 0; c < corners; ++c) {
      const Grid::Entry& e = bk[grid.corner[c]];
      sd[e.slot] = std::max(sd[e.slot], cd[c] * e.weight);
    }
  }
  double area = 0.0, moment = 0.0;
  if (grid.cells) {
    // fast_centroid_sum<true> on partition cells, the same expressions.
    for (const Grid::Cell& cl : grid.cell) {
      const double A = sd[cl.falling], B = sd[cl.rising];
      const auto [area_s, moment_s] = partition_cell(A, B);
      // A = B = 0 (skipped there) gives +0 for both: the sums are unchanged.
      area += cl.w * area_s;
      moment += cl.w * (cl.p * area_s + cl.w * moment_s);
    }
  } else {
    const CentroidVisitor acc = grid.clip ? fast_centroid_sum<true>(outputs[0].fast, sd)
                                          : fast_centroid_sum<false>(outputs[0].fast, sd);
    area = acc.area;
    moment = acc.moment;
  }
  value = area > 0.0 ? std::clamp(moment / area, grid.out_lo, grid.out_hi) : fallback(0, ws);
  return Status::ok;
}

Status Engine::Impl::evaluate_general(std::span<const double> inputs, std::span<double> out,
                                      Workspace& ws) const noexcept {
  const Status st = fuzzify_and_fire(inputs, ws);
  if (st != Status::ok) {
    for (std::size_t o = 0; o < spec.outputs.size(); ++o) out[o] = nan;
    return st;
  }
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const OutputVariable& ov = spec.outputs[o];
    double v = defuzzify(o, ws);
    if (ov.lock_range && !std::isnan(v)) v = std::clamp(v, ov.min, ov.max);
    if (std::isfinite(v)) ws.previous_[o] = v;
    ws.values_[o] = v;
    out[o] = v;
  }
  return Status::ok;
}

Status Engine::evaluate(std::span<const double> inputs, std::span<double> outputs,
                        Workspace& ws) const noexcept {
  const Impl& m = *impl_;
  assert(inputs.size() >= m.spec.inputs.size());
  assert(outputs.size() >= m.spec.outputs.size());
  if (!m.grid.enabled) return m.evaluate_general(inputs, outputs, ws);
  double v;
  Status st;
  switch (m.grid.n) {
    case 2: st = m.evaluate_grid<2>(inputs, v, ws); break;
    case 3: st = m.evaluate_grid<3>(inputs, v, ws); break;
    default: st = m.evaluate_grid<0>(inputs, v, ws); break;
  }
  if (st != Status::ok) {
    outputs[0] = nan;
    return st;
  }
  // As evaluate_general does after defuzzify.
  if (m.grid.lock_range && !std::isnan(v)) v = std::clamp(v, m.grid.out_lo, m.grid.out_hi);
  if (std::isfinite(v)) ws.previous_[0] = v;
  ws.values_[0] = v;
  outputs[0] = v;
  return Status::ok;
}

std::size_t Engine::evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                                   Workspace& ws) const noexcept {
  const std::size_t ni = input_count(), no = output_count();
  const std::size_t rows = std::min(inputs.size() / ni, outputs.size() / no);
  std::size_t bad = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    if (evaluate(inputs.subspan(r * ni, ni), outputs.subspan(r * no, no), ws) != Status::ok) ++bad;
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
  Workspace ws = make_workspace();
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
  Workspace ws = make_workspace();
  if (m.fuzzify_and_fire(inputs, ws) != Status::ok) return nan;
  const std::size_t n = m.gather(output, ws);
  return m.aggregated(output, ws, n, z);
}

}  // namespace fuzzy
