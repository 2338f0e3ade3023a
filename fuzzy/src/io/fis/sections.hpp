#pragma once
// Private to the .fis reader: the first pass, from lines to sections of `Key = value` entries.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common.hpp"

namespace fuzzy::fis_format {

struct Entry {
  std::string key;
  std::string value;  ///< trimmed, inline comment removed
  int line = 0;
  int key_column = 0;
  int value_column = 0;  ///< column of value[0]
};

struct Section {
  enum class Kind { system, input, output, rules } kind = Kind::system;
  int index = 0;  ///< N of [InputN] / [OutputN]
  int line = 0;
  int column = 0;
  std::vector<Entry> entries;  ///< key/value lines, or (rules) the rule lines with an empty key
};

/// A cursor over one line, for the values that have structure (MF definitions, ranges, rules).
struct Cursor {
  std::string_view line;
  std::size_t pos = 0;
  std::size_t end = 0;

  void skip_space() {
    while (pos < end && is_space(line[pos])) ++pos;
  }
  bool at_end() {
    skip_space();
    return pos >= end;
  }
  char peek() {
    skip_space();
    return pos < end ? line[pos] : '\0';
  }
  int column() const { return to_int(pos + 1); }
};

/// `text` decoded to UTF-8 (fuzzy::decode_text with `encoding`, "" to detect), adding to `notes` a
/// reading note when the detection chose a code page. @throws fuzzy::Error naming `file`.
std::string decode(std::string_view text, const std::string& file, const std::string& encoding,
                   std::vector<ReadingNote>& notes);

/// Line `line`, column `column` of the file (1-based), with the line's text.
SourceLocation position(const std::string& file, const std::vector<std::string>& lines, int line, int column);

/// The sections of a .fis file in file order. @throws fuzzy::Error for binary data, text outside
/// a section, a line that is not `Key = value`, or an unknown or duplicate section header.
std::vector<Section> read_sections(const std::string& file, const std::vector<std::string>& lines);

}  // namespace fuzzy::fis_format
