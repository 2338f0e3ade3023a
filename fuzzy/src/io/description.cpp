/// \file io/description.cpp
/// Engine description files (docs/engine-files.md). All three formats end up in one tree layout:
///
///     engine            name, conjunction, disjunction, implication, aggregation, out_of_range,
///                       integration, resolution, sugeno, conclusion_hedges, rules, rule (repeatable)
///     input NAME        range, out_of_range, term NAME (repeatable)
///     output NAME       range, term NAME (repeatable), defuzzifier, default, aggregation,
///                       resolution, lock_previous, lock_range
///     block [NAME]      conjunction, disjunction, implication, rules, rule (repeatable);
///                       any number of blocks, in order (EngineSpec::blocks)
///
/// INI is read by a small reader of our own (Boost's keeps no line numbers) that records where each
/// section, key and value starts, so that every diagnostic points at file:line:column. JSON and XML
/// are read with Boost.PropertyTree and normalised into the same layout; their diagnostics name the
/// file and the key path.
///
/// Order of checks: the whole file's syntax first, then the sections and keys in file order, then
/// the variables, then the rule files (against the variables just read).
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/io/ini.hpp"

// Boost.PropertyTree's JSON parser includes the deprecated <boost/bind.hpp>; keep it quiet.
#ifndef BOOST_BIND_GLOBAL_PLACEHOLDERS
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#endif
#include <algorithm>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/variable.hpp"
#include "../text.hpp"
#include "lex.hpp"
#include "read_file.hpp"

namespace fuzzy {
namespace {

using boost::property_tree::ptree;

// ------------------------------------------------------------------------------------------------
// Text helpers

bool is_space(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

using detail::iequal;
using detail::lower;
using detail::lowercase;

/// A word of a value and where it starts in that value (0-based).
struct Word {
  std::string_view text;
  std::size_t offset = 0;
};

std::vector<Word> split_words(std::string_view s) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i >= s.size()) break;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    out.push_back({s.substr(start, i - start), start});
  }
  return out;
}

std::string join_words(const std::vector<Word>& words) {
  std::string out;
  for (const Word& w : words) {
    if (!out.empty()) out += ' ';
    out += w.text;
  }
  return out;
}

/// [first, last) of `s` without surrounding white space.
std::pair<std::size_t, std::size_t> trimmed(std::string_view s) noexcept {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return {b, e};
}

int to_int(std::size_t v) noexcept {
  return v > static_cast<std::size_t>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max()
                                                                       : static_cast<int>(v);
}

/// Parses a finite decimal number, with an optional leading '+'.
bool parse_decimal(std::string_view s, double& out) noexcept {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
  return ec == std::errc() && ptr == last && std::isfinite(out);
}

/// A number as written in description files: a decimal ("-0.5", "1e-3"), a fraction of two
/// decimals computed as one double division ("1/3", "-4/3"), or nan, inf, +inf, -inf.
/// On failure `why` says what is wrong.
bool parse_number(std::string_view s, double& out, std::string& why) {
  const std::string low = lowercase(s);
  if (low == "nan" || low == "+nan" || low == "-nan") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (low == "inf" || low == "+inf" || low == "infinity" || low == "+infinity") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  if (low == "-inf" || low == "-infinity") {
    out = -std::numeric_limits<double>::infinity();
    return true;
  }
  if (const std::size_t slash = s.find('/'); slash != std::string_view::npos) {
    double num = 0.0;
    double den = 0.0;
    if (!parse_decimal(s.substr(0, slash), num) || !parse_decimal(s.substr(slash + 1), den)) {
      why = "expected a number or a fraction such as 1/3, found '" + std::string(s) + "'";
      return false;
    }
    if (den == 0.0) {
      why = "division by zero in '" + std::string(s) + "'";
      return false;
    }
    out = num / den;
    return true;
  }
  if (!parse_decimal(s, out)) {
    why = "expected a number, found '" + std::string(s) + "'";
    return false;
  }
  return true;
}

// ------------------------------------------------------------------------------------------------
// The document: a tree in the common layout, and (INI only) where each node was written.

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

  SourceLocation at(int line, int column) const {
    SourceLocation where{file, line, column, {}};
    if (line > 0 && static_cast<std::size_t>(line) <= lines.size())
      where.line_text = lines[static_cast<std::size_t>(line - 1)];
    return where;
  }
};

/// INI through fuzzy::ini (which keeps every position), turned into the common tree layout.
Document parse_ini(const std::string& file, const std::string& text) {
  ini::Document parsed = ini::parse(text, file);
  Document doc;
  doc.file = file;
  doc.positions = true;
  doc.lines = std::move(parsed.lines);
  for (const ini::Section& s : parsed.sections) {
    ptree* section = &doc.tree.push_back(ptree::value_type(s.name, ptree()))->second;
    doc.origins[section] = Origin{s.line, s.column, s.name_column, 0};
    for (const ini::Entry& e : s.entries) {
      ptree& node = section->push_back(ptree::value_type(e.key, ptree(e.value)))->second;
      doc.origins[&node] = Origin{e.line, e.key_column, e.name_column, e.value_column};
    }
  }
  return doc;
}

[[noreturn]] void fail_at_path(const std::string& file, const std::string& path, const std::string& message) {
  throw Error(path + ": " + message, SourceLocation{file, 0, 0, {}});
}

bool is_array(const ptree& node) {
  if (node.empty()) return false;
  return std::all_of(node.begin(), node.end(), [](const ptree::value_type& c) { return c.first.empty(); });
}

