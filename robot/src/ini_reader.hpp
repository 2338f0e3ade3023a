#pragma once
// Private to robot/: the INI reader behind the scenario, ensemble and tuning files. Boost's INI
// parser reads the values; the text is scanned again with Boost's rules to keep the line and column
// of every section and key, so every error names file:line:column and the key (docs/tracking.md,
// "Scenario errors"). Unknown sections and keys are errors (check_unknown).
#include <algorithm>
#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fuzzy/error.hpp>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "robot/unicycle.hpp"

namespace robot::detail {

namespace pt = boost::property_tree;

inline std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

// A value without its trailing comment: ';' or '#' at the start or after whitespace ends it.
inline std::string strip_comment(const std::string& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if ((v[i] == ';' || v[i] == '#') && (i == 0 || v[i - 1] == ' ' || v[i - 1] == '\t'))
      return trim(std::string_view(v).substr(0, i));
  return v;
}

// Where each section and key is in the text. Boost's INI parser keeps no positions, so the text
// is scanned with the same rules (trimmed lines, full-line comments, '[name]', 'key = value').
struct Positions {
  struct Key {
    int line = 0, key_column = 0, value_column = 0;
  };
  struct Section {
    std::string name;
    int line = 0;
    std::map<std::string, Key, std::less<>> keys;
  };
  std::vector<Section> sections;  // in file order
  std::vector<std::string> lines;

  const Section* find(std::string_view name) const {
    for (const auto& s : sections)
      if (s.name == name) return &s;
    return nullptr;
  }

  explicit Positions(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::string line;
    Section* current = nullptr;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      lines.push_back(line);
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == ';' || line[first] == '#') continue;
      if (line[first] == '[') {
        const auto close = line.find(']', first);
        sections.push_back({trim(line.substr(first + 1, close - first - 1)), number, {}});
        current = &sections.back();
        continue;
      }
      const auto eq = line.find('=');
      if (eq == std::string::npos || !current) continue;  // Boost reports these
      const auto value = line.find_first_not_of(" \t", eq + 1);
      current->keys[trim(line.substr(0, eq))] = {
          number, static_cast<int>(first) + 1,
          static_cast<int>(value == std::string::npos ? eq + 2 : value + 1)};
    }
  }
};

class Reader {
 public:
  Reader(std::string_view text, std::filesystem::path file) : file_(std::move(file)), pos_(text) {
    std::istringstream in{std::string(text)};
    try {
      pt::read_ini(in, tree_);
    } catch (const pt::ini_parser_error& e) {
      const int line = static_cast<int>(e.line());
      std::string what = e.message();
      for (const auto& sec : pos_.sections) {  // name the key or section of a duplicate
        if (sec.line == line) what += " [" + sec.name + "]";
        for (const auto& [key, p] : sec.keys)
          if (p.line == line) what += " '" + key + "' in [" + sec.name + "]";
      }
      throw fuzzy::Error(what, where(line, 1));
    }
    for (const auto& [key, child] : tree_)
      if (child.empty() && !child.data().empty())
        throw fuzzy::Error("key '" + key + "' outside any section", where(first_line_of(key), 1));
  }

  const std::filesystem::path& file() const { return file_; }

  fuzzy::SourceLocation where(int line, int column) const {
    std::string text = line >= 1 && line <= static_cast<int>(pos_.lines.size()) ? pos_.lines[line - 1] : "";
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return {file_.string(), line, line > 0 ? column : 0, text};
  }

  bool has_section(std::string_view s) const { return pos_.find(s) != nullptr; }
  std::vector<std::string> sections() const {
    std::vector<std::string> names;
    for (const auto& s : pos_.sections) names.push_back(s.name);
    return names;
  }

  /// Marks `section` as known (even when absent) and returns whether `key` is set in it.
  bool has(std::string_view section, std::string_view key) {
    known_[std::string(section)].insert(std::string(key));
    return raw(section, key) != nullptr;
  }

  [[noreturn]] void fail(std::string_view section, std::string_view key, const std::string& what,
                         bool at_value = true) const {
    int line = 0, column = 0;
    if (const auto* s = pos_.find(section)) {
      line = s->line;
      column = 1;
      if (auto k = s->keys.find(key); k != s->keys.end()) {
        line = k->second.line;
        column = at_value ? k->second.value_column : k->second.key_column;
      }
    }
    throw fuzzy::Error("[" + std::string(section) + "] " + std::string(key) + ": " + what,
                       where(line, column));
  }

  std::string text(std::string_view section, std::string_view key, std::string fallback) {
    if (!has(section, key)) return fallback;
    return strip_comment(*raw(section, key));
  }

  double number(std::string_view section, std::string_view key, double fallback) {
    if (!has(section, key)) return fallback;
    const std::string v = strip_comment(*raw(section, key));
    const auto parsed = parse_number(v);
    if (!parsed) fail(section, key, "expected a number, found '" + v + "'");
    if (!std::isfinite(*parsed)) fail(section, key, "expected a finite number, found '" + v + "'");
    return *parsed;
  }

  double positive(std::string_view section, std::string_view key, double fallback) {
    const double v = number(section, key, fallback);
    if (!(v > 0.0)) fail(section, key, "expected a positive number, found " + show(v));
    return v;
  }

