#include "robot/detail/ini_reader.hpp"

#include <fuzzy/io/file.hpp>
#include <fuzzy/number.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace robot::detail {

namespace fs = std::filesystem;

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::string read_text(const fs::path& file, std::string_view what) {
  try {
    return fuzzy::read_text_file(file, std::string(what) + " file");
  } catch (const fuzzy::Error& e) {  // located at the file, as every scenario error is
    throw ConfigError(e.message(), {file.string(), 0, 0, {}});
  }
}

namespace {

// The column of a line's first character that is not blank (1 for an empty line).
int first_column(std::string_view line) {
  const auto p = line.find_first_not_of(" \t\r\v\f");
  return p == std::string_view::npos ? 1 : static_cast<int>(p) + 1;
}

// A syntax error of fuzzy::ini in the scenario files' own words for the three common cases, at
// the line's first character: an unclosed header ("unmatched '['"), a line without '=' ("'='
// character not found in line"), a key before any section ("key 'K' outside any section").
// Other syntax errors keep fuzzy::ini's message and position.
ConfigError syntax_error(const fuzzy::Error& e) {
  const auto& where = e.location();
  if (!where || where->line <= 0) return ConfigError(e);
  const std::string& line = where->line_text;
  const int column = first_column(line);
  const auto at = [&](int c) { return fuzzy::SourceLocation{where->file, where->line, c, line}; };
  const std::string_view rest = std::string_view(line).substr(static_cast<std::size_t>(column - 1));
  if (!rest.empty() && rest.front() == '[') {
    if (rest.find(']') == std::string_view::npos) return ConfigError("unmatched '['", at(column));
    return ConfigError(e);
  }
  const auto eq = rest.find('=');
  if (eq == std::string_view::npos) return ConfigError("'=' character not found in line", at(column));
  if (const std::string key = trim(rest.substr(0, eq)); !key.empty())
    return ConfigError("key '" + key + "' outside any section", at(column));
  return ConfigError(e);
}

}  // namespace

fuzzy::ini::Document parse_ini(std::string_view text, const fs::path& file) {
  fuzzy::ini::Document doc;
  try {
    doc = fuzzy::ini::parse(text, file.string());
  } catch (const fuzzy::Error& e) {
    throw syntax_error(e);
  }
  for (auto s = doc.sections.begin(); s != doc.sections.end(); ++s) {
    for (auto t = doc.sections.begin(); t != s; ++t)
      if (t->name == s->name)
        throw ConfigError(
            "duplicate section name [" + s->name + "] (first on line " + std::to_string(t->line) + ")",
            doc.at(s->line, first_column(doc.lines[static_cast<std::size_t>(s->line - 1)])));
    for (auto k = s->entries.begin(); k != s->entries.end(); ++k)
      for (auto j = s->entries.begin(); j != k; ++j)
        if (j->key == k->key)
          throw ConfigError("duplicate key name '" + k->key + "' in [" + s->name + "] (first on line " +
                                std::to_string(j->line) + ")",
                            doc.at(k->line, k->key_column));
  }
  return doc;
}

Reader::Reader(std::string_view text, fs::path file) : file_(std::move(file)), doc_(parse_ini(text, file_)) {}

std::vector<std::string> Reader::sections() const {
  std::vector<std::string> names;
  for (const auto& s : doc_.sections) names.push_back(s.name);
  return names;
}

const fuzzy::ini::Entry* Reader::entry(std::string_view section, std::string_view key) const {
  const fuzzy::ini::Section* s = doc_.find(section);
  if (!s) return nullptr;
  for (const auto& e : s->entries)
    if (e.key == key) return &e;
  return nullptr;
}

bool Reader::has(std::string_view section, std::string_view key) {
  auto k = known_.find(section);
  if (k == known_.end()) k = known_.emplace(std::string(section), std::set<std::string, std::less<>>{}).first;
  k->second.emplace(key);
  return entry(section, key) != nullptr;
}

void Reader::fail(std::string_view section, std::string_view key, const std::string& what,
                  bool at_value) const {
  int line = 0, column = 0;
  if (const auto* e = entry(section, key)) {
    line = e->line;
    column = at_value ? e->value_column : e->key_column;
  } else if (const auto* s = doc_.find(section)) {
    line = s->line;
    column = first_column(doc_.lines[static_cast<std::size_t>(line - 1)]);
  }
  throw ConfigError("[" + std::string(section) + "] " + std::string(key) + ": " + what, where(line, column));
}

std::string Reader::text(std::string_view section, std::string_view key, std::string fallback) {
  if (!has(section, key)) return fallback;
  return entry(section, key)->value;
}

