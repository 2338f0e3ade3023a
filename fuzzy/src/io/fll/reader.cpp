/// \file io/fll/reader.cpp
/// The fuzzylite Language (fuzzy/io/fll.hpp, docs/formats.md). Lines are `key: value`, the
/// sections start at `InputVariable:`, `OutputVariable:` and `RuleBlock:`, `#` starts a comment
/// (as fuzzylite 6.0's FllImporter). The reader records where every key and value starts so that
/// each diagnostic points at file:line:column.
///
/// Order of checks: every line in file order (syntax, keys, values, terms), then the variables as a
/// whole (Linear arity, Function formulas, term kinds against the defuzzifier, validate()), then
/// the rules of each block (parsed with the native rule grammar, which is fuzzylite's), then the
/// operators the rules need.
#include <cctype>

#include "common.hpp"

#include "fuzzy/io/fis.hpp"

namespace fuzzy {
namespace {

using namespace fll_format;  // NOLINT(google-build-using-namespace)

// ------------------------------------------------------------------------------------------------
// Reader

/// One `key: value` line.
struct Line {
  int number = 0;
  std::string_view raw;  // the whole line as written (for the caret)
  std::string_view key;
  std::string_view value;   // trimmed, comment removed
  std::size_t key_col = 0;  // 1-based
  std::size_t value_col = 0;
};

struct PendingRule {
  Line line;
  std::size_t block = 0;
};

/// Keys seen in the current section (duplicates are refused).
struct Section {
  enum class Kind { none, input, output, block } kind = Kind::none;
  std::size_t index = 0;
  std::vector<std::string> keys;
  Line header;
};

/// Per-output facts read from the file that the checks after the file need.
struct OutputInfo {
  bool aggregation_none = false;  // "aggregation: none" (or no aggregation key)
  Line aggregation_line;
  bool has_aggregation = false;
  bool has_defuzzifier = false;
  std::string weighted_type;  // TakagiSugeno, Tsukamoto, Automatic ("" when not weighted)
  Line defuzzifier_line;
};

struct BlockInfo {
  Line header;
  Line conjunction_line, disjunction_line, implication_line;
  bool has_conjunction = false, has_disjunction = false, has_implication = false;
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  EngineSpec run() {
    spec_.name.clear();
    spec_.sources.push_back(file_);
    read_lines();
    finish_variables();
    finish_rules();
    finish_operators();
    return std::move(spec_);
  }

 private:
  SourceLocation at(const Line& l, std::size_t col) const {
    SourceLocation w;
    w.file = file_;
    w.line = l.number;
    w.column = static_cast<int>(col);
    w.line_text = std::string(l.raw);
    return w;
  }
  [[noreturn]] void fail(const Line& l, std::size_t col, const std::string& message) const {
    throw Error(message, at(l, col));
  }
  [[noreturn]] void fail_value(const Line& l, const std::string& message) const {
    fail(l, l.value_col, message);
  }

  // -- lines --------------------------------------------------------------------------------

  void read_lines() {
    std::size_t pos = 0;
    int line_no = 0;
    while (pos <= text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos), text_.size());
      std::string_view raw = text_.substr(pos, end - pos);
      ++line_no;
      if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
      handle_line(line_no, raw);
      if (end >= text_.size()) break;
      pos = end + 1;
    }
    close_section();
    // A file without "Engine:" is accepted, as fuzzylite does (the name is then empty).
    if (spec_.inputs.empty() && spec_.outputs.empty()) {
      SourceLocation w{file_, line_no, 1, ""};
      throw Error(
          "missing section: the file defines no InputVariable and no OutputVariable "
          "(is it a .fll file?)",
          w);
    }
    if (spec_.outputs.empty()) {
      SourceLocation w{file_, line_no, 1, ""};
      throw Error("missing section: the file defines no OutputVariable", w);
    }
    if (spec_.inputs.empty()) {
      SourceLocation w{file_, line_no, 1, ""};
      throw Error("missing section: the file defines no InputVariable", w);
    }
  }

