#pragma once
/// \file expression.hpp
/// Arithmetic formulas over named variables: the language of fuzzylite 6.0's Function term, compiled
/// once into a postfix program and evaluated without allocation.
///
///     const std::string names[] = {"outputFx", "trueFx"};
///     fuzzy::Expression f = fuzzy::Expression::parse("fabs(outputFx - trueFx)", names);
///     const double values[] = {0.25, 0.5};
///     f.evaluate(values);   // 0.25
///
/// Grammar (EBNF; whitespace is ignored between tokens), loosest binding first. Precedences and
/// associativities are fuzzylite's (its FunctionFactory: or 50, and 60, + - 70, * / % 80, ^ 90
/// right-associative, ~ ! 100 prefix):
///
///     expression  = disjunction ;
///     disjunction = conjunction { "or" conjunction } ;
///     conjunction = sum { "and" sum } ;
///     sum         = product { ( "+" | "-" ) product } ;
///     product     = signed { ( "*" | "/" | "%" ) signed } ;
///     signed      = ( "-" | "+" ) signed | power ;            (* not in fuzzylite: see below *)
///     power       = prefix [ "^" signed ] ;                    (* right-associative *)
///     prefix      = ( "~" | "!" ) prefix | primary ;
///     primary     = number | variable | function "(" expression [ "," expression ] ")"
///                 | "(" expression ")" ;
///     number      = digits [ "." [ digits ] ] [ exponent ] | "." digits [ exponent ] | "inf" | "nan" ;
///     exponent    = ( "e" | "E" ) [ "+" | "-" ] digits ;
///
/// Semantics, as fuzzylite's (fl::Op, with its tolerance ε = 1e-6 in comparisons; "a ≈ b" is
/// a == b or |a − b| < ε or both NaN):
///
/// | operator / function             | value                                                      |
/// |---------------------------------|------------------------------------------------------------|
/// | a % b, fmod(a, b)               | std::fmod(a, b)                                             |
/// | a ^ b, pow(a, b)                | std::pow(a, b); 2^3^2 = 2^(3^2) = 512                        |
/// | ~a                              | −a, binding tighter than ^: ~2^2 = (−2)² = 4                  |
/// | !a                              | 0 if a ≈ 1, else 1                                          |
/// | a and b                         | 1 if a ≈ 1 and b ≈ 1, else 0                                 |
/// | a or b                          | 1 if a ≈ 1 or b ≈ 1, else 0                                  |
/// | eq neq gt ge lt le (a, b)        | 1 or 0: a ≈ b, not ≈, a > b and not ≈, a > b or ≈, ...        |
/// | min, max (a, b)                 | the smaller / larger, ignoring a NaN argument (std::fmin)   |
/// | round(a)                        | floor(a + 0.5) for a > 0, else ceil(a − 0.5) (fuzzylite's)  |
/// | abs fabs acos asin atan ceil cos cosh exp floor log log10 | the <cmath> function           |
/// | sin sinh sqrt tan tanh log1p acosh asinh atanh           | the <cmath> function           |
/// | expm1                           | std::expm1 (not in fuzzylite 6.0)                          |
/// | atan2(y, x)                     | std::atan2                                                  |
///
/// Beyond fuzzylite, and documented as such: unary "-" and "+" (fuzzylite rejects "-x" and only
/// knows "~x"); they bind below ^ as in mathematics, so -2^2 = −4 and 2^-1 = 0.5. Exponents with a
/// sign ("1.5e-3", which fuzzylite splits at the '-'). expm1. Functions need parentheses ("sin x", which
/// fuzzylite reads as a prefix operator, is an error here). There are no named constants (fuzzylite
/// has none: "pi" and "e" are variables). Identifiers are letters, digits and '_', not starting
/// with a digit; an identifier followed by "(" is a function, any other is a variable.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

/// A compiled arithmetic formula over named variables (fuzzylite's Function grammar).
class Expression {
 public:
  /// The deepest evaluation stack a formula may need; deeper formulas are refused by parse().
  static constexpr std::size_t max_stack = 64;
  /// The deepest nesting (parentheses, prefix operators, right-nested ^) parse() accepts.
  static constexpr int max_nesting = 200;

  /// An empty formula: evaluate() gives NaN. (For containers; parse() is the way to make one.)
  Expression() = default;

  /// @throws fuzzy::Error with the 1-based column of the problem (SourceLocation line 1 unless the
  /// caller offsets it) for syntax errors, unknown variables (with suggest()) and unknown functions.
  static Expression parse(std::string_view text, std::span<const std::string> variables);

  /// Values in the order of `variables`. noexcept, allocation-free, thread-safe (const).
  double evaluate(std::span<const double> values) const noexcept;

  const std::string& text() const noexcept { return text_; }
  /// Indices (into `variables`) the formula uses, ascending, each once.
  const std::vector<std::size_t>& uses() const noexcept { return uses_; }
  /// The evaluation stack depth the program needs (≤ max_stack).
  std::size_t stack_depth() const noexcept { return depth_; }
  /// The postfix program as text ("2 3 2 ^ ^"), for tests and explain.
  std::string postfix() const;

  /// The names of the functions of one and of two arguments.
  static std::span<const std::string_view> function_names() noexcept;

  /// One instruction of the postfix program.
  struct Instruction {
    std::uint8_t op = 0;  ///< an opcode (private to the implementation)
    std::size_t index = 0;  ///< variable index (op = variable)
    double value = 0.0;     ///< constant (op = constant)
  };

 private:
  std::string text_;
  std::vector<Instruction> program_;
  std::vector<std::size_t> uses_;
  std::size_t depth_ = 0;
};

}  // namespace fuzzy