namespace {

// A number of the files: a decimal (fuzzy::read_number), or a fraction "a/b". `out_of_range` is,
// for a decimal beyond what a double holds, why (value unset then).
struct ParsedNumber {
  std::optional<double> value;
  std::string out_of_range;
};

ParsedNumber parse_number(std::string_view s) {
  auto one = [](std::string_view t) -> ParsedNumber {
    double v = 0.0;
    switch (fuzzy::read_number(t, v)) {
      case fuzzy::NumberText::ok: return {v, {}};
      case fuzzy::NumberText::out_of_range: return {std::nullopt, fuzzy::out_of_range_reason(t)};
      case fuzzy::NumberText::invalid: break;
    }
    return {};
  };
  if (const auto slash = s.find('/'); slash != std::string_view::npos) {  // "2/3"
    ParsedNumber a = one(trim(s.substr(0, slash)));
    ParsedNumber b = one(trim(s.substr(slash + 1)));
    if (!a.out_of_range.empty()) return a;
    if (!b.out_of_range.empty()) return b;
    if (!a.value || !b.value || *b.value == 0.0) return {};
    return {*a.value / *b.value, {}};
  }
  return one(s);
}

// "'V' is out of range for a double (REASON)".
std::string out_of_range(const std::string& v, const std::string& reason) {
  return "'" + v + "' is out of range for a double (" + reason + ")";
}

// The blank- or comma-separated words of a value.
std::vector<std::string> split_list(std::string v) {
  std::replace(v.begin(), v.end(), ',', ' ');
  std::istringstream in(v);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

double Reader::number(std::string_view section, std::string_view key, double fallback) {
  if (!has(section, key)) return fallback;
  const std::string& v = entry(section, key)->value;
  const ParsedNumber parsed = parse_number(v);
  if (!parsed.out_of_range.empty()) fail(section, key, out_of_range(v, parsed.out_of_range));
  if (!parsed.value) fail(section, key, "expected a number, found '" + v + "'");
  if (!std::isfinite(*parsed.value)) fail(section, key, "expected a finite number, found '" + v + "'");
  return *parsed.value;
}

double Reader::positive(std::string_view section, std::string_view key, double fallback) {
  const double v = number(section, key, fallback);
  if (!(v > 0.0)) fail(section, key, "expected a positive number, found " + show(v));
  return v;
}

double Reader::non_negative(std::string_view section, std::string_view key, double fallback) {
  const double v = number(section, key, fallback);
  if (!(v >= 0.0)) fail(section, key, "expected a number >= 0, found " + show(v));
  return v;
}

long long Reader::integer(std::string_view section, std::string_view key, long long fallback, long long lo,
                          long long hi) {
  if (!has(section, key)) return fallback;
  const std::string& v = entry(section, key)->value;
  long long n = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec != std::errc{} || ptr != v.data() + v.size())
    fail(section, key, "expected an integer, found '" + v + "'");
  if (n < lo || n > hi)
    fail(section, key,
         "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " + v);
  return n;
}

Velocity Reader::pair(std::string_view section, std::string_view key_v, std::string_view key_w,
                      const Velocity& fallback) {
  return {number(section, key_v, fallback[0]), number(section, key_w, fallback[1])};
}

std::vector<std::string> Reader::words(std::string_view section, std::string_view key,
                                       std::vector<std::string> fallback) {
  if (!has(section, key)) return fallback;
  std::vector<std::string> out = split_list(entry(section, key)->value);
  if (out.empty()) fail(section, key, "expected a list of names, found nothing");
  return out;
}

std::vector<double> Reader::numbers(std::string_view section, std::string_view key,
                                    std::vector<double> fallback) {
  if (!has(section, key)) return fallback;
  std::vector<double> out;
  for (const std::string& w : split_list(entry(section, key)->value))
    out.push_back(list_number(section, key, w, "expected a list of finite numbers"));
  if (out.empty()) fail(section, key, "expected a list of numbers, found nothing");
  return out;
}

double Reader::list_number(std::string_view section, std::string_view key, const std::string& word,
                           const std::string& expected) const {
  const ParsedNumber parsed = parse_number(word);
  if (!parsed.out_of_range.empty()) fail(section, key, out_of_range(word, parsed.out_of_range));
  if (!parsed.value || !std::isfinite(*parsed.value)) fail(section, key, expected + ", found '" + word + "'");
  return *parsed.value;
}

std::optional<std::string> Reader::value(std::string_view section, std::string_view key) {
  if (!has(section, key)) return std::nullopt;
  return entry(section, key)->value;
}

fs::path Reader::existing_file(std::string_view section, std::string_view key, const fs::path& fallback) {
  fs::path written = fallback;
  const bool given = has(section, key);
  if (given) written = entry(section, key)->value;
  if (written.empty()) fail(section, key, "expected a file name", false);
  fs::path p = (written.is_relative() ? file_.parent_path() / written : written).lexically_normal();
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return p;
  // the name as written, and for a relative one the folder it was resolved against
  std::string where = given ? "" : "the default";
  if (written.is_relative())
    where += (where.empty() ? "" : ", ") + std::string("relative to ") +
             fs::absolute(file_, ec).parent_path().lexically_normal().string();
  if (!where.empty()) where = " (" + where + ")";
  if (fs::is_directory(p, ec)) fail(section, key, "'" + written.string() + "' is a directory" + where);
  fail(section, key, "no such file '" + written.string() + "'" + where);
}

void Reader::check_unknown() const {
  std::vector<std::string> known_sections;
  for (const auto& [s, keys] : known_) known_sections.push_back(s);
  for (const auto& s : doc_.sections) {
    const auto k = known_.find(s.name);
    if (k == known_.end())
      throw ConfigError("unknown section [" + s.name + "]" + fuzzy::suggest(s.name, known_sections),
                        where(s.line, first_column(doc_.lines[static_cast<std::size_t>(s.line - 1)])));
    const std::vector<std::string> known_keys(k->second.begin(), k->second.end());
    for (const auto& e : s.entries)
      if (!k->second.count(e.key))
        throw ConfigError("[" + s.name + "] unknown key '" + e.key + "'" + fuzzy::suggest(e.key, known_keys),
                          where(e.line, e.key_column));
  }
}

std::string Reader::show(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void unknown_choice(Reader& r, std::string_view section, std::string_view key, const std::string& value,
                    const std::vector<std::string>& choices) {
  r.fail(section, key, "unknown value '" + value + "'" + fuzzy::suggest(value, choices));
}

}  // namespace robot::detail
