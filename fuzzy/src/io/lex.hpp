#pragma once
// Private to fuzzy/src/io: the lexing pieces every reader shares (white space, words, lines,
// inline comments, numbers, positions). Offsets are 0-based; SourceLocation columns 1-based.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/error.hpp"

namespace fuzzy {
struct EngineSpec;
}

namespace fuzzy::lex {

/// For the writers of formats that cannot say how fuzzylite 6.0 reads a term it does not invert
/// in a weighted output (OutputVariable::weighted_terms): a fuzzy::Error naming the first such
/// output, "cannot write <format>: ...". Does nothing when every output uses the default reading.
void refuse_fuzzylite_weighted_terms(const EngineSpec& spec, const std::string& format);

inline bool is_space(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// A word of a text and where it starts in that text (0-based).
struct Word {
  std::string_view text;
  std::size_t offset = 0;
};

/// The blank-separated words of `s`.
std::vector<Word> split_words(std::string_view s);

/// The words joined by single spaces.
std::string join_words(const std::vector<Word>& words);

/// [first, last) of `s` without surrounding white space.
std::pair<std::size_t, std::size_t> trimmed(std::string_view s) noexcept;

/// `s` without surrounding white space.
std::string_view trim(std::string_view s) noexcept;

/// A size as a 1-based column or line number (saturated at INT_MAX).
inline int to_int(std::size_t v) noexcept {
  return v > static_cast<std::size_t>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max()
                                                                       : static_cast<int>(v);
}

/// The lines of `text` without their '\n' or "\r\n"; a UTF-8 byte order mark at the start is dropped.
std::vector<std::string> split_lines(std::string_view text);

/// Where an inline comment starts in `line` at or after `from`: ';' or '#' at `from` or after
/// white space; line.size() when there is none.
std::size_t comment_start(std::string_view line, std::size_t from) noexcept;

inline bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
inline bool is_letter(char c) noexcept { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }

/// What reading a number gave.
enum class Number { ok, invalid, out_of_range };

/// A finite decimal ("1", "-0.5", ".5", "1e-3", "+2"); out_of_range when it overflows a double.
Number decimal(std::string_view s, double& out) noexcept;

/// nan, inf or infinity, with an optional sign, in any case.
bool special_number(std::string_view s, double& out) noexcept;

/// A decimal or a special number (nan, inf, ...).
inline Number number(std::string_view s, double& out) noexcept {
  return special_number(s, out) ? Number::ok : decimal(s, out);
}

/// Line `line`, column `column` (1-based) of a file split into `lines`, with the line's text
/// (empty when the line is outside the file).
template <class Lines>
SourceLocation at(const std::string& file, const Lines& lines, int line, int column) {
  SourceLocation where{file, line, column, {}};
  if (line > 0 && static_cast<std::size_t>(line) <= lines.size())
    where.line_text = std::string(lines[static_cast<std::size_t>(line - 1)]);
  return where;
}

}  // namespace fuzzy::lex