/// JSON: {"engine": {...}, "input e": {"range": "-1 1", "term NB": "triangle -1.5 -1 -0.5"}}.
/// Arrays are accepted for values: words are joined with spaces ("range": [-1, 1]), "rules" files
/// with commas, and each element of "rule" is one rule.
ptree normalize_json(const ptree& raw, const std::string& file) {
  ptree out;
  for (const auto& [section, body] : raw) {
    if (section.empty()) fail_at_path(file, "(top level)", "expected an object of sections, not an array");
    if (body.empty() && !body.data().empty())
      fail_at_path(file, section, "expected a section (an object of keys), not a value");
    if (is_array(body)) fail_at_path(file, section, "expected a section (an object of keys), not an array");
    ptree& sec = out.push_back(ptree::value_type(section, ptree()))->second;
    for (const auto& [key, value] : body) {
      const std::string path = section + "." + key;
      if (value.empty()) {
        sec.push_back(ptree::value_type(key, ptree(value.data())));
        continue;
      }
      if (!is_array(value)) fail_at_path(file, path, "expected a value or an array of values, not an object");
      std::vector<std::string> items;
      for (const auto& item : value) {
        if (!item.second.empty()) fail_at_path(file, path, "expected an array of plain values");
        items.push_back(item.second.data());
      }
      if (key == "rule") {
        for (const std::string& r : items) sec.push_back(ptree::value_type(key, ptree(r)));
        continue;
      }
      std::string joined;
      for (const std::string& s : items) {
        if (!joined.empty()) joined += key == "rules" ? ", " : " ";
        joined += s;
      }
      sec.push_back(ptree::value_type(key, ptree(joined)));
    }
  }
  return out;
}

/// The name="..." attribute of an XML element, appended to its tag ("input" -> "input e").
std::string xml_key(const std::string& tag, const ptree& element, const std::string& file,
                    const std::string& path) {
  const auto attrs = element.get_child_optional("<xmlattr>");
  if (!attrs) return tag;
  std::string key = tag;
  for (const auto& [attr, value] : *attrs) {
    if (attr != "name") fail_at_path(file, path, "unknown attribute '" + attr + "' (only 'name' is allowed)");
    key += " " + value.data();
  }
  return key;
}

/// XML: <fuzzy><engine><name>kp</name>...</engine><input name="e"><range>-1 1</range>
/// <term name="NB">triangle -1.5 -1 -0.5</term></input>...</fuzzy>. The root's tag is free.
ptree normalize_xml(const ptree& raw, const std::string& file) {
  const ptree* root = nullptr;
  for (const auto& [tag, element] : raw) {
    if (tag == "<xmlcomment>") continue;
    if (root != nullptr) fail_at_path(file, tag, "expected a single root element");
    root = &element;
  }
  if (root == nullptr) fail_at_path(file, "(document)", "no root element");
  ptree out;
  for (const auto& [tag, element] : *root) {
    if (tag == "<xmlcomment>") continue;
    if (tag == "<xmlattr>") fail_at_path(file, "(root)", "the root element takes no attributes");
    const std::string section = xml_key(tag, element, file, tag);
    ptree& sec = out.push_back(ptree::value_type(section, ptree()))->second;
    for (const auto& [child_tag, child] : element) {
      if (child_tag == "<xmlattr>" || child_tag == "<xmlcomment>") continue;
      const std::string path = section + "." + child_tag;
      const std::string key = xml_key(child_tag, child, file, path);
      for (const auto& [grandchild, unused] : child) {
        if (grandchild != "<xmlattr>" && grandchild != "<xmlcomment>")
          fail_at_path(file, section + "." + key, "expected text, found element <" + grandchild + ">");
      }
      sec.push_back(ptree::value_type(key, ptree(child.data())));
    }
  }
  return out;
}

/// "cannot read 'x.txt': unsupported extension '.txt' (known: .ini, .json, .xml)".
std::string unsupported_extension(const std::string& path, const std::string& verb) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string known;
  for (const std::string& e : engine_file_extensions()) known += (known.empty() ? "" : ", ") + e;
  return "cannot " + verb + " engine '" + path + "': " +
         (ext.empty() ? std::string("no extension") : "unsupported extension '" + ext + "'") +
         " (known: " + known + ")";
}

std::string read_file(const std::string& path) { return detail::read_text_file(path, "engine description"); }

enum class Format { ini, json, xml };

/// The format of a description by its extension: .json, .xml, anything else INI.
Format format_of(const std::string& path) {
  const std::string ext = lowercase(std::filesystem::path(path).extension().string());
  return ext == ".json" ? Format::json : ext == ".xml" ? Format::xml : Format::ini;
}

Document parse_document(const std::string& path, const std::string& text, Format format) {
  if (format == Format::ini) return parse_ini(path, text);

  Document doc;
  doc.file = path;
  doc.lines = lex::split_lines(text);
  // A UTF-8 byte order mark is accepted as in INI files (Boost's parsers reject it).
  std::istringstream in(text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text);
  ptree raw;
  try {
    if (format == Format::json) {
      boost::property_tree::read_json(in, raw);
      doc.tree = normalize_json(raw, path);
    } else {
      namespace xml = boost::property_tree::xml_parser;
      xml::read_xml(in, raw, xml::no_comments | xml::trim_whitespace);
      doc.tree = normalize_xml(raw, path);
    }
  } catch (const boost::property_tree::file_parser_error& e) {
    throw Error(e.message(), doc.at(to_int(e.line()), 0));
  }
  return doc;
}

// ------------------------------------------------------------------------------------------------
// From the tree to an EngineSpec

enum class Part { key, name, value };

/// A node of the tree with its key path ("input e.term NB") for JSON and XML messages.
struct Node {
  const ptree* tree = nullptr;
  std::string key;
  std::string path;
};

/// A rule file named by `rules`, where it was named, and the block its rules go to.
struct RuleFileRef {
  std::string name;
  Node node;
  std::size_t offset = 0;
  std::size_t block = 0;
};

struct InlineRule {
  Node node;
  std::size_t index = 0;  ///< 1-based among the inline rules of its section (JSON/XML messages)
  std::size_t block = 0;
};

const std::vector<std::string> section_kinds{"engine", "input", "output", "block"};
const std::vector<std::string> engine_keys{"name",        "conjunction",  "disjunction", "implication",
                                           "aggregation", "out_of_range", "integration", "resolution",
                                           "sugeno",      "conclusion_hedges", "rules",  "rule"};
const std::vector<std::string> input_keys{"range", "term", "out_of_range"};
const std::vector<std::string> output_keys{"range",      "term",          "defuzzifier", "default",
                                           "aggregation", "resolution",   "lock_previous",
                                           "lock_range"};
