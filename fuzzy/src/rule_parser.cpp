/// \file rule_parser.cpp
/// The rule language (grammar in fuzzy/rule_parser.hpp, users' guide in docs/rule-language.md):
/// a lexer that keeps positions, and a recursive-descent parser emitting postfix antecedents.
#include "fuzzy/rule_parser.hpp"

#include "fuzzy/io/file.hpp"
#include "fuzzy/number.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>
#include "io/lex.hpp"
#include "text.hpp"

namespace fuzzy {

namespace {

// ---------------------------------------------------------------------------------------------
// Small helpers

using detail::iequal;
using detail::lower;

using lex::is_digit;
using lex::is_letter;
using lex::is_space;
using lex::to_int;

std::optional<Hedge> hedge_keyword(std::string_view word) noexcept {
  Hedge h;
  if (parse_hedge(word, h)) return h;
  return std::nullopt;
}




template <class Variable>
std::vector<std::string> names_of(std::span<const Variable> variables) {
  std::vector<std::string> out;
  out.reserve(variables.size());
  for (const Variable& v : variables) out.push_back(v.display_name());
  return out;
}

template <class Variable>
std::vector<std::string> term_names(const Variable& v) {
  std::vector<std::string> out;
  out.reserve(v.terms.size());
  for (const Term& t : v.terms) out.push_back(t.display_name());
  return out;
}

// A name in a rule is a variable's or term's identifier or its name as written (its label).
template <class Variable>
std::optional<std::size_t> find_variable(std::span<const Variable> variables, std::string_view name) {
  for (std::size_t i = 0; i < variables.size(); ++i)
    if (variables[i].is_called(name)) return i;
  return std::nullopt;
}

template <class Variable>
std::optional<std::size_t> find_term_index(const Variable& v, std::string_view name) {
  for (std::size_t i = 0; i < v.terms.size(); ++i)
    if (v.terms[i].name == name || (!v.terms[i].label.empty() && v.terms[i].label == name)) return i;
  return std::nullopt;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out.empty() ? std::string("none") : out;
}

// ---------------------------------------------------------------------------------------------
// Lexer

enum class Kind { identifier, quoted, number, lparen, rparen, backslash, arrow, dash, newline, end_of_file, invalid };

struct Token {
  Kind kind = Kind::invalid;
  std::string_view text;  ///< as written (quoted: without the quotes; invalid: the offending character)
  int line = 1;           ///< 1-based
  int column = 1;         ///< 1-based byte column
  int end_column = 1;     ///< one past the last byte
  std::string message{};  ///< for invalid tokens: the lexer's error
};

/// "unexpected character" message, naming non-ASCII characters by their code point.
std::string bad_character(std::string_view line, std::size_t i, std::size_t& length) {
  const auto byte = static_cast<unsigned char>(line[i]);
  length = 1;
  if (byte >= 0x80) {
    std::size_t count = 0;
    unsigned code = 0;
    if (byte >= 0xC2 && byte <= 0xDF) {
      count = 1;
      code = byte & 0x1FU;
    } else if (byte >= 0xE0 && byte <= 0xEF) {
      count = 2;
      code = byte & 0x0FU;
    } else if (byte >= 0xF0 && byte <= 0xF4) {
      count = 3;
      code = byte & 0x07U;
    }
    bool valid = count > 0 && i + count < line.size();
    for (std::size_t k = 1; valid && k <= count; ++k) {
      const auto next = static_cast<unsigned char>(line[i + k]);
      valid = (next & 0xC0U) == 0x80U;
      code = (code << 6U) | (next & 0x3FU);
    }
    if (valid && count == 2) valid = code >= 0x800 && (code < 0xD800 || code > 0xDFFF);
    if (valid && count == 3) valid = code >= 0x10000 && code <= 0x10FFFF;
    if (valid) {
      length = count + 1;
      static constexpr char hex_digits[] = "0123456789ABCDEF";
      std::string digits;
      for (unsigned rest = code; rest != 0; rest >>= 4U) digits.insert(digits.begin(), hex_digits[rest & 0xFU]);
      while (digits.size() < 4) digits.insert(digits.begin(), '0');
      return "unexpected character '" + std::string(line.substr(i, length)) + "' (U+" + digits +
             "); names are ASCII letters, digits and '_'";
    }
  }
  if (byte < 0x20 || byte >= 0x7F) {
    static constexpr char hex_digits[] = "0123456789ABCDEF";
    std::string shown = "\\x";
    shown += hex_digits[byte >> 4U];
    shown += hex_digits[byte & 0xFU];
    return "unexpected byte '" + shown + "'";
  }
  std::string message = "unexpected character '" + std::string(1, line[i]) + "'";
  if (line[i] == '=' || line[i] == ':') message += " (write 'variable is term')";
  if (line[i] == '&' || line[i] == '|' || line[i] == '!')
    message += " (the connectives are 'and', 'or' and the hedge 'not')";
  return message;
}

/// Splits `text` into lines (without "\n" and a trailing "\r") and tokens, keeping positions.
/// Lexical errors become `invalid` tokens, reported when the parser reaches them, so that errors
/// come out in file order.
void lex(std::string_view text, std::vector<std::string_view>& lines, std::vector<Token>& tokens) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t stop = text.find('\n', start);
    const bool last = stop == std::string_view::npos;
    if (last) stop = text.size();
    std::string_view line = text.substr(start, stop - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    const int line_number = to_int(lines.size());
    int last_end = 1;

    std::size_t i = 0;
    while (i < line.size()) {
      const char c = line[i];
      if (is_space(c)) { ++i; continue; }
      if (c == '#' || (c == '/' && i + 1 < line.size() && line[i + 1] == '/')) break;  // comment
      Token t;
      t.line = line_number;
      t.column = to_int(i + 1);
      std::size_t length = 1;
      if (is_letter(c)) {
        t.kind = Kind::identifier;
        while (i + length < line.size() && (is_letter(line[i + length]) || is_digit(line[i + length])))
          ++length;
      } else if (is_digit(c) || c == '.' ||
                 ((c == '-' || c == '+') && i + 1 < line.size() &&
                  (is_digit(line[i + 1]) || line[i + 1] == '.'))) {
        // A number, taken generously (digits, letters, '.', exponent signs) and checked when used.
        t.kind = Kind::number;
        while (i + length < line.size()) {
          const char d = line[i + length];
          const char previous = line[i + length - 1];
          if (is_letter(d) || is_digit(d) || d == '.' ||
              ((d == '+' || d == '-') && (previous == 'e' || previous == 'E')))
            ++length;
          else
            break;
        }
      } else if (c == '\'' || c == '"') {
        // A quoted name: any characters up to the same quote on this line (docs/rule-language.md).
        const std::size_t close = line.find(c, i + 1);
        if (close == std::string_view::npos) {
          t.kind = Kind::invalid;
          t.message = std::string("unterminated quoted name (no closing ") + c + " on this line)";
          length = line.size() - i;
        } else if (close == i + 1) {
          t.kind = Kind::invalid;
          t.message = "empty quoted name";
          length = 2;
        } else {
          t.kind = Kind::quoted;
          length = close + 1 - i;
        }
      } else if (c == '(') {
        t.kind = Kind::lparen;
      } else if (c == ')') {
        t.kind = Kind::rparen;
      } else if (c == '\\') {
        t.kind = Kind::backslash;
      } else if (c == '-' && i + 1 < line.size() && line[i + 1] == '>') {
        t.kind = Kind::arrow;
        length = 2;
      } else if (c == '-') {
        t.kind = Kind::dash;
      } else {
        t.kind = Kind::invalid;
        t.message = bad_character(line, i, length);
      }
      if (t.kind == Kind::identifier && i + length < line.size() &&
          static_cast<unsigned char>(line[i + length]) >= 0x80) {
        // A name running into a non-ASCII letter (e.g. a Cyrillic 'М' in "PМ"): report that letter.
        i += length;
        t.kind = Kind::invalid;
        t.column = to_int(i + 1);
        t.message = bad_character(line, i, length);
      }
      t.text = t.kind == Kind::quoted ? line.substr(i + 1, length - 2) : line.substr(i, length);
      t.end_column = to_int(i + length + 1);
      last_end = t.end_column;
      tokens.push_back(std::move(t));
      i += length;
    }
    Token nl;
    nl.kind = last ? Kind::end_of_file : Kind::newline;
    nl.line = line_number;
    nl.column = nl.end_column = last_end;
    if (last) {
      // Point end-of-file errors just after the last token of the file.
      for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
        if (it->kind != Kind::newline) {
          nl.line = it->line;
          nl.column = nl.end_column = it->end_column;
          break;
        }
      }
    }
    tokens.push_back(std::move(nl));
    if (last) break;
    start = stop + 1;
  }
}


