#include "fuzzy/hedge.hpp"

#include "fuzzy/number.hpp"

#include <cmath>
#include <string>

#include "text.hpp"

namespace fuzzy {

namespace {

/// The hedge keywords of the rule language (and the .fll, .fcl and description files).
struct Keyword {
  Hedge hedge;
  std::string_view name;
};
constexpr Keyword keywords[] = {
    {Hedge::not_, "not"},           {Hedge::very, "very"},     {Hedge::somewhat, "somewhat"},
    {Hedge::extremely, "extremely"}, {Hedge::seldom, "seldom"}, {Hedge::any, "any"},
};

}  // namespace

bool parse_hedge(std::string_view word, Hedge& out) noexcept {
  for (const Keyword& k : keywords) {
    if (detail::iequal(word, k.name)) {
      out = k.hedge;
      return true;
    }
  }
  return false;
}

std::string_view name(Hedge h) noexcept {
  for (const Keyword& k : keywords)
    if (k.hedge.kind() == h.kind()) return k.name;
  return "power";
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