const std::vector<std::string> block_keys{"conjunction", "disjunction", "implication", "rules", "rule"};

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// "(only [output] sections have it)" for a key that belongs to other sections than `section`.
std::string where_it_belongs(std::string_view key, std::string_view section) {
  std::vector<std::string> owners;
  if (section != "engine" && contains(engine_keys, key)) owners.emplace_back("[engine]");
  if (section != "input" && contains(input_keys, key)) owners.emplace_back("[input]");
  if (section != "output" && contains(output_keys, key)) owners.emplace_back("[output]");
  if (section != "block" && contains(block_keys, key)) owners.emplace_back("[block]");
  if (owners.empty()) return {};
  std::string s = " (only ";
  for (std::size_t i = 0; i < owners.size(); ++i)
    s += (i == 0 ? "" : i + 1 == owners.size() ? " and " : ", ") + owners[i];
  return s + (owners.size() == 1 ? " sections have it)" : " have it)");
}

class Interpreter {
 public:
  explicit Interpreter(const Document& doc) : doc_(doc) {}

  EngineSpec run() {
    spec_.name = std::filesystem::path(doc_.file).stem().string();
    if (spec_.name.empty()) spec_.name = "engine";
    spec_.sources.push_back(doc_.file);
    for (const auto& [key, body] : doc_.tree) read_section(Node{&body, key, key});
    if (!spec_.blocks.empty() && !engine_rule_keys_.empty()) {
      const Node& n = engine_rule_keys_.front();
      throw error(n, Part::key, 0,
                  "'" + n.key + "' in [engine] of an engine with [block] sections: put the rules in "
                  "their [block]" + (line_of(*first_block_) > 0 ? " (the first [block] is on line " +
                                     std::to_string(line_of(*first_block_)) + ")" : std::string()));
    }
    check_linear_terms();
    // Rules block by block: each block's files in the order listed, then its inline rules.
    const std::size_t blocks = std::max<std::size_t>(spec_.blocks.size(), 1);
    for (std::size_t b = 0; b < blocks; ++b) {
      read_rule_files(b);
      read_inline_rules(b);
    }
    return std::move(spec_);
  }

 private:
  // ---------------------------------------------------------------------------- positions, errors

  SourceLocation where(const Node& n, Part part, std::size_t offset = 0) const {
    if (!doc_.positions) return SourceLocation{doc_.file, 0, 0, {}};
    const auto it = doc_.origins.find(n.tree);
    if (it == doc_.origins.end()) return SourceLocation{doc_.file, 0, 0, {}};
    const Origin& o = it->second;
    int column = o.key_column;
    if (part == Part::name && o.name_column > 0) column = o.name_column;
    if (part == Part::value) column = o.value_column;
    return doc_.at(o.line, column + to_int(offset));
  }

  int line_of(const Node& n) const {
    if (!doc_.positions) return 0;
    const auto it = doc_.origins.find(n.tree);
    return it == doc_.origins.end() ? 0 : it->second.line;
  }

  /// "first ... on line N" for duplicates, when lines are known.
  std::string first_on(const Node& n) const {
    const int line = line_of(n);
    return line > 0 ? " (first on line " + std::to_string(line) + ")" : std::string{};
  }

  Error error(const Node& n, Part part, std::size_t offset, const std::string& message) const {
    if (doc_.positions) return Error(message, where(n, part, offset));
    return Error(n.path + ": " + message, SourceLocation{doc_.file, 0, 0, {}});
  }

  /// A library error without a position (parse_tnorm, make_membership, ...) put at a node.
  Error relocate(const Error& e, const Node& n, Part part, std::size_t offset = 0,
                 const std::string& prefix = {}) const {
    if (e.location()) return e;
    return error(n, part, offset, prefix + e.message());
  }

  /// The value of a key node, trimmed, with the offset of its first character.
  std::pair<std::string_view, std::size_t> value_of(const Node& n, bool allow_empty = false) const {
    const std::string& data = n.tree->data();
    const auto [b, e] = trimmed(data);
    if (b == e && !allow_empty) throw error(n, Part::value, 0, "missing value for '" + n.key + "'");
    return {std::string_view(data).substr(b, e - b), b};
  }

  double number(const Node& n, std::string_view text, std::size_t offset) const {
    double v = 0.0;
    std::string why;
    if (!parse_number(text, v, why)) throw error(n, Part::value, offset, why);
    return v;
  }

  // ---------------------------------------------------------------------------- sections

  void read_section(const Node& sec) {
    const std::vector<Word> words = split_words(sec.key);
    if (words.empty()) throw error(sec, Part::key, 0, "empty section name");
    const std::string kind(words[0].text);
    if (!contains(section_kinds, kind)) {
      throw error(sec, Part::key, 0, "unknown section [" + sec.key + "]" + suggest(kind, section_kinds));
    }
    if (!sec.tree->data().empty() && sec.tree->empty())
      throw error(sec, Part::key, 0, "expected a section of keys");
    if (kind == "engine") {
      if (words.size() > 1) throw error(sec, Part::name, 0, "section [engine] takes no name");
      if (engine_) throw error(sec, Part::key, 0, "duplicate section [engine]" + first_on(*engine_));
      engine_ = sec;
      read_engine(sec);
      return;
    }
    if (kind == "block") {
      std::vector<Word> name(words.begin() + 1, words.end());
      read_block(sec, join_words(name));
      return;
    }
    if (words.size() != 2) {
      throw error(sec, words.size() < 2 ? Part::key : Part::name, 0,
                  "section [" + kind + "] needs one variable name, as in [" + kind + " NAME]");
    }
    const std::string name(words[1].text);
    if (!is_identifier(name)) {
      throw error(
          sec, Part::name, 0,
          "variable name '" + name + "' is not an identifier (a letter or '_', then letters, digits or '_')");
    }
    if (const auto it = variables_.find(name); it != variables_.end()) {
      throw error(sec, Part::name, 0, "variable '" + name + "' is already defined" + first_on(it->second));
    }
    variables_.emplace(name, sec);
    if (kind == "input") {
      InputVariable v;
      read_variable(sec, name, v, false);
      spec_.inputs.push_back(std::move(v));
    } else {
      OutputVariable v;
      read_variable(sec, name, v, true);
      spec_.outputs.push_back(std::move(v));
    }
  }

