/// \file error.cpp
/// fuzzy::Error, compiler-style diagnostics and "did you mean" suggestions.
#include "fuzzy/error.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>
#include "text.hpp"

namespace fuzzy {

namespace {

using detail::iequal;
using detail::lower;

/// Case-insensitive optimal string alignment distance (Damerau-Levenshtein restricted to
/// adjacent transpositions that are not edited again).
std::size_t osa_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::size_t> two_back(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      std::size_t d = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d = std::min(d, two_back[j - 2] + 1);
      current[j] = d;
    }
    std::swap(two_back, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

/// The caret line: the line's prefix up to the column with tabs kept (so the caret lines up in a
/// terminal), UTF-8 continuation bytes dropped and every other character turned into a space.
std::string caret_line(std::string_view line, int column) {
  std::string out;
  const std::size_t limit = std::min(static_cast<std::size_t>(column - 1), line.size() + 1);
  for (std::size_t i = 0; i < limit; ++i) {
    const char c = i < line.size() ? line[i] : ' ';
    if (c == '\t')
      out += '\t';
    else if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U)
      out += ' ';
  }
  out += '^';
  return out;
}

}  // namespace

Error::Error(std::string message)
    : std::runtime_error("error: " + message), message_(std::move(message)) {}

Error::Error(std::string message, SourceLocation where)
    : std::runtime_error(format_diagnostic("error", message, where)),
      message_(std::move(message)),
      where_(std::move(where)) {}

Error Error::at(const SourceLocation& where) const {
  if (where_) return *this;
  return Error(message_, where);
}

std::string format_diagnostic(std::string_view severity, std::string_view message,
                              const SourceLocation& where) {
  std::string out;
  if (!where.file.empty()) out += where.file;
  if (where.line > 0) {
    if (!out.empty()) out += ':';
    out += std::to_string(where.line);
    if (where.column > 0) out += ':' + std::to_string(where.column);
  }
  if (!out.empty()) out += ": ";
  out += severity;
  out += ": ";
  out += message;

  // Only the first physical line of line_text, without a trailing carriage return.
  std::string_view line = where.line_text;
  if (const auto nl = line.find('\n'); nl != std::string_view::npos) line = line.substr(0, nl);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (!line.empty()) {
    out += "\n    ";
    out += line;
    if (where.column > 0) {
      out += "\n    ";
      out += caret_line(line, where.column);
    }
  }
  return out;
}

std::string nearest_name(std::string_view name, std::span<const std::string> known) {
  if (name.empty()) return "";
  const std::size_t allowed = std::max<std::size_t>(1, name.size() / 3);
  const std::string* best = nullptr;
  std::size_t best_distance = 0;
  for (const std::string& candidate : known) {
    if (candidate.empty()) continue;
    const std::size_t d = iequal(name, candidate) ? 0 : osa_distance(name, candidate);
    if (d > allowed) continue;
    if (best == nullptr || d < best_distance) {
      best = &candidate;
      best_distance = d;
    }
  }
  return best != nullptr ? *best : std::string{};
}

std::string suggest(std::string_view name, std::span<const std::string> known) {
  if (known.empty()) return "";
  if (std::string near = nearest_name(name, known); !near.empty())
    return " (did you mean '" + near + "'?)";
  constexpr std::size_t max_listed = 20;
  std::string out = " (known: ";
  for (std::size_t i = 0; i < known.size() && i < max_listed; ++i) {
    if (i > 0) out += ", ";
    out += known[i];
  }
  if (known.size() > max_listed) out += ", ...";
  out += ')';
  return out;
}

}  // namespace fuzzy
