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
#include <string_view>

namespace fuzzy {

enum class Hedge { not_, very, somewhat, extremely, seldom, any };

double apply(Hedge h, double mu) noexcept;
/// Parses a hedge keyword; returns false if `word` is not one.
bool parse_hedge(std::string_view word, Hedge& out) noexcept;
std::string_view name(Hedge h) noexcept;

}  // namespace fuzzy
