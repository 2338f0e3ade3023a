#include "fuzzy/hedge.hpp"

#include "fuzzy/number.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "text.hpp"

namespace fuzzy {

bool parse_hedge(std::string_view word, Hedge& out) noexcept {
  const std::string w = detail::lowercase(word);
  if (w == "not") out = Hedge::not_;
  else if (w == "very") out = Hedge::very;
  else if (w == "somewhat") out = Hedge::somewhat;
  else if (w == "extremely") out = Hedge::extremely;
  else if (w == "seldom") out = Hedge::seldom;
  else if (w == "any") out = Hedge::any;
  else return false;
  return true;
}

std::string_view name(Hedge h) noexcept {
  switch (h.kind()) {
    case Hedge::not_: return "not";
    case Hedge::very: return "very";
    case Hedge::somewhat: return "somewhat";
    case Hedge::extremely: return "extremely";
    case Hedge::seldom: return "seldom";
    case Hedge::any: return "any";
    case Hedge::pow_: return "power";
  }
  return "not";
}

std::string to_string(Hedge h) {
  if (h.kind() != Hedge::pow_) return std::string(name(h));
  return "power(" + format_number(h.exponent()) + ")";
}

double apply_inverse(Hedge h, double w) noexcept {
  switch (h.kind()) {
    case Hedge::not_: return 1.0 - w;
    case Hedge::very: return std::sqrt(w);
    case Hedge::somewhat: return w * w;
    case Hedge::extremely:  // inverse of the S-curve
      return w <= 0.5 ? std::sqrt(0.5 * w) : 1.0 - std::sqrt(0.5 * (1.0 - w));
    case Hedge::seldom:     // inverse of seldom is the S-curve
      return w <= 0.5 ? 2.0 * w * w : 1.0 - 2.0 * (1.0 - w) * (1.0 - w);
    case Hedge::any: return 1.0;
    case Hedge::pow_: return std::pow(w, 1.0 / h.exponent());
  }
  return w;
}

}  // namespace fuzzy