  double non_negative(std::string_view section, std::string_view key, double fallback) {
    const double v = number(section, key, fallback);
    if (!(v >= 0.0)) fail(section, key, "expected a number >= 0, found " + show(v));
    return v;
  }

  long long integer(std::string_view section, std::string_view key, long long fallback, long long lo,
                    long long hi) {
    if (!has(section, key)) return fallback;
    const std::string v = strip_comment(*raw(section, key));
    long long n = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc{} || ptr != v.data() + v.size())
      fail(section, key, "expected an integer, found '" + v + "'");
    if (n < lo || n > hi)
      fail(section, key,
           "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " + v);
    return n;
  }

  Velocity pair(std::string_view section, std::string_view key_v, std::string_view key_w,
                const Velocity& fallback) {
    return {number(section, key_v, fallback[0]), number(section, key_w, fallback[1])};
  }

  std::vector<std::string> words(std::string_view section, std::string_view key,
                                 std::vector<std::string> fallback) {
    if (!has(section, key)) return fallback;
    std::string v = strip_comment(*raw(section, key));
    std::replace(v.begin(), v.end(), ',', ' ');
    std::istringstream in(v);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    if (out.empty()) fail(section, key, "expected a list of names, found nothing");
    return out;
  }

  /// A list of numbers separated by blanks or commas (fractions allowed); `fallback` when absent.
  std::vector<double> numbers(std::string_view section, std::string_view key, std::vector<double> fallback) {
    if (!has(section, key)) return fallback;
    std::string v = strip_comment(*raw(section, key));
    std::replace(v.begin(), v.end(), ',', ' ');
    std::istringstream in(v);
    std::vector<double> out;
    for (std::string w; in >> w;) {
      const auto parsed = parse_number(w);
      if (!parsed || !std::isfinite(*parsed))
        fail(section, key, "expected a list of finite numbers, found '" + w + "'");
      out.push_back(*parsed);
    }
    if (out.empty()) fail(section, key, "expected a list of numbers, found nothing");
    return out;
  }

  /// The raw value (comment stripped), or nullopt.
  std::optional<std::string> value(std::string_view section, std::string_view key) {
    if (!has(section, key)) return std::nullopt;
    return strip_comment(*raw(section, key));
  }

  /// A file relative to the scenario's directory; must exist.
  std::filesystem::path existing_file(std::string_view section, std::string_view key,
                                      const std::filesystem::path& fallback) {
    std::filesystem::path p = fallback;
    const bool given = has(section, key);
    if (given) p = strip_comment(*raw(section, key));
    if (p.empty()) fail(section, key, "expected a file name", false);
    if (p.is_relative()) p = file_.parent_path() / p;
    p = p.lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      fail(section, key, "no such file '" + p.string() + "'" + (given ? "" : " (the default)"));
    return p;
  }

  /// Unknown sections and keys are errors (a typo would otherwise be silently ignored).
  void check_unknown() const {
    std::vector<std::string> known_sections;
    for (const auto& [s, keys] : known_) known_sections.push_back(s);
    for (const auto& s : pos_.sections) {
      const auto k = known_.find(s.name);
      if (k == known_.end())
        throw fuzzy::Error("unknown section [" + s.name + "]" + fuzzy::suggest(s.name, known_sections),
                           where(s.line, 1));
      std::vector<std::string> known_keys(k->second.begin(), k->second.end());
      for (const auto& [key, p] : s.keys)
        if (!k->second.count(key))
          throw fuzzy::Error("[" + s.name + "] unknown key '" + key + "'" + fuzzy::suggest(key, known_keys),
                             where(p.line, p.key_column));
    }
  }

  static std::string show(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  static std::optional<double> parse_number(const std::string& s) {
    auto one = [](std::string_view t) -> std::optional<double> {
      double v = 0.0;
      if (!t.empty() && t.front() == '+') t.remove_prefix(1);
      const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || ec != std::errc{} || ptr != t.data() + t.size()) return std::nullopt;
      return v;
    };
    if (const auto slash = s.find('/'); slash != std::string::npos) {  // "2/3"
      const auto a = one(trim(std::string_view(s).substr(0, slash)));
      const auto b = one(trim(std::string_view(s).substr(slash + 1)));
      if (!a || !b || *b == 0.0) return std::nullopt;
      return *a / *b;
    }
    return one(s);
  }

  const std::string* raw(std::string_view section, std::string_view key) const {
    const auto s = tree_.find(std::string(section));
    if (s == tree_.not_found()) return nullptr;
    const auto k = s->second.find(std::string(key));
    if (k == s->second.not_found()) return nullptr;
    return &k->second.data();
  }

  int first_line_of(const std::string& key) const {
    for (std::size_t i = 0; i < pos_.lines.size(); ++i) {
      const auto eq = pos_.lines[i].find('=');
      if (eq != std::string::npos && trim(pos_.lines[i].substr(0, eq)) == key) return static_cast<int>(i) + 1;
    }
    return 0;
  }

  std::filesystem::path file_;
  Positions pos_;
  pt::ptree tree_;
  std::map<std::string, std::set<std::string>, std::less<>> known_;
};

[[noreturn]] inline void unknown_choice(Reader& r, std::string_view section, std::string_view key,
                                        const std::string& value, const std::vector<std::string>& choices) {
  r.fail(section, key, "unknown value '" + value + "'" + fuzzy::suggest(value, choices));
}

}  // namespace robot::detail