  /// The key's first word, checked against `known`; a second word only for "term".
  std::string key_name(const Node& n, const std::vector<std::string>& known, const std::string& section,
                       std::string* term_name) const {
    const std::vector<Word> words = split_words(n.key);
    if (words.empty()) throw error(n, Part::key, 0, "empty key");
    std::string k(words[0].text);  // not const: returned by move
    if (!contains(known, k)) {
      std::string msg = "unknown key '" + k + "' in [" + section + "]";
      const std::string kind(split_words(section).front().text);
      const std::string elsewhere = where_it_belongs(k, kind);
      msg += elsewhere.empty() ? suggest(k, known) : elsewhere;
      throw error(n, Part::key, 0, msg);
    }
    if (k == "term") {
      if (words.size() != 2) {
        throw error(n, words.size() < 2 ? Part::key : Part::name, 0,
                    "expected one term name: 'term NAME = TYPE PARAMETERS...'");
      }
      *term_name = std::string(words[1].text);
    } else if (words.size() > 1) {
      throw error(n, Part::name, 0, "key '" + k + "' takes no name");
    }
    return k;
  }

  void read_engine(const Node& sec) {
    std::map<std::string, Node> seen;
    std::size_t inline_count = 0;
    for (const auto& [key, value] : *sec.tree) {
      const Node n{&value, key, sec.path + "." + key};
      const std::string k = key_name(n, engine_keys, "engine", nullptr);
      if (k != "rule") {
        if (const auto it = seen.find(k); it != seen.end())
          throw error(n, Part::key, 0, "duplicate key '" + k + "' in [engine]" + first_on(it->second));
        seen.emplace(k, n);
      }
      const auto [text, offset] = value_of(n);
      const std::string s(text);
      try {
        if (k == "name")
          spec_.name = s;
        else if (k == "conjunction")
          spec_.conjunction = parse_tnorm(s);
        else if (k == "disjunction")
          spec_.disjunction = parse_snorm(s);
        else if (k == "implication")
          spec_.implication = parse_tnorm(s);
        else if (k == "aggregation")
          spec_.aggregation = parse_snorm(s);
        else if (k == "out_of_range")
          spec_.out_of_range = parse_out_of_range(s);
        else if (k == "integration")
          spec_.integration = parse_integration(s);
        else if (k == "sugeno")
          spec_.sugeno = parse_sugeno_semantics(s);
        else if (k == "conclusion_hedges")
          spec_.conclusion_hedges = parse_conclusion_hedges(s);
      } catch (const Error& e) {
        throw relocate(e, n, Part::value, offset);
      }
      if (k == "resolution") {
        spec_.resolution = non_negative(n, text, offset, "resolution", "0 = the mode's default");
      } else if (k == "rules" || k == "rule") {
        engine_rule_keys_.push_back(n);
        read_rule_key(n, k, text, offset, 0, inline_count);
      }
    }
  }

  /// [block NAME]: a rule block with its own operators (unset: the engine's) and rules.
  void read_block(const Node& sec, const std::string& name) {
    if (!first_block_) first_block_ = sec;
    RuleBlock block;
    block.name = name;
    block.where = where(sec, name.empty() ? Part::key : Part::name);
    const std::size_t index = spec_.blocks.size();
    std::map<std::string, Node> seen;
    std::size_t inline_count = 0;
    for (const auto& [key, value] : *sec.tree) {
      const Node n{&value, key, sec.path + "." + key};
      const std::string k = key_name(n, block_keys, sec.key, nullptr);
      if (k != "rule") {
        if (const auto it = seen.find(k); it != seen.end())
          throw error(n, Part::key, 0, "duplicate key '" + k + "' in [" + sec.key + "]" + first_on(it->second));
        seen.emplace(k, n);
      }
      const auto [text, offset] = value_of(n);
      const std::string s(text);
      try {
        if (k == "conjunction")
          block.conjunction = parse_tnorm(s);
        else if (k == "disjunction")
          block.disjunction = parse_snorm(s);
        else if (k == "implication")
          block.implication = parse_tnorm(s);
      } catch (const Error& e) {
        throw relocate(e, n, Part::value, offset);
      }
      if (k == "rules" || k == "rule") read_rule_key(n, k, text, offset, index, inline_count);
    }
    spec_.blocks.push_back(std::move(block));
  }

  /// A `rules` or `rule` key of [engine] or [block]: remembered, read once the variables are known.
  void read_rule_key(const Node& n, const std::string& k, std::string_view text, std::size_t offset,
                     std::size_t block, std::size_t& inline_count) {
    if (k == "rules")
      read_rules_list(n, text, offset, block);
    else
      inline_rules_.push_back({n, ++inline_count, block});
  }

