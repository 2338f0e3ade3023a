/// \file io/fis.cpp
/// MATLAB / Octave .fis files (docs/formats-fis.md).
///
/// Reading happens in two passes. The first splits the text into sections ([System], [InputN],
/// [OutputN], [Rules]) of `key = value` entries and rule lines, recording where each starts, and
/// rejects binary data and malformed lines. The second interprets the sections in a fixed order
/// (system, inputs, outputs, rules), so that every diagnostic points at file:line:column.
///
/// Rule lines are index lists, `i1 i2 ..., o1 o2 ... (w) : c`, decoded as Octave's toolkit does
/// (get_mf_index_and_hedge.m): |code| = term index + hedge / 10 with hedge = round(100·frac) / 10,
/// a negative code adds NOT (applied after the hedge), 0 = the variable is not used. fuzzylite
/// writes `x is any` as 0.99.
#include "fuzzy/io/fis.hpp"

#include "read_file.hpp"
#include "semantics_pragma.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/variable.hpp"
#include "../text.hpp"

namespace fuzzy {
namespace {

using detail::iequal;
using detail::lowercase;

bool is_space(char c) noexcept { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
bool is_alnum(char c) noexcept {
  return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

int to_int(std::size_t v) noexcept {
  return v > static_cast<std::size_t>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max()
                                                                       : static_cast<int>(v);
}

bool is_rule_keyword(std::string_view s) {
  const std::string low = lowercase(s);
  for (const char* k : {"if", "then", "and", "or", "is", "with", "table", "end", "not", "very",
                        "somewhat", "extremely", "seldom", "any"}) {
    if (low == k) return true;
  }
  return false;
}

// ------------------------------------------------------------------------------------------------
// Operator and membership names of the format

struct TNormName { const char* fis; TNorm norm; };
struct SNormName { const char* fis; SNorm norm; };

/// First entry of each norm is the name written. MATLAB: min, prod, max, probor, sum; the toolkit
/// adds the algebraic_, bounded_, einstein_, hamacher_ and drastic_ names; fuzzylite's exporter
/// adds the nilpotent norms and normalized_sum.
const TNormName tnorm_names[] = {
    {"min", TNorm::minimum},
    {"prod", TNorm::product},
    {"algebraic_product", TNorm::product},
    {"bounded_difference", TNorm::bounded_difference},
    {"drastic_product", TNorm::drastic},
    {"einstein_product", TNorm::einstein},
    {"hamacher_product", TNorm::hamacher},
    {"nilpotent_minimum", TNorm::nilpotent_minimum},
};
const SNormName snorm_names[] = {
    {"max", SNorm::maximum},
    {"probor", SNorm::probabilistic_sum},
    {"algebraic_sum", SNorm::probabilistic_sum},
    {"sum", SNorm::unbounded_sum},
    {"bounded_sum", SNorm::bounded_sum},
    {"drastic_sum", SNorm::drastic},
    {"einstein_sum", SNorm::einstein},
    {"hamacher_sum", SNorm::hamacher},
    {"nilpotent_maximum", SNorm::nilpotent_maximum},
    {"normalized_sum", SNorm::normalized_sum},
};

struct DefuzzName { const char* fis; Defuzzifier d; };
const DefuzzName defuzz_names[] = {
    {"centroid", Defuzzifier::centroid},
    {"bisector", Defuzzifier::bisector},
    {"mom", Defuzzifier::mean_of_maximum},
    {"som", Defuzzifier::smallest_of_maximum},
    {"lom", Defuzzifier::largest_of_maximum},
    {"wtaver", Defuzzifier::weighted_average},
    {"wtsum", Defuzzifier::weighted_sum},
};

/// .fis membership types and the make_membership name taking the same parameters in the same
/// order (MATLAB's order for the MATLAB names; fuzzylite's for its own *mf names).
struct MfName { const char* fis; const char* ours; };
const MfName mf_names[] = {
    {"trimf", "trimf"},       {"trapmf", "trapmf"},     {"gaussmf", "gaussmf"},
    {"gauss2mf", "gauss2mf"}, {"gbellmf", "gbellmf"},   {"sigmf", "sigmf"},
    {"dsigmf", "dsigmf"},     {"psigmf", "psigmf"},     {"smf", "smf"},
    {"zmf", "zmf"},           {"pimf", "pimf"},         {"constant", "constant"},
    {"linear", "linear"},     {"rampmf", "ramp"},       {"rectmf", "rectangle"},
    {"spikemf", "spike"},     {"cosinemf", "cosine"},   {"concavemf", "concave"},
    {"discretemf", "points"}, {"binarymf", "binary"},   {"function", "function"},
};

template <class Table>
std::vector<std::string> names_of(const Table& table) {
  std::vector<std::string> out;
  for (const auto& e : table) {
    if (std::find(out.begin(), out.end(), e.fis) == out.end()) out.emplace_back(e.fis);
  }
  return out;
}

// ------------------------------------------------------------------------------------------------
// Numbers

/// A finite decimal as Octave's %f reads it ("1", "-0.5", ".5", "1e-3", "+2").
bool parse_decimal(std::string_view s, double& out) noexcept {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::general);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

bool is_nan_word(std::string_view s) {
  const std::string low = lowercase(s);
  return low == "nan" || low == "+nan" || low == "-nan";
}

/// inf, -inf, Inf (Octave prints infinities so).
bool parse_infinity(std::string_view s, double& out) {
  const std::string low = lowercase(s);
  if (low == "inf" || low == "+inf" || low == "infinity" || low == "+infinity") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  if (low == "-inf" || low == "-infinity") {
    out = -std::numeric_limits<double>::infinity();
    return true;
  }
  return false;
}

// ------------------------------------------------------------------------------------------------
// First pass: lines, sections, entries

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

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string line(text.substr(start, end - start));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    if (end == text.size()) break;
    start = end + 1;
  }
  if (!lines.empty() && lines.front().rfind("\xEF\xBB\xBF", 0) == 0) lines.front().erase(0, 3);
  return lines;
}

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

// ------------------------------------------------------------------------------------------------
// The reader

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

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : file_(file), lines_(split_lines(text)) {}

  EngineSpec run() {
    check_bytes();
    split_sections();
    spec_.name = std::filesystem::path(file_).stem().string();  // unless [System] has a Name
    if (spec_.name.empty()) spec_.name = "engine";
    spec_.sources.push_back(file_);
    spec_.sugeno = SugenoSemantics::locations;
    spec_.conclusion_hedges = ConclusionHedges::reshape;
    spec_.out_of_range = OutOfRange::error;
    read_system();
    read_variables();
    read_rules();
    return std::move(spec_);
  }

 private:
  // ---------------------------------------------------------------------------- positions, errors

  SourceLocation at(int line, int column) const {
    SourceLocation where{file_, line, column, {}};
    if (line > 0 && static_cast<std::size_t>(line) <= lines_.size())
      where.line_text = lines_[static_cast<std::size_t>(line - 1)];
    return where;
  }
  Error error(int line, int column, const std::string& message) const {
    return Error(message, at(line, column));
  }
  Error error(const Entry& e, const std::string& message) const {
    return error(e.line, e.value_column, message);
  }
  /// A library error without a position (make_membership, validate, ...) put at a position.
  Error relocate(const Error& e, int line, int column, const std::string& prefix = {}) const {
    if (e.location() && e.location()->line > 0) return e;
    return error(line, column, prefix + e.message());
  }
  std::string_view line_of(int line) const { return lines_[static_cast<std::size_t>(line - 1)]; }

