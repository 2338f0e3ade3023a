#pragma once
/// \file norms.hpp
/// T-norms (conjunction, implication) and s-norms (disjunction, aggregation), as enums applied
/// pairwise. Formulas follow fuzzylite 6.0 and are listed in docs/operators.md.
///
///     fuzzy::apply(fuzzy::TNorm::product, 0.5, 0.4);            // 0.2
///     fuzzy::apply(fuzzy::SNorm::probabilistic_sum, 0.5, 0.4);  // 0.7
#include <algorithm>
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

inline double apply(TNorm t, double a, double b) noexcept {
  switch (t) {
    case TNorm::minimum: return std::min(a, b);
    case TNorm::product: return a * b;
    case TNorm::bounded_difference: return std::max(0.0, a + b - 1.0);
    case TNorm::drastic:
      if (std::max(a, b) == 1.0) return std::min(a, b);
      return 0.0;
    case TNorm::einstein: return (a * b) / (2.0 - (a + b - a * b));
    case TNorm::hamacher:
      if (a + b == 0.0) return 0.0;
      return (a * b) / (a + b - a * b);
    case TNorm::nilpotent_minimum:
      if (a + b > 1.0) return std::min(a, b);
      return 0.0;
  }
  return std::min(a, b);
}

/// A term's membership `mu` implied by a rule's degree: apply(t, mu, degree), except that
/// Einstein's formula, a t-norm on [0, 1] with a pole beyond it (a + b − a·b = 2), takes a degree
/// above 1 (from unbounded_sum) as 1; fuzzylite gives NaN or negative memberships there.
inline double implicate(TNorm t, double mu, double degree) noexcept {
  if (t == TNorm::einstein && degree > 1.0) degree = 1.0;
  return apply(t, mu, degree);
}

inline double apply(SNorm s, double a, double b) noexcept {
  switch (s) {
    case SNorm::maximum: return std::max(a, b);
    case SNorm::probabilistic_sum: return a + b - a * b;
    case SNorm::bounded_sum: return std::min(1.0, a + b);
    case SNorm::drastic:
      if (std::min(a, b) == 0.0) return std::max(a, b);
      return 1.0;
    case SNorm::einstein: return (a + b) / (1.0 + a * b);
    case SNorm::hamacher:
      if (a * b == 1.0) return 1.0;  // fuzzylite's formula, rounding included
      return (a + b - 2.0 * a * b) / (1.0 - a * b);
    case SNorm::nilpotent_maximum:
      if (a + b < 1.0) return std::max(a, b);
      return 1.0;
    case SNorm::normalized_sum: return (a + b) / std::max(1.0, a + b);
    case SNorm::unbounded_sum: return a + b;
  }
  return std::max(a, b);
}


/// Names: the snake_case enumerator names above, plus common aliases ("min", "prod", "max",
/// "probor", "sum" = unbounded_sum, "bsum" ...). @throws fuzzy::Error with a suggestion.
TNorm parse_tnorm(std::string_view name);
SNorm parse_snorm(std::string_view name);
std::string_view name(TNorm t) noexcept;
std::string_view name(SNorm s) noexcept;

}  // namespace fuzzy
