// Takagi-Sugeno, Tsukamoto, rule blocks, chained systems and the per-variable options, against
// closed forms worked by hand in the comments, and against fuzzylite 6.0's own Tsukamoto values
// (tests/data/tsukamoto_fuzzylite.csv, made by tests/data/generate/fl_tsukamoto.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"
#include "postfix.hpp"

using namespace fuzzy;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Catch::Matchers::WithinULP;

namespace {

// Two inputs on [0, 1], each with "lo" = ramp 1 -> 0 and "hi" = ramp 0 -> 1: μ_lo(x) = 1 - x.
EngineSpec two_inputs(std::vector<OutputVariable> outputs) {
  EngineSpec s;
  for (const char* n : {"a", "b"}) s.inputs.push_back({n, 0.0, 1.0, {{"lo", Ramp{1.0, 0.0}}, {"hi", Ramp{0.0, 1.0}}}});
  s.outputs = std::move(outputs);
  return s;
}

OutputVariable sugeno(const char* name, std::vector<Term> terms, Defuzzifier d = Defuzzifier::weighted_average) {
  OutputVariable o{name, -100.0, 100.0, std::move(terms)};
  o.defuzzifier = d;
  return o;
}

std::vector<double> eval(const Engine& e, std::vector<double> in, Workspace* keep = nullptr) {
  Workspace local = e.make_workspace();
  Workspace& ws = keep ? *keep : local;
  std::vector<double> out(e.output_count());
  e.evaluate(in, out, ws);
  return out;
}

}  // namespace

TEST_CASE("zero-order Sugeno: the weighted average of the fired rules' constants", "[sugeno]") {
  EngineSpec s = two_inputs({sugeno("z", {{"p", Singleton{10.0}}, {"q", Singleton{30.0}}})});
  s.rules = parse_rules("if a is lo and b is lo then z is p\nif a is hi or b is hi then z is q\n",
                        "<t>", s.inputs, s.outputs);
  const Engine e(s);
  // a = 0.25, b = 0.5: w1 = min(0.75, 0.5) = 0.5, w2 = max(0.25, 0.5) = 0.5 -> (5 + 15) / 1 = 20.
  CHECK(eval(e, {0.25, 0.5})[0] == 20.0);
  // a = 0.2, b = 0.1: w1 = min(0.8, 0.9) = 0.8, w2 = max(0.2, 0.1) = 0.2 -> (8 + 6) / 1 = 14.
  CHECK_THAT(eval(e, {0.2, 0.1})[0], WithinULP(14.0, 2));
  s.outputs[0].defuzzifier = Defuzzifier::weighted_sum;  // Σ w z = 8 + 6
  CHECK_THAT(eval(Engine(s), {0.2, 0.1})[0], WithinULP(14.0, 2));
}

TEST_CASE("first-order Sugeno: linear terms c1 a + c2 b + c0 at the (clamped) inputs", "[sugeno]") {
  EngineSpec s = two_inputs({sugeno("z", {{"f", Linear{{2.0, -3.0, 1.0}}}, {"g", Linear{{0.5, 0.5}}}})});
  s.rules = parse_rules("if a is lo then z is f\nif a is hi then z is g\n", "<t>", s.inputs, s.outputs);
  const Engine e(s);
  // a = 0.25, b = 0.75: f = 0.5 - 2.25 + 1 = -0.75 (w 0.75), g = 0.125 + 0.375 = 0.5 (w 0.25, no
  // constant) -> (-0.5625 + 0.125) / 1 = -0.4375.
  CHECK_THAT(eval(e, {0.25, 0.75})[0], WithinULP(-0.4375, 2));
  // Clamped input a = 2 -> 1: only g fires, with a = 1, b = 0: 0.5.
  CHECK(eval(e, {2.0, 0.0})[0] == 0.5);
  SECTION("arity is checked") {
    s.outputs[0].terms[0].mf = Linear{{1.0}};
    CHECK_THROWS_WITH(Engine(s), Catch::Contains("has 1 coefficients; the engine has 2 inputs"));
  }
}

