// The compiled plan as the user meets it: workspaces belong to the engine (and its copies) that
// made them, explain names each output's path and defuzzification, the value types compare with
// ==, and the custom weighted defuzzifiers against fuzzylite 6.0's own values
// (tests/data/weighted_custom_fuzzylite.csv, made by tests/data/generate/fl_weighted_custom.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/fuzzy.hpp"

using namespace fuzzy;

namespace {
const std::string root = FUZZYTRACK_SOURCE_DIR;

// The engine of tests/data/generate/fl_weighted_custom.cpp.
EngineSpec custom_engine(Defuzzifier d, TNorm implication, SNorm aggregation) {
  EngineSpec s;
  s.inputs.push_back({"a", 0.0, 1.0,
                      {{"low", Triangle{-0.5, 0.0, 0.6}}, {"mid", Triangle{0.1, 0.5, 0.9}}, {"high", Triangle{0.4, 1.0, 1.5}}}});
  s.inputs.push_back({"b", -1.0, 1.0, {{"neg", Triangle{-1.5, -1.0, 0.2}}, {"pos", Triangle{-0.2, 1.0, 1.5}}}});
  OutputVariable z{"z", -2.0, 3.0,
                   {{"c1", Singleton{0.5}}, {"c2", Singleton{-1.25}}, {"c3", Singleton{2.0}}, {"lin", Linear{{1.5, -0.75, 0.25}}}}};
  z.defuzzifier = d;
  z.default_value = 0.0;
  z.aggregation = aggregation;
  s.outputs.push_back(z);
  s.implication = implication;
  s.rules = parse_rules(
      "if a is low and b is neg then z is c1\nif a is low and b is pos then z is lin\n"
      "if a is mid and b is neg then z is c2\nif a is mid and b is pos then z is c3\n"
      "if a is high and b is neg then z is lin\nif a is high or b is pos then z is c1\n",
      "<custom>", s.inputs, s.outputs);
  return s;
}
}  // namespace

TEST_CASE("a workspace from another engine, or a default one, gives wrong_workspace and NaN",
          "[fuzzy][plan]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  const Engine other = load_engine(root + "/rules/paper/kp.ini");  // the same rules, another plan
  const Engine copy = kp;                                           // shares kp's plan
  Workspace mine = kp.make_workspace();
  Workspace theirs = other.make_workspace();
  Workspace none;
  const std::vector<double> in{0.3, -0.7};
  double out = 0.0;
  CHECK(kp.evaluate(in, std::span<double>(&out, 1), mine) == Status::ok);
  const double expected = out;
  CHECK(copy.evaluate(in, std::span<double>(&out, 1), mine) == Status::ok);
  CHECK(out == expected);
  CHECK(kp.evaluate(in, std::span<double>(&out, 1), theirs) == Status::wrong_workspace);
  CHECK(std::isnan(out));
  CHECK(kp.evaluate(in, std::span<double>(&out, 1), none) == Status::wrong_workspace);
  CHECK(std::isnan(out));
  std::vector<double> rows{0.3, -0.7, 0.1, 0.2}, outs(2, 0.0);
  CHECK(kp.evaluate_batch(rows, outs, theirs) == 2);
  CHECK((std::isnan(outs[0]) && std::isnan(outs[1])));
  CHECK(kp.evaluate_batch(rows, outs, mine) == 0);
  CHECK(outs[0] == expected);
  // Copies and moves keep the owner.
  Workspace copied = mine;
  CHECK(kp.evaluate(in, std::span<double>(&out, 1), copied) == Status::ok);
  Workspace moved = std::move(copied);
  CHECK(kp.evaluate(in, std::span<double>(&out, 1), moved) == Status::ok);
  CHECK(out == expected);
}

TEST_CASE("explain names each output's firing path and defuzzification", "[fuzzy][plan][explain]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  const std::vector<double> in{0.3, -0.7};
  CHECK_THAT(explain(kp, in), Catch::Contains("plan: path grid, centroid by closed-form centroid"));
  CHECK_THAT(explain(kp.with_integration(Integration::fuzzylite), in),
             Catch::Contains("plan: path rule table, centroid by fuzzylite sampling (100 samples)"));
  EngineSpec s = kp.spec();
  s.outputs[0].defuzzifier = Defuzzifier::bisector;
  CHECK_THAT(explain(Engine(s), in), Catch::Contains("plan: path rule table, bisector by exact pieces"));
  s.outputs[0].terms[0].mf = Gaussian{-1.0, 0.2};
  CHECK_THAT(explain(Engine(s), in), Catch::Contains("bisector by adaptive Gauss-Kronrod"));
}