  // ---------------------------------------------------------------------------- first pass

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
    auto numbered = [&](std::string_view prefix, Section::Kind kind) {
      if (inner.size() <= prefix.size() || inner.compare(0, prefix.size(), prefix) != 0) return false;
      const std::string digits = inner.substr(prefix.size());
      int n = 0;
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || n < 1) {
        throw error(ln, s.column,
                    "section [" + inner + "]: expected a number from 1 after '" + std::string(prefix) + "'");
      }
      s.kind = kind;
      s.index = n;
      return true;
    };
    if (inner == "System") {
      s.kind = Section::Kind::system;
    } else if (inner == "Rules") {
      s.kind = Section::Kind::rules;
    } else if (!numbered("Input", Section::Kind::input) && !numbered("Output", Section::Kind::output)) {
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

  // ---------------------------------------------------------------------------- values

  /// A quoted 'text' (or, as fuzzylite accepts, an unquoted word). Nothing may follow the quote.
  std::string string_value(const Entry& e) const {
    const std::string& v = e.value;
    if (v.empty()) throw error(e.line, e.value_column, "missing value for '" + e.key + "'");
    if (v.front() != '\'') return v;
    const std::size_t close = v.find('\'', 1);
    if (close == std::string::npos) {
      throw error(e.line, e.value_column + to_int(v.size()), "missing closing quote (')");
    }
    if (close + 1 != v.size()) {
      throw error(e.line, e.value_column + to_int(close + 1), "unexpected text after the quoted value");
    }
    return v.substr(1, close - 1);
  }

  int count_value(const Entry& e, int minimum) const {
    int n = 0;
    const std::string& v = e.value;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || ec != std::errc() || ptr != v.data() + v.size() || n < minimum) {
      throw error(e, e.key + " must be an integer >= " + std::to_string(minimum) + ", found '" + v + "'");
    }
    return n;
  }

  /// A number token at `column`. NaN is never allowed; infinities only where `allow_infinite`.
  double number_at(std::string_view token, int line, int column, bool allow_infinite,
                   const std::string& what) const {
    double v = 0.0;
    if (parse_decimal(token, v)) return v;
    if (is_nan_word(token)) throw error(line, column, "NaN is not allowed as " + what);
    if (parse_infinity(token, v)) {
      if (allow_infinite) return v;
      throw error(line, column, what + " must be finite, found '" + std::string(token) + "'");
    }
    throw error(line, column, "expected a number for " + what + ", found '" + std::string(token) + "'");
  }

  Cursor cursor(const Entry& e) const {
    const std::string_view l = line_of(e.line);
    const auto start = static_cast<std::size_t>(e.value_column - 1);
    return Cursor{l, start, start + e.value.size()};
  }

  /// Numbers inside [ ... ], separated by white space or commas; the cursor stands on '['.
  struct Numbers {
    std::vector<double> values;
    std::vector<int> columns;
    int open_column = 0;
  };
  Numbers bracket_numbers(Cursor& c, int line, bool allow_infinite, const std::string& what) const {
    Numbers out;
    if (c.peek() != '[') throw error(line, c.column(), "expected '[' before the " + what);
    out.open_column = c.column();
    ++c.pos;
    for (;;) {
      while (c.pos < c.end && (is_space(c.line[c.pos]) || c.line[c.pos] == ',')) ++c.pos;
      if (c.pos >= c.end) throw error(line, c.column(), "missing ']' after the " + what);
      if (c.line[c.pos] == ']') {
        ++c.pos;
        return out;
      }
      const std::size_t start = c.pos;
      while (c.pos < c.end && !is_space(c.line[c.pos]) && c.line[c.pos] != ',' && c.line[c.pos] != ']') ++c.pos;
      const std::string_view token = c.line.substr(start, c.pos - start);
      const int col = to_int(start + 1);
      out.values.push_back(number_at(token, line, col, allow_infinite, what));
      out.columns.push_back(col);
    }
  }

  void expect_end(Cursor& c, int line) const {
    if (!c.at_end()) throw error(line, c.column(), "unexpected text '" + std::string(c.line.substr(c.pos, c.end - c.pos)) + "'");
  }

  /// A name read from the file, as an identifier; errors point at `column`.
  std::string identifier(const std::string& name, int line, int column, const std::string& what) const {
    try {
      return fis_name_to_identifier(name);
    } catch (const Error& e) {
      throw relocate(e, line, column, what + ": ");
    }
  }

  // ---------------------------------------------------------------------------- [System]

  const Section* find_section(Section::Kind kind, int index = 0) const {
    for (const Section& s : sections_)
      if (s.kind == kind && s.index == index) return &s;
    return nullptr;
  }

  /// Entries of a section by key, checking unknown and duplicate keys.
  std::vector<const Entry*> keyed(const Section& s, const std::vector<std::string>& known,
                                  const std::string& section_name) const {
    std::vector<const Entry*> out(known.size(), nullptr);
    for (const Entry& e : s.entries) {
      if (e.key.size() > 2 && e.key.compare(0, 2, "MF") == 0 && is_digit(e.key[2])) continue;
      const auto it = std::find(known.begin(), known.end(), e.key);
      if (it == known.end()) {
        throw error(e.line, e.key_column, "unknown key '" + e.key + "' in [" + section_name + "]" + suggest(e.key, known));
      }
      const auto k = static_cast<std::size_t>(it - known.begin());
      if (out[k] != nullptr) {
        throw error(e.line, e.key_column,
                    "duplicate key '" + e.key + "' in [" + section_name + "] (first on line " +
                        std::to_string(out[k]->line) + ")");
      }
      out[k] = &e;
    }
    return out;
  }

  template <class Norm, class Table>
  std::optional<Norm> norm_value(const Entry* e, const Table& table, const char* kind,
                                 const char* other_kind, const std::vector<std::string>& other) const {
    if (e == nullptr) return std::nullopt;
    const std::string name = string_value(*e);
    if (name.empty()) return std::nullopt;  // fuzzylite writes '' for "none"
    for (const auto& n : table)
      if (name == n.fis) return n.norm;
    if (std::find(other.begin(), other.end(), name) != other.end()) {
      throw error(*e, e->key + " '" + name + "' is " + other_kind + ", but " + e->key + " needs " + kind);
    }
    throw error(*e, e->key + " '" + name + "' is not a known " + std::string(std::string_view(kind).substr(std::string_view(kind).find(' ') + 1)) +
                        " (custom MATLAB functions cannot be read)" + suggest(name, names_of(table)));
  }

