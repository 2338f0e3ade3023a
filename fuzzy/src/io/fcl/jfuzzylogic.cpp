/// \file io/fcl/jfuzzylogic.cpp
/// jFuzzyLogic's dialect of FCL (docs/formats-fcl.md, "jFuzzyLogic's dialect"): its membership
/// keywords with their parameter orders, its operator names, the universe it estimates for an
/// output without RANGE, and the readings where jFuzzyLogic and the IEC text differ (recorded as
/// ReadingNote, and followed under ReadOptions::compat == "jfuzzylogic").
///
/// Everything here is taken from jFuzzyLogic's source (github.com/pcingola/jFuzzyLogic): its
/// grammar fcl/Fcl.g, FunctionBlock.java (terms), RuleBlock.java (operators and their defaults),
/// the membership/, ruleAccumulationMethod/ and ruleConnectionMethod/ classes.
#include <cmath>
#include <map>
#include <set>

#include "reader.hpp"

namespace fuzzy::fcl_format {

namespace {

constexpr JflTerm jfl_terms[] = {
    {"TRIAN", 3, "min mid max"},
    {"TRAPE", 4, "min midLow midHigh max"},
    {"GAUSS", 2, "mean stdev"},
    {"GAUSS2", 4, "mean stdev mean2 stdev2"},
    {"GBELL", 3, "a b mean"},
    {"GENBELL", 3, "a b mean"},
    {"SIGM", 2, "gain t0"},
    {"DSIGM", 4, "a1 c1 a2 c2"},
    {"COSINE", 2, "net_max offset"},
    {"SINGLETONS", -1, "(x, y) ..."},
};

}  // namespace

const JflTerm* find_jfl_term(std::string_view word, bool compat) noexcept {
  // fuzzylite's class Cosine (center, width) is spelled exactly so; jFuzzyLogic's keyword is
  // case-insensitive and takes (half-width, center).
  if (word == "Cosine" && !compat) return nullptr;
  for (const JflTerm& t : jfl_terms)
    if (iequal(t.keyword, word)) return &t;
  return nullptr;
}

Membership jfl_membership(const JflTerm& t, const std::vector<double>& p) {
  const std::string_view k = t.keyword;
  if (k == "TRIAN") return make_membership("triangle", p);
  if (k == "TRAPE") return make_membership("trapezoid", p);
  if (k == "GAUSS") return make_membership("gaussian", p);
  if (k == "GAUSS2") {
    if (p[0] > p[2]) throw Error("GAUSS2 with mean > mean2 is not supported (jFuzzyLogic's GAUSS2 needs mean <= mean2 to be a plateau)");
    return make_membership("gaussian2", p);
  }
  if (k == "GBELL" || k == "GENBELL") return make_membership("gbellmf", p);  // same order: a b c
  if (k == "SIGM") return make_membership("sigmf", p);                     // gain t0 = a c
  // jFuzzyLogic: max(0, sig(a1, c1) - sig(a2, c2)); ours is the absolute difference, equal where
  // the first sigmoid is not below the second: the reader checks that on the variable's domain
  // (jfl_dsigm_exact) once its range is known.
  if (k == "DSIGM") return SigmoidDifference{p[1], p[0], p[2], p[3]};
  if (k == "COSINE") {  // (cos(pi (x - offset) / net_max) + 1) / 2 on |x - offset| <= net_max
    if (!(p[0] > 0)) throw Error("COSINE's net_max (half-width) must be positive");
    return make_membership("cosine", std::vector<double>{p[1], 2.0 * p[0]});
  }
  // SINGLETONS (x, y) ...: one point of height 1 is a singleton; more are a discrete set
  if (p.size() == 2 && p[1] == 1.0) return Singleton{p[0]};
  throw Error(
      "jFuzzyLogic's SINGLETONS with several points or a height other than 1 is not supported "
      "(write one singleton term per value: TERM name := value;)");
}

bool jfl_dsigm_exact(const SigmoidDifference& m, double lo, double hi, bool everywhere) noexcept {
  // sig1 >= sig2 exactly where a1 (x - c1) >= a2 (x - c2), i.e. (a1 - a2) x >= a1 c1 - a2 c2.
  const double a1 = m.rising, c1 = m.left, a2 = m.falling, c2 = m.right;
  const double slope = a1 - a2, offset = a1 * c1 - a2 * c2;
  if (slope == 0.0) return offset <= 0.0;  // the same sign everywhere
  if (everywhere) return false;
  const double cross = offset / slope;  // below it (slope > 0) or above it (slope < 0) sig1 < sig2
  return slope > 0.0 ? lo >= cross : hi <= cross;
}

std::optional<std::pair<double, double>> jfl_universe(const Membership& mf) {
  using P = std::pair<double, double>;
  if (const auto* m = std::get_if<Rectangle>(&mf)) return P{m->start, m->end};  // a point TRIAN / TRAPE
  if (const auto* m = std::get_if<Triangle>(&mf)) return P{m->a, m->c};
  if (const auto* m = std::get_if<Trapezoid>(&mf)) return P{m->a, m->d};
  if (const auto* m = std::get_if<Gaussian>(&mf)) return P{m->mean - 4.0 * m->sigma, m->mean + 4.0 * m->sigma};
  if (const auto* m = std::get_if<Gaussian2>(&mf))
    return P{m->mean1 - 4.0 * m->sigma1, m->mean2 + 4.0 * m->sigma2};
  if (const auto* m = std::get_if<Bell>(&mf)) {  // where the membership falls to 0.001
    const double delta = std::pow(999.0, 1.0 / (2.0 * m->slope)) * m->width;
    return P{std::min(m->center - delta, m->center + delta), std::max(m->center - delta, m->center + delta)};
  }
  if (const auto* m = std::get_if<Sigmoid>(&mf))
    return P{m->inflection - 9.0 / std::abs(m->slope), m->inflection + 9.0 / std::abs(m->slope)};
  if (const auto* m = std::get_if<SigmoidDifference>(&mf)) {
    return P{std::min(m->left - 9.0 / std::abs(m->rising), m->right - 9.0 / std::abs(m->falling)),
             std::max(m->left + 9.0 / std::abs(m->rising), m->right + 9.0 / std::abs(m->falling))};
  }
  if (const auto* m = std::get_if<Cosine>(&mf)) return P{m->center - m->width / 2.0, m->center + m->width / 2.0};
  if (const auto* m = std::get_if<Singleton>(&mf)) return P{m->value, m->value};
  if (const auto* m = std::get_if<PiecewiseLinear>(&mf)) {
    if (m->points.empty()) return std::nullopt;
    return P{m->points.front().first, m->points.back().first};
  }
  return std::nullopt;
}

std::optional<TNorm> jfl_name(const TNorm*, std::string_view w) noexcept {
  if (iequal(w, "DMIN")) return TNorm::drastic;
  if (iequal(w, "NIPMIN")) return TNorm::nilpotent_minimum;
  if (iequal(w, "HAMACHER")) return TNorm::hamacher;
  return std::nullopt;
}

std::optional<SNorm> jfl_name(const SNorm*, std::string_view w) noexcept {
  if (iequal(w, "DMAX")) return SNorm::drastic;
  if (iequal(w, "NIPMAX")) return SNorm::nilpotent_maximum;
  if (iequal(w, "EINSTEIN")) return SNorm::einstein;
  if (iequal(w, "PROBOR")) return SNorm::probabilistic_sum;
  if (iequal(w, "SUM")) return SNorm::unbounded_sum;  // RuleAccumulationMethodSum: a + b, unbounded
  return std::nullopt;
}

std::optional<Defuzzifier> jfl_name(const Defuzzifier*, std::string_view w) noexcept {
  // DefuzzifierCenterOfGravityFunctions computes what DefuzzifierCenterOfGravitySingletons does:
  // sum x y / sum y over the accumulated (value, degree) pairs.
  if (iequal(w, "COGF")) return Defuzzifier::weighted_average;
  return std::nullopt;
}

namespace {

/// jFuzzyLogic's pairs: naming AND (or OR) sets both (RuleBlock.fclTree).
std::pair<TNorm, SNorm> jfl_pair_of_and(TNorm t) noexcept {
  switch (t) {
    case TNorm::product:
      return {t, SNorm::probabilistic_sum};
    case TNorm::bounded_difference:
      return {t, SNorm::bounded_sum};
    case TNorm::drastic:
      return {t, SNorm::drastic};
    case TNorm::nilpotent_minimum:
      return {t, SNorm::nilpotent_maximum};
    case TNorm::hamacher:
      return {t, SNorm::einstein};
    default:
      return {TNorm::minimum, SNorm::maximum};
  }
}

std::pair<TNorm, SNorm> jfl_pair_of_or(SNorm s) noexcept {
  switch (s) {
    case SNorm::probabilistic_sum:
      return {TNorm::product, s};
    case SNorm::bounded_sum:
      return {TNorm::bounded_difference, s};
    case SNorm::drastic:
      return {TNorm::drastic, s};
    case SNorm::nilpotent_maximum:
      return {TNorm::nilpotent_minimum, s};
    case SNorm::einstein:
      return {TNorm::hamacher, s};
    default:
      return {TNorm::minimum, SNorm::maximum};
  }
}

void note(EngineSpec& spec, std::string message, const SourceLocation& where) {
  spec.notes.push_back({std::move(message), where});
}

}  // namespace

void jfl_readings(EngineSpec& spec, const JflContext& c, bool compat) {
  // AND / OR: the last of the two statements sets both in jFuzzyLogic.
  for (std::size_t b = 0; b < spec.blocks.size() && b < c.block_ops.size(); ++b) {
    RuleBlock& block = spec.blocks[b];
    const BlockOps& ops = c.block_ops[b];
    const auto [jand, jor] = !ops.last ? std::pair{TNorm::minimum, SNorm::maximum}
                             : ops.last_is_and ? jfl_pair_of_and(*block.conjunction)
                                               : jfl_pair_of_or(*block.disjunction);
    bool uses_and = false, uses_or = false;
    for (const Rule& r : spec.rules) {
      if (r.block != b) continue;
      uses_and = uses_and || r.antecedent.uses(Connective::and_);
      uses_or = uses_or || r.antecedent.uses(Connective::or_);
    }
    const TNorm our_and = block.conjunction.value_or(spec.conjunction);
    const SNorm our_or = block.disjunction.value_or(spec.disjunction);
    if ((uses_and && our_and != jand) || (uses_or && our_or != jor)) {
      const SourceLocation where = ops.last ? ops.where : block.where;
      if (compat) {
        block.conjunction = jand;
        block.disjunction = jor;
      } else {
        note(spec,
             "AND is " + std::string(name(our_and)) + " and OR is " + std::string(name(our_or)) +
                 " as written (IEC 61131-7); jFuzzyLogic sets both from the last AND/OR statement (" +
                 std::string(name(jand)) + ", " + std::string(name(jor)) + "): --compat jfuzzylogic",
             where);
      }
    }
  }
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    // No DEFAULT: jFuzzyLogic's Variable keeps its value when the defuzzifier gives NaN (nothing
    // fired; reset() sets the default only when it is not NaN), NaN before any value was computed.
    OutputVariable& v = spec.outputs[o];
    if (c.defaulted.count(o) != 0 || v.lock_previous) continue;
    if (compat) {
      v.lock_previous = true;
    } else {
      note(spec,
           "output '" + v.name +
               "' names no DEFAULT: NaN when no rule fires (as fuzzylite reads it); jFuzzyLogic keeps the "
               "previous value (NaN before the first): --compat jfuzzylogic",
           v.where);
    }
  }
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    OutputVariable& v = spec.outputs[o];
    const bool named = c.accumulated.count(o) != 0;
    if (!is_weighted(v.defuzzifier)) {
      if (named) continue;
      if (compat) {
        v.aggregation = SNorm::unbounded_sum;
      } else {
        note(spec,
             "output '" + v.name +
                 "' names no ACCU: accumulated with MAX (IEC 61131-7); jFuzzyLogic's default is SUM (the "
                 "unbounded sum): --compat jfuzzylogic",
             v.where);
      }
      continue;
    }
    if (v.defuzzifier != Defuzzifier::weighted_average) continue;
    // COGS: jFuzzyLogic accumulates rules that conclude the same value with ACCU (default SUM,
    // which leaves the weighted average over rules unchanged) before averaging.
    const SNorm accu = named ? v.aggregation.value_or(SNorm::maximum) : SNorm::unbounded_sum;
    if (compat) {
      if (!named) v.aggregation = SNorm::unbounded_sum;
      spec.sugeno = SugenoSemantics::locations;
      continue;
    }
    if (accu == SNorm::unbounded_sum) continue;
    std::map<double, int> uses;
    for (const Rule& r : spec.rules) {
      for (const Conclusion& k : r.consequent) {
        if (k.variable != o || k.term >= v.terms.size()) continue;
        if (const auto* s = std::get_if<Singleton>(&v.terms[k.term].mf)) ++uses[s->value];
      }
    }
    for (const auto& [value, n] : uses) {
      if (n < 2) continue;
      note(spec,
           "output '" + v.name + "' (COGS): " + std::to_string(n) + " rules conclude the value " +
               format_number(value) +
               "; read as a weighted average over rules (IEC 61131-7); jFuzzyLogic first accumulates them with " +
               std::string(name(accu)) + ": --compat jfuzzylogic",
           v.where);
      break;
    }
  }
}

}  // namespace fuzzy::fcl_format
