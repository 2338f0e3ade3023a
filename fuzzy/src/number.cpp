#include "fuzzy/number.hpp"

#include <charconv>
#include <cmath>

namespace fuzzy {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];  // the longest shortest-round-trip double is 24 characters
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

}  // namespace fuzzy