  /// A non-negative integer (resolutions); `zero` says what 0 means.
  int non_negative(const Node& n, std::string_view text, std::size_t offset, const std::string& key,
                   const std::string& zero) const {
    int r = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), r);
    if (ec != std::errc() || ptr != text.data() + text.size() || r < 0) {
      throw error(n, Part::value, offset,
                  key + " must be a non-negative integer (" + zero + "), found '" + std::string(text) + "'");
    }
    return r;
  }

  bool boolean(const Node& n, std::string_view text, std::size_t offset, const std::string& key) const {
    if (iequal(text, "true")) return true;
    if (iequal(text, "false")) return false;
    const std::vector<std::string> known{"true", "false"};
    throw error(n, Part::value, offset,
                key + " must be true or false, found '" + std::string(text) + "'" + suggest(text, known));
  }

  void read_rules_list(const Node& n, std::string_view text, std::size_t offset, std::size_t block) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t comma = text.find(',', start);
      if (comma == std::string_view::npos) comma = text.size();
      const std::string_view item = text.substr(start, comma - start);
      const auto [b, e] = trimmed(item);
      if (b == e) {
        throw error(n, Part::value, offset + start,
                    "empty file name in 'rules' (a comma-separated list of rule files)");
      }
      rule_files_.push_back({std::string(item.substr(b, e - b)), n, offset + start + b, block});
      if (comma == text.size()) break;
      start = comma + 1;
    }
  }

  template <class Var>
  void read_variable(const Node& sec, const std::string& name, Var& v, bool output) {
    const std::string kind = output ? "output" : "input";
    v.name = name;
    v.where = where(sec, Part::name);
    std::map<std::string, Node> seen;
    std::map<std::string, Node> terms;
    bool have_range = false;
    for (const auto& [key, value] : *sec.tree) {
      const Node n{&value, key, sec.path + "." + key};
      std::string term;
      const std::string k = key_name(n, output ? output_keys : input_keys, sec.key, &term);
      if (k == "term") {
        if (!is_identifier(term)) {
          throw error(
              n, Part::name, 0,
              "term name '" + term + "' is not an identifier (a letter or '_', then letters, digits or '_')");
        }
        if (const auto it = terms.find(term); it != terms.end()) {
          throw error(n, Part::name, 0,
                      "duplicate term '" + term + "' in " + kind + " '" + name + "'" + first_on(it->second));
        }
        terms.emplace(term, n);
        v.terms.push_back(read_term(n, term, kind + " '" + name + "'"));
        continue;
      }
      if (const auto it = seen.find(k); it != seen.end())
        throw error(n, Part::key, 0, "duplicate key '" + k + "' in [" + sec.key + "]" + first_on(it->second));
      seen.emplace(k, n);
      const auto [text, offset] = value_of(n);
      if (k == "range") {
        read_range(n, text, offset, v.min, v.max);
        have_range = true;
      } else if constexpr (std::is_same_v<Var, OutputVariable>) {
        try {
          if (k == "defuzzifier")
            v.defuzzifier = parse_defuzzifier(text);
          else if (k == "aggregation")
            v.aggregation = parse_snorm(text);
        } catch (const Error& e) {
          throw relocate(e, n, Part::value, offset);
        }
        if (k == "default") {
          v.default_value = number(n, text, offset);
          if (std::isinf(*v.default_value))
            throw error(n, Part::value, offset, "default must be a finite number or nan");
        } else if (k == "resolution") {
          v.resolution = non_negative(n, text, offset, "resolution", "0 = the engine's");
        } else if (k == "lock_previous") {
          v.lock_previous = boolean(n, text, offset, k);
        } else if (k == "lock_range") {
          v.lock_range = boolean(n, text, offset, k);
        }
      } else {
        if (k == "out_of_range") {
          try {
            v.out_of_range = parse_out_of_range(text);
          } catch (const Error& e) {
            throw relocate(e, n, Part::value, offset);
          }
        }
      }
    }
    if (!have_range) {
      throw error(sec, Part::name, 0, kind + " '" + name + "' has no range (add 'range = MIN MAX')");
    }
    if (v.terms.empty()) {
      throw error(sec, Part::name, 0,
                  kind + " '" + name + "' has no terms (add 'term NAME = TYPE PARAMETERS...')");
    }
    try {
      validate(v);
    } catch (const Error& e) {
      throw relocate(e, sec, Part::name);
    }
  }

  void read_range(const Node& n, std::string_view text, std::size_t offset, double& lo, double& hi) const {
    const std::vector<Word> words = split_words(text);
    if (words.size() != 2) {
      throw error(n, Part::value, offset,
                  "expected two numbers 'MIN MAX' for the range, found " + std::to_string(words.size()));
    }
    double ends[2] = {0.0, 0.0};
    for (std::size_t i = 0; i < 2; ++i) {
      ends[i] = number(n, words[i].text, offset + words[i].offset);
      if (!std::isfinite(ends[i]))
        throw error(n, Part::value, offset + words[i].offset, "the range must be finite");
    }
    lo = ends[0];
    hi = ends[1];
    if (lo == hi) {
      throw error(n, Part::value, offset,
                  "empty range: MIN (" + std::string(words[0].text) + ") equals MAX (" +
                      std::string(words[1].text) + ")");
    }
    if (lo > hi) {
      throw error(n, Part::value, offset,
                  "inverted range: MIN (" + std::string(words[0].text) + ") is above MAX (" +
                      std::string(words[1].text) + ")");
    }
  }

  Term read_term(const Node& n, const std::string& name, const std::string& owner) {
    const auto [text, offset] = value_of(n);
    const std::vector<Word> words = split_words(text);
    const std::string type(words[0].text);
    std::vector<std::string> known(membership_type_names().begin(), membership_type_names().end());
    known.emplace_back("function");
    if (std::none_of(known.begin(), known.end(), [&](const std::string& k) { return iequal(k, type); })) {
      throw error(n, Part::value, offset,
                  "unknown membership function type '" + type + "'" + suggest(type, known));
    }
    if (iequal(type, "function")) {
      // The formula is the rest of the value, as written (fuzzylite's Function term).
      if (words.size() < 2) {
        throw error(n, Part::value, offset + type.size(),
                    "term '" + name + "' of " + owner + ": expected a formula after 'function'");
      }
      Term t;
      t.name = name;
      t.where = where(n, Part::name);
      t.mf = Function{std::string(text.substr(words[1].offset))};
      return t;
    }
    std::vector<double> params;
    for (std::size_t i = 1; i < words.size(); ++i)
      params.push_back(number(n, words[i].text, offset + words[i].offset));
    Term t;
    t.name = name;
    t.where = where(n, Part::name);
    try {
      t.mf = make_membership(type, params);
    } catch (const Error& e) {
      throw relocate(e, n, Part::value, offset, "term '" + name + "' of " + owner + ": ");
    }
    if (std::holds_alternative<Linear>(t.mf)) linear_terms_.push_back({n, name, owner, params.size()});
    return t;
  }

  /// A linear term has one coefficient per input and a constant: checked once all inputs are read.
  void check_linear_terms() const {
    const std::size_t want = spec_.inputs.size() + 1;
    for (const LinearTerm& lt : linear_terms_) {
      if (lt.count == want) continue;
      const auto [text, offset] = value_of(lt.node);
      throw error(lt.node, Part::value, offset,
                  "term '" + lt.name + "' of " + lt.owner + ": linear takes " + std::to_string(want) +
                      " coefficients (one per input, in input order, then the constant c0), got " +
                      std::to_string(lt.count));
    }
  }

  // ---------------------------------------------------------------------------- rules

  void read_rule_files(std::size_t block) {
    const std::filesystem::path base = std::filesystem::path(doc_.file).parent_path();
    for (const RuleFileRef& ref : rule_files_) {
      if (ref.block != block) continue;
      std::filesystem::path p(ref.name);
      if (p.is_relative() && !base.empty()) p = (base / p).lexically_normal();
      const std::string path = p.string();
      std::error_code ec;
      std::ifstream probe(path);
      if (!probe || std::filesystem::is_directory(p, ec)) {
        throw error(
            ref.node, Part::value, ref.offset,
            "cannot read rule file '" + path + "' (named here, relative to the description's directory)");
      }
      std::vector<Rule> rules;
      try {
        rules = read_rules(path, spec_.inputs, spec_.outputs);
      } catch (const Error& e) {
        throw relocate(e, ref.node, Part::value, ref.offset);
      }
      spec_.sources.push_back(path);
      for (Rule& r : rules) {
        r.block = block;
        spec_.rules.push_back(std::move(r));
      }
    }
  }

  /// Inline rules are parsed at their own line and column, so positions point into the file.
  void read_inline_rules(std::size_t block) {
    for (const InlineRule& ir : inline_rules_) {
      if (ir.block != block) continue;
      const auto [text, offset] = value_of(ir.node);
      const SourceLocation at = where(ir.node, Part::value, offset);
      std::string padded;
      if (at.line > 0) {
        padded.assign(static_cast<std::size_t>(at.line - 1), '\n');
        padded.append(static_cast<std::size_t>(at.column - 1), ' ');
      }
      padded += text;
      std::vector<Rule> rules;
      try {
        rules = parse_rules(padded, doc_.file, spec_.inputs, spec_.outputs);
      } catch (const Error& e) {
        if (!doc_.positions) {
          const std::string section = ir.node.path.substr(0, ir.node.path.rfind('.'));
          std::string msg = section + ".rule #" + std::to_string(ir.index) + ": " + e.message();
          if (e.location() && e.location()->column > 0)
            msg += " (column " + std::to_string(e.location()->column) + " of the rule)";
          throw Error(msg, SourceLocation{doc_.file, 0, 0, {}});
        }
        if (!e.location() || e.location()->line == 0) throw relocate(e, ir.node, Part::value, offset);
        SourceLocation loc = *e.location();
        loc.line_text = doc_.at(loc.line, 0).line_text;
        throw Error(e.message(), loc);
      }
      for (Rule& r : rules) {
        if (doc_.positions) {
          if (r.where.line > 0) r.where.line_text = doc_.at(r.where.line, 0).line_text;
        } else {
          r.where = SourceLocation{doc_.file, 0, 0, {}};
        }
        r.block = block;
        spec_.rules.push_back(std::move(r));
      }
    }
  }

  struct LinearTerm {
    Node node;
    std::string name;
    std::string owner;
    std::size_t count = 0;  ///< coefficients written
  };

  const Document& doc_;
  EngineSpec spec_;
  std::optional<Node> engine_;
  std::optional<Node> first_block_;
  std::vector<Node> engine_rule_keys_;  ///< `rules` and `rule` keys of [engine]
  std::map<std::string, Node> variables_;
  std::vector<RuleFileRef> rule_files_;
  std::vector<InlineRule> inline_rules_;
  std::vector<LinearTerm> linear_terms_;
};


