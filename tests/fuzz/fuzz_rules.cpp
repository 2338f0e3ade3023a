/// Fuzz harness: the rule language (fuzzy/rule_parser.hpp) against the K_P engine's variables.
/// Invariant: a parsed rule written back with to_string parses to the same rule.
#include <string>
#include <vector>

#include "fuzzy/rule_parser.hpp"
#include "harness.hpp"

namespace {

std::vector<fuzzy::Term> terms(std::initializer_list<const char*> names, double lo, double step) {
  std::vector<fuzzy::Term> out;
  double peak = lo;
  for (const char* n : names) {
    const double p[3] = {peak - step, peak, peak + step};
    out.push_back({n, fuzzy::make_membership("triangle", p), {}});
    peak += step;
  }
  return out;
}

const std::vector<fuzzy::InputVariable>& inputs() {
  static const std::vector<fuzzy::InputVariable> v{
      {"e", -1, 1, terms({"NB", "NS", "Z", "PS", "PB"}, -1, 0.5), {}},
      {"de", -1, 1, terms({"NB", "NS", "Z", "PS", "PB"}, -1, 0.5), {}}};
  return v;
}

const std::vector<fuzzy::OutputVariable>& outputs() {
  static const std::vector<fuzzy::OutputVariable> v = [] {
    fuzzy::OutputVariable kp;
    kp.name = "kp";
    kp.terms = terms({"ZE", "PS", "PM", "PL"}, 0, 1.0 / 3.0);
    fuzzy::OutputVariable ki = kp;
    ki.name = "ki";
    return std::vector<fuzzy::OutputVariable>{kp, ki};
  }();
  return v;
}

bool same(const fuzzy::Rule& a, const fuzzy::Rule& b) {
  return a.antecedent == b.antecedent && a.consequent == b.consequent && a.weight == b.weight;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<fuzzy::Rule> rules;
  try {
    rules = fuzzy::parse_rules(fuzz::text(data, size), "fuzz.rules", inputs(), outputs());
  } catch (const fuzzy::Error& e) {
    fuzz::check_error(e);
    FUZZ_CHECK(e.location().has_value() && e.location()->line >= 1 && e.location()->column >= 1);
    return 0;
  }
  for (const fuzzy::Rule& r : rules) {
    FUZZ_CHECK(!r.consequent.empty());
    FUZZ_CHECK(r.weight >= 0.0 && r.weight <= 1.0);
    const std::string written = fuzzy::to_string(r, inputs(), outputs());
    const std::vector<fuzzy::Rule> again = fuzzy::parse_rules(written, "written.rules", inputs(), outputs());
    FUZZ_CHECK(again.size() == 1 && same(again[0], r));
  }
  return 0;
}