  void read_system() {
    const Section* sys = find_section(Section::Kind::system);
    if (sys == nullptr) {
      const int line = sections_.empty() ? 1 : sections_.front().line;
      throw error(line, 1, "missing section [System]");
    }
    static const std::vector<std::string> keys{"Name",      "Type",      "Version",   "NumInputs",
                                               "NumOutputs", "NumRules",  "AndMethod", "OrMethod",
                                               "ImpMethod", "AggMethod", "DefuzzMethod"};
    const auto v = keyed(*sys, keys, "System");
    for (const Entry& e : sys->entries) {
      if (e.key.rfind("MF", 0) == 0) throw error(e.line, e.key_column, "membership functions belong in [InputN] or [OutputN] sections");
    }
    system_ = sys;
    if (v[0] != nullptr) {
      spec_.name = string_value(*v[0]);
    }
    if (v[1] != nullptr) {
      type_ = string_value(*v[1]);
      static const std::vector<std::string> types{"mamdani", "sugeno", "hybrid", "tsukamoto"};
      if (std::find(types.begin(), types.end(), type_) == types.end()) {
        throw error(*v[1], "unknown Type '" + type_ + "'" + suggest(type_, types));
      }
    }
    if (v[2] != nullptr) number_at(v[2]->value, v[2]->line, v[2]->value_column, false, "Version");
    num_inputs_ = v[3];
    num_outputs_ = v[4];
    num_rules_ = v[5];
    const std::vector<std::string> tnames = names_of(tnorm_names);
    const std::vector<std::string> snames = names_of(snorm_names);
    and_ = v[6];
    imp_ = v[8];
    agg_ = v[9];
    if (auto t = norm_value<TNorm>(v[6], tnorm_names, "a t-norm", "an s-norm", snames)) {
      spec_.conjunction = *t;
      and_empty_ = false;
    }
    if (auto s = norm_value<SNorm>(v[7], snorm_names, "an s-norm", "a t-norm", tnames)) {
      spec_.disjunction = *s;
      or_empty_ = false;
    }
    or_ = v[7];
    if (auto t = norm_value<TNorm>(v[8], tnorm_names, "a t-norm", "an s-norm", snames)) {
      spec_.implication = *t;
      imp_empty_ = false;
    }
    if (auto s = norm_value<SNorm>(v[9], snorm_names, "an s-norm", "a t-norm", tnames)) {
      spec_.aggregation = *s;
      agg_empty_ = false;
    }
    if (v[10] != nullptr) {
      const std::string d = string_value(*v[10]);
      bool found = false;
      for (const auto& n : defuzz_names) {
        if (d == n.fis) {
          defuzzifier_ = n.d;
          found = true;
        }
      }
      if (!found) {
        throw error(*v[10], "unknown DefuzzMethod '" + d + "' (custom MATLAB functions cannot be read)" +
                                suggest(d, names_of(defuzz_names)));
      }
    }
  }

  // ---------------------------------------------------------------------------- variables

  /// Where each term was defined, for the checks that need all variables (linear arity).
  struct TermSite {
    int line = 0;
    int column = 0;
  };

  void read_variables() {
    const int n_in = count_of(num_inputs_, Section::Kind::input, "NumInputs", "Input");
    for (int i = 1; i <= n_in; ++i) {
      InputVariable v;
      read_variable(*find_section(Section::Kind::input, i), v, false);
      spec_.inputs.push_back(std::move(v));
    }
    const int n_out = count_of(num_outputs_, Section::Kind::output, "NumOutputs", "Output");
    for (int i = 1; i <= n_out; ++i) {
      OutputVariable v;
      read_variable(*find_section(Section::Kind::output, i), v, true);
      spec_.outputs.push_back(std::move(v));
    }
    // Names must be unique across inputs and outputs (the rule language names them).
    std::vector<std::pair<std::string, const SourceLocation*>> seen;
    auto check = [&](const std::string& name, const SourceLocation& where) {
      for (const auto& [other, loc] : seen) {
        if (other == name) {
          throw Error("duplicate variable name '" + identifier_to_fis_name(name) + "' (first on line " +
                          std::to_string(loc->line) + ")",
                      where);
        }
      }
      seen.emplace_back(name, &where);
    };
    for (const InputVariable& v : spec_.inputs) check(v.name, v.where);
    for (const OutputVariable& v : spec_.outputs) check(v.name, v.where);
    // Sugeno linear terms: c_1 ... c_n c_0 over the n inputs.
    for (std::size_t o = 0; o < spec_.outputs.size(); ++o) {
      const OutputVariable& v = spec_.outputs[o];
      for (std::size_t t = 0; t < v.terms.size(); ++t) {
        if (const auto* lin = std::get_if<Linear>(&v.terms[t].mf)) {
          if (lin->coefficients.size() != spec_.inputs.size() + 1) {
            const TermSite& s = output_sites_[o][t];
            throw error(s.line, s.column,
                        "linear term '" + identifier_to_fis_name(v.terms[t].name) + "' needs NumInputs + 1 = " +
                            std::to_string(spec_.inputs.size() + 1) + " coefficients, found " +
                            std::to_string(lin->coefficients.size()));
          }
        }
      }
    }
    // The outputs' defuzzifiers: one DefuzzMethod for all; fuzzylite's 'hybrid' systems mix
    // Mamdani outputs (DefuzzMethod) with Takagi-Sugeno ones (only constant, linear and function
    // terms: weighted average, or weighted sum when DefuzzMethod says so).
    for (OutputVariable& v : spec_.outputs) {
      v.defuzzifier = defuzzifier_;
      if (type_ == "hybrid" && sugeno_terms(v)) {
        v.defuzzifier = defuzzifier_ == Defuzzifier::weighted_sum ? Defuzzifier::weighted_sum
                                                                  : Defuzzifier::weighted_average;
      }
    }
    bool mamdani = false;
    for (const OutputVariable& v : spec_.outputs) {
      if (v.defuzzifier != Defuzzifier::weighted_average && v.defuzzifier != Defuzzifier::weighted_sum)
        mamdani = true;
    }
    if (mamdani && imp_empty_ && imp_ != nullptr)
      throw error(*imp_, "ImpMethod is empty, but the system has Mamdani outputs (write 'min' or 'prod')");
    if (mamdani && agg_empty_ && agg_ != nullptr)
      throw error(*agg_, "AggMethod is empty, but the system has Mamdani outputs (write 'max' or 'sum')");
  }

  static bool sugeno_terms(const OutputVariable& v) {
    return std::all_of(v.terms.begin(), v.terms.end(), [](const Term& t) {
      return std::holds_alternative<Singleton>(t.mf) || std::holds_alternative<Linear>(t.mf) ||
             std::holds_alternative<Function>(t.mf);
    });
  }

  /// NumInputs / NumOutputs against the [InputN] / [OutputN] sections.
  int count_of(const Entry* declared, Section::Kind kind, const char* key, const char* prefix) const {
    int present = 0;
    for (const Section& s : sections_)
      if (s.kind == kind) present = std::max(present, s.index);
    const int n = declared != nullptr ? count_value(*declared, 0) : present;
    for (const Section& s : sections_) {
      if (s.kind == kind && s.index > n) {
        throw error(s.line, s.column,
                    "section [" + std::string(prefix) + std::to_string(s.index) + "] but " + key + " = " +
                        std::to_string(n));
      }
    }
    for (int i = 1; i <= n; ++i) {
      if (find_section(kind, i) == nullptr) {
        const int line = declared != nullptr ? declared->line : system_->line;
        const int column = declared != nullptr ? declared->value_column : system_->column;
        throw error(line, column,
                    "missing section [" + std::string(prefix) + std::to_string(i) + "] (" + key + " = " +
                        std::to_string(n) + ")");
      }
    }
    return n;
  }