// ------------------------------------------------------------------------------------------------
// Writing: the spec as sections of (key, name, value) entries, then rendered as INI, JSON or XML.

/// "term NB = triangle ..." is {key "term", name "NB", value "triangle ..."}.
struct Entry {
  std::string key;
  std::string name;
  std::string value;
};

/// [input e] is {kind "input", name "e"}; an unnamed block has an empty name.
struct Section {
  std::string kind;
  std::string name;
  std::vector<Entry> entries;
};

bool has_control(std::string_view s) noexcept {
  return std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

/// Throws unless `s` reads back as itself from a value of `format` (values are trimmed; INI drops a
/// comment started by ';' or '#' after white space; XML collapses runs of white space).
void check_value(std::string_view s, const std::string& what, Format format) {
  auto refuse = [&](const std::string& why) {
    const std::string fmt = format == Format::ini ? "INI" : format == Format::json ? "JSON" : "XML";
    throw Error("cannot write " + what + " '" + std::string(s) + "' as " + fmt + ": " + why);
  };
  if (s.empty()) refuse("it is empty");
  if (has_control(s)) refuse("it contains a line break or another control character");
  if (is_space(s.front()) || is_space(s.back())) refuse("it starts or ends with white space");
  if (format == Format::ini && lex::comment_start(s, 0) != s.size())
    refuse("it contains ';' or '#' at its start or after white space, which starts a comment");
  if (format == Format::xml && s.find("  ") != std::string_view::npos)
    refuse("it contains a run of spaces, which XML collapses");
}

/// Block names are section names: words joined by single spaces, and no ']' in INI.
void check_block_name(const RuleBlock& b, std::size_t index, Format format) {
  const std::string what = "the name of block " + std::to_string(index + 1);
  if (b.name.empty()) return;
  check_value(b.name, what, format == Format::ini ? Format::json : format);
  if (join_words(split_words(b.name)) != b.name)
    throw Error("cannot write " + what + " '" + b.name + "': it contains a run of spaces");
  if (format == Format::ini && b.name.find(']') != std::string::npos)
    throw Error("cannot write " + what + " '" + b.name + "' as INI: it contains ']'");
}

std::string numbers(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : " ") + format_number(v);
  return s;
}

std::string term_value(const Term& t, const std::string& owner, Format format) {
  if (const auto* f = std::get_if<Function>(&t.mf)) {
    check_value(f->formula, "the formula of term '" + t.name + "' of " + owner, format);
    return "function " + f->formula;
  }
  std::string s(type_name(t.mf));
  for (double p : parameters(t.mf)) s += " " + format_number(p);
  return s;
}

template <class Var>
void add_terms(Section& sec, const Var& v, const std::string& owner, Format format) {
  for (const Term& t : v.terms) sec.entries.push_back({"term", t.name, term_value(t, owner, format)});
}