  void handle_line(int number, std::string_view raw) {
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const auto c = static_cast<unsigned char>(raw[i]);
      if ((c < 0x20 && c != '\t' && c != '\v' && c != '\f') || c == 0x7F) {
        Line l{number, raw, {}, {}, 0, 0};
        fail(l, i + 1,
             "unexpected control character (byte " + std::to_string(c) + "): this is not a text .fll file");
      }
    }
    std::string_view content = raw.substr(0, std::min(raw.find('#'), raw.size()));
    std::size_t b = 0;
    while (b < content.size() && is_space(content[b])) ++b;
    std::size_t e = content.size();
    while (e > b && is_space(content[e - 1])) --e;
    if (b == e) return;
    Line l;
    l.number = number;
    l.raw = raw;
    const std::size_t colon = content.find(':', b);
    if (colon == std::string_view::npos || colon >= e) {
      fail(l, b + 1, "expected 'key: value', found '" + std::string(content.substr(b, e - b)) + "'");
    }
    std::size_t ke = colon;
    while (ke > b && is_space(content[ke - 1])) --ke;
    l.key = content.substr(b, ke - b);
    l.key_col = b + 1;
    std::size_t vb = colon + 1;
    while (vb < e && is_space(content[vb])) ++vb;
    l.value = content.substr(vb, e - vb);
    l.value_col = vb + 1;
    if (l.key.empty()) fail(l, colon + 1, "expected a key before ':'");
    handle_key(l);
  }

  void handle_key(const Line& l) {
    if (l.key == "Engine") {
      if (seen_engine_) fail(l, l.key_col, "duplicate 'Engine:' (the file names its engine twice)");
      seen_engine_ = true;
      spec_.name = std::string(l.value);
      return;
    }
    if (l.key == "InputVariable" || l.key == "OutputVariable" || l.key == "RuleBlock") {
      close_section();
      open_section(l);
      return;
    }
    if (section_.kind == Section::Kind::none) {
      if (l.key == "description") return;  // the engine's description (not kept: no field)
      fail(l, l.key_col,
           "'" + std::string(l.key) +
               "' outside a section: expected 'Engine:', 'InputVariable:', "
               "'OutputVariable:' or 'RuleBlock:' first");
    }
    if (l.key != "term" && l.key != "rule" && l.key != "description") {
      const std::string key(l.key);
      if (std::find(section_.keys.begin(), section_.keys.end(), key) != section_.keys.end())
        fail(l, l.key_col, "duplicate '" + key + "' in this section");
      section_.keys.push_back(key);
    }
    switch (section_.kind) {
      case Section::Kind::input:
        input_key(l);
        break;
      case Section::Kind::output:
        output_key(l);
        break;
      case Section::Kind::block:
        block_key(l);
        break;
      case Section::Kind::none:
        break;
    }
  }

  void open_section(const Line& l) {
    section_ = Section{};
    section_.header = l;
    if (l.key == "RuleBlock") {
      section_.kind = Section::Kind::block;
      section_.index = spec_.blocks.size();
      RuleBlock b;
      b.name = std::string(l.value);
      b.where = at(l, l.key_col);
      spec_.blocks.push_back(std::move(b));
      BlockInfo info;
      info.header = l;
      blocks_.push_back(info);
      return;
    }
    if (l.value.empty())
      fail(l, l.value_col, "expected the variable's name after '" + std::string(l.key) + ":'");
    std::string label;
    const std::string name = fuzzylite_name(l, l.value_col, std::string(l.value), "variable", label);
    for (const auto& v : spec_.inputs)
      if (v.name == name) fail(l, l.value_col, "duplicate variable name '" + name + "' (an input has it)");
    for (const auto& v : spec_.outputs)
      if (v.name == name) fail(l, l.value_col, "duplicate variable name '" + name + "' (an output has it)");
    if (l.key == "InputVariable") {
      section_.kind = Section::Kind::input;
      section_.index = spec_.inputs.size();
      InputVariable v;
      v.name = name;
      v.label = label;
      v.where = at(l, l.value_col);
      v.out_of_range = OutOfRange::extrapolate;  // fuzzylite's default (lock-range: false)
      spec_.inputs.push_back(std::move(v));
    } else {
      section_.kind = Section::Kind::output;
      section_.index = spec_.outputs.size();
      OutputVariable v;
      v.name = name;
      v.label = label;
      v.where = at(l, l.value_col);
      v.default_value = std::numeric_limits<double>::quiet_NaN();  // fuzzylite's default
      spec_.outputs.push_back(std::move(v));
      outputs_.push_back(OutputInfo{});
    }
  }

  /// Checks a section's required keys when it ends.
  void close_section() {
    const auto has = [&](std::string_view key) {
      return std::find(section_.keys.begin(), section_.keys.end(), key) != section_.keys.end();
    };
    if (section_.kind == Section::Kind::input || section_.kind == Section::Kind::output) {
      if (!has("range"))
        fail(section_.header, section_.header.key_col,
             "missing 'range:' in " + std::string(section_.header.key) + " '" +
                 std::string(section_.header.value) + "'");
    }
    if (section_.kind == Section::Kind::output && !has("defuzzifier"))
      fail(section_.header, section_.header.key_col,
           "missing 'defuzzifier:' in OutputVariable '" + std::string(section_.header.value) + "'");
    section_ = Section{};
  }

  // -- values -------------------------------------------------------------------------------

  bool boolean(const Line& l) const {
    if (l.value == "true") return true;
    if (l.value == "false") return false;
    fail_value(l, "expected 'true' or 'false' for '" + std::string(l.key) + "', found '" +
                      std::string(l.value) + "'");
  }

  void require_enabled(const Line& l, std::string_view what) const {
    if (!boolean(l))
      fail_value(l, "'enabled: false' is not supported (" + std::string(what) +
                        "): remove the disabled element or enable it");
  }

  double number(const Line& l, const Word& w, std::string_view what, bool allow_nan, bool allow_inf) const {
    bool overflow = false;
    const std::optional<double> v = to_double(w.text, overflow);
    const std::size_t col = l.value_col + w.offset;
    if (overflow)
      fail(l, col, std::string(what) + ": " + out_of_range_message(w.text));
    if (!v)
      fail(l, col, "expected a number for " + std::string(what) + ", found '" + std::string(w.text) + "'");
    if (std::isnan(*v) && !allow_nan) fail(l, col, std::string(what) + " must not be NaN");
    if (std::isinf(*v) && !allow_inf)
      fail(l, col, std::string(what) + " must be finite, found '" + std::string(w.text) + "'");
    return *v;
  }

  void range(const Line& l, double& lo, double& hi) const {
    const auto words = split_words(l.value);
    if (words.size() != 2)
      fail_value(l, "expected 'range: minimum maximum' (two numbers), found " + std::to_string(words.size()) +
                        (words.size() == 1 ? " value" : " values"));
    lo = number(l, words[0], "the range's minimum", false, false);
    hi = number(l, words[1], "the range's maximum", false, false);
    if (!(lo < hi))
      fail_value(l, "empty range: the minimum (" + format_number(lo) + ") must be below the maximum (" +
                        format_number(hi) + ")");
  }

  Term term(const Line& l) {
    const auto words = split_words(l.value);
    if (words.size() < 2)
      fail_value(l, "expected 'term: name Class parameters', found '" + std::string(l.value) + "'");
    Term t;
    t.name = fuzzylite_name(l, l.value_col, std::string(words[0].text), "term", t.label);
    t.where = at(l, l.value_col);
    const Word& cls = words[1];
    const std::size_t cls_col = l.value_col + cls.offset;
    const TermClass* tc = find_term_class(cls.text);
    if (tc == nullptr)
      fail(l, cls_col,
           "unknown term class '" + std::string(cls.text) + "'" +
               suggest(cls.text, names_of_table(term_classes)));
    if (tc->fll == "Function") {
      if (words.size() < 3) fail(l, cls_col, "a Function term needs its formula after 'Function'");
      t.mf = Function{std::string(l.value.substr(words[2].offset))};
      functions_.push_back({l, l.value_col + words[2].offset});
      return t;
    }
    std::vector<double> p;
    for (std::size_t i = 2; i < words.size(); ++i)
      p.push_back(number(l, words[i], "parameter " + std::to_string(i - 1) + " of " + std::string(tc->fll),
                         false, true));
    std::size_t count = p.size();
    if (tc->fll == "Discrete") {
      if (count % 2 == 1) --count;  // odd: the last is the height
    } else if (tc->params >= 0) {
      const auto n = static_cast<std::size_t>(tc->params);
      if (count < n || count > n + (tc->height ? 1 : 0)) {
        const std::size_t col =
            count < n ? cls_col : l.value_col + words[2 + n + (tc->height ? 1 : 0)].offset;
        fail(l, col,
             std::string(tc->fll) + " takes " + std::to_string(n) + " parameters (" +
                 std::string(tc->meaning) + (tc->height ? ") and an optional height" : ")") + ", found " +
                 std::to_string(count));
      }
      count = n;
    }
    if (count < p.size()) {
      const double height = p.back();
      if (height != 1.0)
        fail(l, l.value_col + words.back().offset,
             "term height " + format_number(height) +
                 " is not supported (this library's terms have height 1); remove it or write 1");
      p.pop_back();
    }
    if (tc->fll == "Linear" && p.empty())
      fail(l, cls_col, "Linear takes its coefficients c1 ... cn c0, found none");
    try {
      t.mf = make_membership(tc->type, p);
    } catch (const Error& e) {
      fail(l, cls_col, std::string(tc->fll) + ": " + e.message());
    }
    if (tc->fll == "Linear") linears_.push_back({l, cls_col});
    return t;
  }

  void input_key(const Line& l) {
    InputVariable& v = spec_.inputs[section_.index];
    if (l.key == "enabled") {
      require_enabled(l, "InputVariable '" + v.name + "'");
    } else if (l.key == "range") {
      range(l, v.min, v.max);
    } else if (l.key == "lock-range") {
      v.out_of_range = boolean(l) ? OutOfRange::clamp : OutOfRange::extrapolate;
    } else if (l.key == "term") {
      add_term(v.terms, term(l), l);
    } else if (l.key == "description") {
      // not kept (the data model has no description)
    } else {
      static const std::vector<std::string> known = {"enabled", "range", "lock-range", "term", "description"};
      fail(l, l.key_col, "unknown key '" + std::string(l.key) + "' in InputVariable" + suggest(l.key, known));
    }
  }

  void add_term(std::vector<Term>& terms, Term t, const Line& l) const {
    for (const Term& other : terms)
      if (other.name == t.name) fail_value(l, "duplicate term name '" + t.name + "' in this variable");
    terms.push_back(std::move(t));
  }

  void output_key(const Line& l) {
    OutputVariable& v = spec_.outputs[section_.index];
    OutputInfo& info = outputs_[section_.index];
    if (l.key == "enabled") {
      require_enabled(l, "OutputVariable '" + v.name + "'");
    } else if (l.key == "range") {
      range(l, v.min, v.max);
    } else if (l.key == "lock-range") {
      v.lock_range = boolean(l);
    } else if (l.key == "lock-previous" || l.key == "lock-valid") {
      v.lock_previous = boolean(l);
    } else if (l.key == "default") {
      const auto words = split_words(l.value);
      if (words.size() != 1) fail_value(l, "expected one number (or nan) for 'default'");
      v.default_value = number(l, words[0], "the default value", true, true);
    } else if (l.key == "aggregation" || l.key == "accumulation") {
      if (std::find(section_.keys.begin(), section_.keys.end(),
                    l.key == "aggregation" ? "accumulation" : "aggregation") != section_.keys.end())
        fail(l, l.key_col, "both 'aggregation' and 'accumulation' (its obsolete name) in this section");
      info.has_aggregation = true;
      info.aggregation_line = l;
      if (l.value == "none") {
        info.aggregation_none = true;
      } else {
        v.aggregation = snorm(l);
      }
    } else if (l.key == "defuzzifier") {
      defuzzifier(l, v, info);
    } else if (l.key == "term") {
      add_term(v.terms, term(l), l);
    } else if (l.key == "description") {
    } else {
      static const std::vector<std::string> known = {"enabled",       "range",       "lock-range",
                                                     "aggregation",   "defuzzifier", "default",
                                                     "lock-previous", "term",        "description"};
      fail(l, l.key_col,
           "unknown key '" + std::string(l.key) + "' in OutputVariable" + suggest(l.key, known));
    }
  }

  SNorm snorm(const Line& l) const {
    if (const auto s = names::find(names::snorms, &names::Row<SNorm>::fll, l.value)) return *s;
    auto known = names::list(names::snorms, &names::Row<SNorm>::fll);
    known.push_back("none");
    fail_value(l, "unknown SNorm '" + std::string(l.value) + "'" + suggest(l.value, known));
  }

  TNorm tnorm(const Line& l) const {
    if (const auto t = names::find(names::tnorms, &names::Row<TNorm>::fll, l.value)) return *t;
    auto known = names::list(names::tnorms, &names::Row<TNorm>::fll);
    known.push_back("none");
    fail_value(l, "unknown TNorm '" + std::string(l.value) + "'" + suggest(l.value, known));
  }

  void defuzzifier(const Line& l, OutputVariable& v, OutputInfo& info) const {
    const auto words = split_words(l.value);
    if (words.empty()) fail_value(l, "expected a defuzzifier class after 'defuzzifier:'");
    const std::string_view cls = words[0].text;
    if (cls == "none") fail_value(l, "'defuzzifier: none' is not supported: an output needs a defuzzifier");
    const auto found = names::find(names::defuzzifiers, &names::Row<Defuzzifier>::fll, cls);
    if (!found)
      fail_value(l, "unknown defuzzifier '" + std::string(cls) + "'" +
                        suggest(cls, names::list(names::defuzzifiers, &names::Row<Defuzzifier>::fll)));
    v.defuzzifier = *found;
    info.has_defuzzifier = true;
    info.defuzzifier_line = l;
    if (words.size() > 2)
      fail(l, l.value_col + words[2].offset,
           "unexpected '" + std::string(words[2].text) + "' after the defuzzifier's parameter");
    if (is_weighted(*found)) {
      info.weighted_type = "Automatic";  // fuzzylite's default type
      if (words.size() == 2) {
        const std::string_view type = words[1].text;
        if (type != "Automatic" && type != "TakagiSugeno" && type != "Tsukamoto") {
          static const std::vector<std::string> known = {"Automatic", "TakagiSugeno", "Tsukamoto"};
          fail(l, l.value_col + words[1].offset,
               "unknown type '" + std::string(type) + "' of " + std::string(cls) + suggest(type, known));
        }
        info.weighted_type = std::string(type);
      }
      v.resolution = 0;
      return;
    }
    v.resolution = 100;  // fuzzylite's IntegralDefuzzifier default resolution
    if (words.size() == 2) {
      const Word& w = words[1];
      int n = 0;
      const auto [ptr, ec] = std::from_chars(w.text.data(), w.text.data() + w.text.size(), n);
      if (ec != std::errc() || ptr != w.text.data() + w.text.size() || n <= 0)
        fail(l, l.value_col + w.offset,
             "expected a positive whole number of samples (the resolution) after '" + std::string(cls) +
                 "', found '" + std::string(w.text) + "'");
      v.resolution = n;
    }
  }

  void block_key(const Line& l) {
    RuleBlock& b = spec_.blocks[section_.index];
    BlockInfo& info = blocks_[section_.index];
    if (l.key == "enabled") {
      require_enabled(l, "RuleBlock '" + b.name + "'");
    } else if (l.key == "conjunction") {
      info.has_conjunction = true;
      info.conjunction_line = l;
      if (l.value != "none") b.conjunction = tnorm(l);
    } else if (l.key == "disjunction") {
      info.has_disjunction = true;
      info.disjunction_line = l;
      if (l.value != "none") b.disjunction = snorm(l);
    } else if (l.key == "implication") {
      info.has_implication = true;
      info.implication_line = l;
      if (l.value != "none") b.implication = tnorm(l);
    } else if (l.key == "activation") {
      // fuzzylite 6.0 reads a TNorm here as the implication (the 5.x meaning), with a warning.
      for (const auto& n : names::tnorms) {
        if (n.fll == l.value) {
          if (info.has_implication)
            fail(l, l.key_col,
                 "both 'implication' and 'activation: TNorm' (its obsolete form) in this block");
          info.has_implication = true;
          info.implication_line = l;
          b.implication = n.value;
          return;
        }
      }
      if (l.value == "General" || l.value == "none") return;  // none: fuzzylite then uses General
      static const std::vector<std::string> activations = {"First",  "Last",         "Highest",
                                                           "Lowest", "Proportional", "Threshold"};
      const std::string first(split_words(l.value).empty() ? std::string_view{}
                                                           : split_words(l.value)[0].text);
      if (std::find(activations.begin(), activations.end(), first) != activations.end())
        fail_value(l, "activation '" + first + "' is not supported: only General (every rule fires) is");
      std::vector<std::string> known = activations;
      known.push_back("General");
      fail_value(l, "unknown activation '" + std::string(l.value) + "'" + suggest(l.value, known));
    } else if (l.key == "rule") {
      if (l.value.empty()) fail(l, l.value_col, "empty rule: expected 'if ... then ...'");
      rules_.push_back({l, section_.index});
    } else if (l.key == "description") {
    } else {
      static const std::vector<std::string> known = {
          "enabled", "conjunction", "disjunction", "implication", "activation", "rule", "description"};
      fail(l, l.key_col, "unknown key '" + std::string(l.key) + "' in RuleBlock" + suggest(l.key, known));
    }
  }

  // -- after the file -----------------------------------------------------------------------

  void finish_variables() {
    const std::size_t n = spec_.inputs.size();
    // Linear: fuzzylite multiplies the first n coefficients with the inputs and adds the last one
    // when there are more than n; fewer coefficients leave the rest at 0.
    for (auto& out : spec_.outputs) {
      for (auto& t : out.terms) {
        if (auto* lin = std::get_if<Linear>(&t.mf)) {
          if (lin->coefficients.size() > n + 1) {
            const auto& site = find_site(linears_, t.where.line);
            fail(site.line, site.col,
                 "Linear '" + t.name + "' has " + std::to_string(lin->coefficients.size()) +
                     " coefficients but the engine has " + std::to_string(n) + " inputs: expected at most " +
                     std::to_string(n + 1) + " (c1 ... cn c0)");
          }
          lin->coefficients.resize(n + 1, 0.0);
        }
      }
    }
    // Function formulas: over the engine's inputs and outputs.
    std::vector<std::string> names;
    for (const auto& v : spec_.inputs) names.push_back(v.name);
    for (const auto& v : spec_.outputs) names.push_back(v.name);
    for (const auto& site : functions_) {
      const Term* t = find_term_at(site.line.number);
      if (t == nullptr) continue;
      try {
        (void)Expression::parse(std::get<Function>(t->mf).formula, names);
      } catch (const Error& e) {
        const int col = e.location() ? e.location()->column : 1;
        fail(site.line, site.col + static_cast<std::size_t>(std::max(col, 1)) - 1,
             "in the Function formula: " + e.message());
      }
    }
    // Term kinds: fuzzylite evaluates a Constant, Linear or Function term to its value wherever it
    // is, which this library's terms only do in weighted (Sugeno) outputs; and a weighted output
    // needs terms it can take a value from.
    for (std::size_t i = 0; i < spec_.inputs.size(); ++i) {
      for (const auto& t : spec_.inputs[i].terms) {
        if (is_sugeno_term(t.mf))
          throw Error("term '" + t.name + "' of input '" + spec_.inputs[i].name + "' is a " +
                          std::string(class_of(t.mf)) +
                          ": not supported in an input (fuzzylite gives it a constant degree)",
                      t.where);
      }
    }
    for (std::size_t i = 0; i < spec_.outputs.size(); ++i) {
      const OutputVariable& o = spec_.outputs[i];
      const OutputInfo& info = outputs_[i];
      for (const auto& t : o.terms) {
        if (!is_weighted(o.defuzzifier)) {
          if (is_sugeno_term(t.mf))
            throw Error("term '" + t.name + "' of output '" + o.name + "' is a " +
                            std::string(class_of(t.mf)) +
                            ", which needs a WeightedAverage or WeightedSum defuzzifier (this output has " +
                            std::string(fll_name(o.defuzzifier)) + ")",
                        t.where);
          continue;
        }
        // fuzzylite 6.0 takes μ(w) as the rule's value for a term it does not invert: any term
        // under TakagiSugeno, a non-monotonic one under Tsukamoto or Automatic.
        if (is_sugeno_term(t.mf)) continue;
        const bool takagi_sugeno = info.weighted_type == "TakagiSugeno";
        if (!takagi_sugeno && tsukamoto_term(t.mf)) continue;
        spec_.outputs[i].weighted_terms = takagi_sugeno ? WeightedTerms::degree : WeightedTerms::invert_or_degree;
        std::string cls(class_of(t.mf));
        for (auto& ch : cls) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        spec_.notes.push_back(
            {"output '" + o.name + "' term '" + t.name + "' is a " + cls + " in a " +
                 (o.defuzzifier == Defuzzifier::weighted_sum || o.defuzzifier == Defuzzifier::weighted_sum_custom
                      ? "weighted-sum"
                      : "weighted-average") +
                 " output" +
                 (takagi_sugeno ? " of type TakagiSugeno" : "") +
                 ": read as fuzzylite 6.0 does, z = μ(w) at the rule's degree",
             t.where});
      }
      // aggregation: none. Weighted outputs do not aggregate; the integral ones sum (fuzzylite's
      // Aggregated without an SNorm), which is the unbounded sum.
      if ((info.aggregation_none || !info.has_aggregation) && !is_weighted(o.defuzzifier))
        spec_.outputs[i].aggregation = SNorm::unbounded_sum;
    }
    for (const auto& v : spec_.inputs) validate(v);
    for (const auto& v : spec_.outputs) validate(v);
  }

  struct Site {
    Line line;
    std::size_t col = 0;
  };

  const Site& find_site(const std::vector<Site>& sites, int line) const {
    for (const auto& s : sites)
      if (s.line.number == line) return s;
    return sites.front();
  }

  const Term* find_term_at(int line) const {
    for (const auto& v : spec_.outputs)
      for (const auto& t : v.terms)
        if (t.where.line == line) return &t;
    for (const auto& v : spec_.inputs)
      for (const auto& t : v.terms)
        if (t.where.line == line) return &t;
    return nullptr;
  }

  static std::string_view class_of(const Membership& mf) noexcept {
    if (std::holds_alternative<Singleton>(mf)) return "Constant";
    if (std::holds_alternative<Linear>(mf)) return "Linear";
    if (std::holds_alternative<Function>(mf)) return "Function";
    if (std::holds_alternative<PiecewiseLinear>(mf)) return "Discrete";
    if (std::holds_alternative<Gaussian2>(mf)) return "GaussianProduct";
    const std::string_view type = type_name(mf);
    for (const auto& c : term_classes)
      if (c.type == type) return c.fll;
    return type;
  }

  /// A name as fuzzylite 6.0 reads it: letters, digits, '_' and '.' (fl::Op::validName keeps
  /// those). One that is not an identifier ("obstacle.pos", "1st") is known by the identifier
  /// fis_name_alias gives it (obstacle_pos, _1st), with the name as written as `label`; the words
  /// of the rules that spell it are read as that identifier.
  std::string fuzzylite_name(const Line& l, std::size_t column, const std::string& raw, const std::string& what,
                             std::string& label) {
    label.clear();
    if (is_identifier(raw)) return raw;
    const auto allowed = [](char c) { return lex::is_letter(c) || lex::is_digit(c) || c == '.'; };
    if (!std::all_of(raw.begin(), raw.end(), allowed))
      fail(l, column,
           "invalid " + what + " name '" + raw + "': fuzzylite's names are letters, digits, '_' and '.'");
    label = raw;
    std::string id = fis_name_alias(raw);
    fuzzylite_names_.emplace_back(raw, id);
    return id;
  }

  /// The rule with each word that is a fuzzylite name other than an identifier (fuzzylite_name)
  /// replaced by its identifier.
  std::string rule_with_identifiers(std::string_view rule) const {
    std::string out(rule);
    if (fuzzylite_names_.empty()) return out;
    const std::vector<Word> words = split_words(rule);
    for (auto w = words.rbegin(); w != words.rend(); ++w)
      for (const auto& [raw, id] : fuzzylite_names_)
        if (w->text == raw) {
          out.replace(w->offset, raw.size(), id);
          break;
        }
    return out;
  }

  void finish_rules() {
    for (const PendingRule& pr : rules_) {
      const Line& l = pr.line;
      RulePlacement placement;
      placement.start = at(l, l.value_col);
      std::vector<Rule> parsed = parse_rules(rule_with_identifiers(l.value), placement, spec_.inputs, spec_.outputs);
      if (parsed.size() != 1)
        fail(l, l.value_col,
             "expected one rule 'if ... then ...' on a 'rule:' line, found " + std::to_string(parsed.size()));
      Rule r = std::move(parsed.front());
      r.block = pr.block;
      r.where = at(l, l.value_col);
      r.text = std::string(l.value);
      spec_.rules.push_back(std::move(r));
      rule_lines_.push_back(l);
    }
  }

  /// The operators: per-block fields as written ("none" = unset); the engine's taken from the first
  /// block or output that names one. A rule that needs an operator its block leaves at "none" is
  /// refused, as fuzzylite refuses to evaluate it.
  void finish_operators() {
    spec_.out_of_range = OutOfRange::extrapolate;
    spec_.conclusion_hedges = ConclusionHedges::degree;
    spec_.sugeno = SugenoSemantics::rules;
    spec_.resolution = 0;
    for (const auto& b : spec_.blocks) {
      if (b.conjunction && !have_conjunction_) {
        spec_.conjunction = *b.conjunction;
        have_conjunction_ = true;
      }
      if (b.disjunction && !have_disjunction_) {
        spec_.disjunction = *b.disjunction;
        have_disjunction_ = true;
      }
      if (b.implication && !have_implication_) {
        spec_.implication = *b.implication;
        have_implication_ = true;
      }
    }
    for (const auto& o : spec_.outputs) {
      if (o.aggregation) {
        spec_.aggregation = *o.aggregation;
        break;
      }
    }
    for (std::size_t i = 0; i < spec_.rules.size(); ++i) {
      const Rule& r = spec_.rules[i];
      const RuleBlock& b = spec_.blocks[r.block];
      const Line& l = rule_lines_[i];
      for (const Step& s : lower(r.antecedent)) {
        if (s.kind != Step::Kind::connective) continue;
        if (s.connective == Connective::and_ && !b.conjunction)
          fail(l, l.value_col,
               "this rule uses 'and' but its RuleBlock has 'conjunction: none'" +
                   where_set("conjunction", blocks_[r.block].has_conjunction,
                             blocks_[r.block].conjunction_line));
        if (s.connective == Connective::or_ && !b.disjunction)
          fail(l, l.value_col,
               "this rule uses 'or' but its RuleBlock has 'disjunction: none'" +
                   where_set("disjunction", blocks_[r.block].has_disjunction,
                             blocks_[r.block].disjunction_line));
      }
      for (const Conclusion& c : r.consequent) {
        if (!is_weighted(spec_.outputs[c.variable].defuzzifier) && !b.implication)
          fail(l, l.value_col,
               "this rule concludes on '" + spec_.outputs[c.variable].name + "' (" +
                   std::string(fll_name(spec_.outputs[c.variable].defuzzifier)) +
                   ") but its RuleBlock has 'implication: none'" +
                   where_set("implication", blocks_[r.block].has_implication,
                             blocks_[r.block].implication_line));
      }
    }
  }

  static std::string where_set(std::string_view key, bool set, const Line& l) {
    if (!set) return " (the block has no '" + std::string(key) + ":' line, which means none)";
    return " (line " + std::to_string(l.number) + ")";
  }

  std::string_view text_;
  std::string file_;
  EngineSpec spec_;
  Section section_;
  bool seen_engine_ = false;
  bool have_conjunction_ = false, have_disjunction_ = false, have_implication_ = false;
  std::vector<OutputInfo> outputs_;
  std::vector<BlockInfo> blocks_;
  std::vector<Line> rule_lines_;  // per rule of spec_.rules
  std::vector<PendingRule> rules_;
  std::vector<Site> linears_, functions_;
  std::vector<std::pair<std::string, std::string>> fuzzylite_names_;  ///< (as written, identifier)
};

}  // namespace

EngineSpec read_fll(std::string_view bytes, const std::string& file, const ReadOptions& options) {
  return detail::read_engine_text(bytes, file, options, [&](const std::string& text) { return Reader(text, file).run(); });
}

EngineSpec read_fll_file(const std::string& path, const ReadOptions& options) {
  std::string text;
  try {
    text = read_text_file(path, ".fll file");
  } catch (const Error& e) {
    throw e.at(SourceLocation{path, 0, 0, ""});
  }
  return read_fll(text, path, options);
}

}  // namespace fuzzy
