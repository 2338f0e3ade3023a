// Builds a two-rule engine in code and checks one closed-form value: the centroid of the
// aggregated set when "low" and "high" fire equally is the midpoint by symmetry. Then loads the
// installed K_P (FUZZYTRACK_RULES_DIR: the package's fuzzytrack_RULES_DIR, or pkg-config's
// rulesdir) and checks F_KP(0, 0) = 2/3, the closed form of docs/tracking.md.
#include <cmath>
#include <cstdio>
#include <fuzzy/fuzzy.hpp>

int main() {
  fuzzy::EngineSpec spec;
  spec.inputs.push_back({"x", 0.0, 1.0, {{"low", fuzzy::Ramp{1.0, 0.0}}, {"high", fuzzy::Ramp{0.0, 1.0}}}});
  spec.outputs.push_back({"y", 0.0, 10.0, {{"small", fuzzy::Triangle{0, 0, 5}}, {"big", fuzzy::Triangle{5, 10, 10}}}});
  spec.rules = fuzzy::parse_rules("if x is low then y is small\nif x is high then y is big\n", "<consumer>",
                                  spec.inputs, spec.outputs);
  const fuzzy::Engine engine(spec);
  const double y = engine.evaluate({{"x", 0.5}}).at("y");
  std::printf("y(0.5) = %.17g\n", y);
  if (std::fabs(y - 5.0) > 1e-12) return 1;
  try {
    const fuzzy::Engine kp = fuzzy::load_engine(FUZZYTRACK_RULES_DIR "/paper/kp.ini");
    const double k = kp.evaluate({{"e", 0.0}, {"de", 0.0}}).at("kp");
    std::printf("F_KP(0, 0) = %.17g\n", k);
    return std::fabs(k - 2.0 / 3.0) < 1e-15 ? 0 : 1;
  } catch (const fuzzy::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