TEST_CASE("Sugeno semantics: every rule (fuzzylite) or equal locations merged first (Octave)", "[sugeno]") {
  EngineSpec s = two_inputs({sugeno("z", {{"p", Singleton{10.0}}, {"q", Singleton{30.0}}})});
  s.rules = parse_rules("if a is lo then z is p\nif b is lo then z is p\nif a is hi then z is q\n", "<t>",
                        s.inputs, s.outputs);
  // a = 0.25, b = 0.5: w = 0.75, 0.5 (both p) and 0.25 (q).
  // rules:     (0.75·10 + 0.5·10 + 0.25·30) / 1.5 = 20 / 1.5 = 13.333...
  // locations (max): p merged to 0.75 -> (7.5 + 7.5) / 1 = 15
  CHECK_THAT(eval(Engine(s), {0.25, 0.5})[0], WithinULP(20.0 / 1.5, 2));
  s.sugeno = SugenoSemantics::locations;
  CHECK_THAT(eval(Engine(s), {0.25, 0.5})[0], WithinULP(15.0, 2));
  s.aggregation = SNorm::unbounded_sum;  // merged by sum: p 1.25 -> (12.5 + 7.5) / 1.5, as rules
  CHECK_THAT(eval(Engine(s), {0.25, 0.5})[0], WithinULP(20.0 / 1.5, 2));
}

TEST_CASE("conclusion hedges: reshape takes the inverse on Sugeno degrees, degree carries over", "[sugeno][hedge]") {
  EngineSpec s = two_inputs({sugeno("y", {{"p", Singleton{1.0}}, {"q", Singleton{3.0}}}),
                             sugeno("z", {{"p", Singleton{1.0}}, {"q", Singleton{3.0}}})});
  s.rules = parse_rules("if a is lo then y is very p and z is p\nif a is hi then y is q and z is q\n", "<t>",
                        s.inputs, s.outputs);
  // a = 0.36: w1 = 0.64, w2 = 0.36.
  // reshape (Octave): y's p weight = √0.64 = 0.8 -> y = (0.8 + 1.08) / 1.16; z = 0.64 + 1.08 = 1.72.
  auto out = eval(Engine(s), {0.36, 0.0});
  CHECK_THAT(out[0], WithinAbs((0.8 + 3 * 0.36) / (0.8 + 0.36), 1e-15));
  CHECK_THAT(out[1], WithinAbs(0.64 + 3 * 0.36, 1e-15));
  // degree (fuzzylite 6.0): p weight 0.64² = 0.4096 for y, and z inherits it (its bug).
  s.conclusion_hedges = ConclusionHedges::degree;
  out = eval(Engine(s), {0.36, 0.0});
  const double w = 0.64 * 0.64;
  CHECK_THAT(out[0], WithinAbs((w + 3 * 0.36) / (w + 0.36), 1e-15));
  CHECK_THAT(out[1], WithinAbs((w + 3 * 0.36) / (w + 0.36), 1e-15));
}

TEST_CASE("power hedges: μ^e in conditions, NOT applied after the power", "[hedge]") {
  EngineSpec s = two_inputs({sugeno("z", {{"p", Singleton{1.0}}, {"q", Singleton{0.0}}})});
  s.rules = parse_rules("if a is not power(3) hi then z is p\nif a is power(0.5) hi then z is q\n", "<t>",
                        s.inputs, s.outputs);
  // a = 0.5: w1 = 1 - 0.125 = 0.875, w2 = √0.5 -> z = 0.875 / (0.875 + √0.5).
  CHECK_THAT(eval(Engine(s), {0.5, 0.0})[0], WithinAbs(0.875 / (0.875 + std::sqrt(0.5)), 1e-15));
  CHECK(to_string(s.rules[0], s.inputs, s.outputs) == "if a is not power(3) hi then z is p");
  CHECK_THROWS_WITH(parse_rules("if a is power(0) hi then z is p", "r", s.inputs, s.outputs),
                    Catch::Contains("r:1:15: error: the exponent of 'power(...)' must be a finite number > 0"));
}

TEST_CASE("Huge output ranges: the exact modes refused beyond 2^500, the sampled ones in the range", "[range]") {
  EngineSpec s = two_inputs({});
  OutputVariable z;
  z.name = "z";
  z.min = -4.0;
  z.max = std::numeric_limits<double>::max();
  z.terms = {{"t", Gaussian{1e308, 1e307}, {}}};
  s.outputs = {z};
  s.rules = parse_rules("if a is hi then z is t\n", "<t>", s.inputs, s.outputs);
  for (const Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum}) {
    s.outputs[0].defuzzifier = d;
    CHECK_THROWS_WITH(Engine(s), Catch::Contains("needs a range within ±2^500"));
  }
  for (const Integration i : {Integration::octave, Integration::fuzzylite, Integration::jfuzzylogic}) {
    s.integration = i;
    for (const Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector, Defuzzifier::mean_of_maximum}) {
      s.outputs[0].defuzzifier = d;
      const double y = eval(Engine(s), {1.0, 0.0})[0];
      INFO(name(d) << " = " << y);
      CHECK(y >= s.outputs[0].min);
      CHECK(y <= s.outputs[0].max);
    }
  }
  s.integration = Integration::exact;
  s.outputs[0].defuzzifier = Defuzzifier::centroid;
  s.outputs[0].max = 0x1p500;  // the bound itself is accepted
  const double sigma = 0x1p497;  // the range's upper end 2^500 is 8σ
  s.outputs[0].terms[0].mf = Gaussian{6.0 * sigma, sigma};
  // a = 1: the term unclipped on [-4, 8σ], its mean 6σ from the lower end and 2σ from the upper:
  // the truncated gaussian's mean 6σ + σ(e^(-18) - e^(-2)) / (√(π/2)(erf(2/√2) + erf(6/√2)))
  // (the -4 is 2^-495 σ: nothing at this scale).
  const double mean = sigma * (6.0 + (std::exp(-18.0) - std::exp(-2.0)) /
                                         (std::sqrt(M_PI / 2.0) * (std::erf(std::sqrt(2.0)) + std::erf(std::sqrt(18.0)))));
  CHECK_THAT(eval(Engine(s), {1.0, 0.0})[0], WithinRel(mean, 1e-12));
}