  template <class Var>
  void read_variable(const Section& s, Var& v, bool output) {
    const std::string kind = output ? "Output" : "Input";
    const std::string section = kind + std::to_string(s.index);
    static const std::vector<std::string> input_keys{"Name", "Range", "NumMFs", "Enabled", "LockRange"};
    static const std::vector<std::string> output_keys{"Name",    "Range",        "NumMFs",   "Enabled",
                                                      "Default", "LockPrevious", "LockRange"};
    const auto k = keyed(s, output ? output_keys : input_keys, section);
    if (k[0] == nullptr) throw error(s.line, s.column, "[" + section + "] has no Name");
    const std::string fis_name = string_value(*k[0]);
    const std::string what = (output ? "output " : "input ") + std::string("'") + fis_name + "'";
    v.name = identifier(fis_name, k[0]->line, k[0]->value_column + (k[0]->value.front() == '\'' ? 1 : 0),
                        "name of " + what);
    v.where = at(k[0]->line, k[0]->value_column);
    if (k[1] == nullptr) throw error(s.line, s.column, "[" + section + "] has no Range");
    {
      Cursor c = cursor(*k[1]);
      const Numbers r = bracket_numbers(c, k[1]->line, false, "range");
      expect_end(c, k[1]->line);
      if (r.values.size() != 2) {
        throw error(k[1]->line, r.open_column,
                    "expected two numbers [MIN MAX] for the range, found " + std::to_string(r.values.size()));
      }
      v.min = r.values[0];
      v.max = r.values[1];
      if (!(v.min < v.max)) {
        throw error(k[1]->line, r.open_column,
                    std::string(v.min == v.max ? "empty" : "inverted") + " range [" + format_number(v.min) +
                        " " + format_number(v.max) + "] of " + what + " (MIN < MAX required)");
      }
    }
    if (k[3] != nullptr) {
      if (count_value(*k[3], 0) != 1)
        throw error(*k[3], "disabled variables (Enabled=0) are not supported");
    }
    if (k[output ? 6 : 4] != nullptr) {
      const Entry& e = *k[output ? 6 : 4];
      const int lock = count_value(e, 0);
      if (lock > 1) throw error(e, "LockRange must be 0 or 1");
      if constexpr (std::is_same_v<Var, OutputVariable>) {
        v.lock_range = lock == 1;
      } else {
        v.out_of_range = lock == 1 ? OutOfRange::clamp : OutOfRange::extrapolate;
      }
    }
    if constexpr (std::is_same_v<Var, OutputVariable>) {
      v.default_value = std::numeric_limits<double>::quiet_NaN();
      if (k[4] != nullptr) {
        if (!is_nan_word(k[4]->value)) v.default_value = number_at(k[4]->value, k[4]->line, k[4]->value_column, false, "Default");
      }
      if (k[5] != nullptr) {
        const int lock = count_value(*k[5], 0);
        if (lock > 1) throw error(*k[5], "LockPrevious must be 0 or 1");
        v.lock_previous = lock == 1;
      }
    }
    // MFk lines.
    std::vector<const Entry*> mfs;
    for (const Entry& e : s.entries) {
      if (!(e.key.size() > 2 && e.key.compare(0, 2, "MF") == 0 && is_digit(e.key[2]))) continue;
      int idx = 0;
      const auto [ptr, ec] = std::from_chars(e.key.data() + 2, e.key.data() + e.key.size(), idx);
      if (ec != std::errc() || ptr != e.key.data() + e.key.size() || idx < 1) {
        throw error(e.line, e.key_column, "expected MF followed by a number from 1, found '" + e.key + "'");
      }
      if (static_cast<std::size_t>(idx) > mfs.size()) mfs.resize(static_cast<std::size_t>(idx), nullptr);
      if (mfs[static_cast<std::size_t>(idx - 1)] != nullptr) {
        throw error(e.line, e.key_column,
                    "duplicate " + e.key + " in [" + section + "] (first on line " +
                        std::to_string(mfs[static_cast<std::size_t>(idx - 1)]->line) + ")");
      }
      mfs[static_cast<std::size_t>(idx - 1)] = &e;
    }
    const int declared = k[2] != nullptr ? count_value(*k[2], 1) : to_int(mfs.size());
    if (declared == 0) throw error(s.line, s.column, "[" + section + "] has no membership functions");
    if (mfs.size() > static_cast<std::size_t>(declared)) {
      const Entry& e = *mfs.back();
      throw error(e.line, e.key_column, e.key + " but NumMFs = " + std::to_string(declared));
    }
    for (int i = 1; i <= declared; ++i) {
      if (static_cast<std::size_t>(i) > mfs.size() || mfs[static_cast<std::size_t>(i - 1)] == nullptr) {
        const int line = k[2] != nullptr ? k[2]->line : s.line;
        const int column = k[2] != nullptr ? k[2]->value_column : s.column;
        throw error(line, column,
                    "missing MF" + std::to_string(i) + " in [" + section + "] (NumMFs = " + std::to_string(declared) + ")");
      }
    }
    std::vector<TermSite> sites;
    for (const Entry* e : mfs) {
      TermSite site;
      v.terms.push_back(read_term(*e, what, site));
      sites.push_back(site);
      for (std::size_t j = 0; j + 1 < v.terms.size(); ++j) {
        if (v.terms[j].name == v.terms.back().name) {
          throw error(site.line, v.terms.back().where.column,
                      "duplicate membership function name '" + identifier_to_fis_name(v.terms.back().name) +
                          "' in " + what + " (first on line " + std::to_string(v.terms[j].where.line) + ")");
        }
      }
    }
    if (output) output_sites_.push_back(std::move(sites));
    try {
      validate(v);
    } catch (const Error& e) {
      throw relocate(e, v.where.line, v.where.column);
    }
  }

