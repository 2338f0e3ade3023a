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

/// Line `line`, column `column` of the file (1-based), with the line's text.
SourceLocation position(const std::string& file, const std::vector<std::string>& lines, int line, int column);

/// The sections of a .fis file in file order. @throws fuzzy::Error for binary data, text outside
/// a section, a line that is not `Key = value`, or an unknown or duplicate section header.
std::vector<Section> read_sections(const std::string& file, const std::vector<std::string>& lines);

}  // namespace fuzzy::fis_format
