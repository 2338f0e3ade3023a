#pragma once
// Test helpers: a rule's condition tree flattened to postfix (left, right, connective), a compact
// form to check a parse against; and the k-th proposition of a tree, to alter it in place.
#include <cstddef>
#include <vector>

#include "fuzzy/rule.hpp"

namespace test {

struct Step {
  enum class Kind { proposition, connective } kind = Kind::proposition;
  fuzzy::Proposition proposition{};
  fuzzy::Connective connective = fuzzy::Connective::and_;
};

inline void postfix(const fuzzy::Condition& c, std::vector<Step>& out) {
  if (c.is_proposition()) {
    out.push_back({Step::Kind::proposition, c.proposition(), fuzzy::Connective::and_});
    return;
  }
  postfix(c.operands()[0], out);
  for (std::size_t i = 1; i < c.operands().size(); ++i) {
    postfix(c.operands()[i], out);
    out.push_back({Step::Kind::connective, {}, c.connective()});
  }
}

inline std::vector<Step> postfix(const fuzzy::Condition& c) {
  std::vector<Step> out;
  postfix(c, out);
  return out;
}

/// The k-th proposition (0-based, left to right).
inline fuzzy::Proposition& proposition(fuzzy::Condition& c, std::size_t k) {
  fuzzy::Proposition* found = nullptr;
  std::size_t i = 0;
  c.for_each([&](fuzzy::Proposition& p) {
    if (i++ == k) found = &p;
  });
  return *found;
}

}  // namespace test