  /// MFk = 'name' : 'type' , [p1 p2 ...]   (fuzzylite: 'function', [formula])
  Term read_term(const Entry& e, const std::string& owner, TermSite& site) const {
    Cursor c = cursor(e);
    auto quoted_or_word = [&](char stop, const std::string& what, int& column) {
      c.skip_space();
      column = c.column();
      if (c.pos >= c.end) throw error(e.line, c.column(), "missing " + what);
      std::string out;
      if (c.line[c.pos] == '\'') {
        const std::size_t close = c.line.find('\'', c.pos + 1);
        if (close == std::string_view::npos || close >= c.end)
          throw error(e.line, to_int(c.end + 1), "missing closing quote (') of the " + what);
        out = std::string(c.line.substr(c.pos + 1, close - c.pos - 1));
        column = to_int(c.pos + 2);
        c.pos = close + 1;
      } else {
        const std::size_t start = c.pos;
        while (c.pos < c.end && c.line[c.pos] != stop) ++c.pos;
        std::size_t last = c.pos;
        while (last > start && is_space(c.line[last - 1])) --last;
        out = std::string(c.line.substr(start, last - start));
      }
      if (out.empty()) throw error(e.line, column, "empty " + what);
      return out;
    };
    auto expect = [&](char ch, const std::string& after) {
      if (c.peek() != ch) {
        throw error(e.line, c.column(),
                    std::string("expected '") + ch + "' after the " + after +
                        " (MFk = 'name':'type',[parameters])");
      }
      ++c.pos;
    };
    int name_column = 0;
    const std::string fis_name = quoted_or_word(':', "membership function name", name_column);
    expect(':', "name");
    int type_column = 0;
    const std::string type = quoted_or_word(',', "membership function type", type_column);
    expect(',', "type");
    Term t;
    t.name = identifier(fis_name, e.line, name_column, "membership function name");
    t.where = at(e.line, name_column);
    site = TermSite{e.line, 0};
    const MfName* mf = nullptr;
    for (const MfName& m : mf_names)
      if (type == m.fis) mf = &m;
    if (mf == nullptr) {
      throw error(e.line, type_column,
                  "unknown membership function type '" + type + "' (custom MATLAB functions cannot be read)" +
                      suggest(type, names_of(mf_names)));
    }
    const std::string prefix = e.key + " '" + fis_name + "' of " + owner + ": ";
    if (std::string_view(mf->ours) == "function") {
      // fuzzylite: the formula between the brackets, as written.
      if (c.peek() != '[') throw error(e.line, c.column(), "expected '[' before the formula");
      const std::size_t open = c.pos;
      const std::size_t close = c.line.rfind(']', c.end - 1);
      if (close == std::string_view::npos || close <= open || close >= c.end)
        throw error(e.line, to_int(c.end + 1), "missing ']' after the formula");
      std::string formula(c.line.substr(open + 1, close - open - 1));
      const auto b = formula.find_first_not_of(" \t");
      const auto l = formula.find_last_not_of(" \t");
      formula = b == std::string::npos ? std::string{} : formula.substr(b, l - b + 1);
      if (formula.empty()) throw error(e.line, to_int(open + 1), prefix + "empty formula");
      c.pos = close + 1;
      expect_end(c, e.line);
      site.column = to_int(open + 1);
      t.mf = Function{formula};
      return t;
    }
    const Numbers p = bracket_numbers(c, e.line, true, "parameters");
    expect_end(c, e.line);
    site.column = p.open_column;
    try {
      t.mf = make_membership(mf->ours, p.values);
    } catch (const Error& err) {
      throw relocate(err, e.line, p.open_column, prefix);
    }
    return t;
  }

  // ---------------------------------------------------------------------------- [Rules]

  /// One decoded index: the term (or no_term for fuzzylite's "any") and the hedges.
  struct Code {
    bool used = false;
    std::size_t term = 0;
    std::vector<Hedge> hedges;
  };

  Code decode(double v, int line, int column, std::size_t terms, const std::string& who, bool conclusion) const {
    Code out;
    if (v == 0.0) return out;
    out.used = true;
    const double a = std::fabs(v);
    const double index = std::trunc(a);
    if (index == 0.0) {
      if (std::round(100.0 * a) == 99.0 && !conclusion) {  // fuzzylite's "any"
        out.term = no_term;
        if (v < 0) out.hedges.push_back(Hedge::not_);
        out.hedges.push_back(Hedge::any);
        return out;
      }
      throw error(line, column,
                  "index " + format_number(v) + " of " + who +
                      " has no term (0 = not used; 1.." + std::to_string(terms) + " = a membership function)");
    }
    if (index > static_cast<double>(terms)) {
      throw error(line, column,
                  "index " + format_number(v) + " refers to membership function " + format_number(index) + " but " +
                      who + " has " + std::to_string(terms));
    }
    out.term = static_cast<std::size_t>(index) - 1;
    const double e = std::round(100.0 * (a - index)) / 10.0;  // the toolkit's hedge
    if (v < 0) out.hedges.push_back(Hedge::not_);
    if (e == 2.0) {
      out.hedges.push_back(Hedge::very);
    } else if (e == 0.5) {
      out.hedges.push_back(Hedge::somewhat);
    } else if (e != 0.0) {
      out.hedges.push_back(Hedge::power(e));
    }
    return out;
  }

  void read_rules() {
    const Section* rules = find_section(Section::Kind::rules);
    std::size_t count = rules != nullptr ? rules->entries.size() : 0;
    if (num_rules_ != nullptr) {
      const int declared = count_value(*num_rules_, 0);
      if (static_cast<std::size_t>(declared) != count) {
        if (rules == nullptr)
          throw error(*num_rules_, "NumRules = " + std::to_string(declared) + " but the file has no [Rules] section");
        throw error(*num_rules_, "NumRules = " + std::to_string(declared) + " but [Rules] has " +
                                     std::to_string(count) + (count == 1 ? " rule" : " rules"));
      }
    }
    if (rules == nullptr) return;
    for (const Entry& e : rules->entries) spec_.rules.push_back(read_rule(e));
  }

