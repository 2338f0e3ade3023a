#pragma once
// Private to the FCL reader: its lexer (positions kept for every token), the rules as collected,
// and the rules step (rules.cpp).
#include <cstddef>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common.hpp"

namespace fuzzy::fcl_format {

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

using lex::is_digit;
using lex::is_letter;

inline std::string describe(const Token& t) {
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

  SourceLocation at(int line, int column) const { return lex::at(file_, lines_, line, column); }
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

  /// The first jFuzzyLogic /* comment read, if any.
  const std::optional<Token>& c_comment() const noexcept { return c_comment_; }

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
          text_.substr(pos_ + n, 2) == "(*" || text_.substr(pos_ + n, 2) == "/*")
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
      } else if (text_.substr(pos_, 2) == "(*" || text_.substr(pos_, 2) == "/*") {
        // the standard's (* ... *) and jFuzzyLogic's /* ... */
        const bool c_style = text_[pos_] == '/';
        const int line = line_, col = col_;
        const std::size_t close = text_.find(c_style ? "*/" : "*)", pos_ + 2);
        if (close == std::string_view::npos) {
          throw Error(c_style ? "comment '/*' is never closed with '*/'" : "comment '(*' is never closed with '*)'",
                      at(line, col));
        }
        if (c_style && !c_comment_) c_comment_ = Token{Token::Kind::symbol, text_.substr(pos_, 2), pos_, line, col};
        advance(close + 2 - pos_);
      } else {
        return;
      }
    }
  }

  std::string_view text_;
  std::optional<Token> c_comment_;
  const std::string& file_;
  std::vector<std::string_view> lines_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

/// A number as FCL files write it: a decimal, or inf / -inf / nan (fuzzylite writes those).
inline bool parse_number(std::string_view s, double& out) noexcept { return lex::number(s, out) == lex::Number::ok; }

// ------------------------------------------------------------------------------------------------
// Blocks

struct DeclaredVariable {
  bool output = false;
  std::size_t index = 0;
  Token name;
  std::optional<Token> block;  ///< its FUZZIFY / DEFUZZIFY
  std::optional<std::pair<double, double>> range;  ///< jFuzzyLogic's RANGE after the declaration
  Token range_key{};
};

struct Span {
  double min = 0.0, max = 0.0;
};

inline const char* const block_keywords[] = {"VAR_INPUT", "VAR_OUTPUT", "FUZZIFY",
                                      "DEFUZZIFY", "RULEBLOCK",  "END_FUNCTION_BLOCK"};

inline bool is_block_keyword(const Token& t) noexcept {
  for (const char* k : block_keywords)
    if (t.is(k)) return true;
  return t.is("VAR") || t.is("OPTION") || t.is("FUNCTION_BLOCK");
}

inline std::string first_at(const Token& t) {
  return " (first at line " + std::to_string(t.line) + ")";
}

/// A rule as collected in its RULEBLOCK, parsed once every variable is known.
struct PendingRule {
  std::size_t block = 0;
  Token keyword;              ///< RULE
  std::vector<Token> tokens;  ///< from IF to the last token before ';' / the end of the rule
};

/// Parses the collected rules (conditions may name outputs: fuzzylite's chained engines) into
/// spec.rules, errors at their .fcl positions. Unparenthesised mixed AND and OR: AND binds tighter
/// (the IEC reading, with a ReadingNote where jFuzzyLogic's left-to-right reading differs), or
/// left to right when `jfl_order` (--compat jfuzzylogic).
void read_rules(const Lexer& lex, const std::vector<PendingRule>& rules, EngineSpec& spec, bool jfl_order);

// ------------------------------------------------------------------------------------------------
// jFuzzyLogic's dialect (jfuzzylogic.cpp)

/// A membership keyword of jFuzzyLogic's grammar, with its parameter count (-1: points) and order.
struct JflTerm {
  std::string_view keyword;
  int count;
  std::string_view params;
};

/// jFuzzyLogic's keyword (any case; fuzzylite's exact spelling "Cosine" only when `compat`).
const JflTerm* find_jfl_term(std::string_view word, bool compat) noexcept;
/// Our membership function for jFuzzyLogic's keyword and its parameters in its order (for
/// SINGLETONS: x1 y1 x2 y2 ...). @throws fuzzy::Error (no position) for what has no exact equal.
Membership jfl_membership(const JflTerm& t, const std::vector<double>& params);
/// Whether a DSIGM read as `m` (the absolute difference of its sigmoids) equals jFuzzyLogic's
/// max(0, sig(a1, c1) - sig(a2, c2)) at every x of [lo, hi] (everywhere when `everywhere`): the
/// first sigmoid is never below the second there.
bool jfl_dsigm_exact(const SigmoidDifference& m, double lo, double hi, bool everywhere) noexcept;
/// jFuzzyLogic's FUNCTION formula (its grammar fun_pm) as the engine's Function language, its
/// precedences made explicit by parentheses; `variables` are the names it may use.
/// @throws fuzzy::Error (no position; `error_offset` set to the offset in `text` of the problem).
std::string jfl_formula(std::string_view text, std::span<const std::string> variables, std::size_t& error_offset);
/// The universe jFuzzyLogic estimates for a term (its estimateUniverse), if it has one.
std::optional<std::pair<double, double>> jfl_universe(const Membership& mf);
/// jFuzzyLogic's operator names beyond the standard's and fuzzylite's (the pointer picks the kind).
std::optional<TNorm> jfl_name(const TNorm*, std::string_view word) noexcept;
std::optional<SNorm> jfl_name(const SNorm*, std::string_view word) noexcept;
std::optional<Defuzzifier> jfl_name(const Defuzzifier*, std::string_view word) noexcept;

/// A rule block's last AND or OR statement (jFuzzyLogic sets both operators from it).
struct BlockOps {
  bool last = false;
  bool last_is_and = false;
  SourceLocation where{};
};

struct JflContext {
  std::vector<BlockOps> block_ops;   ///< per block
  std::set<std::size_t> accumulated; ///< outputs whose ACCU the file names
  std::set<std::size_t> defaulted;   ///< outputs whose DEFAULT the file names
};

/// The readings where jFuzzyLogic and the IEC text differ (AND/OR pairs, the default ACCU, COGS
/// merging equal values, an output without DEFAULT when no rule fires): jFuzzyLogic's when
/// `compat`, else the IEC one with a ReadingNote.
void jfl_readings(EngineSpec& spec, const JflContext& context, bool compat);

/// A RULEBLOCK's ACCU (the standard's place for it).
struct BlockAccu {
  std::size_t block;
  SNorm norm;
  Token where;
};

/// Block ACCUs set the aggregation of every output their rules conclude (recorded in
/// `accumulated`); a contradiction with another ACCU of the output is an error.
void apply_block_accumulation(const Lexer& lex, const std::vector<BlockAccu>& block_accu,
                              const std::map<std::size_t, Token>& output_accu, EngineSpec& spec,
                              std::set<std::size_t>& accumulated);

/// The standard pairs AND and OR by De Morgan (MIN with MAX, PROD with ASUM, BDIF with BSUM): a
/// block that names one of them and whose rules use the other gets the dual.
void complete_de_morgan(EngineSpec& spec);

}  // namespace fuzzy::fcl_format
