#pragma once
/// \file hedge.hpp
/// Linguistic hedges, applied to a membership degree. Semantics (docs/rule-language.md, "Hedges"):
///
/// | hedge     | h(μ)                                         |
/// |-----------|----------------------------------------------|
/// | not       | 1 − μ                                        |
/// | very      | μ²                                           |
/// | somewhat  | √μ                                           |
/// | extremely | 2μ² for μ ≤ 0.5, else 1 − 2(1 − μ)² (fuzzylite's S-curve) |
/// | seldom    | √(μ/2) for μ ≤ 0.5, else 1 − √((1 − μ)/2)    |
/// | any       | 1 (the proposition always holds; no term)    |
///
/// Hedges written before a term apply right to left: "not very PS" is not(very(μ_PS)).
#include <cmath>
#include <string_view>

namespace fuzzy {

enum class Hedge { not_, very, somewhat, extremely, seldom, any };

inline double apply(Hedge h, double mu) noexcept {
  switch (h) {
    case Hedge::not_: return 1.0 - mu;
    case Hedge::very: return mu * mu;
    case Hedge::somewhat: return std::sqrt(mu);
    case Hedge::extremely:
      return mu <= 0.5 ? 2.0 * mu * mu : 1.0 - 2.0 * (1.0 - mu) * (1.0 - mu);
    case Hedge::seldom:
      return mu <= 0.5 ? std::sqrt(0.5 * mu) : 1.0 - std::sqrt(0.5 * (1.0 - mu));
    case Hedge::any: return 1.0;
  }
  return mu;
}

/// Parses a hedge keyword; returns false if `word` is not one.
bool parse_hedge(std::string_view word, Hedge& out) noexcept;
std::string_view name(Hedge h) noexcept;

}  // namespace fuzzy
