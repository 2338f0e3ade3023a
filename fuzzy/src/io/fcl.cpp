/// \file io/fcl.cpp
/// IEC 61131-7 Fuzzy Control Language (docs/formats-fcl.md): a reader for the standard and for
/// the dialect of fuzzylite 6.0 (its FclImporter and FclExporter), and a writer.
///
/// Reading: one lexer over the whole text (keywords case-insensitive, names case-sensitive;
/// comments `//`, `#`, `(* ... *)` and fuzzylite's `%` lines), one recursive-descent pass over the
/// blocks recording every position, then the rules. Each rule is translated token by token into
/// the native rule language (`NOT (a IS b)` and `NOT a IS b` become `a is not b`, `,` between
/// conclusions becomes `and`) and parsed with fuzzy::parse_rules; a map from each native column
/// back to the FCL token it came from moves the parser's errors to the .fcl line and column.
///
/// Writing: standard FCL where the standard has the construct, fuzzylite's dialect otherwise;
/// numbers shortest round-trip; a fuzzy::Error for what neither can express.
#include "fuzzy/io/fcl.hpp"

#include "read_file.hpp"
#include "semantics_pragma.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "../text.hpp"
#include "fuzzy/analysis.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/variable.hpp"

namespace fuzzy {
namespace {

using detail::iequal;
using detail::lowercase;

// ------------------------------------------------------------------------------------------------
// Names of the format

/// fuzzylite's membership classes, with our type name and the parameter count (-1: any).
struct TermClass {
  std::string_view fcl;   ///< as fuzzylite writes it
  std::string_view ours;  ///< make_membership's long name
  int count;              ///< parameters before fuzzylite's optional height
  std::string_view params;
};

constexpr TermClass term_classes[] = {
    {"Triangle", "triangle", 3, "a b c"},
    {"Trapezoid", "trapezoid", 4, "a b c d"},
    {"Rectangle", "rectangle", 2, "start end"},
    {"Gaussian", "gaussian", 2, "mean sigma"},
    {"GaussianProduct", "gaussian2", 4, "meanA sigmaA meanB sigmaB"},
    {"Bell", "bell", 3, "center width slope"},
    {"Sigmoid", "sigmoid", 2, "inflection slope"},
    {"SigmoidDifference", "dsigmoid", 4, "left rising falling right"},
    {"SigmoidProduct", "psigmoid", 4, "left rising falling right"},
    {"SShape", "sshape", 2, "start end"},
    {"ZShape", "zshape", 2, "start end"},
    {"PiShape", "pishape", 4, "bottomLeft topLeft topRight bottomRight"},
    {"Ramp", "ramp", 2, "start end"},
    {"Cosine", "cosine", 2, "center width"},
    {"Concave", "concave", 2, "inflection end"},
    {"Spike", "spike", 2, "center width"},
    {"Binary", "binary", 2, "start direction"},
    {"Discrete", "points", -1, "x1 y1 x2 y2 ..."},
    {"Constant", "singleton", 1, "value"},
    {"Linear", "linear", -1, "c1 ... cn c0"},
    {"Function", "function", -1, "formula"},
};

const TermClass* find_term_class(std::string_view word) noexcept {
  for (const TermClass& c : term_classes)
    if (iequal(c.fcl, word)) return &c;
  return nullptr;
}

const TermClass* term_class_of(std::string_view ours) noexcept {
  for (const TermClass& c : term_classes)
    if (c.ours == ours) return &c;
  return nullptr;
}

template <class E>
struct Named {
  std::string_view name;
  E value;
};

// The FCL codes first (what the writer uses), then fuzzylite's class names.
constexpr Named<TNorm> tnorm_names[] = {
    {"MIN", TNorm::minimum},
    {"PROD", TNorm::product},
    {"BDIF", TNorm::bounded_difference},
    {"DPROD", TNorm::drastic},
    {"EPROD", TNorm::einstein},
    {"HPROD", TNorm::hamacher},
    {"NMIN", TNorm::nilpotent_minimum},
    {"Minimum", TNorm::minimum},
    {"AlgebraicProduct", TNorm::product},
    {"BoundedDifference", TNorm::bounded_difference},
    {"DrasticProduct", TNorm::drastic},
    {"EinsteinProduct", TNorm::einstein},
    {"HamacherProduct", TNorm::hamacher},
    {"NilpotentMinimum", TNorm::nilpotent_minimum},
};

constexpr Named<SNorm> snorm_names[] = {
    {"MAX", SNorm::maximum},
    {"ASUM", SNorm::probabilistic_sum},
    {"BSUM", SNorm::bounded_sum},
    {"DSUM", SNorm::drastic},
    {"ESUM", SNorm::einstein},
    {"HSUM", SNorm::hamacher},
    {"NMAX", SNorm::nilpotent_maximum},
    {"NSUM", SNorm::normalized_sum},
    {"UnboundedSum", SNorm::unbounded_sum},  // no FCL code: fuzzylite's class name
    {"Maximum", SNorm::maximum},
    {"AlgebraicSum", SNorm::probabilistic_sum},
    {"BoundedSum", SNorm::bounded_sum},
    {"DrasticSum", SNorm::drastic},
    {"EinsteinSum", SNorm::einstein},
    {"HamacherSum", SNorm::hamacher},
    {"NilpotentMaximum", SNorm::nilpotent_maximum},
    {"NormalizedSum", SNorm::normalized_sum},
};

constexpr Named<Defuzzifier> method_names[] = {
    {"COG", Defuzzifier::centroid},
    {"COA", Defuzzifier::bisector},
    {"LM", Defuzzifier::smallest_of_maximum},
    {"RM", Defuzzifier::largest_of_maximum},
    {"MM", Defuzzifier::mean_of_maximum},
    {"COGS", Defuzzifier::weighted_average},
    {"COGSS", Defuzzifier::weighted_sum},
    {"Centroid", Defuzzifier::centroid},
    {"Bisector", Defuzzifier::bisector},
    {"SmallestOfMaximum", Defuzzifier::smallest_of_maximum},
    {"LargestOfMaximum", Defuzzifier::largest_of_maximum},
    {"MeanOfMaximum", Defuzzifier::mean_of_maximum},
    {"WeightedAverage", Defuzzifier::weighted_average},
    {"WeightedSum", Defuzzifier::weighted_sum},
};

template <class E, std::size_t N>
std::string_view code_of(const Named<E> (&table)[N], E value) noexcept {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return {};
}

template <class E, std::size_t N>
std::vector<std::string> names_of(const Named<E> (&table)[N]) {
  std::vector<std::string> out;
  for (const Named<E>& n : table) out.emplace_back(n.name);
  return out;
}

bool is_integral(Defuzzifier d) noexcept {
  return d != Defuzzifier::weighted_average && d != Defuzzifier::weighted_sum;
}

/// fuzzylite's default resolution of its integral defuzzifiers (what its .fll export states).
constexpr int fuzzylite_resolution = 100;

// ------------------------------------------------------------------------------------------------
// Lexer

struct Token {
  enum class Kind { end, word, number, symbol } kind = Kind::end;
  std::string_view text;
  std::size_t offset = 0;
  int line = 1;
  int column = 1;

