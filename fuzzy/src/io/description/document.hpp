#pragma once
// Private to the description reader: a description file (INI, JSON or XML) as a tree in the
// common layout (see reader.cpp), and for INI where each node was written.
#include <boost/property_tree/ptree.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "../lex.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy::description {

using boost::property_tree::ptree;

/// Where a node was written (1-based; 0 = none).
struct Origin {
  int line = 0;
  int key_column = 0;    ///< first character of the key, or of the section name
  int name_column = 0;   ///< the NAME in "term NAME" or "[input NAME]"
  int value_column = 0;  ///< first character of the value
};

struct Document {
  std::string file;
  ptree tree;
  bool positions = false;  ///< true for INI: every node has an origin
  std::vector<std::string> lines;
  std::unordered_map<const ptree*, Origin> origins;

  SourceLocation at(int line, int column) const { return lex::at(file, lines, line, column); }
};

enum class Format { ini, json, xml };

/// The format of a description by its extension: .json, .xml, anything else INI.
Format format_of(const std::string& path);

/// The tree of `text`. @throws fuzzy::Error on a syntax error, with its position.
Document parse_document(const std::string& path, const std::string& text, Format format);

}  // namespace fuzzy::description
