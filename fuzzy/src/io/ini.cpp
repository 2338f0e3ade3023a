/// \file io/ini.cpp
/// The INI reader of fuzzy/io/ini.hpp.
#include "fuzzy/io/ini.hpp"

#include <cstddef>
#include <utility>

#include "lex.hpp"

namespace fuzzy::ini {

SourceLocation Document::at(int line, int column) const { return lex::at(file, lines, line, column); }

const Section* Document::find(std::string_view name) const noexcept {
  for (const Section& s : sections)
    if (s.name == name) return &s;
  return nullptr;
}

Document parse(std::string_view text, std::string file) {
  using lex::is_space;
  using lex::to_int;
  Document doc;
  doc.file = std::move(file);
  doc.lines = lex::split_lines(text);
  for (std::size_t i = 0; i < doc.lines.size(); ++i) {
    const std::string& line = doc.lines[i];
    const int ln = to_int(i + 1);
    std::size_t p = 0;
    while (p < line.size() && is_space(line[p])) ++p;
    if (p == line.size() || line[p] == ';' || line[p] == '#') continue;

    if (line[p] == '[') {
      const std::size_t close = line.find(']', p);
      if (close == std::string::npos) {
        std::size_t end = line.size();
        while (end > p && is_space(line[end - 1])) --end;
        throw Error("expected ']' to close the section header", doc.at(ln, to_int(end + 1)));
      }
      std::size_t after = close + 1;
      while (after < line.size() && is_space(line[after])) ++after;
      if (after < line.size() && line[after] != ';' && line[after] != '#')
        throw Error("unexpected text after the section header", doc.at(ln, to_int(after + 1)));
      const std::vector<lex::Word> words = lex::split_words(std::string_view(line).substr(p + 1, close - p - 1));
      if (words.empty()) throw Error("empty section name", doc.at(ln, to_int(p + 1)));
      Section s;
      s.name = lex::join_words(words);
      s.line = ln;
      s.column = to_int(p + 2 + words[0].offset);
      s.name_column = words.size() > 1 ? to_int(p + 2 + words[1].offset) : 0;
      doc.sections.push_back(std::move(s));
      continue;
    }

    const std::size_t eq = line.find('=', p);
    if (eq == std::string::npos)
      throw Error("expected 'key = value' or a '[section]' header", doc.at(ln, to_int(p + 1)));
    const std::vector<lex::Word> key_words = lex::split_words(std::string_view(line).substr(p, eq - p));
    if (key_words.empty()) throw Error("missing key before '='", doc.at(ln, to_int(p + 1)));
    Entry e;
    e.key = lex::join_words(key_words);
    if (doc.sections.empty()) {
      throw Error("key '" + e.key + "' before any section header (start with a section such as [engine])",
                  doc.at(ln, to_int(p + 1)));
    }
    std::size_t v = eq + 1;
    while (v < line.size() && is_space(line[v])) ++v;
    std::size_t end = lex::comment_start(line, v);
    while (end > v && is_space(line[end - 1])) --end;
    e.value = line.substr(v, end - v);
    e.line = ln;
    e.key_column = to_int(p + 1);
    e.name_column = key_words.size() > 1 ? to_int(p + 1 + key_words[1].offset) : 0;
    e.value_column = to_int(v + 1);
    doc.sections.back().entries.push_back(std::move(e));
  }
  return doc;
}

}  // namespace fuzzy::ini
