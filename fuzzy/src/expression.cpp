/// \file expression.cpp
/// fuzzylite's Function formulas (fuzzy/expression.hpp): a recursive-descent parser that emits a
/// postfix program directly, and a switch-dispatched evaluator on a fixed-size stack.
#include "fuzzy/expression.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/number.hpp"

namespace fuzzy {
namespace {

// Opcodes. Constants and variables push; unary ones replace the top; binary ones pop two.
enum Op : std::uint8_t {
  op_constant,
  op_variable,
  // unary
  op_negate,
  op_not,
  op_abs,
  op_acos,
  op_acosh,
  op_asin,
  op_asinh,
  op_atan,
  op_atanh,
  op_ceil,
  op_cos,
  op_cosh,
  op_exp,
  op_expm1,
  op_floor,
  op_log,
  op_log10,
  op_log1p,
  op_round,
  op_sin,
  op_sinh,
  op_sqrt,
  op_tan,
  op_tanh,
  // binary
  op_add,
  op_subtract,
  op_multiply,
  op_divide,
  op_modulo,
  op_power,
  op_and,
  op_or,
  op_atan2,
  op_min,
  op_max,
  op_eq,
  op_neq,
  op_gt,
  op_ge,
  op_lt,
  op_le,
};

constexpr bool is_binary(std::uint8_t op) noexcept {
  return op >= op_add;
}

struct FunctionEntry {
  std::string_view name;
  Op op;
  int arity;
};

// fuzzylite 6.0's FunctionFactory functions (and expm1); "fabs" and "abs" are the same, as are
// "pow" and "^", "fmod" and "%".
constexpr std::array<FunctionEntry, 35> functions = {{
    {"abs", op_abs, 1},     {"acos", op_acos, 1},   {"acosh", op_acosh, 1}, {"asin", op_asin, 1},
    {"asinh", op_asinh, 1}, {"atan", op_atan, 1},   {"atanh", op_atanh, 1}, {"ceil", op_ceil, 1},
    {"cos", op_cos, 1},     {"cosh", op_cosh, 1},   {"exp", op_exp, 1},     {"expm1", op_expm1, 1},
    {"fabs", op_abs, 1},    {"floor", op_floor, 1}, {"log", op_log, 1},     {"log10", op_log10, 1},
    {"log1p", op_log1p, 1}, {"round", op_round, 1}, {"sin", op_sin, 1},     {"sinh", op_sinh, 1},
    {"sqrt", op_sqrt, 1},   {"tan", op_tan, 1},     {"tanh", op_tanh, 1},   {"atan2", op_atan2, 2},
    {"fmod", op_modulo, 2}, {"max", op_max, 2},     {"min", op_min, 2},     {"pow", op_power, 2},
    {"eq", op_eq, 2},       {"neq", op_neq, 2},     {"gt", op_gt, 2},       {"ge", op_ge, 2},
    {"lt", op_lt, 2},       {"le", op_le, 2},       {"", op_constant, 0},
}};
constexpr std::size_t function_count = functions.size() - 1;  // the last entry is a sentinel

const std::array<std::string_view, function_count>& function_name_array() {
  static const auto names = [] {
    std::array<std::string_view, function_count> out{};
    for (std::size_t i = 0; i < function_count; ++i) out[i] = functions[i].name;
    return out;
  }();
  return names;
}

const FunctionEntry* find_function(std::string_view name) noexcept {
  for (std::size_t i = 0; i < function_count; ++i)
    if (functions[i].name == name) return &functions[i];
  return nullptr;
}

std::string_view op_text(std::uint8_t op) noexcept {
  switch (op) {
    case op_negate:
      return "~";
    case op_not:
      return "!";
    case op_add:
      return "+";
    case op_subtract:
      return "-";
    case op_multiply:
      return "*";
    case op_divide:
      return "/";
    case op_modulo:
      return "%";
    case op_power:
      return "^";
    case op_and:
      return "and";
    case op_or:
      return "or";
    default:
      break;
  }
  for (std::size_t i = 0; i < function_count; ++i)
    if (functions[i].op == op) return functions[i].name;
  return "?";
}

// fuzzylite's tolerance in comparisons (fl::fuzzylite::macheps).
constexpr double macheps = 1e-6;

bool approx(double a, double b) noexcept {
  return a == b || std::fabs(a - b) < macheps || (std::isnan(a) && std::isnan(b));
}

double fl_round(double x) noexcept {
  return x > 0.0 ? std::floor(x + 0.5) : std::ceil(x - 0.5);
}

bool is_digit(char c) noexcept {
  return c >= '0' && c <= '9';
}
bool is_ident_start(char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident(char c) noexcept {
  return is_ident_start(c) || is_digit(c);
}
bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

class Compiler {
 public:
  Compiler(std::string_view text, std::span<const std::string> variables)
      : text_(text), variables_(variables) {}

  void run(std::vector<Expression::Instruction>& program, std::size_t& depth) {
    skip();
    if (pos_ >= text_.size()) fail(pos_, "the formula is empty");
    disjunction(0);
    skip();
    if (pos_ < text_.size()) {
      if (text_[pos_] == ')') fail(pos_, "unbalanced ')'");
      fail(pos_, "expected an operator or the end of the formula, found " + describe());
    }
    program = std::move(program_);
    depth = max_depth_;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& message) const {
    SourceLocation where;
    where.file = "<formula>";
    where.line = 1;
    where.column = static_cast<int>(at) + 1;
    where.line_text = std::string(text_);
    throw Error(message, where);
  }

  void skip() noexcept {
    while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
  }

  std::string describe() const {
    if (pos_ >= text_.size()) return "the end of the formula";
    std::size_t end = pos_ + 1;
    if (is_ident(text_[pos_]))
      while (end < text_.size() && is_ident(text_[end])) ++end;
    return "'" + std::string(text_.substr(pos_, end - pos_)) + "'";
  }

  /// The identifier at pos_ (without consuming it), or "".
  std::string_view peek_word() const noexcept {
    if (pos_ >= text_.size() || !is_ident_start(text_[pos_])) return {};
    std::size_t end = pos_;
    while (end < text_.size() && is_ident(text_[end])) ++end;
    return text_.substr(pos_, end - pos_);
  }

  void enter(std::size_t at) {
    if (++nesting_ > Expression::max_nesting)
      fail(at, "the formula is nested deeper than " + std::to_string(Expression::max_nesting) + " levels");
  }
  void leave() noexcept { --nesting_; }

  void emit(std::uint8_t op, std::size_t at, double value = 0.0, std::size_t index = 0) {
    if (op == op_constant || op == op_variable) {
      if (++depth_ > Expression::max_stack)
        fail(at, "the formula needs an evaluation stack deeper than " +
                     std::to_string(Expression::max_stack) + " values; simplify it");
      max_depth_ = std::max(max_depth_, depth_);
    } else if (is_binary(op)) {
      --depth_;
    }
    program_.push_back({op, index, value});
  }

  void disjunction(int /*unused*/) {
    conjunction();
    for (;;) {
      skip();
      if (peek_word() != "or") return;
      const std::size_t at = pos_;
      pos_ += 2;
      conjunction();
      emit(op_or, at);
    }
  }

  void conjunction() {
    sum();
    for (;;) {
      skip();
      if (peek_word() != "and") return;
      const std::size_t at = pos_;
      pos_ += 3;
      sum();
      emit(op_and, at);
    }
  }

  void sum() {
    product();
    for (;;) {
      skip();
      if (pos_ >= text_.size() || (text_[pos_] != '+' && text_[pos_] != '-')) return;
      const std::size_t at = pos_;
      const Op op = text_[pos_] == '+' ? op_add : op_subtract;
      ++pos_;
      product();
      emit(op, at);
    }
  }

  void product() {
    signed_term();
    for (;;) {
      skip();
      if (pos_ >= text_.size()) return;
      const char c = text_[pos_];
      if (c != '*' && c != '/' && c != '%') return;
      const std::size_t at = pos_;
      ++pos_;
      signed_term();
      emit(c == '*' ? op_multiply : c == '/' ? op_divide : op_modulo, at);
    }
  }

  void signed_term() {
    skip();
    if (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) {
      const std::size_t at = pos_;
      const bool negate = text_[pos_] == '-';
      ++pos_;
      enter(at);
      signed_term();
      leave();
      if (negate) emit(op_negate, at);
      return;
    }
    power();
  }

  void power() {
    prefix();
    skip();
    if (pos_ < text_.size() && text_[pos_] == '^') {
      const std::size_t at = pos_;
      ++pos_;
      enter(at);
      signed_term();  // right-associative: 2^3^2 = 2^(3^2); 2^-1 = 0.5
      leave();
      emit(op_power, at);
    }
  }

  void prefix() {
    skip();
    if (pos_ < text_.size() && (text_[pos_] == '~' || text_[pos_] == '!')) {
      const std::size_t at = pos_;
      const Op op = text_[pos_] == '~' ? op_negate : op_not;
      ++pos_;
      enter(at);
      prefix();
      leave();
      emit(op, at);
      return;
    }
    primary();
  }

  void primary() {
    skip();
    if (pos_ >= text_.size())
      fail(pos_, "expected a number, a variable, a function or '(', found the end of the formula");
    const char c = text_[pos_];
    const std::size_t at = pos_;
    if (c == '(') {
      ++pos_;
      enter(at);
      disjunction(0);
      leave();
      skip();
      if (pos_ >= text_.size() || text_[pos_] != ')')
        fail(pos_,
             "expected ')' to close the '(' at column " + std::to_string(at + 1) + ", found " + describe());
      ++pos_;
      return;
    }
    if (is_digit(c) || c == '.') {
      number();
      return;
    }
    if (is_ident_start(c)) {
      const std::string_view word = peek_word();
      pos_ += word.size();
      if (word == "inf") {
        emit(op_constant, at, std::numeric_limits<double>::infinity());
        return;
      }
      if (word == "nan") {
        emit(op_constant, at, std::numeric_limits<double>::quiet_NaN());
        return;
      }
      if (word == "and" || word == "or") fail(at, "expected an operand before '" + std::string(word) + "'");
      skip();
      if (pos_ < text_.size() && text_[pos_] == '(') {
        call(word, at);
        return;
      }
      for (std::size_t i = 0; i < variables_.size(); ++i) {
        if (variables_[i] == word) {
          emit(op_variable, at, 0.0, i);
          return;
        }
      }
      if (find_function(word) != nullptr)
        fail(at, "function '" + std::string(word) +
                     "' needs its argument in parentheses: " + std::string(word) + "(...)");
      fail(at, "unknown variable '" + std::string(word) + "'" + suggest(word, variables_));
    }
    if (c == ')') fail(at, "expected an operand before ')'");
    fail(at, "expected a number, a variable, a function or '(', found '" + std::string(1, c) + "'");
  }

  void call(std::string_view name, std::size_t at) {
    const FunctionEntry* f = find_function(name);
    if (f == nullptr) {
      const auto& names = function_name_array();
      const std::vector<std::string> known(names.begin(), names.end());
      fail(at, "unknown function '" + std::string(name) + "'" + suggest(name, known));
    }
    enter(at);
    ++pos_;  // '('
    int count = 0;
    skip();
    if (pos_ < text_.size() && text_[pos_] == ')') {
      fail(pos_, "function '" + std::string(name) + "' takes " + std::to_string(f->arity) +
                     (f->arity == 1 ? " argument" : " arguments") + ", found none");
    }
    for (;;) {
      skip();
      const std::size_t arg_at = pos_;
      disjunction(0);
      ++count;
      if (count > f->arity)
        fail(arg_at, "function '" + std::string(name) + "' takes " + std::to_string(f->arity) +
                         (f->arity == 1 ? " argument" : " arguments") + ", found more");
      skip();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < text_.size() && text_[pos_] == ')') {
        ++pos_;
        break;
      }
      fail(pos_, "expected ',' or ')' in the arguments of '" + std::string(name) + "', found " + describe());
    }
    if (count != f->arity)
      fail(pos_ - 1, "function '" + std::string(name) + "' takes " + std::to_string(f->arity) +
                         " arguments, found " + std::to_string(count));
    leave();
    emit(f->op, at);
  }

  void number() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') ++pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    if (pos_ - start == 1 && text_[start] == '.') fail(start, "malformed number '.'");
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (pos_ >= text_.size() || !is_digit(text_[pos_]))
        fail(start, "malformed number '" + std::string(text_.substr(start, pos_ - start)) +
                        "': the exponent has no digits");
      while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    }
    if (pos_ < text_.size() && (is_ident(text_[pos_]) || text_[pos_] == '.')) {
      std::size_t end = pos_;
      while (end < text_.size() && (is_ident(text_[end]) || text_[end] == '.')) ++end;
      fail(start, "malformed number '" + std::string(text_.substr(start, end - start)) + "'");
    }
    const std::string_view token = text_.substr(start, pos_ - start);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range)
      fail(start, "number " + out_of_range_message(token));
    if (ec != std::errc() || ptr != token.data() + token.size())
      fail(start, "malformed number '" + std::string(token) + "'");
    emit(op_constant, start, value);
  }

  std::string_view text_;
  std::span<const std::string> variables_;
  std::size_t pos_ = 0;
  int nesting_ = 0;
  std::size_t depth_ = 0;
  std::size_t max_depth_ = 0;
  std::vector<Expression::Instruction> program_;
};

}  // namespace

