#pragma once
/// \file defuzzifier.hpp
/// Defuzzifiers and how the aggregated output set is integrated.
///
/// The default integration is exact: where every output term is piecewise linear and the operators
/// keep the aggregated set piecewise polynomial (min or product implication; max, sum, bounded-sum
/// or probabilistic-sum aggregation), the centroid and bisector are computed in closed form;
/// otherwise the set is integrated adaptively (Gauss-Kronrod) to 1e-12 relative.
/// The sampled modes reproduce the peers like for like (docs/defuzzification.md).
#include <string_view>

namespace fuzzy {

enum class Defuzzifier {
  centroid,           ///< ∫ z μ(z) dz / ∫ μ(z) dz
  bisector,           ///< z splitting the area under μ in two halves
  mean_of_maximum,    ///< mean of the set where μ is maximal
  smallest_of_maximum,
  largest_of_maximum,
  weighted_average,   ///< Σ w_i z_i / Σ w_i over fired rules (singleton / Sugeno outputs)
  weighted_sum,       ///< Σ w_i z_i
  /// fuzzylite 6.0's WeightedAverageCustom: the products and sums of weighted_average done by the
  /// output's implication and aggregation, S(I(w_i, z_i)) / S(w_i) (product and unbounded_sum
  /// give weighted_average).
  weighted_average_custom,
  weighted_sum_custom,  ///< fuzzylite 6.0's WeightedSumCustom: S(I(w_i, z_i))
};


/// True for the defuzzifiers of rule outputs (weighted_average, weighted_sum and their custom forms),
/// false for those that integrate an aggregated set.
constexpr bool is_weighted(Defuzzifier d) noexcept {
  return d == Defuzzifier::weighted_average || d == Defuzzifier::weighted_sum ||
         d == Defuzzifier::weighted_average_custom || d == Defuzzifier::weighted_sum_custom;
}

/// How the aggregated set is integrated for centroid, bisector and the maxima.
enum class Integration {
  exact,       ///< closed form (piecewise polynomial) or adaptive to 1e-12 relative
  fuzzylite,   ///< fuzzylite 6.0: midpoint rule x_i = lo + (i + ½)dx, resolution N (default 100),
               ///< its 1e-6 absolute tolerances in comparisons and rule firing
  octave,      ///< Octave fuzzy-logic-toolkit / MATLAB: N samples linspace(lo, hi, N) including
               ///< both ends (default 101), trapezoid rule for the centroid
  jfuzzylogic, ///< jFuzzyLogic: N samples (default 1000) x_i = lo + i(hi - lo)/N, i < N (hi not
               ///< sampled), x accumulated step by step; sums for the centroid
};

/// "centroid", "bisector", "mom"/"mean_of_maximum", "som", "lom", "wtaver"/"weighted_average",
/// "wtsum"/"weighted_sum", "weighted_average_custom", "weighted_sum_custom". @throws fuzzy::Error
/// with a suggestion.
Defuzzifier parse_defuzzifier(std::string_view name);
std::string_view name(Defuzzifier d) noexcept;
/// "exact", "fuzzylite", "octave", "jfuzzylogic". @throws fuzzy::Error.
Integration parse_integration(std::string_view name);
std::string_view name(Integration i) noexcept;

}  // namespace fuzzy
