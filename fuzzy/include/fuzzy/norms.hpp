#pragma once
/// \file norms.hpp
/// T-norms (conjunction, implication) and s-norms (disjunction, aggregation), as enums applied
/// pairwise. Formulas follow fuzzylite 6.0 and are listed in docs/operators.md.
///
///     fuzzy::apply(fuzzy::TNorm::product, 0.5, 0.4);            // 0.2
///     fuzzy::apply(fuzzy::SNorm::probabilistic_sum, 0.5, 0.4);  // 0.7
#include <string_view>

namespace fuzzy {

enum class TNorm {
  minimum,             ///< min(a, b)                  (Mamdani implication)
  product,             ///< a·b                        (Larsen implication)
  bounded_difference,  ///< max(0, a + b − 1)          (Łukasiewicz)
  drastic,             ///< b if a = 1, a if b = 1, else 0
  einstein,            ///< a·b / (2 − (a + b − a·b))
  hamacher,            ///< a·b / (a + b − a·b), 0 when a = b = 0
  nilpotent_minimum,   ///< min(a, b) if a + b > 1, else 0
};

enum class SNorm {
  maximum,             ///< max(a, b)
  probabilistic_sum,   ///< a + b − a·b
  bounded_sum,         ///< min(1, a + b)
  drastic,             ///< b if a = 0, a if b = 0, else 1
  einstein,            ///< (a + b) / (1 + a·b)
  hamacher,            ///< (a + b − 2ab) / (1 − ab), 1 when a = b = 1
  nilpotent_maximum,   ///< max(a, b) if a + b < 1, else 1
  normalized_sum,      ///< (a + b) / max(1, a + b)
  unbounded_sum,       ///< a + b (may exceed 1; Octave's "sum")
};

double apply(TNorm t, double a, double b) noexcept;
double apply(SNorm s, double a, double b) noexcept;

/// Names: the snake_case enumerator names above, plus common aliases ("min", "prod", "max",
/// "probor", "sum" = unbounded_sum, "bsum" ...). @throws fuzzy::Error with a suggestion.
TNorm parse_tnorm(std::string_view name);
SNorm parse_snorm(std::string_view name);
std::string_view name(TNorm t) noexcept;
std::string_view name(SNorm s) noexcept;

}  // namespace fuzzy
