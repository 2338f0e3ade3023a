/// \file io/description/reader.cpp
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

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "../../text.hpp"
#include "fuzzy/io/file.hpp"
#include "fuzzy/io/fis.hpp"
#include "../decode.hpp"
#include "../lex.hpp"
#include "document.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/variable.hpp"

namespace fuzzy {
namespace {

using description::Document;
using description::Format;
using description::format_of;
using description::Origin;
using description::parse_document;
using description::ptree;

using boost::property_tree::ptree;

using detail::iequal;
using detail::lower;
using detail::lowercase;
using lex::is_space;
using lex::join_words;
using lex::split_words;
using lex::to_int;
using lex::trimmed;
using lex::trim;
using lex::Word;

bool parse_decimal(std::string_view s, double& out) noexcept { return lex::decimal(s, out) == lex::Number::ok; }

/// A number as written in description files: a decimal ("-0.5", "1e-3"), a fraction of two
/// decimals computed as one double division ("1/3", "-4/3"), or nan, inf, +inf, -inf.
/// On failure `why` says what is wrong.
bool parse_number(std::string_view s, double& out, std::string& why) {
  if (lex::special_number(s, out)) return true;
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
  if (const lex::Number n = lex::decimal(s, out); n != lex::Number::ok) {
    why = n == lex::Number::out_of_range ? out_of_range_message(s)
                                         : "expected a number, found '" + std::string(s) + "'";
    return false;
  }
  return true;
}

std::string read_file(const std::string& path) { return read_text_file(path, "engine description"); }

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
  /// `encoding`: the rule files' (decode_text's; "" detects).
  Interpreter(const Document& doc, std::string encoding) : doc_(doc), encoding_(std::move(encoding)) {}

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
    if (words.size() < 2) {
      throw error(sec, Part::key, 0, "section [" + kind + "] needs one variable name, as in [" + kind + " NAME]");
    }
    std::string label;
    const std::string name =
        written_name(std::string(trim(std::string_view(sec.key).substr(words[1].offset))), label, variable_ids_);
    if (label.empty() && words.size() != 2) {
      throw error(sec, Part::name, 0, "section [" + kind + "] needs one variable name, as in [" + kind + " NAME]");
    }
    if (label.empty() && !is_identifier(name)) {
      throw error(
          sec, Part::name, 0,
          "variable name '" + name + "' is not an identifier (a letter or '_', then letters, digits or '_'; "
          "quote any other name: [" + kind + " 'far left'])");
    }
    const std::string as_written = label.empty() ? name : label;
    if (const auto it = variables_.find(as_written); it != variables_.end()) {
      throw error(sec, Part::name, 0, "variable '" + as_written + "' is already defined" + first_on(it->second));
    }
    variables_.emplace(as_written, sec);
    variable_ids_.push_back(name);
    if (kind == "input") {
      InputVariable v;
      read_variable(sec, name, v, false);
      v.label = label;
      spec_.inputs.push_back(std::move(v));
    } else {
      OutputVariable v;
      read_variable(sec, name, v, true);
      v.label = label;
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
    if (k == "term" && words.size() > 2 && (words[1].text.front() == '\'' || words[1].text.front() == '"')) {
      *term_name = std::string(trim(std::string_view(n.key).substr(words[1].offset)));  // a quoted name
    } else if (k == "term") {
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

  /// A variable's or term's name from a key: a quoted name ('far left', "it's") is the name as
  /// written, returned as its identifier (distinct_alias, distinct from `taken`) with `label` set
  /// to it when they differ; anything else is returned as it is, with `label` empty.
  static std::string written_name(const std::string& text, std::string& label, const std::vector<std::string>& taken) {
    label.clear();
    if (text.size() < 3 || (text.front() != '\'' && text.front() != '"') || text.back() != text.front() ||
        text.find(text.front(), 1) != text.size() - 1)
      return text;
    std::string as_written = text.substr(1, text.size() - 2);
    if (fis_name_alias(as_written) == as_written) return as_written;
    label = as_written;
    return detail::distinct_alias(as_written, taken);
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
    std::map<std::string, Node> terms;  ///< by name as written
    std::vector<std::string> term_ids;
    bool have_range = false;
    for (const auto& [key, value] : *sec.tree) {
      const Node n{&value, key, sec.path + "." + key};
      std::string term;
      const std::string k = key_name(n, output ? output_keys : input_keys, sec.key, &term);
      if (k == "term") {
        std::string label;
        term = written_name(term, label, term_ids);
        if (label.empty() && !is_identifier(term)) {
          throw error(
              n, Part::name, 0,
              "term name '" + term + "' is not an identifier (a letter or '_', then letters, digits or '_')");
        }
        const std::string as_written = label.empty() ? term : label;
        if (const auto it = terms.find(as_written); it != terms.end()) {
          throw error(n, Part::name, 0,
                      "duplicate term '" + as_written + "' in " + kind + " '" + name + "'" + first_on(it->second));
        }
        if (std::find(term_ids.begin(), term_ids.end(), term) != term_ids.end()) {
          throw error(n, Part::name, 0,
                      "term '" + term + "' in " + kind + " '" + name + "' is the identifier of a term named before it");
        }
        terms.emplace(as_written, n);
        term_ids.push_back(term);
        v.terms.push_back(read_term(n, term, kind + " '" + name + "'"));
        v.terms.back().label = label;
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
        const std::string text =
            detail::decode_engine_text(read_text_file(path, "rule file"), path, encoding_, spec_.notes);
        rules = parse_rules(text, path, spec_.inputs, spec_.outputs);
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
      RulePlacement placement;
      placement.start = where(ir.node, Part::value, offset);
      std::vector<Rule> rules;
      try {
        rules = parse_rules(text, placement, spec_.inputs, spec_.outputs);
      } catch (const Error& e) {
        if (doc_.positions) throw;
        // Without positions (JSON, XML): the key's path, and the column in the rule.
        const std::string section = ir.node.path.substr(0, ir.node.path.rfind('.'));
        std::string msg = section + ".rule #" + std::to_string(ir.index) + ": " + e.message();
        if (e.location() && e.location()->column > 0)
          msg += " (column " + std::to_string(e.location()->column) + " of the rule)";
        throw Error(msg, SourceLocation{doc_.file, 0, 0, {}});
      }
      for (Rule& r : rules) {
        if (!doc_.positions) r.where = SourceLocation{doc_.file, 0, 0, {}};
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
  std::string encoding_;
  EngineSpec spec_;
  std::optional<Node> engine_;
  std::optional<Node> first_block_;
  std::vector<Node> engine_rule_keys_;  ///< `rules` and `rule` keys of [engine]
  std::map<std::string, Node> variables_;  ///< by name as written
  std::vector<std::string> variable_ids_;
  std::vector<RuleFileRef> rule_files_;
  std::vector<InlineRule> inline_rules_;
  std::vector<LinearTerm> linear_terms_;
};

/// The 8-bit encoding an XML declaration (`<?xml version="1.0" encoding="windows-1250"?>`) names
/// when decode_text knows it, else "" (UTF-8 declared or not, the content decides: a file saved
/// in a code page under a UTF-8 declaration still reads).
std::string xml_encoding(std::string_view bytes) {
  if (bytes.rfind("\xEF\xBB\xBF", 0) == 0) bytes.remove_prefix(3);
  if (bytes.rfind("<?xml", 0) != 0) return {};
  const std::string_view decl = bytes.substr(0, bytes.find("?>"));
  const std::size_t key = decl.find("encoding");
  if (key == std::string_view::npos) return {};
  const std::size_t open = decl.find_first_of("\"'", key);
  if (open == std::string_view::npos) return {};
  const std::size_t close = decl.find(decl[open], open + 1);
  if (close == std::string_view::npos) return {};
  const std::string name = canonical_encoding(decl.substr(open + 1, close - open - 1));
  return name == "utf-8" ? std::string() : name;
}

/// JSON is UTF-8 (RFC 8259): bytes that are not are an error at their line and column, not a guess.
void require_utf8_json(std::string_view bytes, const std::string& file) {
  const std::size_t bad = detail::invalid_utf8(bytes);
  if (bad == std::string_view::npos) return;
  const std::string_view before = bytes.substr(0, bad);
  const std::size_t line_start = before.rfind('\n');
  const int line = lex::to_int(static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n')) + 1);
  const int column = lex::to_int(bad - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1);
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(bytes[bad])));
  throw Error(std::string("byte ") + byte +
                  " is not UTF-8: a JSON file is UTF-8 (name its encoding with --encoding to read it anyway)",
              lex::at(file, lex::split_lines(bytes), line, column));
}

/// A description's bytes decoded (docs/formats.md, "Encoding": `--encoding`, else JSON as UTF-8,
/// an XML declaration's code page, or the detected encoding), parsed and interpreted.
EngineSpec read_description(std::string_view bytes, const std::string& file, Format format,
                            const ReadOptions& options) {
  std::vector<ReadingNote> notes;
  std::string text;
  if (format == Format::json && options.encoding.empty()) {
    require_utf8_json(bytes, file);
    text = std::string(bytes);
  } else if (const std::string declared = format == Format::xml && options.encoding.empty() ? xml_encoding(bytes) : "";
             !declared.empty()) {
    text = detail::decode_engine_text(bytes, file, declared, notes);
    notes.push_back({"the file is not UTF-8: read as " + declared + " (its XML declaration names it)",
                    SourceLocation{file, 1, 1, {}}});
  } else {
    text = detail::decode_engine_text(bytes, file, options.encoding, notes);
  }
  EngineSpec spec = Interpreter(parse_document(file, text, format), options.encoding).run();
  spec.notes.insert(spec.notes.begin(), notes.begin(), notes.end());
  return spec;
}

}  // namespace

EngineSpec read_engine_spec(const std::string& path, const ReadOptions& options) {
  return read_description(read_file(path), path, format_of(path), options);
}

EngineSpec parse_engine_spec(std::string_view text, const std::string& path, const ReadOptions& options) {
  return read_description(text, path, format_of(path), options);
}

EngineSpec read_ini(std::string_view text, const std::string& file, const ReadOptions& options) {
  return read_description(text, file, Format::ini, options);
}

EngineSpec read_json(std::string_view text, const std::string& file, const ReadOptions& options) {
  return read_description(text, file, Format::json, options);
}

EngineSpec read_xml(std::string_view text, const std::string& file, const ReadOptions& options) {
  return read_description(text, file, Format::xml, options);
}

}  // namespace fuzzy
