#include "lex.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "../text.hpp"
#include "fuzzy/engine.hpp"

namespace fuzzy::lex {

void refuse_fuzzylite_weighted_terms(const EngineSpec& spec, const std::string& format) {
  for (const OutputVariable& o : spec.outputs) {
    if (o.weighted_terms == WeightedTerms::invert) continue;
    throw Error("cannot write " + format + ": output '" + o.display_name() + "' reads " +
                (o.weighted_terms == WeightedTerms::degree ? "its terms" : "its non-monotonic terms") +
                " as fuzzylite 6.0 does (z = μ(w) at the rule's degree), which " + format +
                " cannot express");
  }
}

std::vector<Word> split_words(std::string_view s) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i >= s.size()) break;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    out.push_back({s.substr(start, i - start), start});
  }
  return out;
}

std::string join_words(const std::vector<Word>& words) {
  std::string out;
  for (const Word& w : words) {
    if (!out.empty()) out += ' ';
    out += w.text;
  }
  return out;
}

std::pair<std::size_t, std::size_t> trimmed(std::string_view s) noexcept {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return {b, e};
}

std::string_view trim(std::string_view s) noexcept {
  const auto [b, e] = trimmed(s);
  return s.substr(b, e - b);
}

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(start, end - start));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    if (end == text.size()) break;
    start = end + 1;
  }
  if (!lines.empty() && lines.front().rfind("\xEF\xBB\xBF", 0) == 0) lines.front().erase(0, 3);
  return lines;
}

std::size_t comment_start(std::string_view line, std::size_t from) noexcept {
  for (std::size_t j = from; j < line.size(); ++j) {
    if ((line[j] == ';' || line[j] == '#') && (j == from || is_space(line[j - 1]))) return j;
  }
  return line.size();
}

Number decimal(std::string_view s, double& out) noexcept {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return Number::invalid;
  const char* last = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), last, out, std::chars_format::general);
  if (ptr != last) return Number::invalid;
  if (ec == std::errc::result_out_of_range) return Number::out_of_range;
  return ec == std::errc() && std::isfinite(out) ? Number::ok : Number::invalid;
}

bool special_number(std::string_view s, double& out) noexcept {
  if (s.size() > 9) return false;
  char low[10] = {};
  for (std::size_t i = 0; i < s.size(); ++i) low[i] = detail::lower(s[i]);
  const std::string_view w(low, s.size());
  const bool negative = !w.empty() && w.front() == '-';
  const std::string_view body = !w.empty() && (w.front() == '-' || w.front() == '+') ? w.substr(1) : w;
  if (body == "nan") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (body == "inf" || body == "infinity") {
    out = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return true;
  }
  return false;
}

}  // namespace fuzzy::lex
