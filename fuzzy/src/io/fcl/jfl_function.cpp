/// \file io/fcl/jfl_function.cpp
/// jFuzzyLogic's `FUNCTION` terms (docs/formats-fcl.md, "jFuzzyLogic's dialect"): its formula
/// grammar (Fcl.g: fun_pm, fun_md, fun_mp, fun_atom) translated into the engine's Function
/// language (fuzzy/expression.hpp), every operation parenthesised so that jFuzzyLogic's precedences
/// and associativities hold (`^` and `%` bind alike and associate to the left there: `2 ^ 3 ^ 2` is
/// 64). Its functions map to the same <cmath> ones (membership/functions/Mff*.java): `ln` is log,
/// `log` is log10, `abs` is fabs, `^` pow, `%` fmod (Java's % on doubles).
#include <cstddef>
#include <string>
#include <string_view>

#include "fuzzy/expression.hpp"
#include "reader.hpp"

namespace fuzzy::fcl_format {

namespace {

class FormulaTranslator {
 public:
  FormulaTranslator(std::string_view text, std::span<const std::string> variables)
      : text_(text), variables_(variables) {}

  std::string run() {
    std::string out = sum();
    skip();
    if (pos_ < text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return out;
  }

  std::size_t error_offset() const noexcept { return pos_; }

 private:
  void skip() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
  }
  bool take(char c) {
    skip();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& message) const { throw Error(message); }

  /// Each operation and parenthesis may nest the translation one level deeper: past the Function
  /// language's limit of nesting, counted over the whole formula, it is refused before it is built.
  void deeper() {
    if (++nesting_ > Expression::max_nesting) {
      fail("the formula has more than " + std::to_string(Expression::max_nesting) +
           " operations and parentheses (the Function language's limit of nesting)");
    }
  }

  // fun_pm: fun_md ((PLUS | MINUS) fun_md)*
  std::string sum() {
    std::string left = product();
    for (;;) {
      if (take('+')) {
        deeper();
        left = "(" + left + " + " + product() + ")";
      } else if (take('-')) {
        deeper();
        left = "(" + left + " - " + product() + ")";
      } else {
        return left;
      }
    }
  }
  // fun_md: fun_mp ((STAR | SLASH) fun_mp)*
  std::string product() {
    std::string left = power();
    for (;;) {
      if (take('*')) {
        deeper();
        left = "(" + left + " * " + power() + ")";
      } else if (take('/')) {
        deeper();
        left = "(" + left + " / " + power() + ")";
      } else {
        return left;
      }
    }
  }
  // fun_mp: fun_atom ((HAT | PERCENT) fun_atom)*, left to right
  std::string power() {
    std::string left = atom();
    for (;;) {
      if (take('^')) {
        deeper();
        left = "pow(" + left + ", " + atom() + ")";
      } else if (take('%')) {
        deeper();
        left = "fmod(" + left + ", " + atom() + ")";
      } else {
        return left;
      }
    }
  }
  // fun_atom: atom | (EXP | LN | LOG | SIN | COS | TAN | ABS)? '(' fun_pm ')'; atom: REAL | ID
  std::string atom() {
    skip();
    if (pos_ >= text_.size()) fail("the formula ends where a number, a variable or '(' was expected");
    const char c = text_[pos_];
    if (c == '(') {
      deeper();
      ++pos_;
      std::string inner = sum();
      if (!take(')')) fail("expected ')'");
      return "(" + inner + ")";
    }
    if (lex::is_digit(c) || c == '.' || ((c == '+' || c == '-') && pos_ + 1 < text_.size() &&
                                         (lex::is_digit(text_[pos_ + 1]) || text_[pos_ + 1] == '.'))) {
      std::size_t n = 1;
      while (pos_ + n < text_.size()) {
        const char d = text_[pos_ + n];
        const bool exponent_sign = (d == '+' || d == '-') && (text_[pos_ + n - 1] == 'e' || text_[pos_ + n - 1] == 'E');
        if (!(lex::is_digit(d) || d == '.' || d == 'e' || d == 'E' || exponent_sign)) break;
        ++n;
      }
      const std::string_view number = text_.substr(pos_, n);
      double v = 0.0;
      if (lex::number(number, v) != lex::Number::ok || !std::isfinite(v))
        fail("'" + std::string(number) + "' is not a finite number");
      pos_ += n;
      return "(" + std::string(number) + ")";
    }
    if (lex::is_letter(c)) {
      std::size_t n = 1;
      while (pos_ + n < text_.size() &&
             (lex::is_letter(text_[pos_ + n]) || lex::is_digit(text_[pos_ + n]) || text_[pos_ + n] == '_'))
        ++n;
      std::string word(text_.substr(pos_, n));
      const std::size_t at = pos_;
      pos_ += n;
      skip();
      if (pos_ < text_.size() && text_[pos_] == '(') {
        static constexpr std::pair<std::string_view, std::string_view> functions[] = {
            {"exp", "exp"}, {"ln", "log"}, {"log", "log10"}, {"sin", "sin"},
            {"cos", "cos"}, {"tan", "tan"}, {"abs", "fabs"}};
        for (const auto& [jfl, ours] : functions) {
          if (!iequal(word, jfl)) continue;
          deeper();
          ++pos_;
          std::string inner = sum();
          if (!take(')')) fail("expected ')'");
          return std::string(ours) + "(" + inner + ")";
        }
        pos_ = at;
        fail("unknown function '" + word + "' (jFuzzyLogic's are exp, ln, log, sin, cos, tan, abs)");
      }
      for (const std::string& v : variables_)
        if (v == word) return word;
      pos_ = at;
      fail("unknown variable '" + word + "'" + suggest(word, variables_));
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  std::string_view text_;
  std::span<const std::string> variables_;
  std::size_t pos_ = 0;
  int nesting_ = 0;
};

}  // namespace

std::string jfl_formula(std::string_view text, std::span<const std::string> variables, std::size_t& error_offset) {
  FormulaTranslator t(text, variables);
  try {
    return t.run();
  } catch (const Error&) {
    error_offset = t.error_offset();
    throw;
  }
}

}  // namespace fuzzy::fcl_format
