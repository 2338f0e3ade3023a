// The C spellings of numbers and names shared by the code generator's backends (codegen.hpp).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "codegen.hpp"

namespace fuzzy::detail::codegen {

std::string c_double(double v) {
  if (std::isnan(v)) return "NAN";
  if (std::isinf(v)) return v > 0 ? "HUGE_VAL" : "(-HUGE_VAL)";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  std::string s = buf;
  return v < 0 || std::signbit(v) ? "(" + s + ")" : s;
}

std::string c_float(float v) {
  if (std::isnan(v)) return "NAN";
  if (std::isinf(v)) return v > 0 ? "HUGE_VALF" : "(-HUGE_VALF)";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%af", static_cast<double>(v));
  std::string s = buf;
  return std::signbit(v) ? "(" + s + ")" : s;
}

float float_up(double v) noexcept {
  const auto f = static_cast<float>(v);  // nearest
  return static_cast<double>(f) >= v ? f : std::nextafter(f, HUGE_VALF);
}

float float_down(double v) noexcept {
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) <= v ? f : std::nextafter(f, -HUGE_VALF);
}

std::string c_comment(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto ch = static_cast<unsigned char>(s[i]);
    if (ch == '*' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "* /";
      ++i;
    } else if (ch == '\n' || ch == '\r' || ch == '\t') {
      out += ' ';
    } else if (ch < 0x20 || ch >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", ch);
      out += buf;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out;
}

std::string c_identifier(std::string_view s) {
  std::string out;
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    out += std::isalnum(u) != 0 && u < 0x80 ? ch : '_';
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0])) != 0) out.insert(out.begin(), '_');
  return out;
}

}  // namespace fuzzy::detail::codegen
