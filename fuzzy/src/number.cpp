#include "fuzzy/number.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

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

std::string out_of_range_reason(std::string_view text) {
  // strtod saturates an overflow at ±HUGE_VAL and an underflow at (or near) 0
  const double near = std::strtod(std::string(text).c_str(), nullptr);
  return std::fabs(near) > 1.0 ? "its magnitude is above 1.8e308" : "its magnitude is below 4.9e-324 and it is not 0";
}

std::string out_of_range_message(std::string_view text) {
  return "'" + std::string(text) + "' is out of range for a double (" + out_of_range_reason(text) + ")";
}

}  // namespace fuzzy
