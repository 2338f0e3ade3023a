#pragma once
/// \file io/ini.hpp
/// The INI reader behind the engine description files and the robot's scenario, ensemble and
/// tuning files: "[section]" headers, "key = value" lines, ';' and '#' comments (whole lines, or
/// after white space in a value). It keeps where every section, key and value was written, so a
/// reader of its own keys can point at file:line:column.
///
///     const fuzzy::ini::Document doc = fuzzy::ini::parse(text, "rules/paper/kp.ini");
///     for (const fuzzy::ini::Section& s : doc.sections)
///       for (const fuzzy::ini::Entry& e : s.entries)
///         if (e.value.empty()) throw fuzzy::Error("empty value", doc.at(e.line, e.value_column));
///
/// Section and key names are normalised to single spaces ("term   NB" is "term NB"); repeated
/// sections and keys are kept in file order (a reader decides whether that is an error).
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/error.hpp"

namespace fuzzy::ini {

/// One "key = value" line. Columns are 1-based.
struct Entry {
  std::string key;        ///< the words before '=' joined by single spaces
  std::string value;      ///< after '=', trimmed, without an inline comment
  int line = 0;
  int key_column = 0;     ///< first character of the key
  int name_column = 0;    ///< the second word of the key ("term NB": NB), 0 if there is none
  int value_column = 0;   ///< first character of the value (just after '=' when it is empty)
  bool operator==(const Entry&) const = default;
};

/// One "[name]" header and the entries under it.
struct Section {
  std::string name;       ///< the words between the brackets joined by single spaces
  int line = 0;
  int column = 0;         ///< first character of the name
  int name_column = 0;    ///< its second word ("[input e]": e), 0 if there is none
  std::vector<Entry> entries;
  bool operator==(const Section&) const = default;
};

struct Document {
  std::string file;
  std::vector<std::string> lines;    ///< the text's lines (no line ends, no byte order mark)
  std::vector<Section> sections;     ///< in file order

  /// A position in this file, with the line's text for the caret display.
  SourceLocation at(int line, int column) const;
  /// The first section of that name, or nullptr.
  const Section* find(std::string_view name) const noexcept;
};

/// Parses INI text. @throws fuzzy::Error at the line and column of a syntax error: an unclosed or
/// empty section header, text after a header, a line that is neither a header nor "key = value",
/// a missing key, a key before any section.
Document parse(std::string_view text, std::string file);

}  // namespace fuzzy::ini