// ---------------------------------------------------------------------------------------------
// Parser

constexpr int max_depth = 200;  // parentheses nesting (keeps the recursion bounded)

class Parser {
 public:
  Parser(std::string_view text, const RulePlacement& placement, std::span<const InputVariable> inputs,
         std::span<const OutputVariable> outputs)
      : place_(placement), inputs_(inputs), outputs_(outputs) {
    lex(text, lines_, tokens_);
  }

  std::vector<Rule> parse_file() {
    std::vector<Rule> rules;
    for (;;) {
      const Token& t = peek(true);
      if (t.kind == Kind::end_of_file) break;
      if (keyword(t, "if")) {
        rules.push_back(parse_rule());
      } else if (keyword(t, "table")) {
        parse_table(rules);
      } else if (keyword(t, "end")) {
        fail(t, "'end' without 'table'");
      } else {
        std::string message = "expected a rule ('if ...') or a table ('table ...'), found " + describe(t);
        if (keyword(t, "and") || keyword(t, "or") || keyword(t, "then") || keyword(t, "with"))
          message += "; a rule continues on the next line only when its line ends inside it "
                     "(before 'then' or after a connective)";
        else if (is_name(t) && pos_ + 1 < tokens_.size() && keyword(tokens_[pos_ + 1], "is"))
          message += " (a rule starts with 'if')";
        fail(t, message);
      }
    }
    return rules;
  }

