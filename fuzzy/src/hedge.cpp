#include "fuzzy/hedge.hpp"

#include <cctype>
#include <cmath>
#include <string>

namespace fuzzy {

double apply(Hedge h, double mu) noexcept {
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

bool parse_hedge(std::string_view word, Hedge& out) noexcept {
  std::string w;
  for (char ch : word) w.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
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
  switch (h) {
    case Hedge::not_: return "not";
    case Hedge::very: return "very";
    case Hedge::somewhat: return "somewhat";
    case Hedge::extremely: return "extremely";
    case Hedge::seldom: return "seldom";
    case Hedge::any: return "any";
  }
  return "not";
}

}  // namespace fuzzy
