// Builds a two-rule engine in code and checks one closed-form value: the centroid of the
// aggregated set when "low" and "high" fire equally is the midpoint by symmetry.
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
  return std::fabs(y - 5.0) < 1e-12 ? 0 : 1;
}
