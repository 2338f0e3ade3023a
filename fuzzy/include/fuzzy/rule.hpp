#pragma once
/// \file rule.hpp
/// A rule: an antecedent (propositions joined by and/or, in postfix form), a consequent (one or
/// more conclusions "output is term") and a weight. Rules are built by the rule parser
/// (fuzzy/rule_parser.hpp) or in code, and resolved against the engine's variables by index.
///
///     // if e is NB and de is not Z then kp is PM with 0.8
///     Rule r;
///     r.antecedent = {Step::prop({0, 0}), Step::prop({1, 2, {Hedge::not_}}), Step::op(Connective::and_)};
///     r.consequent = {{0, 2}};
///     r.weight = 0.8;
#include <cstddef>
#include <limits>
#include <string>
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
};

enum class Connective { and_, or_ };

/// One step of a postfix antecedent program: push a proposition's degree, or pop two and combine.
struct Step {
  enum class Kind { proposition, connective } kind = Kind::proposition;
  Proposition proposition{};
  Connective connective = Connective::and_;

  static Step prop(Proposition p) { return Step{Kind::proposition, std::move(p), Connective::and_}; }
  static Step op(Connective c) { return Step{Kind::connective, {}, c}; }
};

/// "output is [hedge...] term". Hedges reshape the output term (Zadeh's reading, as Octave's
/// toolkit): "kp is very PM" uses μ_PM(z)² as the consequent set.
struct Conclusion {
  std::size_t variable = 0;  ///< index into the engine's outputs
  std::size_t term = 0;      ///< index into that output's terms
  std::vector<Hedge> hedges{};
};

struct Rule {
  std::vector<Step> antecedent;  ///< postfix; non-empty and well formed (validated by Engine)
  std::vector<Conclusion> consequent;
  double weight = 1.0;           ///< in [0, 1]; multiplies the antecedent's degree
  std::size_t block = 0;         ///< index of its rule block (EngineSpec::blocks; 0 if there are none)
  SourceLocation where{};        ///< the rule's position in its file (for diagnostics)
  std::string text{};            ///< the rule as written (for explain and check)
};

}  // namespace fuzzy