  bool is(std::string_view keyword) const noexcept { return kind == Kind::word && iequal(text, keyword); }
  bool sym(std::string_view s) const noexcept { return kind == Kind::symbol && text == s; }
};

bool is_letter(char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) noexcept {
  return c >= '0' && c <= '9';
}

std::string describe(const Token& t) {
  if (t.kind == Token::Kind::end) return "the end of the file";
  return "'" + std::string(t.text) + "'";
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text_.size(); ++i) {
      if (i == text_.size() || text_[i] == '\n') {
        std::string_view l = text_.substr(start, i - start);
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        lines_.push_back(l);
        start = i + 1;
      }
    }
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") {  // UTF-8 byte order mark
      pos_ = 3;
      col_ = 4;
    }
  }

  SourceLocation at(int line, int column) const {
    SourceLocation loc{file_, line, column, {}};
    if (line >= 1 && static_cast<std::size_t>(line) <= lines_.size())
      loc.line_text = std::string(lines_[static_cast<std::size_t>(line - 1)]);
    return loc;
  }
  SourceLocation at(const Token& t) const { return at(t.line, t.column); }
  /// Just after the token (for "expected ... after X").
  SourceLocation after(const Token& t) const {
    return at(t.line, t.column + static_cast<int>(t.text.size()));
  }

  [[noreturn]] void fail(const Token& t, const std::string& message) const { throw Error(message, at(t)); }

  Token next() {
    skip_blanks();
    Token t;
    t.offset = pos_;
    t.line = line_;
    t.column = col_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    auto take = [&](std::size_t n, Token::Kind kind) {
      t.kind = kind;
      t.text = text_.substr(pos_, n);
      advance(n);
      return t;
    };
    if (is_letter(c)) {
      std::size_t n = 1;
      while (pos_ + n < text_.size() && (is_letter(text_[pos_ + n]) || is_digit(text_[pos_ + n]))) ++n;
      return take(n, Token::Kind::word);
    }
    const bool sign = (c == '+' || c == '-') && pos_ + 1 < text_.size() &&
                      (is_digit(text_[pos_ + 1]) || text_[pos_ + 1] == '.' || is_letter(text_[pos_ + 1]));
    if (is_digit(c) || sign || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
      // A number, or a malformed one (the whole run, for the message): digits, letters, '.', and a
      // sign after an exponent; stops before "..".
      std::size_t n = sign ? 1 : 0;
      while (pos_ + n < text_.size()) {
        const char d = text_[pos_ + n];
        if (d == '.' && pos_ + n + 1 < text_.size() && text_[pos_ + n + 1] == '.') break;
        const bool exponent_sign = (d == '+' || d == '-') &&
                                   (text_[pos_ + n - 1] == 'e' || text_[pos_ + n - 1] == 'E') &&
                                   !is_letter(text_[pos_]);
        if (!(is_letter(d) || is_digit(d) || d == '.' || exponent_sign)) break;
        ++n;
      }
      return take(n, Token::Kind::number);
    }
    if (text_.substr(pos_, 2) == ":=" || text_.substr(pos_, 2) == "..") return take(2, Token::Kind::symbol);
    if (c == ':' || c == ';' || c == '(' || c == ')' || c == ',' || c == '|')
      return take(1, Token::Kind::symbol);
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", u);
      throw Error(std::string("unexpected byte ") + hex + " (FCL files are ASCII text)", at(line_, col_));
    }
    throw Error(std::string("unexpected character '") + c + "'", at(line_, col_));
  }

  Token peek() {
    const State s = state();
    Token t = next();
    restore(s);
    return t;
  }

  /// The raw text from here to the next ';' or the end of the line (a Function's formula, the
  /// function block's name), trimmed; the ';' is not consumed. Comments end it too.
  std::pair<std::string_view, Token> raw_to_end_of_statement() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) advance(1);
    Token t;
    t.kind = Token::Kind::word;
    t.offset = pos_;
    t.line = line_;
    t.column = col_;
    std::size_t n = 0;
    while (pos_ + n < text_.size()) {
      const char c = text_[pos_ + n];
      if (c == '\n' || c == ';' || c == '#' || text_.substr(pos_ + n, 2) == "//" ||
          text_.substr(pos_ + n, 2) == "(*")
        break;
      ++n;
    }
    std::string_view raw = text_.substr(pos_, n);
    while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\t' || raw.back() == '\r'))
      raw.remove_suffix(1);
    advance(raw.size());
    t.text = raw;
    return {raw, t};
  }

 private:
  struct State {
    std::size_t pos;
    int line, col;
  };
  State state() const noexcept { return {pos_, line_, col_}; }
  void restore(State s) noexcept {
    pos_ = s.pos;
    line_ = s.line;
    col_ = s.col;
  }

  void advance(std::size_t n) noexcept {
    for (std::size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
    }
  }

  bool at_line_start() const noexcept {
    for (std::size_t i = pos_; i > 0; --i) {
      const char c = text_[i - 1];
      if (c == '\n') return true;
      if (c != ' ' && c != '\t') return false;
    }
    return true;
  }

  void skip_to_line_end() noexcept {
    while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
  }

  void skip_blanks() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') {
        advance(1);
      } else if (c == '#' || text_.substr(pos_, 2) == "//" || (c == '%' && at_line_start())) {
        skip_to_line_end();
      } else if (text_.substr(pos_, 2) == "(*") {
        const int line = line_, col = col_;
        const std::size_t close = text_.find("*)", pos_ + 2);
        if (close == std::string_view::npos)
          throw Error("comment '(*' is never closed with '*)'", at(line, col));
        advance(close + 2 - pos_);
      } else {
        return;
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::vector<std::string_view> lines_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

/// A number as FCL files write it: a decimal, or inf / -inf / nan (fuzzylite writes those).
bool parse_number(std::string_view s, double& out) noexcept {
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
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::general);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

// ------------------------------------------------------------------------------------------------
// Reader

/// A rule as collected in its RULEBLOCK, parsed once every variable is known.
struct PendingRule {
  std::size_t block = 0;
  Token keyword;              ///< RULE
  std::vector<Token> tokens;  ///< from IF to the last token before ';' / the end of the rule
};

struct DeclaredVariable {
  bool output = false;
  std::size_t index = 0;
  Token name;
  std::optional<Token> block;  ///< its FUZZIFY / DEFUZZIFY
};

const char* const block_keywords[] = {"VAR_INPUT", "VAR_OUTPUT", "FUZZIFY",
                                      "DEFUZZIFY", "RULEBLOCK",  "END_FUNCTION_BLOCK"};

bool is_block_keyword(const Token& t) noexcept {
  for (const char* k : block_keywords)
    if (t.is(k)) return true;
  return t.is("VAR") || t.is("OPTION") || t.is("FUNCTION_BLOCK");
}

std::string first_at(const Token& t) {
  return " (first at line " + std::to_string(t.line) + ")";
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : file_(file), lex_(text, file) {}

  EngineSpec run() {
    Token t = lex_.next();
    if (t.kind == Token::Kind::end) lex_.fail(t, "empty file: expected FUNCTION_BLOCK");
    if (!t.is("FUNCTION_BLOCK")) {
      lex_.fail(t,
                "expected FUNCTION_BLOCK at the start of the file, found " + describe(t) +
                    (t.kind == Token::Kind::word ? suggest(t.text, std::vector<std::string>{"FUNCTION_BLOCK"})
                                                 : ""));
    }
    const Token start = t;
    {
      const auto [raw, where] = lex_.raw_to_end_of_statement();
      spec_.name = raw.empty() ? std::filesystem::path(file_).stem().string() : std::string(raw);
      if (spec_.name.empty()) spec_.name = "engine";
      optional_semicolon();
    }
    for (;;) {
      t = lex_.next();
      if (t.kind == Token::Kind::end) {
        lex_.fail(t, "missing END_FUNCTION_BLOCK (the file ends inside the FUNCTION_BLOCK of line " +
                         std::to_string(start.line) + ")");
      }
      if (t.is("END_FUNCTION_BLOCK")) break;
      if (t.is("VAR_INPUT") || t.is("VAR_OUTPUT")) {
        read_declarations(t);
      } else if (t.is("FUZZIFY")) {
        read_fuzzify(t);
      } else if (t.is("DEFUZZIFY")) {
        read_defuzzify(t);
      } else if (t.is("RULEBLOCK")) {
        read_ruleblock(t);
      } else if (t.is("VAR")) {
        lex_.fail(t,
                  "VAR blocks (internal variables) are not supported: declare VAR_INPUT and VAR_OUTPUT only");
      } else if (t.is("OPTION")) {
        lex_.fail(t, "OPTION blocks (manufacturer-specific settings) are not supported");
      } else {
        std::vector<std::string> known(std::begin(block_keywords), std::end(block_keywords));
        lex_.fail(t,
                  "expected a block (VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK) or "
                  "END_FUNCTION_BLOCK, found " +
                      describe(t) + (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
      }
    }
    optional_semicolon();
    if (const Token extra = lex_.next(); extra.kind != Token::Kind::end) {
      lex_.fail(extra, "unexpected " + describe(extra) +
                           " after END_FUNCTION_BLOCK (a file holds one function block)");
    }
    finish();
    return std::move(spec_);
  }

 private:
  // ---------------------------------------------------------------------------- small parsers

  Token expect_symbol(std::string_view s, std::string_view after_what) {
    const Token t = lex_.next();
    if (!t.sym(s)) {
      lex_.fail(t, "expected '" + std::string(s) + "' " + std::string(after_what) + ", found " + describe(t));
    }
    return t;
  }

  Token expect_name(std::string_view what) {
    const Token t = lex_.next();
    if (t.kind != Token::Kind::word) lex_.fail(t, "expected " + std::string(what) + ", found " + describe(t));
    return t;
  }

  double expect_number(std::string_view what, bool nan_allowed = false) {
    const Token t = lex_.next();
    double v = 0.0;
    if ((t.kind != Token::Kind::number && t.kind != Token::Kind::word) || !parse_number(t.text, v)) {
      lex_.fail(t, "expected " + std::string(what) + " (a number), found " + describe(t));
    }
    if (std::isnan(v) && !nan_allowed) lex_.fail(t, "NaN is not allowed as " + std::string(what));
    return v;
  }

  void optional_semicolon() {
    if (lex_.peek().sym(";")) lex_.next();
  }

  /// A statement ends with ';' or, as fuzzylite writes rules and reads everything, at the end of
  /// its line.
  void end_statement(const Token& last, std::string_view what) {
    const Token t = lex_.peek();
    if (t.sym(";")) {
      lex_.next();
      return;
    }
    if (t.kind != Token::Kind::end && t.line == last.line) {
      lex_.fail(t, "expected ';' after " + std::string(what) + ", found " + describe(t));
    }
  }

  // The last token read, for end_statement (tokens are values; this keeps the code short).
  Token last_ = {};
  Token next_tracked() { return last_ = lex_.next(); }

  template <class E, std::size_t N>
  std::optional<E> read_named(const Named<E> (&table)[N], std::string_view keyword, std::string_view kind) {
    expect_symbol(":", "after " + std::string(keyword));
    const Token t = next_tracked();
    if (t.is("NONE")) return std::nullopt;
    if (t.kind == Token::Kind::word) {
      for (const Named<E>& n : table)
        if (iequal(n.name, t.text)) return n.value;
    }
    lex_.fail(t, "unknown " + std::string(kind) + " " + describe(t) + " in " + std::string(keyword) +
                     (t.kind == Token::Kind::word ? suggest(t.text, names_of(table)) : ""));
  }

  void once(std::map<std::string, Token>& seen, const Token& key, const std::string& where) {
    const std::string k = lowercase(key.text);
    if (const auto it = seen.find(k); it != seen.end())
      lex_.fail(key, "duplicate " + std::string(key.text) + " in " + where + first_at(it->second));
    seen.emplace(k, key);
  }

  std::vector<std::string> declared_names() const {
    std::vector<std::string> out;
    for (const auto& [name, d] : declared_) out.push_back(name);
    return out;
  }

  // ---------------------------------------------------------------------------- blocks

  void read_declarations(const Token& opener) {
    const bool output = opener.is("VAR_OUTPUT");
    for (;;) {
      Token t = lex_.next();
      if (t.kind == Token::Kind::end) {
        lex_.fail(t, "missing END_VAR (the file ends inside the " + std::string(opener.text) + " of line " +
                         std::to_string(opener.line) + ")");
      }
      if (t.is("END_VAR")) {
        optional_semicolon();
        return;
      }
      if (is_block_keyword(t)) lex_.fail(t, "missing END_VAR before " + describe(t));
      std::vector<Token> names;
      for (;;) {
        if (t.kind != Token::Kind::word) lex_.fail(t, "expected a variable name, found " + describe(t));
        if (!is_identifier(t.text)) lex_.fail(t, "variable name " + describe(t) + " is not an identifier");
        names.push_back(t);
        const Token sep = lex_.next();
        if (sep.sym(":")) break;
        if (!sep.sym(","))
          lex_.fail(sep, "expected ':' and the type after " + describe(t) + ", found " + describe(sep));
        t = lex_.next();
      }
      const Token type = next_tracked();
      if (!type.is("REAL") && !type.is("LREAL")) {
        lex_.fail(type, "unsupported type " + describe(type) + " (fuzzy variables are REAL)");
      }
      end_statement(type, "the declaration");
      for (const Token& n : names) {
        const std::string name(n.text);
        if (const auto it = declared_.find(name); it != declared_.end())
          lex_.fail(n, "variable '" + name + "' is declared twice" + first_at(it->second.name));
        DeclaredVariable d;
        d.output = output;
        d.name = n;
        if (output) {
          d.index = spec_.outputs.size();
          OutputVariable v;
          v.name = name;
          v.where = lex_.at(n);
          v.default_value = std::numeric_limits<double>::quiet_NaN();  // fuzzylite's default
          spec_.outputs.push_back(std::move(v));
        } else {
          d.index = spec_.inputs.size();
          InputVariable v;
          v.name = name;
          v.where = lex_.at(n);
          spec_.inputs.push_back(std::move(v));
        }
        declared_.emplace(name, d);
      }
    }
  }

  DeclaredVariable& variable_of_block(const Token& opener, bool output) {
    const Token n = expect_name(output ? "the name of an output variable" : "the name of an input variable");
    const auto it = declared_.find(std::string(n.text));
    const char* const decl = output ? "VAR_OUTPUT" : "VAR_INPUT";
    if (it == declared_.end()) {
      lex_.fail(n, "variable '" + std::string(n.text) + "' of " + std::string(opener.text) +
                       " is not declared in " + decl + suggest(n.text, declared_names()));
    }
    DeclaredVariable& d = it->second;
    if (d.output != output) {
      lex_.fail(n, std::string(n.text.data(), n.text.size()) + " is declared in " +
                       (d.output ? "VAR_OUTPUT" : "VAR_INPUT") + " (line " + std::to_string(d.name.line) +
                       "): use " + (d.output ? "DEFUZZIFY" : "FUZZIFY"));
    }
    if (d.block) {
      lex_.fail(n, "duplicate " + std::string(opener.text) + " block for '" + std::string(n.text) + "'" +
                       first_at(*d.block));
    }
    d.block = n;
    return d;
  }

  template <class Var>
  void read_range(Var& v, std::map<std::string, Token>& seen, const Token& key, const std::string& where) {
    once(seen, key, where);
    if (lex_.peek().sym(":=")) lex_.next();
    const Token open = expect_symbol("(", "after RANGE :=");
    const Token lo_token = lex_.peek();
    const double lo = expect_number("the lower end of the range");
    expect_symbol("..", "between the ends of the range");
    const double hi = expect_number("the upper end of the range");
    const Token close = expect_symbol(")", "after the range");
    if (!std::isfinite(lo) || !std::isfinite(hi))
      lex_.fail(lo_token, "the range of " + where + " must be finite");
    if (lo == hi) lex_.fail(open, "empty range of " + where + ": both ends are " + format_number(lo));
    if (lo > hi) {
      lex_.fail(open,
                "inverted range of " + where + ": " + format_number(lo) + " is above " + format_number(hi));
    }
    v.min = lo;
    v.max = hi;
    end_statement(close, "RANGE");
  }

  /// TERM name := membership ;
  Term read_term(const std::vector<Term>& terms, const std::string& owner, bool output) {
    const Token n = expect_name("a term name");
    if (!is_identifier(n.text)) lex_.fail(n, "term name " + describe(n) + " is not an identifier");
    for (const Term& t : terms) {
      if (t.name == n.text) {
        lex_.fail(n, "duplicate term '" + t.name + "' in " + owner + " (first at line " +
                         std::to_string(t.where.line) + ")");
      }
    }
    expect_symbol(":=", "after the term name");
    Term term;
    term.name = std::string(n.text);
    term.where = lex_.at(n);
    const std::string who = "term '" + term.name + "' of " + owner;
    const Token first = lex_.peek();
    auto make = [&](std::string_view type, const std::vector<double>& params, const Token& at) {
      try {
        term.mf = make_membership(type, params);
      } catch (const Error& e) {
        lex_.fail(at, who + ": " + e.message());
      }
    };
    if (first.kind == Token::Kind::number) {  // a singleton
      const double v = expect_number("the singleton's value");
      if (!std::isfinite(v)) lex_.fail(first, who + ": the singleton's value must be finite");
      term.mf = Singleton{v};
      end_statement(first, "the term");
      return term;
    }
    if (first.sym("(")) {  // the standard's points (x, y) (x, y) ...
      std::vector<double> params;
      Token close;
      while (lex_.peek().sym("(")) {
        lex_.next();
        params.push_back(expect_number("the x of a point"));
        expect_symbol(",", "between the x and y of a point");
        params.push_back(expect_number("the y of a point"));
        close = expect_symbol(")", "after a point");
      }
      make("points", params, first);
      end_statement(close, "the points");
      return term;
    }
    if (first.kind != Token::Kind::word) {
      lex_.fail(first,
                "expected a membership function (a number, points '(x, y) ...' or a type such as "
                "Triangle), found " +
                    describe(first));
    }
    lex_.next();
    const TermClass* cls = find_term_class(first.text);
    if (!cls) {
      std::vector<std::string> known;
      for (const TermClass& c : term_classes) known.emplace_back(c.fcl);
      lex_.fail(first, "unknown membership function type '" + std::string(first.text) + "'" +
                           suggest(first.text, known));
    }
    if (cls->ours == "function" || cls->ours == "linear") {
      if (!output) {
        lex_.fail(first, who + ": " + std::string(cls->fcl) +
                             " terms are Takagi-Sugeno conclusions and belong to outputs (DEFUZZIFY)");
      }
    }
    if (cls->ours == "function") {
      const auto [formula, at] = lex_.raw_to_end_of_statement();
      if (formula.empty()) lex_.fail(at, who + ": Function needs a formula");
      term.mf = Function{std::string(formula)};
      end_statement(at, "the formula");
      return term;
    }
    std::vector<double> params;
    std::vector<Token> at;
    Token last = first;
    for (;;) {
      const Token t = lex_.peek();
      if (t.sym(";") || t.kind == Token::Kind::end || t.line != first.line) break;
      const double v = expect_number("a parameter of " + std::string(cls->fcl), true);
      if (std::isnan(v)) lex_.fail(t, who + ": NaN is not allowed as a parameter");
      params.push_back(v);
      at.push_back(t);
      last = t;
    }
    end_statement(last, "the parameters");
    // fuzzylite's optional trailing height: only 1 is representable.
    const bool has_height = (cls->count >= 0 && params.size() == static_cast<std::size_t>(cls->count) + 1 &&
                             cls->ours != "singleton") ||
                            (cls->ours == "points" && params.size() % 2 == 1 && params.size() > 1);
    if (has_height) {
      if (params.back() != 1.0) {
        lex_.fail(at.back(),
                  who + ": a height other than 1 (" + format_number(params.back()) + ") is not supported");
      }
      params.pop_back();
    }
    if (cls->count >= 0 && params.size() != static_cast<std::size_t>(cls->count)) {
      lex_.fail(first, who + ": " + std::string(cls->fcl) + " takes " + std::to_string(cls->count) +
                           " parameters (" + std::string(cls->params) + ")" +
                           (cls->ours == "singleton" ? "" : " and an optional height") + ", found " +
                           std::to_string(params.size()));
    }
    if (cls->ours == "linear" && params.size() != spec_.inputs.size() + 1) {
      lex_.fail(first, who + ": Linear takes one coefficient per input and a constant (" +
                           std::to_string(spec_.inputs.size() + 1) + " numbers for the " +
                           std::to_string(spec_.inputs.size()) + " inputs declared), found " +
                           std::to_string(params.size()));
    }
    make(cls->ours, params, first);
    return term;
  }

  void read_enabled() {
    expect_symbol(":", "after ENABLED");
    const Token t = next_tracked();
    if (t.is("FALSE")) lex_.fail(t, "disabled elements (ENABLED : FALSE) are not supported");
    if (!t.is("TRUE")) lex_.fail(t, "expected TRUE or FALSE after ENABLED :, found " + describe(t));
    end_statement(t, "ENABLED");
  }

  /// LOCK : PREVIOUS | RANGE (fuzzylite's). Returns {previous, range}.
  std::pair<bool, bool> read_lock(bool output) {
    expect_symbol(":", "after LOCK");
    bool previous = false, range = false;
    for (;;) {
      const Token t = next_tracked();
      if (t.is("RANGE")) {
        range = true;
      } else if (t.is("PREVIOUS") && output) {
        previous = true;
      } else if (t.is("PREVIOUS")) {
        lex_.fail(t, "LOCK : PREVIOUS applies to outputs (an input's lock is RANGE)");
      } else {
        lex_.fail(t, std::string("expected ") + (output ? "PREVIOUS or RANGE" : "RANGE") +
                         " after LOCK :, found " + describe(t));
      }
      if (!lex_.peek().sym("|")) break;
      lex_.next();
    }
    end_statement(last_, "LOCK");
    return {previous, range};
  }

  void read_fuzzify(const Token& opener) {
    DeclaredVariable& d = variable_of_block(opener, false);
    InputVariable& v = spec_.inputs[d.index];
    v.where = lex_.at(*d.block);
    const std::string where = "input '" + v.name + "'";
    std::map<std::string, Token> seen;
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Token::Kind::end || is_block_keyword(t)) {
        lex_.fail(t, "missing END_FUZZIFY of '" + v.name + "' (FUZZIFY at line " +
                         std::to_string(opener.line) + ") before " + describe(t));
      }
      if (t.is("END_FUZZIFY")) break;
      if (t.is("RANGE")) {
        read_range(v, seen, t, where);
      } else if (t.is("TERM")) {
        v.terms.push_back(read_term(v.terms, where, false));
      } else if (t.is("LOCK")) {
        once(seen, t, where);
        read_lock(false);
        v.out_of_range = OutOfRange::clamp;
      } else if (t.is("ENABLED")) {
        once(seen, t, where);
        read_enabled();
      } else {
        lex_.fail(t,
                  "unexpected " + describe(t) + " in FUZZIFY (expected RANGE, TERM, LOCK or END_FUZZIFY)" +
                      (t.kind == Token::Kind::word
                           ? suggest(t.text, std::vector<std::string>{"RANGE", "TERM", "LOCK", "END_FUZZIFY"})
                           : ""));
      }
    }
    optional_semicolon();
    finish_variable(v, seen, opener, where);
  }

  void read_defuzzify(const Token& opener) {
    DeclaredVariable& d = variable_of_block(opener, true);
    OutputVariable& v = spec_.outputs[d.index];
    v.where = lex_.at(*d.block);
    const std::string where = "output '" + v.name + "'";
    std::map<std::string, Token> seen;
    bool have_method = false;
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Token::Kind::end || is_block_keyword(t)) {
        lex_.fail(t, "missing END_DEFUZZIFY of '" + v.name + "' (DEFUZZIFY at line " +
                         std::to_string(opener.line) + ") before " + describe(t));
      }
      if (t.is("END_DEFUZZIFY")) break;
      if (t.is("RANGE")) {
        read_range(v, seen, t, where);
      } else if (t.is("TERM")) {
        v.terms.push_back(read_term(v.terms, where, true));
      } else if (t.is("METHOD")) {
        once(seen, t, where);
        const std::optional<Defuzzifier> m = read_named(method_names, "METHOD", "defuzzification method");
        if (!m) lex_.fail(last_, "an output needs a defuzzification METHOD (NONE given)");
        v.defuzzifier = *m;
        have_method = true;
        end_statement(last_, "METHOD");
      } else if (t.is("ACCU")) {
        once(seen, t, where);
        v.aggregation = read_named(snorm_names, "ACCU", "accumulation method");
        output_accu_.emplace(d.index, t);
        end_statement(last_, "ACCU");
      } else if (t.is("DEFAULT")) {
        once(seen, t, where);
        read_default(v);
      } else if (t.is("LOCK")) {
        once(seen, t, where);
        const auto [previous, range] = read_lock(true);
        v.lock_previous = previous;  // fuzzylite: LOCK sets both flags
        v.lock_range = range;
      } else if (t.is("ENABLED")) {
        once(seen, t, where);
        read_enabled();
      } else {
        const std::vector<std::string> known{"RANGE",   "TERM", "METHOD",       "ACCU",
                                             "DEFAULT", "LOCK", "END_DEFUZZIFY"};
        lex_.fail(t,
                  "unexpected " + describe(t) +
                      " in DEFUZZIFY (expected RANGE, TERM, METHOD, ACCU, DEFAULT, LOCK or END_DEFUZZIFY)" +
                      (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
      }
    }
    optional_semicolon();
    if (!have_method) lex_.fail(*d.block, "DEFUZZIFY '" + v.name + "' has no METHOD (e.g. METHOD : COG;)");
    finish_variable(v, seen, opener, where);
    v.resolution = is_integral(v.defuzzifier) ? fuzzylite_resolution : 0;
  }

  /// DEFAULT := value [| NC]  or the standard's DEFAULT := NC.
  void read_default(OutputVariable& v) {
    expect_symbol(":=", "after DEFAULT");
    Token t = next_tracked();
    bool nc = false;
    if (t.is("NC")) {
      nc = true;
      v.default_value = std::numeric_limits<double>::quiet_NaN();
    } else {
      double value = 0.0;
      if ((t.kind != Token::Kind::number && t.kind != Token::Kind::word) || !parse_number(t.text, value))
        lex_.fail(t, "expected the default value (a number, nan or NC), found " + describe(t));
      if (std::isinf(value)) lex_.fail(t, "the default value must be finite or nan");
      v.default_value = value;
      if (lex_.peek().sym("|")) {
        lex_.next();
        t = next_tracked();
        if (!t.is("NC")) lex_.fail(t, "expected NC after '|', found " + describe(t));
        nc = true;
      }
    }
    v.lock_previous = v.lock_previous || nc;
    end_statement(last_, "DEFAULT");
  }

  template <class Var>
  void finish_variable(Var& v, const std::map<std::string, Token>& seen, const Token& opener,
                       const std::string& where) {
    if (v.terms.empty()) lex_.fail(opener, where + " has no terms (add TERM name := ...;)");
    if (seen.count("range") == 0) {
      // The standard makes RANGE optional: the span of the terms' points and singletons, as other
      // FCL tools do; named forms need an explicit RANGE.
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Term& t : v.terms) {
        if (const auto* p = std::get_if<PiecewiseLinear>(&t.mf)) {
          for (const auto& [x, y] : p->points) lo = std::min(lo, x), hi = std::max(hi, x);
        } else if (const auto* s = std::get_if<Singleton>(&t.mf)) {
          lo = std::min(lo, s->value), hi = std::max(hi, s->value);
        } else {
          lex_.fail(opener, where +
                                " has no RANGE (required when terms are not points or singletons: "
                                "RANGE := (min .. max);)");
        }
      }
      if (!(lo < hi)) lex_.fail(opener, where + " has no RANGE and its terms span no interval");
      v.min = lo;
      v.max = hi;
    }
    try {
      validate(v);
    } catch (const Error& e) {
      if (e.location()) throw;
      throw Error(e.message(), v.where);
    }
  }

  void read_ruleblock(const Token& opener) {
    RuleBlock block;
    block.where = lex_.at(opener);
    if (const Token n = lex_.peek(); n.kind == Token::Kind::word && n.line == opener.line && !is_setting(n)) {
      lex_.next();
      block.name = std::string(n.text);
    }
    optional_semicolon();
    const std::size_t index = spec_.blocks.size();
    const std::string where = block.name.empty() ? "RULEBLOCK" : "RULEBLOCK '" + block.name + "'";
    std::map<std::string, Token> seen;
    std::map<long long, Token> numbers;
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Token::Kind::end || is_block_keyword(t)) {
        lex_.fail(t, "missing END_RULEBLOCK (RULEBLOCK at line " + std::to_string(opener.line) + ") before " +
                         describe(t));
      }
      if (t.is("END_RULEBLOCK")) break;
      if (t.is("AND")) {
        once(seen, t, where);
        block.conjunction = read_named(tnorm_names, "AND", "t-norm");
        end_statement(last_, "AND");
      } else if (t.is("OR")) {
        once(seen, t, where);
        block.disjunction = read_named(snorm_names, "OR", "s-norm");
        end_statement(last_, "OR");
      } else if (t.is("ACT")) {
        once(seen, t, where);
        block.implication = read_named(tnorm_names, "ACT", "activation method");
        end_statement(last_, "ACT");
      } else if (t.is("ACCU")) {  // the standard's place for it; ours is per output
        once(seen, t, where);
        const std::optional<SNorm> s = read_named(snorm_names, "ACCU", "accumulation method");
        if (s) block_accu_.push_back({index, *s, t});
        end_statement(last_, "ACCU");
      } else if (t.is("ENABLED")) {
        once(seen, t, where);
        read_enabled();
      } else if (t.is("RULE")) {
        const Token num = lex_.next();
        long long n = 0;
        const auto [ptr, ec] = std::from_chars(num.text.data(), num.text.data() + num.text.size(), n);
        if (num.kind != Token::Kind::number || ec != std::errc() ||
            ptr != num.text.data() + num.text.size() || n < 0)
          lex_.fail(num, "expected the rule's number after RULE, found " + describe(num));
        if (const auto it = numbers.find(n); it != numbers.end())
          lex_.fail(num,
                    "duplicate rule number " + std::to_string(n) + " in " + where + first_at(it->second));
        numbers.emplace(n, num);
        expect_symbol(":", "after the rule's number");
        read_rule(t, index);
      } else {
        const std::vector<std::string> known{"AND", "OR", "ACT", "ACCU", "RULE", "END_RULEBLOCK"};
        lex_.fail(t, "unexpected " + describe(t) +
                         " in RULEBLOCK (expected AND, OR, ACT, ACCU, RULE or END_RULEBLOCK)" +
                         (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
      }
    }
    optional_semicolon();
    spec_.blocks.push_back(std::move(block));
  }

  /// A word that starts a RULEBLOCK setting rather than naming the block ("RULEBLOCK" alone on its
  /// line is followed by them in fuzzylite's files).
  bool is_setting(const Token& t) {
    return t.is("AND") || t.is("OR") || t.is("ACT") || t.is("ACCU") || t.is("RULE") ||
           t.is("END_RULEBLOCK") || t.is("ENABLED");
  }

  /// The rule's tokens: to ';' or to the end of the line, continuing on the next line when the line
  /// ends inside the rule (after a connective, IS, a hedge, THEN, WITH, '(' or ',', or inside
  /// parentheses).
  void read_rule(const Token& keyword, std::size_t block) {
    PendingRule r;
    r.block = block;
    r.keyword = keyword;
    int depth = 0;
    for (;;) {
      const Token t = lex_.peek();
      if (t.kind == Token::Kind::end) break;
      if (t.sym(";")) {
        lex_.next();
        break;
      }
      if (!r.tokens.empty() && t.line != r.tokens.back().line) {
        const Token& b = r.tokens.back();
        const bool open =
            depth > 0 || b.sym("(") || b.sym(",") ||
            (b.kind == Token::Kind::word &&
             (b.is("IF") || b.is("THEN") || b.is("AND") || b.is("OR") || b.is("IS") || b.is("NOT") ||
              b.is("WITH") || b.is("VERY") || b.is("SOMEWHAT") || b.is("EXTREMELY") || b.is("SELDOM")));
        if (!open || t.is("RULE") || t.is("END_RULEBLOCK") || is_block_keyword(t)) break;
        if (t.kind == Token::Kind::word) {  // "AND : MIN" on the next line is a setting, not a continuation
          const Token n = peek_second();
          if (n.sym(":")) break;
        }
      }
      if (t.kind == Token::Kind::symbol && !t.sym("(") && !t.sym(")") && !t.sym(",")) {
        lex_.fail(t, "unexpected " + describe(t) + " in a rule");
      }
      if (r.tokens.empty() && t.line != keyword.line && (t.is("RULE") || t.is("END_RULEBLOCK"))) break;
      if (t.sym("(")) ++depth;
      if (t.sym(")")) --depth;
      r.tokens.push_back(lex_.next());
    }
    if (r.tokens.empty()) throw Error("empty rule: expected IF ... THEN ...", lex_.after(keyword));
    rules_.push_back(std::move(r));
  }

  Token peek_second() {
    // The lexer restores its state on peek; two-token lookahead by copying it.
    Lexer copy = lex_;
    copy.next();
    return copy.next();
  }

  // ---------------------------------------------------------------------------- rules

  /// One rule translated into the native language, and where each piece came from.
  struct Native {
    std::string text;
    struct Piece {
      std::size_t begin, end;  ///< [begin, end) in text
      Token source;
    };
    std::vector<Piece> pieces;

    void add(std::string_view s, const Token& source) {
      if (!text.empty()) text += ' ';
      pieces.push_back({text.size(), text.size() + s.size(), source});
      text += s;
    }
  };

  Native translate(const PendingRule& r) const {
    Native out;
    const std::vector<Token>& t = r.tokens;
    bool consequent = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Token& tok = t[i];
      if (tok.is("THEN")) consequent = true;
      if (tok.is("NOT") && !consequent && (i == 0 || !t[i - 1].is("IS"))) {
        // The standard's NOT before a condition: NOT (v IS [NOT] t) and NOT v IS [NOT] t.
        const bool paren = i + 1 < t.size() && t[i + 1].sym("(");
        std::size_t j = i + (paren ? 2 : 1);
        if (j + 1 < t.size() && t[j].kind == Token::Kind::word && t[j + 1].is("IS")) {
          out.add(t[j].text, t[j]);
          out.add(t[j + 1].text, t[j + 1]);
          out.add("not", tok);
          std::size_t k = j + 2;
          // hedges and the term, up to the closing parenthesis
          while (k < t.size() && t[k].kind == Token::Kind::word && !t[k].is("AND") && !t[k].is("OR") &&
                 !t[k].is("THEN")) {
            out.add(t[k].text, t[k]);
            ++k;
          }
          if (paren) {
            if (k >= t.size() || !t[k].sym(")")) {
              lex_.fail(k < t.size() ? t[k] : t.back(),
                        "NOT ( ... ) is supported around one condition 'variable IS term' only");
            }
            ++k;
          }
          i = k - 1;
          continue;
        }
        lex_.fail(tok,
                  "NOT before a parenthesised condition is supported around one 'variable IS term' "
                  "only (write 'variable IS NOT term')");
      }
      if (tok.sym(",")) {
        if (!consequent) lex_.fail(tok, "unexpected ',' in a condition (join conditions with AND or OR)");
        out.add("and", tok);
        continue;
      }
      out.add(tok.text, tok);
    }
    return out;
  }

  /// Moves an error of the native parser (line 1, a column of `n.text`) to the .fcl token.
  /// The .fcl position of column `column` (1-based) of `n.text`.
  SourceLocation locate(const Native& n, int column, const PendingRule& r) const {
    if (column <= 0) return lex_.at(r.tokens.front());
    const std::size_t c = static_cast<std::size_t>(column - 1);
    for (const Native::Piece& p : n.pieces) {
      if (c < p.end) {
        const std::size_t into = c >= p.begin ? c - p.begin : 0;
        const bool same = n.text.substr(p.begin, p.end - p.begin) == p.source.text;
        return lex_.at(p.source.line, p.source.column + static_cast<int>(same ? into : 0));
      }
    }
    return lex_.after(r.tokens.back());
  }

  /// The native parser's error, moved to the .fcl: its position, the positions it quotes ("the
  /// '(' at line 1, column 4") and its notion of the end of the text (the rule's end here).
  Error relocate(const Native& n, const Error& e, const PendingRule& r) const {
    std::string message = e.message();
    for (const std::string_view end : {"the end of the file", "the end of the line"}) {
      for (std::size_t at = message.find(end); at != std::string::npos; at = message.find(end, at)) {
        message.replace(at, end.size(), "the end of the rule");
      }
    }
    const std::string quoted = "line 1, column ";
    if (const std::size_t at = message.find(quoted); at != std::string::npos) {
      std::size_t digits = at + quoted.size();
      int column = 0;
      while (digits < message.size() && message[digits] >= '0' && message[digits] <= '9')
        column = column * 10 + (message[digits++] - '0');
      const SourceLocation loc = locate(n, column, r);
      message.replace(at, digits - at,
                      "line " + std::to_string(loc.line) + ", column " + std::to_string(loc.column));
    }
    return Error(message, locate(n, e.location() ? e.location()->column : 0, r));
  }

  std::string rule_text(const PendingRule& r) const {
    std::string out;
    for (const Token& t : r.tokens) {
      if (!out.empty() && !t.sym(")") && !t.sym(",") && out.back() != '(') out += ' ';
      out += t.text;
    }
    return out;
  }

  void parse_rules_now() {
    // Conditions may name outputs (fuzzylite's chained engines): the outputs are offered to the
    // parser as extra inputs after the real ones, and their propositions marked afterwards.
    std::vector<InputVariable> conditions = spec_.inputs;
    for (const OutputVariable& o : spec_.outputs) {
      InputVariable v;
      v.name = o.name;
      v.min = o.min;
      v.max = o.max;
      v.terms = o.terms;
      v.where = o.where;
      conditions.push_back(std::move(v));
    }
    const std::size_t n_in = spec_.inputs.size();
    for (const PendingRule& r : rules_) {
      const Native n = translate(r);
      std::vector<Rule> parsed;
      try {
        parsed = parse_rules(n.text, file_, conditions, spec_.outputs);
      } catch (const Error& e) {
        throw relocate(n, e, r);
      }
      if (parsed.size() != 1) lex_.fail(r.tokens.front(), "expected one rule 'IF ... THEN ...'");
      Rule rule = std::move(parsed.front());
      for (Step& s : rule.antecedent) {
        if (s.kind == Step::Kind::proposition && !s.proposition.output && s.proposition.variable >= n_in) {
          s.proposition.output = true;
          s.proposition.variable -= n_in;
        }
      }
      rule.block = r.block;
      rule.where = lex_.at(r.tokens.front());
      rule.text = rule_text(r);
      spec_.rules.push_back(std::move(rule));
    }
  }

  /// The standard's ACCU in a RULEBLOCK: the aggregation of every output its rules conclude.
  void apply_block_accumulation() {
    std::map<std::size_t, std::pair<SNorm, Token>> from_block;  // output -> (norm, ACCU token)
    for (const BlockAccu& a : block_accu_) {
      for (const Rule& r : spec_.rules) {
        if (r.block != a.block) continue;
        for (const Conclusion& c : r.consequent) {
          OutputVariable& o = spec_.outputs[c.variable];
          if (const auto it = output_accu_.find(c.variable);
              it != output_accu_.end() && o.aggregation != a.norm) {
            lex_.fail(a.where, "this ACCU contradicts the ACCU of output '" + o.name + "' at line " +
                                   std::to_string(it->second.line));
          }
          if (const auto it = from_block.find(c.variable);
              it != from_block.end() && it->second.first != a.norm) {
            lex_.fail(a.where, "this ACCU contradicts the ACCU at line " +
                                   std::to_string(it->second.second.line) + " for output '" + o.name +
                                   "' (an output accumulates one way)");
          }
          from_block.emplace(c.variable, std::make_pair(a.norm, a.where));
          o.aggregation = a.norm;
        }
      }
    }
  }

  /// The standard pairs AND and OR by De Morgan (MIN with MAX, PROD with ASUM, BDIF with BSUM): a
  /// block that names one of them and whose rules use the other gets the dual. (fuzzylite leaves the
  /// other unset and cannot evaluate such a block; blocks that do not need it are left as written.)
  void complete_de_morgan() {
    for (std::size_t b = 0; b < spec_.blocks.size(); ++b) {
      RuleBlock& block = spec_.blocks[b];
      bool uses_and = false, uses_or = false;
      for (const Rule& r : spec_.rules) {
        if (r.block != b) continue;
        for (const Step& s : r.antecedent) {
          if (s.kind != Step::Kind::connective) continue;
          (s.connective == Connective::and_ ? uses_and : uses_or) = true;
        }
      }
      if (uses_or && !block.disjunction && block.conjunction) block.disjunction = dual(*block.conjunction);
      if (uses_and && !block.conjunction && block.disjunction) block.conjunction = dual(*block.disjunction);
    }
  }

  static std::optional<SNorm> dual(TNorm t) noexcept {
    switch (t) {
      case TNorm::minimum:
        return SNorm::maximum;
      case TNorm::product:
        return SNorm::probabilistic_sum;
      case TNorm::bounded_difference:
        return SNorm::bounded_sum;
      case TNorm::drastic:
        return SNorm::drastic;
      case TNorm::einstein:
        return SNorm::einstein;
      case TNorm::hamacher:
        return SNorm::hamacher;
      case TNorm::nilpotent_minimum:
        return SNorm::nilpotent_maximum;
    }
    return std::nullopt;
  }

  static std::optional<TNorm> dual(SNorm s) noexcept {
    switch (s) {
      case SNorm::maximum:
        return TNorm::minimum;
      case SNorm::probabilistic_sum:
        return TNorm::product;
      case SNorm::bounded_sum:
        return TNorm::bounded_difference;
      case SNorm::drastic:
        return TNorm::drastic;
      case SNorm::einstein:
        return TNorm::einstein;
      case SNorm::hamacher:
        return TNorm::hamacher;
      case SNorm::nilpotent_maximum:
        return TNorm::nilpotent_minimum;
      case SNorm::normalized_sum:
      case SNorm::unbounded_sum:
        return std::nullopt;  // no dual t-norm
    }
    return std::nullopt;
  }

  void finish() {
    const DeclaredVariable* missing = nullptr;  // the first one declared
    for (const auto& [name, d] : declared_) {
      if (!d.block && (!missing || d.name.offset < missing->name.offset)) missing = &d;
    }
    if (missing) {
      lex_.fail(missing->name, std::string(missing->output ? "output" : "input") + " '" +
                                   std::string(missing->name.text) + "' has no " +
                                   (missing->output ? "DEFUZZIFY" : "FUZZIFY") + " block");
    }
    parse_rules_now();
    apply_block_accumulation();
    complete_de_morgan();
    // What fuzzylite's import implies (docs/formats-fcl.md, "Semantics").
    spec_.out_of_range = OutOfRange::extrapolate;
    spec_.conclusion_hedges = ConclusionHedges::degree;
    spec_.sugeno = SugenoSemantics::rules;
    spec_.sources = {file_};
  }

  struct BlockAccu {
    std::size_t block;
    SNorm norm;
    Token where;
  };

  const std::string& file_;
  Lexer lex_;
  EngineSpec spec_;
  std::map<std::string, DeclaredVariable> declared_;
  std::map<std::size_t, Token> output_accu_;
  std::vector<BlockAccu> block_accu_;
  std::vector<PendingRule> rules_;
};

