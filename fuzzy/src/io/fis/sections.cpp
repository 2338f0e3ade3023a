#include "sections.hpp"

#include "../decode.hpp"

#include <charconv>
#include <cstdio>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace fuzzy::fis_format {
namespace {

/// End of the meaningful part of a value: a '%' or '#' outside quotes and brackets starts a comment.
std::size_t comment_start(std::string_view line, std::size_t from) noexcept {
  bool quoted = false;
  int depth = 0;
  for (std::size_t j = from; j < line.size(); ++j) {
    const char c = line[j];
    if (c == '\'') quoted = !quoted;
    if (quoted) continue;
    if (c == '[') ++depth;
    if (c == ']' && depth > 0) --depth;
    if ((c == '%' || c == '#') && depth == 0) return j;
  }
  return line.size();
}

class Splitter {
 public:
  Splitter(const std::string& file, const std::vector<std::string>& lines) : file_(file), lines_(lines) {}

  std::vector<Section> run() {
    check_bytes();
    split_sections();
    return std::move(sections_);
  }

 private:
  Error error(int line, int column, const std::string& message) const {
    return Error(message, position(file_, lines_, line, column));
  }


  /// Text files only: control characters other than tab, CR, VT, FF mean binary data.
  void check_bytes() const {
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const std::string& l = lines_[i];
      for (std::size_t j = 0; j < l.size(); ++j) {
        const auto c = static_cast<unsigned char>(l[j]);
        if ((c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') || c == 0x7F) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "0x%02X", c);
          throw error(to_int(i + 1), to_int(j + 1),
                      std::string("unexpected byte ") + hex + ": this is not a text .fis file");
        }
      }
    }
  }

  void split_sections() {
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const std::string& line = lines_[i];
      const int ln = to_int(i + 1);
      std::size_t p = 0;
      while (p < line.size() && is_space(line[p])) ++p;
      if (p == line.size() || line[p] == '%' || line[p] == '#') continue;
      if (line[p] == '[') {
        start_section(line, ln, p);
        continue;
      }
      if (sections_.empty()) {
        throw error(ln, to_int(p + 1), "text before the first section (a .fis starts with [System])");
      }
      Section& s = sections_.back();
      std::size_t end = comment_start(line, p);
      while (end > p && is_space(line[end - 1])) --end;
      if (s.kind == Section::Kind::rules) {
        s.entries.push_back({"", line.substr(p, end - p), ln, to_int(p + 1), to_int(p + 1)});
        continue;
      }
      const std::size_t eq = line.find('=', p);
      if (eq == std::string::npos || eq >= end) {
        throw error(ln, to_int(p + 1), "expected 'Key = value'");
      }
      std::size_t key_end = eq;
      while (key_end > p && is_space(line[key_end - 1])) --key_end;
      if (key_end == p) throw error(ln, to_int(p + 1), "missing key before '='");
      std::size_t v = eq + 1;
      while (v < end && is_space(line[v])) ++v;
      s.entries.push_back({line.substr(p, key_end - p), line.substr(v, end > v ? end - v : 0), ln,
                           to_int(p + 1), to_int(v + 1)});
    }
  }

  void start_section(const std::string& line, int ln, std::size_t p) {
    const std::size_t close = line.find(']', p);
    if (close == std::string::npos) {
      std::size_t end = line.size();
      while (end > p && is_space(line[end - 1])) --end;
      throw error(ln, to_int(end + 1), "expected ']' to close the section header");
    }
    std::size_t after = close + 1;
    while (after < line.size() && is_space(line[after])) ++after;
    if (after < line.size() && line[after] != '%' && line[after] != '#')
      throw error(ln, to_int(after + 1), "unexpected text after the section header");
    std::string inner;
    for (std::size_t j = p + 1; j < close; ++j)
      if (!is_space(line[j])) inner += line[j];
    Section s;
    s.line = ln;
    s.column = to_int(p + 2);
    // Section names in any case ([system], [INPUT1]), as MATLAB's readfis reads them.
    const std::string low = lowercase(inner);
    auto numbered = [&](std::string_view prefix, Section::Kind kind) {
      if (low.size() <= prefix.size() || low.compare(0, prefix.size(), prefix) != 0) return false;
      const std::string digits = inner.substr(prefix.size());
      int n = 0;
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || n < 1) {
        throw error(ln, s.column,
                    "section [" + inner + "]: expected a number from 1 after '" + inner.substr(0, prefix.size()) + "'");
      }
      s.kind = kind;
      s.index = n;
      return true;
    };
    if (low == "system") {
      s.kind = Section::Kind::system;
    } else if (low == "rules") {
      s.kind = Section::Kind::rules;
    } else if (!numbered("input", Section::Kind::input) && !numbered("output", Section::Kind::output)) {
      static const std::vector<std::string> known{"System", "Input1", "Output1", "Rules"};
      throw error(ln, s.column, "unknown section [" + inner + "]" + suggest(inner, known));
    }
    for (const Section& other : sections_) {
      if (other.kind == s.kind && other.index == s.index) {
        throw error(ln, s.column,
                    "duplicate section [" + inner + "] (first on line " + std::to_string(other.line) + ")");
      }
    }
    sections_.push_back(std::move(s));
  }

  const std::string& file_;
  const std::vector<std::string>& lines_;
  std::vector<Section> sections_;
};

}  // namespace

std::string decode(std::string_view text, const std::string& file, const std::string& encoding,
                   std::vector<ReadingNote>& notes) {
  return detail::decode_engine_text(text, file, encoding, notes);
}

SourceLocation position(const std::string& file, const std::vector<std::string>& lines, int line, int column) {
  return lex::at(file, lines, line, column);
}

std::vector<Section> read_sections(const std::string& file, const std::vector<std::string>& lines) {
  return Splitter(file, lines).run();
}

}  // namespace fuzzy::fis_format
