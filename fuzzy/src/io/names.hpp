#pragma once
// Private to the library: the names of the norms and defuzzifiers in each format, one row per
// operator (adding an operator is one row here). Columns: our name (fuzzy::name, the description
// files), fuzzylite's class name (.fll, and read in .fcl), the .fis name (MATLAB/Octave) and the
// FCL code (IEC 61131-7; a fuzzylite class name where the standard has none). An empty name: the
// format has none (never matched when reading; the writer refuses).
#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/norms.hpp"
#include "../text.hpp"

namespace fuzzy::names {

template <class E>
struct Row {
  E value;
  std::string_view ours, fll, fis, fcl;
};
template <class E>
using Column = std::string_view Row<E>::*;

inline constexpr Row<TNorm> tnorms[] = {
    {TNorm::minimum, "minimum", "Minimum", "min", "MIN"},
    {TNorm::product, "product", "AlgebraicProduct", "prod", "PROD"},
    {TNorm::bounded_difference, "bounded_difference", "BoundedDifference", "bounded_difference", "BDIF"},
    {TNorm::drastic, "drastic", "DrasticProduct", "drastic_product", "DPROD"},
    {TNorm::einstein, "einstein", "EinsteinProduct", "einstein_product", "EPROD"},
    {TNorm::hamacher, "hamacher", "HamacherProduct", "hamacher_product", "HPROD"},
    {TNorm::nilpotent_minimum, "nilpotent_minimum", "NilpotentMinimum", "nilpotent_minimum", "NMIN"},
};

inline constexpr Row<SNorm> snorms[] = {
    {SNorm::maximum, "maximum", "Maximum", "max", "MAX"},
    {SNorm::probabilistic_sum, "probabilistic_sum", "AlgebraicSum", "probor", "ASUM"},
    {SNorm::bounded_sum, "bounded_sum", "BoundedSum", "bounded_sum", "BSUM"},
    {SNorm::drastic, "drastic", "DrasticSum", "drastic_sum", "DSUM"},
    {SNorm::einstein, "einstein", "EinsteinSum", "einstein_sum", "ESUM"},
    {SNorm::hamacher, "hamacher", "HamacherSum", "hamacher_sum", "HSUM"},
    {SNorm::nilpotent_maximum, "nilpotent_maximum", "NilpotentMaximum", "nilpotent_maximum", "NMAX"},
    {SNorm::normalized_sum, "normalized_sum", "NormalizedSum", "normalized_sum", "NSUM"},
    {SNorm::unbounded_sum, "unbounded_sum", "UnboundedSum", "sum", "UnboundedSum"},
};

inline constexpr Row<Defuzzifier> defuzzifiers[] = {
    {Defuzzifier::centroid, "centroid", "Centroid", "centroid", "COG"},
    {Defuzzifier::bisector, "bisector", "Bisector", "bisector", "COA"},
    {Defuzzifier::mean_of_maximum, "mean_of_maximum", "MeanOfMaximum", "mom", "MM"},
    {Defuzzifier::smallest_of_maximum, "smallest_of_maximum", "SmallestOfMaximum", "som", "LM"},
    {Defuzzifier::largest_of_maximum, "largest_of_maximum", "LargestOfMaximum", "lom", "RM"},
    {Defuzzifier::weighted_average, "weighted_average", "WeightedAverage", "wtaver", "COGS"},
    {Defuzzifier::weighted_sum, "weighted_sum", "WeightedSum", "wtsum", "COGSS"},
    {Defuzzifier::weighted_average_custom, "weighted_average_custom", "WeightedAverageCustom", "", ""},
    {Defuzzifier::weighted_sum_custom, "weighted_sum_custom", "WeightedSumCustom", "", ""},
};

/// The .fis names Octave's toolkit adds for the same norms (read, never written).
inline constexpr std::pair<std::string_view, TNorm> fis_tnorm_aliases[] = {{"algebraic_product", TNorm::product}};
inline constexpr std::pair<std::string_view, SNorm> fis_snorm_aliases[] = {{"algebraic_sum", SNorm::probabilistic_sum}};

/// The name of `value` in `column`.
template <class E, std::size_t N>
constexpr std::string_view name_of(const Row<E> (&table)[N], Column<E> column, E value) noexcept {
  for (const Row<E>& r : table)
    if (r.value == value) return r.*column;
  return table[0].*column;
}

/// The operator named `name` in `column` (compared with `equal`).
template <class E, std::size_t N, class Equal>
std::optional<E> find(const Row<E> (&table)[N], Column<E> column, std::string_view name, Equal equal) {
  for (const Row<E>& r : table)
    if (!(r.*column).empty() && equal(r.*column, name)) return r.value;
  return std::nullopt;
}
template <class E, std::size_t N>
std::optional<E> find(const Row<E> (&table)[N], Column<E> column, std::string_view name) {
  return find(table, column, name, [](std::string_view a, std::string_view b) { return a == b; });
}

/// The distinct names of `column`, in table order (for suggestions).
template <class E, std::size_t N>
std::vector<std::string> list(const Row<E> (&table)[N], Column<E> column) {
  std::vector<std::string> out;
  for (const Row<E>& r : table) {
    const std::string n(r.*column);
    if (n.empty()) continue;
    bool seen = false;
    for (const std::string& o : out) seen = seen || o == n;
    if (!seen) out.push_back(n);
  }
  return out;
}

/// The operator called `name` (case-insensitive) in `aliases` or in `rows` (ours, fuzzylite's class
/// name, the .fis name), so an operator with a row needs no alias. @throws fuzzy::Error "unknown
/// WHAT 'name'" with a suggestion from the aliases and our names.
template <class E, std::size_t N, std::size_t M>
E parse(std::string_view what, std::string_view name, const std::array<std::pair<std::string_view, E>, N>& aliases,
        const Row<E> (&rows)[M]) {
  const std::string low = detail::lowercase(name);
  for (const auto& [n, e] : aliases) {
    if (n == low) return e;
  }
  for (const Row<E>& r : rows) {
    if (low == r.ours || detail::iequal(name, r.fll) || (!r.fis.empty() && low == r.fis)) return r.value;
  }
  std::vector<std::string> known;
  known.reserve(N + M);
  for (const auto& [n, e] : aliases) known.emplace_back(n);
  for (const Row<E>& r : rows) {
    if (std::find(known.begin(), known.end(), r.ours) == known.end()) known.emplace_back(r.ours);
  }
  throw Error("unknown " + std::string(what) + " '" + std::string(name) + "'" + suggest(name, known));
}

}  // namespace fuzzy::names