// ------------------------------------------------------------------------------------------------
// Writer

[[noreturn]] void refuse(const std::string& message) {
  throw Error("cannot write FCL: " + message);
}

std::string num(double v) {
  return format_number(v);
}

std::string write_term(const Term& t, const std::string& owner, std::size_t inputs) {
  const std::string who = "term '" + t.name + "' of " + owner;
  if (!is_identifier(t.name)) refuse(who + ": the name is not an identifier");
  std::string out = "  TERM " + t.name + " := ";
  if (const auto* p = std::get_if<PiecewiseLinear>(&t.mf)) {
    for (std::size_t i = 0; i < p->points.size(); ++i) {
      out += (i ? " (" : "(") + num(p->points[i].first) + ", " + num(p->points[i].second) + ")";
    }
  } else if (const auto* s = std::get_if<Singleton>(&t.mf)) {
    out += num(s->value);
  } else if (const auto* f = std::get_if<Function>(&t.mf)) {
    const std::string& x = f->formula;
    if (x.empty() || x.find_first_of(";\n\r#") != std::string::npos || x.find("//") != std::string::npos ||
        x.find("(*") != std::string::npos) {
      refuse(who + ": the formula '" + x + "' is empty or holds ';', a line break or a comment marker");
    }
    out += "Function " + x;
  } else {
    const TermClass* cls = term_class_of(type_name(t.mf));
    if (!cls) refuse(who + ": membership type '" + std::string(type_name(t.mf)) + "' has no FCL form");
    const std::vector<double> params = parameters(t.mf);
    if (cls->ours == "linear" && params.size() != inputs + 1) {
      refuse(who + ": Linear has " + std::to_string(params.size()) + " coefficients but the engine has " +
             std::to_string(inputs) + " inputs (FCL's Linear takes one per input and a constant)");
    }
    out += cls->fcl;
    for (double v : params) out += " " + num(v);
  }
  return out + ";\n";
}