  Rule read_rule(const Entry& e) const {
    Cursor c = cursor(e);
    struct Token {
      std::string_view text;
      int column;
    };
    auto next_number = [&]() -> std::optional<Token> {
      c.skip_space();
      if (c.pos >= c.end) return std::nullopt;
      const char ch = c.line[c.pos];
      if (ch == ',' || ch == '(' || ch == ')' || ch == ':') return std::nullopt;
      const std::size_t start = c.pos;
      while (c.pos < c.end && !is_space(c.line[c.pos]) && c.line[c.pos] != ',' && c.line[c.pos] != '(' &&
             c.line[c.pos] != ')' && c.line[c.pos] != ':')
        ++c.pos;
      return Token{c.line.substr(start, c.pos - start), to_int(start + 1)};
    };
    const std::string shape = " (a rule is 'i1 i2 ..., o1 o2 ... (weight) : 1|2')";
    auto expect = [&](char ch, const std::string& what) {
      if (c.peek() != ch) {
        if (c.pos >= c.end) throw error(e.line, c.column(), "the rule ends early: expected " + what + shape);
        throw error(e.line, c.column(), "expected " + what + shape);
      }
      ++c.pos;
    };
    Rule r;
    r.where = at(e.line, e.value_column);
    // Antecedent.
    const std::size_t n_in = spec_.inputs.size();
    const std::size_t n_out = spec_.outputs.size();
    std::vector<Code> in;
    for (;;) {
      const auto t = next_number();
      if (!t) break;
      if (in.size() == n_in) {
        throw error(e.line, t->column,
                    "too many input indices: the system has " + std::to_string(n_in) +
                        (n_in == 1 ? " input" : " inputs") + " (missing ','?)");
      }
      const double v = number_at(t->text, e.line, t->column, false, "an input index");
      in.push_back(decode(v, e.line, t->column, spec_.inputs[in.size()].terms.size(),
                          "input '" + identifier_to_fis_name(spec_.inputs[in.size()].name) + "'", false));
    }
    if (in.size() < n_in) {
      throw error(e.line, c.column(),
                  "expected " + std::to_string(n_in) + " input indices, found " + std::to_string(in.size()));
    }
    expect(',', "',' after the input indices");
    std::vector<Code> out;
    for (;;) {
      const auto t = next_number();
      if (!t) break;
      if (out.size() == n_out) {
        throw error(e.line, t->column,
                    "too many output indices: the system has " + std::to_string(n_out) +
                        (n_out == 1 ? " output" : " outputs"));
      }
      const double v = number_at(t->text, e.line, t->column, false, "an output index");
      out.push_back(decode(v, e.line, t->column, spec_.outputs[out.size()].terms.size(),
                           "output '" + identifier_to_fis_name(spec_.outputs[out.size()].name) + "'", true));
    }
    if (out.size() < n_out) {
      throw error(e.line, c.column(),
                  "expected " + std::to_string(n_out) + " output indices, found " + std::to_string(out.size()));
    }
    expect('(', "'(' and the rule's weight");
    const auto w = next_number();
    if (!w) throw error(e.line, c.column(), "missing weight inside '( )'");
    r.weight = number_at(w->text, e.line, w->column, false, "the weight");
    if (r.weight < 0.0 || r.weight > 1.0)
      throw error(e.line, w->column, "weight " + std::string(w->text) + " is outside [0, 1]");
    expect(')', "')' after the weight");
    expect(':', "':' and the connective (1 = and, 2 = or)");
    const auto conn = next_number();
    if (!conn) throw error(e.line, c.column(), "missing connective after ':' (1 = and, 2 = or)");
    if (conn->text != "1" && conn->text != "2") {
      throw error(e.line, conn->column,
                  "connective must be 1 (and) or 2 (or), found '" + std::string(conn->text) + "'");
    }
    const Connective connective = conn->text == "1" ? Connective::and_ : Connective::or_;
    if (!c.at_end()) {
      throw error(e.line, c.column(),
                  "unexpected text '" + std::string(c.line.substr(c.pos, c.end - c.pos)) + "' after the rule");
    }
    // Build.
    std::size_t props = 0;
    for (std::size_t i = 0; i < n_in; ++i) {
      if (!in[i].used) continue;
      r.antecedent.push_back(Step::prop(Proposition{i, in[i].term, in[i].hedges, false}));
      if (++props >= 2) r.antecedent.push_back(Step::op(connective));
    }
    if (props == 0) {
      throw error(e.line, e.value_column,
                  "the rule has no condition (every input index is 0); fuzzylite's exporter writes such "
                  "rules for conditions on output variables (chained systems), which a .fis cannot express");
    }
    if (props >= 2) {
      const bool empty = connective == Connective::and_ ? and_empty_ && and_ != nullptr
                                                        : or_empty_ && or_ != nullptr;
      if (empty) {
        throw error(e.line, conn->column,
                    std::string(connective == Connective::and_ ? "AndMethod" : "OrMethod") +
                        " is empty in [System], but this rule joins its conditions with it");
      }
    }
    for (std::size_t j = 0; j < n_out; ++j) {
      if (!out[j].used) continue;
      r.consequent.push_back(Conclusion{j, out[j].term, out[j].hedges});
    }
    if (r.consequent.empty()) {
      throw error(e.line, e.value_column, "the rule has no conclusion (every output index is 0)");
    }
    try {
      r.text = to_string(r, spec_.inputs, spec_.outputs);
    } catch (const Error&) {
      r.text = e.value;
    }
    return r;
  }

  std::string file_;
  std::vector<std::string> lines_;
  std::vector<Section> sections_;
  EngineSpec spec_;
  const Section* system_ = nullptr;
  const Entry* num_inputs_ = nullptr;
  const Entry* num_outputs_ = nullptr;
  const Entry* num_rules_ = nullptr;
  const Entry* and_ = nullptr;
  const Entry* or_ = nullptr;
  const Entry* imp_ = nullptr;
  const Entry* agg_ = nullptr;
  bool and_empty_ = true;
  bool or_empty_ = true;
  bool imp_empty_ = true;
  bool agg_empty_ = true;
  std::string type_ = "mamdani";
  Defuzzifier defuzzifier_ = Defuzzifier::centroid;
  std::vector<std::vector<TermSite>> output_sites_;
};

// ------------------------------------------------------------------------------------------------
// The writer

[[noreturn]] void refuse(const std::string& feature, const std::string& element) {
  throw Error("cannot write a .fis: " + feature + " (" + element + ")");
}

std::string fis_tnorm(TNorm t) {
  for (const auto& n : tnorm_names)
    if (n.norm == t) return n.fis;
  return "min";
}
std::string fis_snorm(SNorm s) {
  for (const auto& n : snorm_names)
    if (n.norm == s) return n.fis;
  return "max";
}
std::string fis_defuzzifier(Defuzzifier d) {
  for (const auto& n : defuzz_names)
    if (n.d == d) return n.fis;
  return "centroid";
}

std::string numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ' ';
    out += format_number(v[i]);
  }
  return out + "]";
}

/// 'type',[parameters] in the .fis order of the type.
std::string fis_term(const Term& t, const std::string& owner, std::size_t inputs) {
  struct V {
    const std::string& who;
    std::size_t inputs;
    std::string operator()(const Triangle& m) const { return "'trimf'," + numbers({m.a, m.b, m.c}); }
    std::string operator()(const Trapezoid& m) const { return "'trapmf'," + numbers({m.a, m.b, m.c, m.d}); }
    std::string operator()(const Rectangle& m) const { return "'rectmf'," + numbers({m.start, m.end}); }
    std::string operator()(const Gaussian& m) const { return "'gaussmf'," + numbers({m.sigma, m.mean}); }
    std::string operator()(const Gaussian2& m) const {
      return "'gauss2mf'," + numbers({m.sigma1, m.mean1, m.sigma2, m.mean2});
    }
    std::string operator()(const Bell& m) const { return "'gbellmf'," + numbers({m.width, m.slope, m.center}); }
    std::string operator()(const Sigmoid& m) const { return "'sigmf'," + numbers({m.slope, m.inflection}); }
    std::string operator()(const SigmoidDifference& m) const {
      return "'dsigmf'," + numbers({m.rising, m.left, m.falling, m.right});
    }
    std::string operator()(const SigmoidProduct& m) const {
      return "'psigmf'," + numbers({m.rising, m.left, m.falling, m.right});
    }
    std::string operator()(const SShape& m) const { return "'smf'," + numbers({m.start, m.end}); }
    std::string operator()(const ZShape& m) const { return "'zmf'," + numbers({m.start, m.end}); }
    std::string operator()(const PiShape& m) const {
      return "'pimf'," + numbers({m.bottom_left, m.top_left, m.top_right, m.bottom_right});
    }
    std::string operator()(const Ramp& m) const { return "'rampmf'," + numbers({m.start, m.end}); }
    std::string operator()(const Cosine& m) const { return "'cosinemf'," + numbers({m.center, m.width}); }
    std::string operator()(const Concave& m) const { return "'concavemf'," + numbers({m.inflection, m.end}); }
    std::string operator()(const Spike& m) const { return "'spikemf'," + numbers({m.center, m.width}); }
    std::string operator()(const Binary& m) const { return "'binarymf'," + numbers({m.start, m.direction}); }
    std::string operator()(const PiecewiseLinear& m) const {
      std::vector<double> flat;
      for (const auto& [x, y] : m.points) {
        flat.push_back(x);
        flat.push_back(y);
      }
      return "'discretemf'," + numbers(flat);
    }
    std::string operator()(const Singleton& m) const { return "'constant'," + numbers({m.value}); }
    std::string operator()(const Linear& m) const {
      if (m.coefficients.size() != inputs + 1) {
        refuse("a linear term with " + std::to_string(m.coefficients.size()) + " coefficients for " +
                   std::to_string(inputs) + " inputs (c1 ... cn c0 needed)",
               who);
      }
      return "'linear'," + numbers(m.coefficients);
    }
    std::string operator()(const Function&) const {
      refuse("Function terms have no MATLAB/Octave equivalent", who);
    }
  };
  return std::visit(V{owner, inputs}, t.mf);
}

