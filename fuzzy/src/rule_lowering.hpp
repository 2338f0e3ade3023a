#pragma once
// Private to the library: a rule's condition tree lowered to the postfix program the engine runs.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/rule.hpp"

namespace fuzzy {

/// One step of a postfix antecedent program: push a proposition's degree, or pop two and combine.
struct Step {
  enum class Kind { proposition, connective } kind = Kind::proposition;
  Proposition proposition{};
  Connective connective = Connective::and_;
};

/// The condition in postfix order (left operand, right operand, connective).
std::vector<Step> lower(const Condition& condition);

namespace detail {
struct Infix {
  std::string text;
  int precedence;  ///< 1 = or, 2 = and, 3 = proposition
};

template <class F>
Infix infix(const Condition& c, F& proposition) {
  if (c.is_proposition()) return {proposition(c.proposition()), 3};
  const int precedence = c.connective() == Connective::and_ ? 2 : 1;
  const std::vector<Condition>& operands = c.operands();
  Infix out = infix(operands[0], proposition);
  if (out.precedence < precedence) out.text = "(" + out.text + ")";
  for (std::size_t i = 1; i < operands.size(); ++i) {
    Infix right = infix(operands[i], proposition);
    if (right.precedence <= precedence) right.text = "(" + right.text + ")";
    out.text += precedence == 2 ? " and " : " or ";
    out.text += right.text;
  }
  out.precedence = precedence;
  return out;
}
}  // namespace detail

/// The condition as infix text with the fewest parentheses that read back to the same tree: "and"
/// binds tighter than "or", both are left-associative, so "(a or b) and c" and "a and (b and c)"
/// keep theirs. `proposition(p)` gives a proposition's text (and may throw).
template <class F>
std::string infix(const Condition& c, F&& proposition) {
  return detail::infix(c, proposition).text;
}

}  // namespace fuzzy