void write_hedges(std::string& out, const std::vector<Hedge>& hedges, const std::string& who) {
  for (const Hedge& h : hedges) {
    if (h.kind() == Hedge::pow_) refuse(who + ": power hedge " + to_string(h) + " has no FCL form");
    out += name(h);
    out += ' ';
  }
}

/// A rule in FCL (fuzzylite's lower-case spelling, which the standard's case-insensitive keywords
/// allow): parentheses where the postfix form needs them, hedges by name.
std::string write_rule(const Rule& r, const EngineSpec& spec, std::size_t index) {
  const std::string who = "rule " + std::to_string(index + 1) +
                          (r.where.line > 0 ? " (line " + std::to_string(r.where.line) + ")" : "");
  struct Part {
    std::string text;
    bool is_or = false;
    bool compound = false;
  };
  std::vector<Part> stack;
  for (const Step& s : r.antecedent) {
    if (s.kind == Step::Kind::proposition) {
      const Proposition& p = s.proposition;
      const bool out = p.output;
      if ((out && p.variable >= spec.outputs.size()) || (!out && p.variable >= spec.inputs.size()))
        refuse(who + ": a condition names a variable index outside the engine");
      const std::string& var = out ? spec.outputs[p.variable].name : spec.inputs[p.variable].name;
      const std::vector<Term>& terms = out ? spec.outputs[p.variable].terms : spec.inputs[p.variable].terms;
      std::string text = var + " is ";
      write_hedges(text, p.hedges, who);
      if (p.term == no_term) {
        if (p.hedges.empty() || p.hedges.back().kind() != Hedge::any)
          refuse(who + ": a condition has no term");
        text.pop_back();
      } else {
        if (p.term >= terms.size()) refuse(who + ": a condition names a term index outside '" + var + "'");
        text += terms[p.term].name;
      }
      stack.push_back({text, false, false});
    } else {
      if (stack.size() < 2) refuse(who + ": malformed antecedent");
      Part b = std::move(stack.back());
      stack.pop_back();
      Part a = std::move(stack.back());
      stack.pop_back();
      const bool is_or = s.connective == Connective::or_;
      // and binds tighter than or, both left-associative: parenthesise an or inside an and, and any
      // compound right operand of the same connective.
      if (!is_or && a.compound && a.is_or) a.text = "(" + a.text + ")";
      if (b.compound && (b.is_or || !is_or)) b.text = "(" + b.text + ")";
      stack.push_back({a.text + (is_or ? " or " : " and ") + b.text, is_or, true});
    }
  }
  if (stack.size() != 1) refuse(who + ": malformed antecedent");
  if (r.consequent.empty()) refuse(who + ": no conclusion");
  std::string out = "if " + stack.front().text + " then ";
  for (std::size_t i = 0; i < r.consequent.size(); ++i) {
    const Conclusion& c = r.consequent[i];
    if (c.variable >= spec.outputs.size() || c.term >= spec.outputs[c.variable].terms.size())
      refuse(who + ": a conclusion names an output or term outside the engine");
    if (i) out += " and ";
    out += spec.outputs[c.variable].name + " is ";
    write_hedges(out, c.hedges, who);
    out += spec.outputs[c.variable].terms[c.term].name;
  }
  if (!(r.weight >= 0.0 && r.weight <= 1.0)) refuse(who + ": weight " + num(r.weight) + " outside [0, 1]");
  if (r.weight != 1.0) out += " with " + num(r.weight);
  return out;
}

