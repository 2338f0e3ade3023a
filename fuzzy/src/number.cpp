#include "fuzzy/number.hpp"

#include <charconv>
#include <cmath>

#include "io/lex.hpp"

namespace fuzzy {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];  // the longest shortest-round-trip double is 24 characters
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

NumberText read_number(std::string_view s, double& out) noexcept {
  double v = 0.0;
  switch (lex::number(s, v)) {
    case lex::Number::ok:
      out = v;
      return NumberText::ok;
    case lex::Number::out_of_range: return NumberText::out_of_range;
    case lex::Number::invalid: break;
  }
  return NumberText::invalid;
}

}  // namespace fuzzy