/// The rules of block `block` in spec order, as text.
std::vector<std::string> rule_texts(const EngineSpec& spec, std::size_t block) {
  std::vector<std::string> out;
  const std::size_t blocks = std::max<std::size_t>(spec.blocks.size(), 1);
  for (std::size_t i = 0; i < spec.rules.size(); ++i) {
    const Rule& r = spec.rules[i];
    if (r.block >= blocks) {
      throw Error("cannot write rule " + std::to_string(i + 1) + " of engine '" + spec.name +
                  "': it names block " + std::to_string(r.block + 1) + " but the engine has " +
                  (spec.blocks.empty() ? std::string("no blocks") : std::to_string(blocks) + " blocks"));
    }
    if (r.block != block) continue;
    try {
      out.push_back(to_string(r, spec.inputs, spec.outputs));
    } catch (const Error& e) {
      const std::string msg = "cannot write rule " + std::to_string(i + 1) + " of engine '" + spec.name +
                              "': " + e.message();
      if (e.location()) throw Error(msg, *e.location());
      throw Error(msg);
    }
  }
  return out;
}

/// The rules of a block as entries: inline (`files` null) or `rules = FILE`.
void add_rules(Section& sec, const EngineSpec& spec, std::size_t block, const std::vector<std::string>* files,
               Format format) {
  if (files != nullptr) {
    const std::string& f = (*files)[block];
    check_value(f, "the rule file name", format);
    if (f.find(',') != std::string::npos)
      throw Error("cannot write the rule file name '" + f + "': 'rules' is a comma-separated list");
    sec.entries.push_back({"rules", "", f});
    return;
  }
  for (std::string& r : rule_texts(spec, block)) sec.entries.push_back({"rule", "", std::move(r)});
}

std::vector<Section> sections_of(const EngineSpec& spec, const std::vector<std::string>* files, Format format) {
  check_value(spec.name, "the engine name", format);
  std::vector<Section> out;
  Section engine{"engine", "", {}};
  engine.entries = {{"name", "", spec.name},
                    {"conjunction", "", std::string(name(spec.conjunction))},
                    {"disjunction", "", std::string(name(spec.disjunction))},
                    {"implication", "", std::string(name(spec.implication))},
                    {"aggregation", "", std::string(name(spec.aggregation))},
                    {"out_of_range", "", std::string(name(spec.out_of_range))},
                    {"integration", "", std::string(name(spec.integration))},
                    {"resolution", "", std::to_string(spec.resolution)},
                    {"sugeno", "", std::string(name(spec.sugeno))},
                    {"conclusion_hedges", "",
                     std::string(name(spec.conclusion_hedges))}};
  if (spec.blocks.empty()) add_rules(engine, spec, 0, files, format);
  out.push_back(std::move(engine));

  for (const InputVariable& v : spec.inputs) {
    Section sec{"input", v.name, {}};
    sec.entries.push_back({"range", "", numbers({v.min, v.max})});
    if (v.out_of_range) sec.entries.push_back({"out_of_range", "", std::string(name(*v.out_of_range))});
    add_terms(sec, v, "input '" + v.name + "'", format);
    out.push_back(std::move(sec));
  }
  for (const OutputVariable& v : spec.outputs) {
    Section sec{"output", v.name, {}};
    sec.entries.push_back({"range", "", numbers({v.min, v.max})});
    sec.entries.push_back({"defuzzifier", "", std::string(name(v.defuzzifier))});
    if (v.default_value) sec.entries.push_back({"default", "", format_number(*v.default_value)});
    if (v.aggregation) sec.entries.push_back({"aggregation", "", std::string(name(*v.aggregation))});
    if (v.resolution != 0) sec.entries.push_back({"resolution", "", std::to_string(v.resolution)});
    if (v.lock_previous) sec.entries.push_back({"lock_previous", "", "true"});
    if (v.lock_range) sec.entries.push_back({"lock_range", "", "true"});
    add_terms(sec, v, "output '" + v.name + "'", format);
    out.push_back(std::move(sec));
  }
  for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
    const RuleBlock& block = spec.blocks[b];
    check_block_name(block, b, format);
    Section sec{"block", block.name, {}};
    if (block.conjunction) sec.entries.push_back({"conjunction", "", std::string(name(*block.conjunction))});
    if (block.disjunction) sec.entries.push_back({"disjunction", "", std::string(name(*block.disjunction))});
    if (block.implication) sec.entries.push_back({"implication", "", std::string(name(*block.implication))});
    add_rules(sec, spec, b, files, format);
    out.push_back(std::move(sec));
  }
  if (spec.blocks.empty()) rule_texts(spec, 0);  // checks every rule's block even when written to files
  return out;
}

std::string render_ini(const std::vector<Section>& sections) {
  std::string s = "; engine description (docs/engine-files.md)\n";
  for (const Section& sec : sections) {
    s += "\n[" + sec.kind + (sec.name.empty() ? "" : " " + sec.name) + "]\n";
    for (const Entry& e : sec.entries) s += e.key + (e.name.empty() ? "" : " " + e.name) + " = " + e.value + "\n";
  }
  return s;
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string render_json(const std::vector<Section>& sections) {
  std::string s = "{\n";
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Section& sec = sections[i];
    s += "  " + json_string(sec.kind + (sec.name.empty() ? "" : " " + sec.name)) + ": {";
    bool first = true;
    std::vector<const Entry*> rules;
    for (const Entry& e : sec.entries) {
      if (e.key == "rule") {
        rules.push_back(&e);
        continue;
      }
      s += std::string(first ? "" : ",") + "\n    " + json_string(e.key + (e.name.empty() ? "" : " " + e.name)) +
           ": " + json_string(e.value);
      first = false;
    }
    if (!rules.empty()) {
      s += std::string(first ? "" : ",") + "\n    \"rule\": [";
      for (std::size_t r = 0; r < rules.size(); ++r)
        s += std::string(r == 0 ? "" : ",") + "\n      " + json_string(rules[r]->value);
      s += "\n    ]";
      first = false;
    }
    s += std::string(first ? "" : "\n  ") + "}" + (i + 1 < sections.size() ? ",\n" : "\n");
  }
  return s + "}\n";
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_open(const std::string& tag, const std::string& name) {
  return "<" + tag + (name.empty() ? "" : " name=\"" + xml_escape(name) + "\"") + ">";
}

std::string render_xml(const std::vector<Section>& sections) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- engine description (docs/engine-files.md) -->\n<fuzzy>\n";
  for (const Section& sec : sections) {
    s += "  " + xml_open(sec.kind, sec.name) + "\n";
    for (const Entry& e : sec.entries)
      s += "    " + xml_open(e.key, e.name) + xml_escape(e.value) + "</" + e.key + ">\n";
    s += "  </" + sec.kind + ">\n";
  }
  return s + "</fuzzy>\n";
}