bool plain_name(const std::string& s) {
  return !s.empty() && s.find_first_of(";\n\r#") == std::string::npos && s.find("//") == std::string::npos &&
         s.find("(*") == std::string::npos && s.front() != ' ' && s.back() != ' ';
}

}  // namespace

EngineSpec read_fcl(std::string_view text, const std::string& file) {
  EngineSpec spec = Reader(text, file).run();
  detail::apply_semantics_pragma(text, file, spec);
  return spec;
}

EngineSpec read_fcl_file(const std::string& path) {
  return read_fcl(detail::read_text_file(path, "FCL file"), path);
}

std::string write_fcl(const EngineSpec& spec) {
  if (!plain_name(spec.name))
    refuse("engine name '" + spec.name + "' cannot be written after FUNCTION_BLOCK");
  std::ostringstream out;
  out << "// " << detail::semantics_pragma(spec) << "\n";
  out << "// IEC 61131-7 FCL written by fuzzytrack; named terms, hedges and extra operators in fuzzylite "
         "6.0's dialect.\n\n";
  out << "FUNCTION_BLOCK " << spec.name << "\n\n";
  std::map<std::string, int> declared;  // FCL declares inputs and outputs in one name space
  auto names = [&](const auto& vars, const char* kind) {
    out << kind << "\n";
    for (const auto& v : vars) {
      if (!is_identifier(v.name)) refuse(std::string("variable '") + v.name + "' is not an identifier");
      if (++declared[v.name] > 1) refuse("two variables are named '" + v.name + "'");
      out << "  " << v.name << ": REAL;\n";
    }
    out << "END_VAR\n\n";
  };
  names(spec.inputs, "VAR_INPUT");
  names(spec.outputs, "VAR_OUTPUT");
  auto range = [&](double lo, double hi) { out << "  RANGE := (" << num(lo) << " .. " << num(hi) << ");\n"; };

  for (const InputVariable& v : spec.inputs) {
    const std::string who = "input '" + v.name + "'";
    out << "FUZZIFY " << v.name << "\n";
    range(v.min, v.max);
    for (const Term& t : v.terms) {
      if (std::holds_alternative<Linear>(t.mf) || std::holds_alternative<Function>(t.mf))
        refuse("term '" + t.name + "' of " + who + ": " + std::string(type_name(t.mf)) +
               " terms belong to outputs");
      out << write_term(t, who, spec.inputs.size());
    }
    const OutOfRange o = v.out_of_range.value_or(spec.out_of_range);
    if (o == OutOfRange::clamp) out << "  LOCK : RANGE;\n";
    out << "END_FUZZIFY\n\n";
  }

  // Unset per-output and per-block operators: written with the engine's value when the spec has no
  // rule blocks (a native engine: the file then states every operator, as fuzzylite needs to
  // evaluate it) or when the engine's value is not the default; otherwise left unwritten, which
  // reads back as unset.
  const EngineSpec defaults{};
  const bool explicit_all = spec.blocks.empty();
  for (const OutputVariable& v : spec.outputs) {
    const std::string who = "output '" + v.name + "'";
    out << "DEFUZZIFY " << v.name << "\n";
    range(v.min, v.max);
    for (const Term& t : v.terms) out << write_term(t, who, spec.inputs.size());
    out << "  METHOD : " << code_of(method_names, v.defuzzifier) << ";\n";
    if (is_integral(v.defuzzifier) && v.resolution != 0 && v.resolution != fuzzylite_resolution) {
      refuse(who + ": resolution " + std::to_string(v.resolution) +
             " has no FCL form (fuzzylite's FCL reader samples at 100)");
    }
    std::optional<SNorm> accu = v.aggregation;
    if (!accu && is_integral(v.defuzzifier) && (explicit_all || spec.aggregation != defaults.aggregation))
      accu = spec.aggregation;
    if (accu) out << "  ACCU : " << code_of(snorm_names, *accu) << ";\n";
    out << "  DEFAULT := " << num(v.fallback());
    if (v.lock_previous && !v.lock_range) out << " | NC";
    out << ";\n";
    if (v.lock_range) out << (v.lock_previous ? "  LOCK : PREVIOUS | RANGE;\n" : "  LOCK : RANGE;\n");
    out << "END_DEFUZZIFY\n\n";
  }

  std::vector<RuleBlock> blocks = spec.blocks;
  if (blocks.empty() && !spec.rules.empty()) blocks.push_back(RuleBlock{});
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const RuleBlock& block = blocks[b];
    if (!block.name.empty() && !is_identifier(block.name))
      refuse("rule block '" + block.name + "' is not an identifier");
    out << "RULEBLOCK " << block.name << "\n";
    auto tnorm = [&](const char* key, const std::optional<TNorm>& set, TNorm engine, TNorm def) {
      if (set)
        out << "  " << key << " : " << code_of(tnorm_names, *set) << ";\n";
      else if (explicit_all || engine != def)
        out << "  " << key << " : " << code_of(tnorm_names, engine) << ";\n";
    };
    tnorm("AND", block.conjunction, spec.conjunction, defaults.conjunction);
    if (block.disjunction) {
      out << "  OR : " << code_of(snorm_names, *block.disjunction) << ";\n";
    } else if (explicit_all || spec.disjunction != defaults.disjunction) {
      out << "  OR : " << code_of(snorm_names, spec.disjunction) << ";\n";
    }
    tnorm("ACT", block.implication, spec.implication, defaults.implication);
    std::size_t number = 0;
    for (std::size_t i = 0; i < spec.rules.size(); ++i) {
      const Rule& r = spec.rules[i];
      if (r.block >= blocks.size())
        refuse("rule " + std::to_string(i + 1) + " names a rule block outside the engine");
      if (r.block != b) continue;
      out << "  RULE " << ++number << " : " << write_rule(r, spec, i) << ";\n";
    }
    out << "END_RULEBLOCK\n\n";
  }
  out << "END_FUNCTION_BLOCK\n";
  return out.str();
}

}  // namespace fuzzy