TEST_CASE("Tsukamoto: the exact inverse of each monotonic term", "[tsukamoto]") {
  const std::vector<Membership> terms = {Ramp{0.6, 0.4}, Ramp{0.0, 0.25}, Sigmoid{0.5, -30.0}, Sigmoid{0.13, 30.0},
                                         ZShape{0.3, 0.6}, SShape{0.0, 0.25}, Concave{0.5, 0.4},
                                         Concave{0.24, 0.25}};
  for (const Membership& mf : terms) {
    for (double w : {0.05, 0.2, 0.5, 0.7, 0.95}) {
      const double z = tsukamoto(mf, w, 0.0, 1.0);
      INFO(type_name(mf) << " w = " << w << " z = " << z);
      CHECK_THAT(membership(mf, z), WithinAbs(w, 1e-14));  // μ(z) = w: a fact, not a recording
    }
  }
}

TEST_CASE("Tsukamoto in fuzzylite mode reproduces fuzzylite 6.0's own inverses", "[tsukamoto][fuzzylite]") {
  std::ifstream in(std::string(FUZZYTRACK_DATA_DIR) + "/tsukamoto_fuzzylite.csv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);  // header: type,p1,p2,w,lo,hi,z
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string type, cell;
    std::getline(row, type, ',');
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 6);
    const double p[2] = {v[0], v[1]};
    const Membership mf = make_membership(type, p);
    INFO(line);
    const double z = tsukamoto_fuzzylite(mf, v[2], v[3], v[4]);
    if (std::isinf(v[5])) CHECK(z == v[5]);
    else CHECK_THAT(z, WithinAbs(v[5], 1e-15));
    ++rows;
  }
  CHECK(rows >= 40);
}

TEST_CASE("Tsukamoto engine: weighted average of the inverses", "[tsukamoto]") {
  EngineSpec s = two_inputs({sugeno("z", {{"up", Ramp{0.0, 1.0}}, {"down", Ramp{1.0, 0.0}}})});
  s.outputs[0].min = 0.0;
  s.outputs[0].max = 1.0;
  s.rules = parse_rules("if a is hi then z is up\nif a is lo then z is down\n", "<t>", s.inputs, s.outputs);
  // a = 0.2: w_up = 0.2 -> z 0.2; w_down = 0.8 -> z = 1 - 0.8 = 0.2: average 0.2.
  CHECK_THAT(eval(Engine(s), {0.2, 0.0})[0], WithinAbs(0.2, 1e-15));
  s.outputs[0].terms[0].mf = Triangle{0.0, 0.5, 1.0};
  CHECK_THROWS_WITH(Engine(s), Catch::Contains("monotonic ones (Tsukamoto"));
  // A flat sigmoid is 0.5 everywhere: no z has μ(z) = w unless w = 0.5, and then every z has.
  s.outputs[0].terms[0].mf = Sigmoid{0.5, 0.0};
  CHECK_THROWS_WITH(Engine(s), Catch::Contains("is a sigmoid of slope 0, constant at 0.5, which has no inverse"));
  s.integration = Integration::fuzzylite;
  CHECK_THROWS_WITH(Engine(s), Catch::Contains("is a sigmoid of slope 0"));
  // The concave inverse 2e - i + (i - e)/w: with e = DBL_MAX, 2e is inf, and for small w the
  // quotient is -inf, so inf - inf would be NaN: parameters beyond +-2^500 are refused.
  s.integration = Integration::exact;
  s.outputs[0].terms[0].mf = Concave{0.5, std::numeric_limits<double>::max()};
  CHECK_THROWS_WITH(Engine(s), Catch::Contains("needs finite parameters within +-2^500"));
  s.outputs[0].terms[0].mf = Concave{0.5, 0x1p500};  // at the limit: accepted
  CHECK_NOTHROW(Engine(s));
}