void write_text_file(const std::string& path, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error("cannot write '" + path + "': it is a directory");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write '" + path + "'");
  out << text;
  out.close();
  if (!out) throw Error("cannot write '" + path + "'");
}

}  // namespace

EngineSpec read_engine_spec(const std::string& path) {
  const Document doc = parse_document(path, read_file(path), format_of(path));
  return Interpreter(doc).run();
}

EngineSpec parse_engine_spec(std::string_view text, const std::string& path) {
  const Document doc = parse_document(path, std::string(text), format_of(path));
  return Interpreter(doc).run();
}

EngineSpec read_ini(std::string_view text, const std::string& file) {
  const Document doc = parse_document(file, std::string(text), Format::ini);
  return Interpreter(doc).run();
}

EngineSpec read_json(std::string_view text, const std::string& file) {
  const Document doc = parse_document(file, std::string(text), Format::json);
  return Interpreter(doc).run();
}

EngineSpec read_xml(std::string_view text, const std::string& file) {
  const Document doc = parse_document(file, std::string(text), Format::xml);
  return Interpreter(doc).run();
}

std::string write_ini(const EngineSpec& spec) { return render_ini(sections_of(spec, nullptr, Format::ini)); }
std::string write_json(const EngineSpec& spec) { return render_json(sections_of(spec, nullptr, Format::json)); }
std::string write_xml(const EngineSpec& spec) { return render_xml(sections_of(spec, nullptr, Format::xml)); }

std::vector<std::string> rule_file_names(const EngineSpec& spec, std::string_view rules_file_name) {
  if (spec.blocks.empty()) return {std::string(rules_file_name)};
  const std::filesystem::path p{std::string(rules_file_name)};
  std::vector<std::string> out;
  for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
    const std::string& name = spec.blocks[b].name;
    const bool unique = std::count_if(spec.blocks.begin(), spec.blocks.end(),
                                      [&](const RuleBlock& o) { return o.name == name; }) == 1;
    const std::string tag = is_identifier(name) && unique ? name : std::to_string(b + 1);
    out.push_back((p.parent_path() / (p.stem().string() + "_" + tag + p.extension().string())).string());
  }
  return out;
}

std::string write_engine_description(const EngineSpec& spec, std::string_view rules_file_name) {
  const std::vector<std::string> files = rule_file_names(spec, rules_file_name);
  return render_ini(sections_of(spec, &files, Format::ini));
}

std::string write_rules(const EngineSpec& spec, std::size_t block) {
  const std::size_t blocks = std::max<std::size_t>(spec.blocks.size(), 1);
  if (block >= blocks) {
    throw Error("cannot write the rules of block " + std::to_string(block + 1) + ": the engine has " +
                (spec.blocks.empty() ? std::string("no blocks") : std::to_string(blocks) + " blocks"));
  }
  std::string s = "# rules, one per line (docs/rule-language.md)";
  if (!spec.blocks.empty()) s += ": block " + std::to_string(block + 1) + " of " + std::to_string(blocks);
  s += "\n";
  for (const std::string& r : rule_texts(spec, block)) s += r + "\n";
  return s;
}

std::vector<std::string> write_native(const EngineSpec& spec, const std::string& ini_path) {
  const std::filesystem::path ini(ini_path);
  const std::string rules_file_name = ini.stem().string() + ".rules";
  const std::vector<std::string> names = rule_file_names(spec, rules_file_name);
  // Everything is rendered before anything is written: an error leaves no half-written engine.
  std::vector<std::pair<std::string, std::string>> files{{ini_path, write_engine_description(spec, rules_file_name)}};
  for (std::size_t b = 0; b < names.size(); ++b)
    files.emplace_back((ini.parent_path() / names[b]).string(), write_rules(spec, b));
  std::vector<std::string> written;
  for (const auto& [path, text] : files) {
    write_text_file(path, text);
    written.push_back(path);
  }
  return written;
}

std::vector<std::string> engine_file_extensions() {
  return {".ini", ".json", ".xml", ".fis", ".fll", ".fcl"};
}

EngineSpec read_any_engine(const std::string& path) {
  std::error_code ec;  // the same messages for every format, before looking at the extension
  if (std::filesystem::is_directory(path, ec))
    throw Error("cannot read engine description '" + path + "': it is a directory");
  const std::string ext = lowercase(std::filesystem::path(path).extension().string());
  if (ext == ".ini" || ext == ".json" || ext == ".xml") return read_engine_spec(path);
  if (ext == ".fis") return read_fis_file(path);
  if (ext == ".fll") return read_fll_file(path);
  if (ext == ".fcl") return read_fcl_file(path);
  throw Error(unsupported_extension(path, "read"));
}

std::vector<std::string> write_any_engine(const EngineSpec& spec, const std::string& path) {
  const std::string ext = lowercase(std::filesystem::path(path).extension().string());
  if (ext == ".ini") return write_native(spec, path);
  if (ext == ".fis" || ext == ".fll" || ext == ".fcl") {
    // Rendered first: a feature the format cannot express throws before anything is written.
    const std::string text = ext == ".fis" ? write_fis(spec) : ext == ".fll" ? write_fll(spec) : write_fcl(spec);
    write_text_file(path, text);
    return {path};
  }
  if (ext != ".json" && ext != ".xml") throw Error(unsupported_extension(path, "write"));
  const std::string text = ext == ".json" ? write_json(spec) : write_xml(spec);
  write_text_file(path, text);
  return {path};
}

Engine load_engine(const std::string& path) {
  EngineSpec spec = read_any_engine(path);
  try {
    return Engine(std::move(spec));
  } catch (const Error& e) {
    throw e.at(SourceLocation{path, 0, 0, {}});  // errors without a position at least name the file
  }
}

}  // namespace fuzzy