Expression Expression::parse(std::string_view text, std::span<const std::string> variables) {
  Expression e;
  e.text_ = std::string(text);
  Compiler(text, variables).run(e.program_, e.depth_);
  for (const Instruction& i : e.program_)
    if (i.op == op_variable) e.uses_.push_back(i.index);
  std::sort(e.uses_.begin(), e.uses_.end());
  e.uses_.erase(std::unique(e.uses_.begin(), e.uses_.end()), e.uses_.end());
  return e;
}

double Expression::evaluate(std::span<const double> values) const noexcept {
  if (program_.empty()) return std::numeric_limits<double>::quiet_NaN();
  double stack[max_stack] = {};  // zeroed: the analyzer cannot see that parse() bounded the depth
  std::size_t sp = 0;  // number of values on the stack
  for (const Instruction& in : program_) {
    if (in.op == op_constant) {
      stack[sp++] = in.value;
      continue;
    }
    if (in.op == op_variable) {
      stack[sp++] = in.index < values.size() ? values[in.index] : std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (!is_binary(in.op)) {
      double& a = stack[sp - 1];
      switch (in.op) {
        case op_negate:
          a = -a;
          break;
        case op_not:
          a = approx(a, 1.0) ? 0.0 : 1.0;
          break;
        case op_abs:
          a = std::fabs(a);
          break;
        case op_acos:
          a = std::acos(a);
          break;
        case op_acosh:
          a = std::acosh(a);
          break;
        case op_asin:
          a = std::asin(a);
          break;
        case op_asinh:
          a = std::asinh(a);
          break;
        case op_atan:
          a = std::atan(a);
          break;
        case op_atanh:
          a = std::atanh(a);
          break;
        case op_ceil:
          a = std::ceil(a);
          break;
        case op_cos:
          a = std::cos(a);
          break;
        case op_cosh:
          a = std::cosh(a);
          break;
        case op_exp:
          a = std::exp(a);
          break;
        case op_expm1:
          a = std::expm1(a);
          break;
        case op_floor:
          a = std::floor(a);
          break;
        case op_log:
          a = std::log(a);
          break;
        case op_log10:
          a = std::log10(a);
          break;
        case op_log1p:
          a = std::log1p(a);
          break;
        case op_round:
          a = fl_round(a);
          break;
        case op_sin:
          a = std::sin(a);
          break;
        case op_sinh:
          a = std::sinh(a);
          break;
        case op_sqrt:
          a = std::sqrt(a);
          break;
        case op_tan:
          a = std::tan(a);
          break;
        case op_tanh:
          a = std::tanh(a);
          break;
        default:
          break;
      }
      continue;
    }
    const double b = stack[--sp];
    double& a = stack[sp - 1];
    switch (in.op) {
      case op_add:
        a = a + b;
        break;
      case op_subtract:
        a = a - b;
        break;
      case op_multiply:
        a = a * b;
        break;
      case op_divide:
        a = a / b;
        break;
      case op_modulo:
        a = std::fmod(a, b);
        break;
      case op_power:
        a = std::pow(a, b);
        break;
      case op_and:
        a = (approx(a, 1.0) && approx(b, 1.0)) ? 1.0 : 0.0;
        break;
      case op_or:
        a = (approx(a, 1.0) || approx(b, 1.0)) ? 1.0 : 0.0;
        break;
      case op_atan2:
        a = std::atan2(a, b);
        break;
      case op_min:
        a = std::fmin(a, b);
        break;
      case op_max:
        a = std::fmax(a, b);
        break;
      case op_eq:
        a = approx(a, b) ? 1.0 : 0.0;
        break;
      case op_neq:
        a = approx(a, b) ? 0.0 : 1.0;
        break;
      case op_gt:
        a = (!approx(a, b) && a > b) ? 1.0 : 0.0;
        break;
      case op_ge:
        a = (approx(a, b) || a > b) ? 1.0 : 0.0;
        break;
      case op_lt:
        a = (!approx(a, b) && a < b) ? 1.0 : 0.0;
        break;
      case op_le:
        a = (approx(a, b) || a < b) ? 1.0 : 0.0;
        break;
      default:
        break;
    }
  }
  return stack[0];
}

std::string Expression::postfix() const {
  std::string out;
  for (const Instruction& in : program_) {
    if (!out.empty()) out += ' ';
    if (in.op == op_constant) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, in.value);
      out.append(buf, r.ptr);
    } else if (in.op == op_variable) {
      out += '$' + std::to_string(in.index);
    } else {
      out += op_text(in.op);
    }
  }
  return out;
}

std::span<const std::string_view> Expression::function_names() noexcept {
  return function_name_array();
}

}  // namespace fuzzy
