#pragma once
/// \file variable.hpp
/// Linguistic variables: a name, a range and named terms.
///
///     fuzzy::InputVariable e{"e", -1.0, 1.0, {{"NB", fuzzy::Triangle{-1.5, -1, -0.5}}, ...}};
///     fuzzy::validate(e);   // throws on an empty range, duplicate terms, bad names
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"

namespace fuzzy {

/// A named membership function.
struct Term {
  std::string name;
  Membership mf;
  SourceLocation where{};  ///< where it was defined (for diagnostics); may be empty
};

struct InputVariable {
  std::string name;
  double min = 0.0;  ///< lower end of the range
  double max = 1.0;  ///< upper end of the range (min < max)
  std::vector<Term> terms;
  SourceLocation where{};

  /// Index of the term called `term`, or nullopt.
  std::optional<std::size_t> find_term(std::string_view term) const noexcept;
};

struct OutputVariable {
  std::string name;
  double min = 0.0;
  double max = 1.0;
  std::vector<Term> terms;
  Defuzzifier defuzzifier = Defuzzifier::centroid;
  /// Returned when no rule fires. Unset means the midpoint of the range; NaN only if set to NaN.
  std::optional<double> default_value{};
  SourceLocation where{};

  std::optional<std::size_t> find_term(std::string_view term) const noexcept;
  /// The value returned when no rule fires.
  double fallback() const noexcept {
    return default_value ? *default_value : 0.5 * (min + max);
  }
};

/// @throws fuzzy::Error: empty or inverted or non-finite range, no terms, duplicate term names,
/// invalid identifiers. Errors point at the term's or variable's `where` when set.
void validate(const InputVariable& v);
void validate(const OutputVariable& v);

/// True when `s` is a valid variable or term name: a letter or '_' followed by letters, digits, '_'.
bool is_identifier(std::string_view s) noexcept;

}  // namespace fuzzy
