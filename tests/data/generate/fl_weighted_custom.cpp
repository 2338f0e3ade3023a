// fuzzylite 6.0's WeightedAverageCustom and WeightedSumCustom on a Takagi-Sugeno engine, for
// tests/fuzzy/test_plan_custom.cpp: weighted_custom_fuzzylite.csv
// (defuzzifier,implication,aggregation,a,b,z).
//   g++ -std=c++17 fl_weighted_custom.cpp -lfuzzylite -o fl_weighted_custom
//   ./fl_weighted_custom > ../weighted_custom_fuzzylite.csv
// The engine (the test builds the same one): inputs a on [0, 1] (low, mid, high) and b on [-1, 1]
// (neg, pos), triangles; output z on [-2, 3] with constants c1 = 0.5, c2 = -1.25, c3 = 2 and
// lin = 1.5 a - 0.75 b + 0.25; conjunction minimum, disjunction maximum; six rules (below).
// Every value is fuzzylite's; names are ours (the test maps them back).
#include <fl/Headers.h>
#include <fl/defuzzifier/WeightedAverageCustom.h>  // not in Headers.h
#include <fl/defuzzifier/WeightedSumCustom.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

fl::TNorm* implication(const std::string& n) {
  if (n == "minimum") return new fl::Minimum;
  if (n == "product") return new fl::AlgebraicProduct;
  return new fl::EinsteinProduct;  // "einstein"
}

fl::SNorm* aggregation(const std::string& n) {
  if (n == "maximum") return new fl::Maximum;
  if (n == "unbounded_sum") return new fl::UnboundedSum;
  return new fl::AlgebraicSum;  // "probabilistic_sum"
}

double run(const std::string& defuzzifier, const std::string& imp, const std::string& agg, double a,
           double b) {
  fl::Engine engine("custom");
  auto* ia = new fl::InputVariable("a", 0.0, 1.0);
  ia->addTerm(new fl::Triangle("low", -0.5, 0.0, 0.6));
  ia->addTerm(new fl::Triangle("mid", 0.1, 0.5, 0.9));
  ia->addTerm(new fl::Triangle("high", 0.4, 1.0, 1.5));
  engine.addInputVariable(ia);
  auto* ib = new fl::InputVariable("b", -1.0, 1.0);
  ib->addTerm(new fl::Triangle("neg", -1.5, -1.0, 0.2));
  ib->addTerm(new fl::Triangle("pos", -0.2, 1.0, 1.5));
  engine.addInputVariable(ib);
  auto* z = new fl::OutputVariable("z", -2.0, 3.0);
  z->addTerm(new fl::Constant("c1", 0.5));
  z->addTerm(new fl::Constant("c2", -1.25));
  z->addTerm(new fl::Constant("c3", 2.0));
  z->addTerm(new fl::Linear("lin", {1.5, -0.75, 0.25}, &engine));
  z->setDefaultValue(0.0);
  z->setAggregation(aggregation(agg));
  if (defuzzifier == "weighted_average_custom") z->setDefuzzifier(new fl::WeightedAverageCustom);
  else z->setDefuzzifier(new fl::WeightedSumCustom);
  engine.addOutputVariable(z);
  auto* block = new fl::RuleBlock("rules");
  block->setConjunction(new fl::Minimum);
  block->setDisjunction(new fl::Maximum);
  block->setImplication(implication(imp));
  block->setActivation(new fl::General);
  for (const char* r : {"if a is low and b is neg then z is c1", "if a is low and b is pos then z is lin",
                        "if a is mid and b is neg then z is c2", "if a is mid and b is pos then z is c3",
                        "if a is high and b is neg then z is lin", "if a is high or b is pos then z is c1"}) {
    block->addRule(fl::Rule::parse(r, &engine));
  }
  engine.addRuleBlock(block);
  ia->setValue(a);
  ib->setValue(b);
  engine.process();
  return z->getValue();
}

}  // namespace

int main() {
  std::printf("defuzzifier,implication,aggregation,a,b,z\n");
  for (const char* d : {"weighted_average_custom", "weighted_sum_custom"}) {
    for (const char* imp : {"minimum", "product", "einstein"}) {
      for (const char* agg : {"maximum", "unbounded_sum", "probabilistic_sum"}) {
        for (int i = 0; i <= 10; ++i) {
          for (int j = 0; j <= 8; ++j) {
            const double a = i / 10.0, b = -1.0 + j / 4.0;
            std::printf("%s,%s,%s,%.17g,%.17g,%.17g\n", d, imp, agg, a, b, run(d, imp, agg, a, b));
          }
        }
      }
    }
  }
}
