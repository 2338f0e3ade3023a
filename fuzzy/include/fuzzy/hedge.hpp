#pragma once
/// \file hedge.hpp
/// Linguistic hedges, applied to a membership degree. Semantics (docs/rule-language.md, "Hedges"):
///
/// | hedge      | h(μ)                                         |
/// |------------|----------------------------------------------|
/// | not        | 1 − μ                                        |
/// | very       | μ²                                           |
/// | somewhat   | √μ                                           |
/// | extremely  | 2μ² for μ ≤ 0.5, else 1 − 2(1 − μ)² (fuzzylite's S-curve) |
/// | seldom     | √(μ/2) for μ ≤ 0.5, else 1 − √((1 − μ)/2)    |
/// | any        | 1 (the proposition always holds; no term)    |
/// | power(e)   | μ^e, e > 0 (MATLAB/Octave .fis hedges: .05 → μ^0.5, .2 → μ², .3 → μ³, .dd → μ^(dd/10)) |
///
/// Hedges written before a term apply right to left: "not very PS" is not(very(μ_PS)).
///
///     fuzzy::Hedge h = fuzzy::Hedge::very;          // the keyword hedges convert implicitly
///     fuzzy::Hedge p = fuzzy::Hedge::power(3.0);    // μ³ (the toolkit's "extremely")
#include <cmath>
#include <string>
#include <string_view>

namespace fuzzy {

class Hedge {
 public:
  /// The kind; `Hedge::very` etc. name a kind and convert to a Hedge.
  enum Kind : unsigned char { not_, very, somewhat, extremely, seldom, any, pow_ };

  constexpr Hedge(Kind k = not_) noexcept : kind_(k) {}  // NOLINT(google-explicit-constructor)
  /// μ^e. e must be finite and > 0 (validated by the engine; parse_hedge_power checks it).
  static constexpr Hedge power(double e) noexcept {
    Hedge h(pow_);
    h.exponent_ = e;
    return h;
  }

  constexpr Kind kind() const noexcept { return kind_; }
  /// The exponent of a power hedge (1 for the others).
  constexpr double exponent() const noexcept { return exponent_; }

  friend constexpr bool operator==(Hedge a, Hedge b) noexcept {
    return a.kind_ == b.kind_ && (a.kind_ != pow_ || a.exponent_ == b.exponent_);
  }

 private:
  Kind kind_ = not_;
  double exponent_ = 1.0;
};

inline double apply(Hedge h, double mu) noexcept {
  switch (h.kind()) {
    case Hedge::not_: return 1.0 - mu;
    case Hedge::very: return mu * mu;
    case Hedge::somewhat: return std::sqrt(mu);
    case Hedge::extremely:
      return mu <= 0.5 ? 2.0 * mu * mu : 1.0 - 2.0 * (1.0 - mu) * (1.0 - mu);
    case Hedge::seldom:
      return mu <= 0.5 ? std::sqrt(0.5 * mu) : 1.0 - std::sqrt(0.5 * (1.0 - mu));
    case Hedge::any: return 1.0;
    case Hedge::pow_: return std::pow(mu, h.exponent());
  }
  return mu;
}

/// The inverse of a hedge on [0, 1] (not: itself; any: 1). Used where a hedge on a Sugeno
/// conclusion acts on the rule's degree (the toolkit's w^(1/e), see ConclusionHedges).
double apply_inverse(Hedge h, double w) noexcept;

/// Parses a hedge keyword (not, very, somewhat, extremely, seldom, any); returns false if `word`
/// is not one. Power hedges are written `power(e)` in the rule language (the parser reads them).
bool parse_hedge(std::string_view word, Hedge& out) noexcept;
/// The keyword, or "power" for a power hedge.
std::string_view name(Hedge h) noexcept;
/// As written in the rule language: the keyword, or "power(e)" with e to the last bit.
std::string to_string(Hedge h);

}  // namespace fuzzy
