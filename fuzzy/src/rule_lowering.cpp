#include "rule_lowering.hpp"

#include <cstddef>

namespace fuzzy {

namespace {

void emit(const Condition& c, std::vector<Step>& out) {
  if (c.is_proposition()) {
    out.push_back(Step{Step::Kind::proposition, c.proposition(), Connective::and_});
    return;
  }
  // ((o0 c o1) c o2) ...: o0 o1 c o2 c ...
  const std::vector<Condition>& o = c.operands();
  emit(o[0], out);
  for (std::size_t i = 1; i < o.size(); ++i) {
    emit(o[i], out);
    out.push_back(Step{Step::Kind::connective, {}, c.connective()});
  }
}

}  // namespace

std::vector<Step> lower(const Condition& condition) {
  std::vector<Step> out;
  out.reserve(2 * condition.size() - 1);
  emit(condition, out);
  return out;
}

}  // namespace fuzzy
