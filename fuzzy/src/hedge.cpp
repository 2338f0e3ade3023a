#include "fuzzy/hedge.hpp"

#include <cctype>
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
