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
#include "fuzzy/norms.hpp"

namespace fuzzy {

/// What to do with an input outside its variable's range.
enum class OutOfRange {
  clamp,        ///< use the nearest end of the range (default; fuzzylite's `lock-range: true`)
  extrapolate,  ///< evaluate the membership functions where the input is (fuzzylite's default)
  error,        ///< evaluate() reports Status::out_of_range and writes NaN outputs (Octave's)
};
OutOfRange parse_out_of_range(std::string_view name);  ///< "clamp", "extrapolate", "error"
std::string_view name(OutOfRange o) noexcept;

/// A named membership function.
struct Term {
  std::string name;
  Membership mf;
  SourceLocation where{};  ///< where it was defined (for diagnostics); may be empty
  std::string label{};     ///< as InputVariable::label (a .fis `About-Five` is `name` About__Five)
  const std::string& display_name() const noexcept { return label.empty() ? name : label; }
  bool operator==(const Term&) const = default;
};

struct InputVariable {
  std::string name;
  double min = 0.0;  ///< lower end of the range
  double max = 1.0;  ///< upper end of the range (min < max)
  std::vector<Term> terms;
  SourceLocation where{};
  /// Overrides the engine's out_of_range for this input (unset: the engine's).
  std::optional<OutOfRange> out_of_range{};
  /// The name as the source file spells it when that is not an identifier (a .fis `LDL-Level` is
  /// `name` LDL__Level); empty when it is `name`. Users see display_name() (docs/cli.md).
  std::string label{};

  /// Index of the term called `term`, or nullopt.
  std::optional<std::size_t> find_term(std::string_view term) const noexcept;
  /// The name users see: `label`, or `name` when there is none.
  const std::string& display_name() const noexcept { return label.empty() ? name : label; }
  /// Whether `s` names this variable: its name or its label.
  bool is_called(std::string_view s) const noexcept { return s == name || (!label.empty() && s == label); }
  bool operator==(const InputVariable&) const = default;
};

/// How a weighted_average / weighted_sum output reads a term that is not constant, linear or
/// function (docs/formats.md "Checks beyond fuzzylite's importer").
enum class WeightedTerms {
  invert,            ///< monotonic terms only, inverted at the rule's degree (Tsukamoto); others refused
  invert_or_degree,  ///< fuzzylite 6.0's Tsukamoto/Automatic: monotonic inverted, any other z = μ(w)
  degree,            ///< fuzzylite 6.0's TakagiSugeno: every such term gives z = μ(w)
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
  /// Overrides the engine's aggregation for this output (unset: the engine's). fuzzylite and
  /// FCL set it per output.
  std::optional<SNorm> aggregation{};
  /// Samples for the sampled integration modes (fuzzylite's `Centroid 200`); 0: the engine's.
  int resolution = 0;
  /// When no rule fires, return the last value this workspace computed for it instead of the
  /// default (fuzzylite's `lock-previous`; makes the workspace carry state between calls).
  bool lock_previous = false;
  /// Clamp the defuzzified value to [min, max] (fuzzylite's `lock-range`).
  bool lock_range = false;
  std::string label{};  ///< as InputVariable::label
  /// How a weighted output reads its terms other than constant, linear and function; the .fll
  /// reader sets the fuzzylite readings for the files fuzzylite reads that way.
  WeightedTerms weighted_terms = WeightedTerms::invert;

  std::optional<std::size_t> find_term(std::string_view term) const noexcept;
  const std::string& display_name() const noexcept { return label.empty() ? name : label; }
  bool is_called(std::string_view s) const noexcept { return s == name || (!label.empty() && s == label); }
  /// The value returned when no rule fires.
  double fallback() const noexcept {
    return default_value ? *default_value : 0.5 * (min + max);
  }
  bool operator==(const OutputVariable&) const = default;
};

/// @throws fuzzy::Error: empty or inverted or non-finite range, no terms, duplicate term names,
/// invalid identifiers. Errors point at the term's or variable's `where` when set.
void validate(const InputVariable& v);
void validate(const OutputVariable& v);

/// Copies of `vars` with the names of the variables and their terms set to display_name(): to
/// print rules as users know them.
std::vector<InputVariable> displayed(std::vector<InputVariable> vars);
std::vector<OutputVariable> displayed(std::vector<OutputVariable> vars);

/// True when `s` is a valid variable or term name: a letter or '_' followed by letters, digits, '_'.
bool is_identifier(std::string_view s) noexcept;

}  // namespace fuzzy