TEST_CASE("rule blocks: each block's own operators", "[blocks]") {
  EngineSpec s = two_inputs({sugeno("y", {{"p", Singleton{1.0}}}), sugeno("z", {{"p", Singleton{1.0}}})});
  s.outputs[0].defuzzifier = s.outputs[1].defuzzifier = Defuzzifier::weighted_sum;
  s.blocks = {RuleBlock{"minimum"}, RuleBlock{"product", TNorm::product, SNorm::probabilistic_sum}};
  s.rules = parse_rules("if a is hi and b is hi then y is p\nif a is hi and b is hi then z is p\n", "<t>",
                        s.inputs, s.outputs);
  s.rules[1].block = 1;
  const auto out = eval(Engine(s), {0.5, 0.25});
  CHECK(out[0] == 0.25);   // min(0.5, 0.25)
  CHECK(out[1] == 0.125);  // 0.5 · 0.25
  s.rules[1].block = 2;
  CHECK_THROWS_WITH(Engine(s), Catch::Contains("rule names block 2 but the engine has 2 block(s)"));
}

TEST_CASE("chained conditions read the activation an output's term has received so far", "[blocks][chained]") {
  EngineSpec s = two_inputs({sugeno("y", {{"p", Singleton{1.0}}, {"q", Singleton{2.0}}}),
                             sugeno("z", {{"r", Singleton{5.0}}})});
  s.outputs[1].defuzzifier = Defuzzifier::weighted_sum;
  s.rules = parse_rules("if a is hi then y is p\nif b is hi then y is p\nif y is p then z is r\n", "<t>",
                        s.inputs, s.outputs);
  REQUIRE(test::postfix(s.rules[2].antecedent)[0].proposition.output);
  // a = 0.3, b = 0.6: y's p activation = max(0.3, 0.6) = 0.6 -> z = 5 · 0.6 = 3.
  CHECK_THAT(eval(Engine(s), {0.3, 0.6})[1], WithinULP(3.0, 1));
  // Rules run in order: a condition before the conclusions sees nothing, so z fires no rule and
  // takes its default (the midpoint of [-100, 100]).
  std::swap(s.rules[0], s.rules[2]);
  CHECK(eval(Engine(s), {0.3, 0.6})[1] == 0.0);
}

TEST_CASE("lock_previous keeps the last value, lock_range clamps, per-input out_of_range", "[sugeno][state]") {
  EngineSpec s = two_inputs({sugeno("z", {{"p", Singleton{150.0}}})});
  s.rules = parse_rules("if a is hi then z is p\n", "<t>", s.inputs, s.outputs);
  s.outputs[0].default_value = std::numeric_limits<double>::quiet_NaN();
  {
    const Engine e(s);
    Workspace ws = e.make_workspace();
    CHECK(eval(e, {0.5, 0}, &ws)[0] == 150.0);
    CHECK(std::isnan(eval(e, {0.0, 0}, &ws)[0]));  // nothing fired: the default, NaN
  }
  s.outputs[0].lock_previous = true;
  s.outputs[0].lock_range = true;
  {
    const Engine e(s);
    Workspace ws = e.make_workspace();
    CHECK(std::isnan(eval(e, {0.0, 0}, &ws)[0]));   // no previous value yet
    CHECK(eval(e, {0.5, 0}, &ws)[0] == 100.0);      // clamped to the range's end
    CHECK(eval(e, {0.0, 0}, &ws)[0] == 100.0);      // nothing fired: the last value
  }
  s.out_of_range = OutOfRange::error;
  s.inputs[0].out_of_range = OutOfRange::clamp;
  {
    const Engine e(s);
    Workspace ws = e.make_workspace();
    std::vector<double> out(1);
    CHECK(e.evaluate(std::vector<double>{7.0, 0.5}, out, ws) == Status::ok);           // a clamped
    CHECK(e.evaluate(std::vector<double>{0.5, 7.0}, out, ws) == Status::out_of_range);  // b: error
  }
}

TEST_CASE("one output takes one implication", "[blocks]") {
  EngineSpec s = two_inputs({OutputVariable{"y", 0.0, 1.0, {{"t", Triangle{0.0, 0.5, 1.0}}}}});
  s.blocks = {RuleBlock{"a", std::nullopt, std::nullopt, TNorm::minimum},
              RuleBlock{"b", std::nullopt, std::nullopt, TNorm::product}};
  s.rules = parse_rules("if a is hi then y is t\nif b is hi then y is t\n", "<t>", s.inputs, s.outputs);
  s.rules[1].block = 1;
  CHECK_THROWS_WITH(Engine(s), Catch::Contains("different implications (minimum and product)"));
}
