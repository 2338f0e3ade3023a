#pragma once
/// \file rule.hpp
/// A rule: an antecedent (a condition tree of propositions joined by and/or), a consequent (one or
/// more conclusions "output is term") and a weight. Rules are built by the rule parser
/// (fuzzy/rule_parser.hpp) or in code, and resolved against the engine's variables by index.
///
///     // if e is NB and de is not Z then kp is PM with 0.8
///     Rule r;
///     r.antecedent = Condition::is(0, 0) && Condition::is(1, 2, {Hedge::not_});
///     r.consequent = {{0, 2}};
///     r.weight = 0.8;
///
/// A condition is well formed by construction: a proposition, or a connective with two or more
/// operands.
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/hedge.hpp"

namespace fuzzy {

inline constexpr std::size_t no_term = std::numeric_limits<std::size_t>::max();

/// "variable is [hedge...] term". `term` is no_term when the last hedge is `any`.
///
/// A proposition may name an output variable (chained systems, as fuzzylite's): its degree is the
/// activation that the output's term has received from the rules evaluated before it (all earlier
/// blocks, and earlier rules of the same block), aggregated with the output's aggregation (summed
/// when the output has none).
struct Proposition {
  std::size_t variable = 0;     ///< index into the engine's inputs (or outputs, when `output`)
  std::size_t term = 0;         ///< index into that variable's terms, or no_term for "any"
  std::vector<Hedge> hedges{};  ///< as written, left to right; applied right to left
  bool output = false;          ///< `variable` indexes the outputs

  bool operator==(const Proposition&) const = default;
};

enum class Connective { and_, or_ };

/// An antecedent: a proposition, or a connective joining two or more conditions, left to right:
/// "a and b and c" is one `and` of three operands, the same as (a and b) and c (the connectives
/// are left-associative); "a and (b and c)" keeps its group as the second operand. Joining onto a
/// condition of the same connective appends to it, so long chains stay flat.
class Condition {
 public:
  Condition() = default;  ///< "input 0 is term 0"
  Condition(Proposition p) : proposition_(std::move(p)) {}  // NOLINT(google-explicit-constructor)

  /// "input `variable` is [hedges] `term`" (term = no_term with a last hedge `any`).
  static Condition is(std::size_t variable, std::size_t term, std::vector<Hedge> hedges = {}) {
    return Condition(Proposition{variable, term, std::move(hedges), false});
  }
  /// "output `variable` is [hedges] `term`": the activation the output's term has received so far.
  static Condition output_is(std::size_t variable, std::size_t term, std::vector<Hedge> hedges = {}) {
    return Condition(Proposition{variable, term, std::move(hedges), true});
  }
  static Condition join(Connective c, Condition left, Condition right) {
    if (!left.is_proposition() && left.connective_ == c) {
      left.operands_.push_back(std::move(right));
      return left;
    }
    Condition out;
    out.connective_ = c;
    out.operands_.reserve(2);
    out.operands_.push_back(std::move(left));
    out.operands_.push_back(std::move(right));
    return out;
  }
  static Condition and_(Condition left, Condition right) {
    return join(Connective::and_, std::move(left), std::move(right));
  }
  static Condition or_(Condition left, Condition right) {
    return join(Connective::or_, std::move(left), std::move(right));
  }
  friend Condition operator&&(Condition left, Condition right) {
    return join(Connective::and_, std::move(left), std::move(right));
  }
  friend Condition operator||(Condition left, Condition right) {
    return join(Connective::or_, std::move(left), std::move(right));
  }

  bool is_proposition() const noexcept { return operands_.empty(); }
  /// The proposition (meaningful when is_proposition()).
  const Proposition& proposition() const noexcept { return proposition_; }
  Proposition& proposition() noexcept { return proposition_; }
  /// The connective (meaningful when !is_proposition()).
  Connective connective() const noexcept { return connective_; }
  /// The operands, joined left to right by connective() (two or more; none for a proposition).
  const std::vector<Condition>& operands() const noexcept { return operands_; }

  /// Calls f(proposition) for each proposition, left to right.
  template <class F>
  void for_each(F&& f) const {
    if (is_proposition()) {
      f(proposition_);
      return;
    }
    for (const Condition& c : operands_) c.for_each(f);
  }
  template <class F>
  void for_each(F&& f) {
    if (is_proposition()) {
      f(proposition_);
      return;
    }
    for (Condition& c : operands_) c.for_each(f);
  }
  /// True when the connective `c` joins some of the condition's operands.
  bool uses(Connective c) const noexcept {
    if (is_proposition()) return false;
    if (connective_ == c) return true;
    for (const Condition& o : operands_)
      if (o.uses(c)) return true;
    return false;
  }
  /// The number of propositions.
  std::size_t size() const noexcept {
    if (is_proposition()) return 1;
    std::size_t n = 0;
    for (const Condition& o : operands_) n += o.size();
    return n;
  }

  bool operator==(const Condition&) const = default;

 private:
  Proposition proposition_{};
  Connective connective_ = Connective::and_;
  std::vector<Condition> operands_{};  ///< empty (a proposition), or two or more
};

/// "output is [hedge...] term". Hedges reshape the output term (Zadeh's reading, as Octave's
/// toolkit): "kp is very PM" uses μ_PM(z)² as the consequent set.
struct Conclusion {
  std::size_t variable = 0;  ///< index into the engine's outputs
  std::size_t term = 0;      ///< index into that output's terms
  std::vector<Hedge> hedges{};

  bool operator==(const Conclusion&) const = default;
};

struct Rule {
  Condition antecedent{};
  std::vector<Conclusion> consequent;
  double weight = 1.0;           ///< in [0, 1]; multiplies the antecedent's degree
  std::size_t block = 0;         ///< index of its rule block (EngineSpec::blocks; 0 if there are none)
  SourceLocation where{};        ///< the rule's position in its file (for diagnostics)
  std::string text{};            ///< the rule as written (for explain and check)

  bool operator==(const Rule&) const = default;
};

}  // namespace fuzzy