TEST_CASE("the value types compare with ==", "[fuzzy][plan]") {
  const EngineSpec kp = read_engine_spec(root + "/rules/paper/kp.ini");
  InputVariable e = kp.inputs[0];
  CHECK(e == kp.inputs[0]);
  e.terms[1].mf = Triangle{-1.0, -0.5, 0.1};
  CHECK_FALSE(e == kp.inputs[0]);
  CHECK(kp.outputs[0] == kp.outputs[0]);
  OutputVariable o = kp.outputs[0];
  o.default_value = 0.25;
  CHECK_FALSE(o == kp.outputs[0]);
  CHECK(Membership{Gaussian{0.0, 1.0}} == Membership{Gaussian{0.0, 1.0}});
  CHECK_FALSE(Membership{Gaussian{0.0, 1.0}} == Membership{Bell{0.0, 1.0, 1.0}});
}

TEST_CASE("weighted_average_custom and weighted_sum_custom give fuzzylite 6.0's values",
          "[fuzzy][plan][defuzzifier]") {
  CHECK(parse_defuzzifier("WeightedAverageCustom") == Defuzzifier::weighted_average_custom);
  CHECK(parse_defuzzifier("weighted_sum_custom") == Defuzzifier::weighted_sum_custom);
  CHECK(name(Defuzzifier::weighted_average_custom) == "weighted_average_custom");
  std::ifstream file(std::string(FUZZYTRACK_DATA_DIR) + "/weighted_custom_fuzzylite.csv");
  REQUIRE(file);
  std::string line;
  std::getline(file, line);  // header: defuzzifier,implication,aggregation,a,b,z
  std::size_t rows = 0;
  while (std::getline(file, line)) {
    std::istringstream row(line);
    std::string d, imp, agg, cell;
    std::getline(row, d, ',');
    std::getline(row, imp, ',');
    std::getline(row, agg, ',');
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 3);
    const Engine e(custom_engine(parse_defuzzifier(d), parse_tnorm(imp), parse_snorm(agg)));
    Workspace ws = e.make_workspace();
    double z = 0.0;
    REQUIRE(e.evaluate(std::vector<double>{v[0], v[1]}, std::span<double>(&z, 1), ws) == Status::ok);
    INFO(line);
    CHECK(z == Approx(v[2]).epsilon(1e-12).margin(1e-14));
    ++rows;
  }
  CHECK(rows == 2 * 3 * 3 * 11 * 9);
  // With product and unbounded sum they are weighted_average and weighted_sum.
  const Engine avg(custom_engine(Defuzzifier::weighted_average, TNorm::product, SNorm::unbounded_sum));
  const Engine custom(custom_engine(Defuzzifier::weighted_average_custom, TNorm::product, SNorm::unbounded_sum));
  Workspace wa = avg.make_workspace(), wc = custom.make_workspace();
  for (double a : {0.05, 0.37, 0.81}) {
    double za = 0.0, zc = 0.0;
    (void)avg.evaluate(std::vector<double>{a, 0.1}, std::span<double>(&za, 1), wa);
    (void)custom.evaluate(std::vector<double>{a, 0.1}, std::span<double>(&zc, 1), wc);
    CHECK(zc == Approx(za).epsilon(1e-15));
  }
}

TEST_CASE("the custom weighted defuzzifiers in the formats: fuzzylite's names, refused where none exists",
          "[fuzzy][plan][defuzzifier][io]") {
  for (const Defuzzifier d : {Defuzzifier::weighted_average_custom, Defuzzifier::weighted_sum_custom}) {
    const EngineSpec s = custom_engine(d, TNorm::minimum, SNorm::maximum);
    const std::string fll = write_fll(s);
    CHECK(fll.find(d == Defuzzifier::weighted_average_custom ? "defuzzifier: WeightedAverageCustom"
                                                               : "defuzzifier: WeightedSumCustom") != std::string::npos);
    const EngineSpec back = read_fll(fll, "<fll>");
    REQUIRE(back.outputs.size() == 1);
    CHECK(back.outputs[0].defuzzifier == d);
    const Engine a(s), b(back);
    for (double x : {0.05, 0.37, 0.81}) {
      const std::map<std::string, double> in{{"a", x}, {"b", 0.1}};
      CHECK(a.evaluate(in).at("z") == b.evaluate(in).at("z"));
    }
    CHECK_THROWS_WITH(write_fis(s), Catch::Contains("has no MATLAB/Octave equivalent"));
    CHECK_THROWS_WITH(write_fcl(s), Catch::Contains("has no FCL method"));
  }
}