/// The index code of "variable is [hedges] term": term + hedge / 10, negative for NOT.
std::string fis_code(std::size_t term, const std::vector<Hedge>& hedges, const std::string& who) {
  std::size_t i = 0;
  bool negate = false;
  if (i < hedges.size() && hedges[i].kind() == Hedge::not_) {
    negate = true;
    ++i;
  }
  if (i < hedges.size() && hedges[i].kind() == Hedge::any) {
    if (negate) refuse("'not any' has no .fis code", who);
    if (i + 1 != hedges.size()) refuse("hedges after 'any'", who);
    return "0.99";  // fuzzylite's code for "any"
  }
  double e = 0.0;
  if (i < hedges.size()) {
    const Hedge h = hedges[i];
    switch (h.kind()) {
      case Hedge::very: e = 2.0; break;
      case Hedge::somewhat: e = 0.5; break;
      case Hedge::pow_: e = h.exponent(); break;
      default:
        refuse("hedge '" + std::string(name(h)) +
                   "' has no .fis code (only not, very, somewhat and power(e) with e = 0.1, 0.2, ... 9.9)",
               who);
    }
    ++i;
  }
  if (i != hedges.size()) {
    refuse("a .fis holds at most one hedge (very, somewhat or power(e)) with an optional outer not", who);
  }
  std::string code = std::to_string(term + 1);
  if (e != 0.0) {
    const double tenths = std::round(e * 10.0);
    if (!(tenths >= 1.0 && tenths <= 99.0) || tenths / 10.0 != e) {
      refuse("hedge power(" + format_number(e) +
                 ") has no .fis code (the exponent must be a multiple of 0.1 in [0.1, 9.9])",
             who);
    }
    const int dd = static_cast<int>(tenths);
    char frac[16];
    if (dd % 10 == 0)
      std::snprintf(frac, sizeof frac, ".%d", dd / 10);
    else
      std::snprintf(frac, sizeof frac, ".%02d", dd);
    code += frac;
  }
  return negate ? "-" + code : code;
}

bool weighted(Defuzzifier d) { return d == Defuzzifier::weighted_average || d == Defuzzifier::weighted_sum; }