 private:
  // --- token access -------------------------------------------------------------------------

  /// The next token; newlines are skipped when `skip_newlines`. Lexical errors throw here.
  const Token& peek(bool skip_newlines) {
    if (skip_newlines)
      while (tokens_[pos_].kind == Kind::newline) ++pos_;
    const Token& t = tokens_[pos_];
    if (t.kind == Kind::invalid) fail(t, t.message);
    return t;
  }

  const Token& take(bool skip_newlines) {
    const Token& t = peek(skip_newlines);
    if (t.kind != Kind::end_of_file) ++pos_;
    return t;
  }

  static bool keyword(const Token& t, std::string_view word) noexcept {
    return t.kind == Kind::identifier && iequal(t.text, word);
  }

  static bool is_name(const Token& t) noexcept {
    return (t.kind == Kind::identifier && !is_rule_keyword(t.text)) || t.kind == Kind::quoted;
  }

  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Kind::newline: return std::string(place_.line_end);
      case Kind::end_of_file: return std::string(place_.text_end);
      default: return "'" + std::string(t.text) + "'";
    }
  }

  /// The file position of line `line`, column `column` (1-based) of the text.
  SourceLocation location(int line, int column) const {
    const std::string_view text_line =
        line >= 1 && static_cast<std::size_t>(line) <= lines_.size() ? lines_[static_cast<std::size_t>(line - 1)]
                                                                      : std::string_view{};
    SourceLocation where;
    where.file = place_.start.file;
    if (!place_.pieces.empty()) {
      const std::size_t line_offset =
          text_line.data() ? static_cast<std::size_t>(text_line.data() - lines_.front().data()) : 0;
      const std::size_t c = static_cast<std::size_t>(std::max(column, 1) - 1) + line_offset;
      for (const RulePlacement::Piece& p : place_.pieces) {
        if (c >= p.end) continue;
        where.line = p.line;
        where.column = p.column + (p.verbatim && c >= p.begin ? to_int(c - p.begin) : 0);
        if (place_.line_text) where.line_text = place_.line_text(where.line);
        return where;
      }
      return place_.end;
    }
    if (place_.start.line <= 0) {  // the file's positions are unknown: positions in the text
      where.line = line;
      where.column = column;
      where.line_text = std::string(text_line);
      return where;
    }
    where.line = place_.start.line + line - 1;
    where.column = line == 1 ? place_.start.column + column - 1 : column;
    where.line_text = line == 1 && !place_.start.line_text.empty() ? place_.start.line_text : std::string(text_line);
    return where;
  }
  /// "line L, column C" of a token, in the file.
  std::string position_text(const Token& t) const {
    const SourceLocation at = location(t);
    return "line " + std::to_string(at.line) + ", column " + std::to_string(at.column);
  }
  SourceLocation location(const Token& t) const { return location(t.line, t.column); }

  [[noreturn]] void fail(const Token& t, const std::string& message) const {
    throw Error(message, location(t));
  }

  /// The source text of tokens [first, last], one segment per line, joined by a space.
  std::string source_text(std::size_t first, std::size_t last) const {
    std::string out;
    std::size_t i = first;
    while (i <= last && i < tokens_.size()) {
      if (tokens_[i].kind == Kind::newline || tokens_[i].kind == Kind::end_of_file) { ++i; continue; }
      const int line = tokens_[i].line;
      const int begin = tokens_[i].column;
      int end = tokens_[i].end_column;
      while (i <= last && i < tokens_.size() && tokens_[i].line == line &&
             tokens_[i].kind != Kind::newline && tokens_[i].kind != Kind::end_of_file) {
        end = tokens_[i].end_column;
        ++i;
      }
      const std::string_view l = lines_[static_cast<std::size_t>(line - 1)];
      if (!out.empty()) out += ' ';
      const auto from = std::min(static_cast<std::size_t>(begin - 1), l.size());
      out += l.substr(from, static_cast<std::size_t>(end - begin));
    }
    return out;
  }

  // --- names --------------------------------------------------------------------------------

  std::size_t resolve_input(const Token& t, std::string_view role) const {
    if (auto i = find_variable(inputs_, t.text)) return *i;
    if (find_variable(outputs_, t.text))
      fail(t, "output variable '" + std::string(t.text) + "' used " + std::string(role) +
                  " (inputs: " + join(names_of(inputs_)) + ")");
    fail(t, "unknown input variable '" + std::string(t.text) + "'" +
                suggest(t.text, names_of(inputs_)));
  }

  std::size_t resolve_output(const Token& t, std::string_view role) const {
    if (auto i = find_variable(outputs_, t.text)) return *i;
    if (find_variable(inputs_, t.text))
      fail(t, "input variable '" + std::string(t.text) + "' used " + std::string(role) +
                  " (outputs: " + join(names_of(outputs_)) + ")");
    fail(t, "unknown output variable '" + std::string(t.text) + "'" +
                suggest(t.text, names_of(outputs_)));
  }

  template <class Variable>
  std::size_t resolve_term(const Token& t, const Variable& v, std::string_view kind) const {
    if (auto i = find_term_index(v, t.text)) return *i;
    fail(t, "unknown term '" + std::string(t.text) + "' of " + std::string(kind) + " '" + v.name +
                "'" + suggest(t.text, term_names(v)));
  }

  /// A variable name where one is expected (not a keyword, not punctuation).
  const Token& expect_name(bool skip_newlines, const std::string& what) {
    const Token& t = peek(skip_newlines);
    if (!is_name(t)) fail(t, "expected " + what + ", found " + describe(t));
    return take(skip_newlines);
  }

  /// "is" after the variable `variable`.
  void expect_is(const Token& variable, bool skip_newlines) {
    const Token& t = peek(skip_newlines);
    if (!keyword(t, "is"))
      fail(t, "missing 'is' after '" + std::string(variable.text) + "', found " + describe(t));
    take(skip_newlines);
  }

  /// { hedge } and the term name; returns the term token, or nullptr after "any".
  const Token* hedges_and_term(std::vector<Hedge>& hedges, bool allow_any) {
    std::string_view previous = "is";
    for (;;) {
      const Token& t = peek(true);
      std::optional<Hedge> h = t.kind == Kind::identifier ? hedge_keyword(t.text) : std::nullopt;
      if (!h && t.kind == Kind::identifier && iequal(t.text, "power") && peek_kind(1) == Kind::lparen) {
        h = parse_power();
        hedges.push_back(*h);
        previous = "power(...)";
        continue;
      }
      if (!h) break;
      if (*h == Hedge::any && !allow_any)
        fail(t, "'any' cannot be used in a conclusion (it has no term to reshape)");
      hedges.push_back(*h);
      previous = t.text;
      take(true);
      if (*h == Hedge::any) return nullptr;
    }
    const Token& t = peek(true);
    if (!is_name(t)) fail(t, "missing term after '" + std::string(previous) + "', found " + describe(t));
    return &take(true);
  }

  // --- rules --------------------------------------------------------------------------------

  Rule parse_rule() {
    const std::size_t first = pos_;
    const Token& if_token = take(true);
    Rule rule;
    rule.where = location(if_token);

    rule.antecedent = parse_disjunction(0);
    {
      const Token& t = peek(true);
      if (t.kind == Kind::rparen) fail(t, "unbalanced parentheses: ')' without a matching '('");
      if (!keyword(t, "then")) {
        if (t.kind == Kind::end_of_file) fail(t, "missing 'then': the file ends inside the rule");
        fail(t, "missing 'then' (or 'and', 'or') before " + describe(t));
      }
      take(true);
    }

    // Consequent: newlines are skipped inside a conclusion; after one, a newline ends the rule.
    for (;;) {
      parse_conclusion(rule.consequent);
      const Token& t = peek(false);
      if (keyword(t, "and")) {
        take(false);
        continue;
      }
      if (keyword(t, "with")) {
        take(false);
        rule.weight = parse_weight();
        const Token& after = peek(false);
        if (after.kind != Kind::newline && after.kind != Kind::end_of_file)
          fail(after, "unexpected " + describe(after) + " after the weight; a rule ends with its weight");
        break;
      }
      if (t.kind == Kind::newline || t.kind == Kind::end_of_file) break;
      if (keyword(t, "or")) fail(t, "conclusions are joined with 'and', not 'or'");
      fail(t, "unexpected " + describe(t) +
                  " after the conclusion; expected 'and', 'with' or " + std::string(place_.line_end));
    }
    rule.text = source_text(first, pos_ - 1);
    return rule;
  }

  Condition parse_disjunction(int depth) {
    Condition out = parse_conjunction(depth);
    while (keyword(peek(true), "or")) {
      take(true);
      out = Condition::or_(std::move(out), parse_conjunction(depth));
    }
    return out;
  }

  Condition parse_conjunction(int depth) {
    Condition out = parse_primary(depth);
    while (keyword(peek(true), "and")) {
      take(true);
      out = Condition::and_(std::move(out), parse_primary(depth));
    }
    return out;
  }

  Condition parse_primary(int depth) {
    const Token& t = peek(true);
    if (t.kind == Kind::lparen) {
      if (depth >= max_depth) fail(t, "parentheses nested too deeply (more than 200 levels)");
      const Token& open = take(true);
      Condition inner = parse_disjunction(depth + 1);
      const Token& close = peek(true);
      if (close.kind != Kind::rparen)
        fail(close, "unbalanced parentheses: missing ')' before " + describe(close) +
                        " to close the '(' at " + position_text(open));
      take(true);
      return inner;
    }
    // Inside parentheses a ')' here closes them: "()" lacks a condition, it is not unbalanced.
    if (t.kind == Kind::rparen && depth == 0) fail(t, "unbalanced parentheses: ')' without a matching '('");
    if (!is_name(t)) fail(t, "expected a condition 'variable is term', found " + describe(t));
    const Token& variable = take(true);
    Proposition p;
    // A condition on an output reads the activation its term has received so far (chaining).
    const std::optional<std::size_t> output =
        find_variable(inputs_, variable.text) ? std::nullopt : find_variable(outputs_, variable.text);
    p.output = output.has_value();
    p.variable = output ? *output : resolve_input(variable, "in a condition");
    expect_is(variable, true);
    const Token* term = hedges_and_term(p.hedges, true);
    if (!term) p.term = no_term;
    else if (output) p.term = resolve_term(*term, outputs_[p.variable], "output");
    else p.term = resolve_term(*term, inputs_[p.variable], "input");
    return Condition(std::move(p));
  }

  void parse_conclusion(std::vector<Conclusion>& out) {
    const Token& t = peek(true);
    if (!is_name(t)) fail(t, "expected a conclusion 'output is term', found " + describe(t));
    const Token& variable = take(true);
    Conclusion c;
    c.variable = resolve_output(variable, "in a conclusion");
    expect_is(variable, true);
    const Token* term = hedges_and_term(c.hedges, false);
    c.term = resolve_term(*term, outputs_[c.variable], "output");
    out.push_back(std::move(c));
  }

  /// The number after "with" (which may be on the next line).
  /// Kind of the token `ahead` tokens after the current one (newlines skipped), for lookahead.
  Kind peek_kind(std::size_t ahead) const {
    std::size_t i = pos_;
    for (std::size_t n = 0;; ++i) {
      if (i >= tokens_.size()) return Kind::end_of_file;
      if (tokens_[i].kind == Kind::newline) continue;
      if (n++ == ahead) return tokens_[i].kind;
    }
  }

  /// "power" "(" number ")": the hedge μ^e (MATLAB/Octave .fis hedges), e finite and > 0.
  Hedge parse_power() {
    take(true);  // power
    const Token& open = take(true);
    const Token& t = peek(true);
    if (t.kind != Kind::number) fail(t, "expected the exponent of 'power(...)', found " + describe(t));
    double e = 0.0;
    if (lex::decimal(t.text, e) != lex::Number::ok || !(e > 0.0))
      fail(t, "the exponent of 'power(...)' must be a finite number > 0, found '" + std::string(t.text) + "'");
    take(true);
    const Token& close = peek(true);
    if (close.kind != Kind::rparen)
      fail(close, "missing ')' to close the 'power(' at " + position_text(open) + ", found " + describe(close));
    take(true);
    return Hedge::power(e);
  }

  double parse_weight() {
    const Token& t = peek(true);
    if (t.kind != Kind::number) fail(t, "weight must be a number in [0, 1], found " + describe(t));
    double w = 0.0;
    const lex::Number n = lex::decimal(t.text, w);
    if (n == lex::Number::invalid) fail(t, "weight must be a number in [0, 1], found '" + std::string(t.text) + "'");
    if (n == lex::Number::out_of_range || !(w >= 0.0 && w <= 1.0))
      fail(t, "weight " + std::string(t.text) + " is outside [0, 1]");
    w += 0.0;  // -0 reads as 0
    take(true);
    return w;
  }

  // --- tables -------------------------------------------------------------------------------

  /// Expects the end of the line (or file) after a table's header or row.
  void expect_line_end(const std::string& after) {
    const Token& t = peek(false);
    if (t.kind != Kind::newline && t.kind != Kind::end_of_file)
      fail(t, "unexpected " + describe(t) + " after " + after);
    take(false);
  }

  void parse_table(std::vector<Rule>& rules) {
    const Token& table = take(true);
    const Token& row_token = expect_name(false, "the row variable after 'table'");
    const std::size_t row_var = resolve_input(row_token, "as a table's row variable");
    {
      const Token& t = peek(false);
      if (t.kind != Kind::backslash)
        fail(t, "expected '\\' between the row and column variables ('table e \\ de -> out'), found " +
                    describe(t));
      take(false);
    }
    const Token& col_token = expect_name(false, "the column variable after '\\'");
    const std::size_t col_var = resolve_input(col_token, "as a table's column variable");
    if (col_var == row_var)
      fail(col_token, "a table's row and column variables are the same ('" + inputs_[row_var].name + "')");
    {
      const Token& t = peek(false);
      if (t.kind != Kind::arrow)
        fail(t, "expected '->' and the output variable after '" + std::string(col_token.text) +
                    "', found " + describe(t));
      take(false);
    }
    const Token& out_token = expect_name(false, "the output variable after '->'");
    const std::size_t out_var = resolve_output(out_token, "as a table's output");
    double weight = 1.0;
    if (keyword(peek(false), "with")) {
      take(false);
      weight = parse_weight();
    }
    expect_line_end("the table header");

    const InputVariable& rows = inputs_[row_var];
    const InputVariable& cols = inputs_[col_var];
    const OutputVariable& output = outputs_[out_var];
    const auto missing_end = [&](const Token& t) {
      if (t.kind == Kind::end_of_file) fail(table, "table without 'end' (the file ends inside it)");
      fail(t, "missing 'end' of the table started at line " + std::to_string(location(table).line));
    };

    // Header row: the column terms.
    std::vector<std::size_t> columns;
    std::vector<int> column_at;
    {
      const Token& first = peek(true);
      if (first.kind == Kind::end_of_file || keyword(first, "if") || keyword(first, "table"))
        missing_end(first);
      if (keyword(first, "end"))
        fail(first, "table without a header row (expected the terms of '" + cols.name + "')");
      while (peek(false).kind != Kind::newline && peek(false).kind != Kind::end_of_file) {
        const Token& t = peek(false);
        if (!is_name(t))
          fail(t, "expected a term of '" + cols.name + "' in the table's header row, found " + describe(t));
        const std::size_t term = resolve_term(t, cols, "input");
        for (std::size_t k = 0; k < columns.size(); ++k)
          if (columns[k] == term)
            fail(t, "duplicate column '" + std::string(t.text) + "' in the table's header row (first at column " +
                        std::to_string(location(t.line, column_at[k]).column) + ")");
        columns.push_back(term);
        column_at.push_back(t.column);
        take(false);
      }
      take(false);
    }

    // Rows until "end".
    std::vector<std::size_t> seen_rows;
    std::vector<int> seen_at;
    for (;;) {
      const Token& head = peek(true);
      if (head.kind == Kind::end_of_file || keyword(head, "if") || keyword(head, "table")) missing_end(head);
      if (keyword(head, "end")) {
        take(false);
        expect_line_end("'end'");
        return;
      }
      if (!is_name(head))
        fail(head, "expected a term of '" + rows.name + "' starting a table row, or 'end', found " + describe(head));
      const std::size_t row = resolve_term(head, rows, "input");
      for (std::size_t k = 0; k < seen_rows.size(); ++k)
        if (seen_rows[k] == row)
          fail(head, "duplicate row '" + std::string(head.text) + "' in the table (first at line " +
                         std::to_string(location(seen_at[k], 1).line) + ")");
      seen_rows.push_back(row);
      seen_at.push_back(head.line);
      take(false);

      std::size_t count = 0;
      for (;;) {
        const Token& cell = peek(false);
        if (cell.kind == Kind::newline || cell.kind == Kind::end_of_file) {
          if (count != columns.size())
            fail(cell, "table row '" + std::string(head.text) + "' has " + std::to_string(count) +
                           " cell" + (count == 1 ? "" : "s") + " but the header has " +
                           std::to_string(columns.size()) + " column" + (columns.size() == 1 ? "" : "s"));
          take(false);
          break;
        }
        if (count == columns.size())
          fail(cell, "table row '" + std::string(head.text) + "' has more cells than the header's " +
                         std::to_string(columns.size()) + " column" + (columns.size() == 1 ? "" : "s"));
        if (cell.kind == Kind::dash) {
          take(false);
          ++count;
          continue;
        }
        if (!is_name(cell))
          fail(cell, "expected a term of '" + output.name + "' or '-' in a table cell, found " + describe(cell));
        const std::size_t term = resolve_term(cell, output, "output");
        const std::size_t col = columns[count];
        Rule rule;
        rule.antecedent = Condition::is(row_var, row) && Condition::is(col_var, col);
        rule.consequent = {Conclusion{out_var, term, {}}};
        rule.weight = weight;
        rule.where = location(cell);
        rule.text = "if " + rows.name + " is " + rows.terms[row].name + " and " + cols.name + " is " +
                    cols.terms[col].name + " then " + output.name + " is " + output.terms[term].name;
        if (weight != 1.0) rule.text += " with " + format_number(weight);
        rules.push_back(std::move(rule));
        take(false);
        ++count;
      }
    }
  }

  const RulePlacement& place_;
  std::span<const InputVariable> inputs_;
  std::span<const OutputVariable> outputs_;
  std::vector<std::string_view> lines_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

}  // namespace

bool is_rule_keyword(std::string_view word) noexcept {
  static constexpr std::string_view words[] = {"if", "then", "and", "or", "is", "with", "table", "end"};
  for (std::string_view w : words)
    if (iequal(word, w)) return true;
  return hedge_keyword(word).has_value();
}

std::vector<Rule> parse_rules(std::string_view text, const RulePlacement& placement,
                              std::span<const InputVariable> inputs,
                              std::span<const OutputVariable> outputs) {
  Parser parser(text, placement, inputs, outputs);
  return parser.parse_file();
}

std::vector<Rule> parse_rules(std::string_view text, std::string_view file,
                              std::span<const InputVariable> inputs,
                              std::span<const OutputVariable> outputs) {
  RulePlacement placement;
  placement.start.file = std::string(file);
  return parse_rules(text, placement, inputs, outputs);
}

std::vector<Rule> read_rules(const std::string& path, std::span<const InputVariable> inputs,
                             std::span<const OutputVariable> outputs) {
  return parse_rules(read_text_file(path, "rule file"), path, inputs, outputs);
}

}  // namespace fuzzy
