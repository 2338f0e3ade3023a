#include "rule_lowering.hpp"

namespace fuzzy {

namespace {

void emit(const Condition& c, std::vector<Step>& out) {
  if (c.is_proposition()) {
    out.push_back(Step{Step::Kind::proposition, c.proposition(), Connective::and_});
    return;
  }
  emit(c.left(), out);
  emit(c.right(), out);
  out.push_back(Step{Step::Kind::connective, {}, c.connective()});
}

}  // namespace

std::vector<Step> lower(const Condition& condition) {
  std::vector<Step> out;
  out.reserve(2 * condition.size() - 1);
  emit(condition, out);
  return out;
}

}  // namespace fuzzy