std::string fis_string(const std::string& s, const std::string& who) {
  for (char c : s) {
    if (c == '\'' || c == '\n' || c == '\r') refuse("a quote or line break in a name", who);
  }
  return "'" + s + "'";
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Names

std::string fis_name_to_identifier(std::string_view name) {
  if (name.empty()) throw Error("empty name");
  std::string out;
  for (const char c : name) {
    if (is_alnum(c) || c == '_') {
      out += c;
    } else if (c == '-') {
      out += "__";
    } else {
      throw Error("name '" + std::string(name) + "' has the character '" + std::string(1, c) +
                  "' (names may have letters, digits, '_' and '-')");
    }
  }
  if (is_digit(out.front())) out.insert(out.begin(), '_');
  if (is_rule_keyword(out)) out += '_';
  return out;
}

std::string identifier_to_fis_name(std::string_view identifier) {
  std::string s(identifier);
  if (s.size() > 1 && s.back() == '_' && is_rule_keyword(std::string_view(s).substr(0, s.size() - 1))) s.pop_back();
  if (s.size() > 1 && s[0] == '_' && is_digit(s[1])) s.erase(0, 1);
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '_' && i + 1 < s.size() && s[i + 1] == '_') {
      out += '-';
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

// ------------------------------------------------------------------------------------------------

EngineSpec read_fis(std::string_view text, const std::string& file) {
  EngineSpec spec = Reader(text, file).run();
  detail::apply_semantics_pragma(text, file, spec);
  return spec;
}

EngineSpec read_fis_file(const std::string& path) { return read_fis(detail::read_text_file(path, ".fis file"), path); }

std::string write_fis(const EngineSpec& spec) {
  const std::string engine = "engine '" + spec.name + "'";
  if (spec.inputs.empty()) refuse("a .fis needs at least one input", engine);
  if (spec.outputs.empty()) refuse("a .fis needs at least one output", engine);
  // Rule blocks: one, with the engine's operators.
  if (spec.blocks.size() > 1) {
    refuse("several rule blocks (a .fis has one [Rules] section with the [System] operators)", engine);
  }
  if (spec.blocks.size() == 1) {
    const RuleBlock& b = spec.blocks.front();
    const std::string who = "rule block '" + b.name + "'";
    if (b.conjunction && *b.conjunction != spec.conjunction) refuse("a rule block's own conjunction", who);
    if (b.disjunction && *b.disjunction != spec.disjunction) refuse("a rule block's own disjunction", who);
    if (b.implication && *b.implication != spec.implication) refuse("a rule block's own implication", who);
  }
  // Type and DefuzzMethod: one defuzzifier for the Mamdani outputs, one for the Sugeno ones.
  std::optional<Defuzzifier> mamdani, sugeno;
  for (const OutputVariable& v : spec.outputs) {
    const std::string who = "output '" + v.name + "'";
    std::optional<Defuzzifier>& slot = weighted(v.defuzzifier) ? sugeno : mamdani;
    if (slot && *slot != v.defuzzifier) {
      refuse("outputs with different defuzzifiers (" + std::string(name(*slot)) + ", " +
                 std::string(name(v.defuzzifier)) + "): a .fis has one DefuzzMethod",
             who);
    }
    slot = v.defuzzifier;
    if (v.aggregation && *v.aggregation != spec.aggregation) {
      refuse("an output's own aggregation (" + std::string(name(*v.aggregation)) +
                 ") differing from the engine's (" + std::string(name(spec.aggregation)) + ")",
             who);
    }
  }
  std::string type = "mamdani";
  Defuzzifier defuzz = Defuzzifier::centroid;
  if (mamdani && sugeno) {
    // fuzzylite's 'hybrid': read back as Sugeno exactly the outputs with only constant/linear terms.
    type = "hybrid";
    defuzz = *mamdani;
    if (*sugeno != Defuzzifier::weighted_average) {
      refuse("a hybrid system's Takagi-Sugeno outputs must use the weighted average", engine);
    }
    for (const OutputVariable& v : spec.outputs) {
      const bool only_sugeno_terms = std::all_of(v.terms.begin(), v.terms.end(), [](const Term& t) {
        return std::holds_alternative<Singleton>(t.mf) || std::holds_alternative<Linear>(t.mf) ||
               std::holds_alternative<Function>(t.mf);
      });
      if (weighted(v.defuzzifier) != only_sugeno_terms) {
        refuse(weighted(v.defuzzifier)
                   ? "in a system mixing Mamdani and Takagi-Sugeno outputs, a weighted-average output needs "
                     "constant or linear terms only"
                   : "in a system mixing Mamdani and Takagi-Sugeno outputs, a Mamdani output cannot have "
                     "only constant or linear terms",
               "output '" + v.name + "'");
      }
    }
  } else if (sugeno) {
    type = "sugeno";
    defuzz = *sugeno;
  } else {
    defuzz = *mamdani;
  }

  // Rules, checked before anything is written.
  std::vector<std::string> rule_lines;
  for (std::size_t r = 0; r < spec.rules.size(); ++r) {
    const Rule& rule = spec.rules[r];
    const std::string who = "rule " + std::to_string(r + 1) + (rule.text.empty() ? "" : " '" + rule.text + "'");
    std::vector<std::string> in(spec.inputs.size(), "0");
    std::vector<std::string> out(spec.outputs.size(), "0");
    // The postfix program must be p1 p2 op p3 op ... (flat, one connective): check its shape.
    if (rule.antecedent.size() % 2 == 0) refuse("a malformed antecedent", who);
    for (std::size_t s = 0; s < rule.antecedent.size(); ++s) {
      const bool expect_prop = s == 0 || s % 2 == 1;
      if ((rule.antecedent[s].kind == Step::Kind::proposition) != expect_prop) {
        refuse("nested conditions (a .fis joins all conditions of a rule with one connective)", who);
      }
    }
    std::optional<Connective> connective;
    std::size_t props = 0;
    bool any_used = false;
    for (std::size_t s = 0; s < rule.antecedent.size(); ++s) {
      const Step& step = rule.antecedent[s];
      if (step.kind == Step::Kind::connective) {
        if (connective && *connective != step.connective) {
          refuse("'and' and 'or' in one rule (a .fis joins all conditions of a rule with one connective)", who);
        }
        connective = step.connective;
        continue;
      }
      const Proposition& p = step.proposition;
      if (p.output) refuse("a condition on an output variable (chained systems)", who);
      if (p.variable >= spec.inputs.size()) refuse("a condition on an unknown input", who);
      if (in[p.variable] != "0") {
        refuse("two conditions on input '" + spec.inputs[p.variable].name + "' (a .fis has one index per input)",
               who);
      }
      const bool any = !p.hedges.empty() && p.hedges.back().kind() == Hedge::any;
      if (!any && p.term >= spec.inputs[p.variable].terms.size()) refuse("a condition on an unknown term", who);
      any_used = any_used || any;
      in[p.variable] = fis_code(any ? 0 : p.term, p.hedges, who);
      ++props;
    }
    if (props == 0) refuse("a rule without conditions", who);
    if (any_used && connective == Connective::or_) {
      refuse("'is any' in an 'or' rule (MATLAB and Octave read its code as 'not used')", who);
    }
    if (rule.consequent.empty()) refuse("a rule without conclusions", who);
    for (const Conclusion& c : rule.consequent) {
      if (c.variable >= spec.outputs.size()) refuse("a conclusion on an unknown output", who);
      if (c.term >= spec.outputs[c.variable].terms.size()) refuse("a conclusion on an unknown term", who);
      if (out[c.variable] != "0") {
        refuse("two conclusions on output '" + spec.outputs[c.variable].name + "' (a .fis has one index per output)",
               who);
      }
      if (!c.hedges.empty() && c.hedges.back().kind() == Hedge::any) refuse("'any' in a conclusion", who);
      out[c.variable] = fis_code(c.term, c.hedges, who);
    }
    if (!(rule.weight >= 0.0 && rule.weight <= 1.0)) refuse("a weight outside [0, 1]", who);
    std::string line;
    for (std::size_t i = 0; i < in.size(); ++i) line += (i ? " " : "") + in[i];
    line += ", ";
    for (std::size_t j = 0; j < out.size(); ++j) line += (j ? " " : "") + out[j];
    line += " (" + format_number(rule.weight) + ") : ";
    line += connective == Connective::or_ ? "2" : "1";
    rule_lines.push_back(std::move(line));
  }

  std::ostringstream os;
  // The settings a .fis has no key for (MATLAB, Octave and fuzzylite skip the comment).
  os << "% " << detail::semantics_pragma(spec) << "\n";
  os << "[System]\n";
  os << "Name=" << fis_string(spec.name, engine) << "\n";
  os << "Type='" << type << "'\n";
  os << "Version=2.0\n";
  os << "NumInputs=" << spec.inputs.size() << "\n";
  os << "NumOutputs=" << spec.outputs.size() << "\n";
  os << "NumRules=" << spec.rules.size() << "\n";
  os << "AndMethod='" << fis_tnorm(spec.conjunction) << "'\n";
  os << "OrMethod='" << fis_snorm(spec.disjunction) << "'\n";
  os << "ImpMethod='" << fis_tnorm(spec.implication) << "'\n";
  os << "AggMethod='" << fis_snorm(spec.aggregation) << "'\n";
  os << "DefuzzMethod='" << fis_defuzzifier(defuzz) << "'\n";
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const InputVariable& v = spec.inputs[i];
    const std::string who = "input '" + v.name + "'";
    os << "\n[Input" << i + 1 << "]\n";
    os << "Name=" << fis_string(identifier_to_fis_name(v.name), who) << "\n";
    os << "Range=" << numbers({v.min, v.max}) << "\n";
    if (v.out_of_range) {
      // fuzzylite's lock-range: 1 = clamp, 0 = evaluate where the input is.
      if (*v.out_of_range != OutOfRange::error)  // 'error' is in the fuzzytrack comment line only
        os << "LockRange=" << (*v.out_of_range == OutOfRange::clamp ? 1 : 0) << "\n";
    }
    os << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      os << "MF" << t + 1 << "=" << fis_string(identifier_to_fis_name(v.terms[t].name), who) << ":"
         << fis_term(v.terms[t], "term '" + v.terms[t].name + "' of " + who, spec.inputs.size()) << "\n";
    }
  }
  for (std::size_t j = 0; j < spec.outputs.size(); ++j) {
    const OutputVariable& v = spec.outputs[j];
    const std::string who = "output '" + v.name + "'";
    os << "\n[Output" << j + 1 << "]\n";
    os << "Name=" << fis_string(identifier_to_fis_name(v.name), who) << "\n";
    os << "Range=" << numbers({v.min, v.max}) << "\n";
    // fuzzylite's keys, only where they change what the file means.
    if (v.default_value && !std::isnan(*v.default_value)) os << "Default=" << format_number(*v.default_value) << "\n";
    if (v.lock_previous) os << "LockPrevious=1\n";
    if (v.lock_range) os << "LockRange=1\n";
    os << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      os << "MF" << t + 1 << "=" << fis_string(identifier_to_fis_name(v.terms[t].name), who) << ":"
         << fis_term(v.terms[t], "term '" + v.terms[t].name + "' of " + who, spec.inputs.size()) << "\n";
    }
  }
  os << "\n[Rules]\n";
  for (const std::string& l : rule_lines) os << l << "\n";
  return os.str();
}

}  // namespace fuzzy
