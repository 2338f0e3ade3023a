#pragma once
// Private to fuzzy/src/io: the lexing pieces every reader shares (white space, words, lines,
// inline comments). Positions are 0-based offsets here; readers turn them into 1-based columns.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fuzzy::lex {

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

}  // namespace fuzzy::lex
