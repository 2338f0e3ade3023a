// Tests of jFuzzyLogic's dialect of FCL (docs/formats-fcl.md, "jFuzzyLogic's dialect"): the small
// files of tests/data/fcl_wild/, one per construct, against jFuzzyLogic's semantics as its source
// defines them (github.com/pcingola/jFuzzyLogic: the membership/ classes' formulas, RuleBlock's
// operators and defaults, DefuzzifierCenterOfGravity's sampling), as closed forms derived here;
// the readings that differ (default: the IEC text, with a note; --compat jfuzzylogic: jFuzzyLogic's)
// with both values; the constructs refused with their line and column; CRLF equal to LF.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/membership.hpp"
#include "spec_names.hpp"

namespace {

const std::string dir = std::string(FUZZYTRACK_DATA_DIR) + "/fcl_wild/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fuzzy::EngineSpec read(const std::string& name, const std::string& compat = "") {
  return fuzzy::read_fcl_file(dir + name, fuzzy::ReadOptions{compat, ""});
}

double eval1(const fuzzy::EngineSpec& spec, const std::map<std::string, double>& in) {
  return fuzzy::Engine(spec).evaluate(in).begin()->second;
}

using test::has_note;

/// The notes other than "names no DEFAULT" (test_fcl_jfuzzylogic_blocks.cpp checks that one).
std::vector<fuzzy::ReadingNote> notes_besides_default(const fuzzy::EngineSpec& spec) {
  std::vector<fuzzy::ReadingNote> out;
  for (const fuzzy::ReadingNote& n : spec.notes)
    if (n.message.find("names no DEFAULT") == std::string::npos) out.push_back(n);
  return out;
}

double sig(double gain, double t0, double x) { return 1.0 / (1.0 + std::exp(-gain * (x - t0))); }

std::string error_of(const std::string& text) {
  try {
    fuzzy::read_fcl(text, "t.fcl");
  } catch (const fuzzy::Error& e) {
    return std::string(e.what());
  }
  return "";
}

/// The engine of accu_*.fcl: inputs lo/hi as points, outputs triangles [0 2 4] and [2 4 6].
std::string wrap(const std::string& fuzzify, const std::string& defuzzify_extra, const std::string& rules) {
  return "FUNCTION_BLOCK t\nVAR_INPUT\n  x : REAL;\nEND_VAR\nVAR_OUTPUT\n  y : REAL;\nEND_VAR\nFUZZIFY x\n" +
         fuzzify + "\nEND_FUZZIFY\nDEFUZZIFY y\n  RANGE := (0 .. 10);\n  TERM a := TRIAN 0 2 4;\n" +
         defuzzify_extra + "\n  METHOD : COG;\nEND_DEFUZZIFY\nRULEBLOCK No1\n" + rules +
         "\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
}

}  // namespace

TEST_CASE("jFuzzyLogic membership keywords, with its parameter orders and formulas", "[fcl][jfuzzylogic]") {
  const fuzzy::EngineSpec spec = read("membership_keywords.fcl");
  CHECK(spec.dialect == "jFuzzyLogic FCL");
  const auto& terms = spec.inputs.at(0).terms;
  REQUIRE(terms.size() == 9);
  auto mu = [&](std::size_t t, double x) { return fuzzy::membership(terms[t].mf, x); };
  const double pi = std::acos(-1.0);
  for (double x = -1.0; x <= 11.0; x += 0.125) {
    INFO("x = " << x);
    // MembershipFunctionTriangular(1, 3, 7), Trapetzoidal(0, 2, 4, 8)
    const double tri = x < 1 || x > 7 ? 0.0 : x <= 3 ? (x - 1) / 2 : 1 - (x - 3) / 4;
    CHECK(mu(0, x) == Approx(tri).margin(1e-15));
    const double tra = x < 0 || x > 8 ? 0.0 : x >= 2 && x <= 4 ? 1.0 : x < 2 ? x / 2 : 1 - (x - 4) / 4;
    CHECK(mu(1, x) == Approx(tra).margin(1e-15));
    // Gaussian(mean 5, stdev 1.5); Gaussian2(3, 1, 6, 2)
    CHECK(mu(2, x) == Approx(std::exp(-(x - 5) * (x - 5) / (2 * 1.5 * 1.5))).margin(1e-15));
    const double g2 = x < 3 ? std::exp(-(x - 3) * (x - 3) / 2.0) : x > 6 ? std::exp(-(x - 6) * (x - 6) / 8.0) : 1.0;
    CHECK(mu(3, x) == Approx(g2).margin(1e-15));
    // GenBell(a 2, b 1.5, mean 5): 1 / (1 + |(x - mean)/a|^(2b))
    CHECK(mu(4, x) == Approx(1.0 / (1.0 + std::pow(std::abs((x - 5) / 2.0), 3.0))).margin(1e-15));
    // Sigmoidal(gain 2, t0 4)
    CHECK(mu(5, x) == Approx(sig(2, 4, x)).margin(1e-15));
    // DifferenceSigmoidal(3, 2, 3, 6): max(0, sig1 - sig2)
    CHECK(mu(6, x) == Approx(std::max(0.0, sig(3, 2, x) - sig(3, 6, x))).margin(1e-15));
    // Cosine(net_max 2, offset 5): (cos(pi (x - 5)/2) + 1)/2 on |x - 5| <= 2
    const double c = std::abs(x - 5) <= 2 ? (std::cos((x - 5) * pi / 2) + 1) / 2 : 0.0;
    CHECK(mu(7, x) == Approx(c).margin(1e-12));
    CHECK(mu(8, x) == Approx(1.0 / (1.0 + std::pow(std::abs((x - 4) / 1.0), 4.0))).margin(1e-15));
  }
}

TEST_CASE("ACCU : SUM is jFuzzyLogic's unbounded sum", "[fcl][jfuzzylogic]") {
  // At x = 0.75 the rules fire 0.25 (a: [0 2 4]) and 0.75 (b: [2 4 6]). Each clipped symmetric
  // triangle of half-base 2 has area 2h(2 - h) and its centroid at its peak: the centroid of their
  // sum is (0.875·2 + 1.875·4)/2.75 = 37/11.
  const fuzzy::EngineSpec spec = read("accu_sum.fcl");
  CHECK(spec.dialect == "jFuzzyLogic FCL");
  CHECK(spec.outputs[0].aggregation == fuzzy::SNorm::unbounded_sum);
  CHECK(notes_besides_default(spec).empty());
  CHECK(eval1(spec, {{"x", 0.75}}) == Approx(37.0 / 11.0).epsilon(1e-12));
}

TEST_CASE("No ACCU: MAX by default (IEC), SUM under --compat jfuzzylogic, with a note", "[fcl][jfuzzylogic]") {
  const fuzzy::EngineSpec iec = read("accu_default.fcl");
  const fuzzy::EngineSpec jfl = read("accu_default.fcl", "jfuzzylogic");
  const fuzzy::EngineSpec max = read("accu_max.fcl");
  CHECK(has_note(iec, "names no ACCU", 12));
  CHECK(jfl.notes.empty());
  CHECK(jfl.outputs[0].aggregation == fuzzy::SNorm::unbounded_sum);
  for (double x : {0.1, 0.5, 0.75}) {
    CHECK(eval1(iec, {{"x", x}}) == eval1(max, {{"x", x}}));
  }
  CHECK(eval1(jfl, {{"x", 0.75}}) == Approx(37.0 / 11.0).epsilon(1e-12));
  CHECK(eval1(iec, {{"x", 0.75}}) != Approx(37.0 / 11.0).epsilon(1e-6));
}

TEST_CASE("Unparenthesised AND after OR: AND tighter by default, left to right under jfuzzylogic", "[fcl][jfuzzylogic]") {
  // p = 0.2, q = 0.9, r = 0.1. IEC: max(0.2, min(0.9, 0.1)) = 0.2; jFuzzyLogic: min(max(0.2, 0.9),
  // 0.1) = 0.1. Rule 2 fires 1 - p = 0.8 for the value 0; COGS (SUM) = w1 / (w1 + 0.8).
  const std::map<std::string, double> in{{"p", 0.2}, {"q", 0.9}, {"r", 0.1}};
  const fuzzy::EngineSpec iec = read("mixed_and_or.fcl");
  const fuzzy::EngineSpec jfl = read("mixed_and_or.fcl", "jfuzzylogic");
  CHECK(has_note(iec, "AND after OR", 30));
  CHECK(jfl.notes.empty());
  CHECK(eval1(iec, in) == Approx(0.2 / 1.0).epsilon(1e-14));
  CHECK(eval1(jfl, in) == Approx(0.1 / 0.9).epsilon(1e-14));
  // A AND before the OR reads the same both ways: no note.
  std::string text = slurp(dir + "mixed_and_or.fcl");
  const std::string from = "IF p IS t OR q IS t AND r IS t";
  text.replace(text.find(from), from.size(), "IF p IS t AND q IS t OR r IS t");
  CHECK(notes_besides_default(fuzzy::read_fcl(text, "same.fcl")).empty());
}

TEST_CASE("COGS merges rules that conclude the same singleton with ACCU under jfuzzylogic", "[fcl][jfuzzylogic]") {
  // p = 0.6, q = 0.5: rules fire 0.6 and 0.5 for 1, 0.4 for 0. Over rules: 1.1/1.5; jFuzzyLogic's
  // COGS accumulates the two for the value 1 with MAX first: 0.6/1.0.
  const std::map<std::string, double> in{{"p", 0.6}, {"q", 0.5}};
  const fuzzy::EngineSpec iec = read("cogs_merge.fcl");
  const fuzzy::EngineSpec jfl = read("cogs_merge.fcl", "jfuzzylogic");
  CHECK(has_note(iec, "2 rules conclude the value 1", 17));
  CHECK(eval1(iec, in) == Approx(1.1 / 1.5).epsilon(1e-14));
  CHECK(eval1(jfl, in) == Approx(0.6).epsilon(1e-14));
}

TEST_CASE("jFuzzyLogic's last AND/OR statement sets both operators", "[fcl][jfuzzylogic]") {
  // AND : MIN; OR : ASUM; then AND is PROD in jFuzzyLogic. p = 0.6, q = 0.5: rule 1 fires
  // min = 0.5 (IEC) or 0.3 (jFuzzyLogic); rule 2 fires 0.4 for 0.
  const std::map<std::string, double> in{{"p", 0.6}, {"q", 0.5}};
  const fuzzy::EngineSpec iec = read("and_or_pair.fcl");
  const fuzzy::EngineSpec jfl = read("and_or_pair.fcl", "jfuzzylogic");
  CHECK(has_note(iec, "last AND/OR statement", 25));
  CHECK(eval1(iec, in) == Approx(0.5 / 0.9).epsilon(1e-14));
  CHECK(eval1(jfl, in) == Approx(0.3 / 0.7).epsilon(1e-14));
  CHECK(jfl.blocks[0].conjunction == fuzzy::TNorm::product);
}

TEST_CASE("jFuzzyLogic's operator names and its HAMACHER/EINSTEIN pair", "[fcl][jfuzzylogic]") {
  const fuzzy::EngineSpec iec = read("operators.fcl");
  const fuzzy::EngineSpec jfl = read("operators.fcl", "jfuzzylogic");
  CHECK(iec.dialect == "jFuzzyLogic FCL");
  CHECK(iec.blocks[0].conjunction == fuzzy::TNorm::hamacher);
  CHECK(iec.blocks[0].implication == fuzzy::TNorm::product);
  CHECK(iec.outputs[0].aggregation == fuzzy::SNorm::probabilistic_sum);
  CHECK(iec.blocks[0].disjunction == fuzzy::SNorm::hamacher);  // De Morgan dual
  CHECK(has_note(iec, "last AND/OR statement", 22));
  CHECK(jfl.blocks[0].disjunction == fuzzy::SNorm::einstein);  // RuleBlock: HAMACHER with EINSTEIN
}

TEST_CASE("RANGE after the declaration, universes estimated as jFuzzyLogic does, named rules", "[fcl][jfuzzylogic]") {
  const fuzzy::EngineSpec spec = read("declared_range.fcl");
  CHECK(spec.dialect == "jFuzzyLogic FCL");
  CHECK(spec.inputs[0].min == 0.0);
  CHECK(spec.inputs[0].max == 10.0);
  CHECK(spec.outputs[0].min == 1.0);  // GAUSS 5 1: mean ± 4 stdev
  CHECK(spec.outputs[0].max == 9.0);
  REQUIRE(spec.rules.size() == 1);
  // a clipped gaussian symmetric on [1, 9]: the centroid is its mean
  CHECK(eval1(spec, {{"x", 4.0}}) == Approx(5.0).epsilon(1e-12));
}

TEST_CASE("jFuzzyLogic's sampled centroid (--compat jfuzzylogic) on any engine", "[fcl][jfuzzylogic][compat]") {
  // DefuzzifierCenterOfGravity: 1000 samples x_0 = lo, x += (hi - lo)/1000 (hi not sampled),
  // Σ x μ(x) / Σ μ(x). Here one rule of degree 1 on the triangle [0 2 4] over [0, 10], written as
  // the sum itself.
  const fuzzy::EngineSpec spec = read("accu_max.fcl");
  const fuzzy::Engine jfl = fuzzy::Engine(spec).emulating(fuzzy::Integration::jfuzzylogic);
  const double got = jfl.evaluate({{"x", 0.0}}).at("y");
  double x = 0.0, sum = 0.0, wsum = 0.0;
  for (int i = 0; i < 1000; ++i, x += 0.01) {
    const double mu = x < 0 || x > 4 ? 0.0 : x <= 2 ? x / 2 : 1 - (x - 2) / 2;
    sum += mu;
    wsum += x * mu;
  }
  CHECK(got == Approx(wsum / sum).epsilon(1e-13));
  // and at 0.75 (max of two clipped triangles): close to the exact centroid, not equal
  const double exact = fuzzy::Engine(spec).evaluate({{"x", 0.75}}).at("y");
  const double sampled = jfl.evaluate({{"x", 0.75}}).at("y");
  CHECK(sampled == Approx(exact).margin(1e-3));
  CHECK(sampled != exact);
  CHECK(fuzzy::parse_integration("jfuzzylogic") == fuzzy::Integration::jfuzzylogic);
  CHECK(fuzzy::name(fuzzy::Integration::jfuzzylogic) == "jfuzzylogic");
}

TEST_CASE("fuzzylite and Octave sampling (--compat) evaluate .fcl files", "[fcl][jfuzzylogic][compat]") {
  // The symmetric case (x = 0.5: both rules 0.5) gives 3 in every mode: Octave's trapezoid rule
  // over 1001 samples including both ends and fuzzylite's midpoint rule over 1000 see samples
  // symmetric about 3.
  const fuzzy::EngineSpec spec = read("accu_max.fcl");
  for (fuzzy::Integration mode : {fuzzy::Integration::fuzzylite, fuzzy::Integration::octave}) {
    const fuzzy::Engine e = fuzzy::Engine(spec).emulating(mode, mode == fuzzy::Integration::octave ? 1001 : 1000);
    CHECK(e.evaluate({{"x", 0.5}}).at("y") == Approx(3.0).epsilon(1e-9));
    CHECK(e.evaluate({{"x", 0.75}}).at("y") ==
          Approx(fuzzy::Engine(spec).evaluate({{"x", 0.75}}).at("y")).margin(1e-3));
  }
}

TEST_CASE("CRLF line endings read as LF", "[fcl][jfuzzylogic]") {
  for (const char* name : {"membership_keywords.fcl", "mixed_and_or.fcl", "cogs_merge.fcl", "declared_range.fcl"}) {
    const std::string lf = slurp(dir + name);
    std::string crlf;
    for (char c : lf) {
      if (c == '\n') crlf += '\r';
      crlf += c;
    }
    fuzzy::EngineSpec a = fuzzy::read_fcl(lf, name), b = fuzzy::read_fcl(crlf, name);
    CHECK(a.notes.size() == b.notes.size());
    for (fuzzy::ReadingNote& n : a.notes) n.where = {};
    for (fuzzy::ReadingNote& n : b.notes) n.where = {};
    a.sources = b.sources = {};
    for (auto* s : {&a, &b}) {
      for (auto& v : s->inputs) v.where = {};
      for (auto& v : s->outputs) v.where = {};
      for (auto& r : s->rules) r.where = {};
      for (auto& bl : s->blocks) bl.where = {};
      for (auto& v : s->inputs)
        for (auto& t : v.terms) t.where = {};
      for (auto& v : s->outputs) {
        for (auto& t : v.terms) t.where = {};
        if (v.default_value && std::isnan(*v.default_value)) v.default_value = 0.0;  // NaN != NaN
      }
    }
    CHECK(a == b);
  }
}

TEST_CASE("jFuzzyLogic constructs without an exact equal are refused at their position", "[fcl][jfuzzylogic]") {
  const std::string tri = "  TERM lo := (0, 1) (1, 0);";
  std::string cogf = wrap(tri, "", "  RULE 1 : IF x IS lo THEN y IS a;");
  cogf.replace(cogf.find("METHOD : COG"), 12, "METHOD : COGF");
  // COGF is read (test_fcl_jfuzzylogic_blocks.cpp): jFuzzyLogic's centre of gravity of singletons
  CHECK(fuzzy::read_fcl(cogf, "t.fcl").outputs.at(0).defuzzifier == fuzzy::Defuzzifier::weighted_average);
  CHECK_THAT(error_of(wrap("  TERM s := SINGLETONS (1, 0.5) (2, 1);", "", "  RULE 1 : IF x IS s THEN y IS a;")),
             Catch::Contains("t.fcl:9:13") && Catch::Contains("SINGLETONS"));
  CHECK_THAT(error_of(wrap("  TERM d := DSIGM 3 6 3 2;", "", "  RULE 1 : IF x IS d THEN y IS a;")),
             Catch::Contains("t.fcl:9:13") && Catch::Contains("DSIGM"));
  CHECK_THAT(error_of(wrap("  TERM v := TRIAN 0 x 2;", "", "  RULE 1 : IF x IS v THEN y IS a;")),
             Catch::Contains("t.fcl:9:21") && Catch::Contains("naming a variable"));
  CHECK_THAT(error_of(wrap("  TERM c := (0, 1) (1, 0);\n  /* never closed", "", "")),
             Catch::Contains("t.fcl:10:3") && Catch::Contains("never closed"));
  // SINGLETONS with one point of height 1 is a singleton
  CHECK_NOTHROW(fuzzy::read_fcl(wrap(tri, "  TERM s := SINGLETONS (3, 1);", "  RULE 1 : IF x IS lo THEN y IS a;"), "t.fcl"));
}

TEST_CASE("jFuzzyLogic's defaults and rule layout: no METHOD is COG, THEN on its own line, repeated numbers", "[fcl][jfuzzylogic]") {
  // x = 0.5 fires the symmetric triangle [1 2 3] at 0.5: centroid 2.
  const fuzzy::EngineSpec nm = read("no_method.fcl");
  CHECK(nm.outputs[0].defuzzifier == fuzzy::Defuzzifier::centroid);
  CHECK(has_note(nm, "names no METHOD", 12));
  CHECK(eval1(nm, {{"x", 0.5}}) == Approx(2.0).epsilon(1e-14));
  // p = 0.25: rule 1 fires 0.25 for 1, the second rule 1 fires 0.75 for 0: COGS = 0.25.
  const fuzzy::EngineSpec rl = read("rule_layout.fcl");
  REQUIRE(rl.rules.size() == 2);
  CHECK(eval1(rl, {{"p", 0.25}}) == Approx(0.25).epsilon(1e-14));
}

TEST_CASE("jFuzzyLogic files written back as FCL evaluate the same", "[fcl][jfuzzylogic]") {
  for (const char* name : {"membership_keywords.fcl", "accu_sum.fcl", "mixed_and_or.fcl", "declared_range.fcl"}) {
    INFO(name);
    const fuzzy::EngineSpec spec = read(name);
    const fuzzy::EngineSpec back = fuzzy::read_fcl(fuzzy::write_fcl(spec), "back.fcl");
    const fuzzy::Engine a(spec), b(back);
    std::vector<double> in(a.input_count(), 0.0), out_a(1), out_b(1);
    fuzzy::Workspace wa = a.make_workspace(), wb = b.make_workspace();
    for (double v = 0.05; v < 1.0; v += 0.1) {
      for (double& x : in) x = v * (name[0] == 'm' && name[1] == 'e' ? 10.0 : 1.0);
      a.evaluate(in, out_a, wa);
      b.evaluate(in, out_b, wb);
      CHECK(((std::isnan(out_a[0]) && std::isnan(out_b[0])) || out_a[0] == out_b[0]));
    }
  }
}

TEST_CASE("Cosine spelled as fuzzylite spells it is fuzzylite's, jFuzzyLogic's under its compat", "[fcl][jfuzzylogic]") {
  const std::string text = wrap("  RANGE := (0 .. 10);\n  TERM c := Cosine 5 2;", "", "  RULE 1 : IF x IS c THEN y IS a;");
  const fuzzy::EngineSpec fl_spec = fuzzy::read_fcl(text, "t.fcl");
  const auto& fl = fl_spec.inputs[0].terms[0].mf;
  const auto jfl_spec = fuzzy::read_fcl(text, "t.fcl", fuzzy::ReadOptions{"jfuzzylogic", ""});
  const auto& jfl = jfl_spec.inputs[0].terms[0].mf;
  const double pi = std::acos(-1.0);
  // fuzzylite: center 5, width 2; jFuzzyLogic: net_max 5 (half-width), offset 2 (center)
  CHECK(fuzzy::membership(fl, 5.5) == Approx(0.5 * (1 + std::cos(2.0 / 2.0 * pi * 0.5))).margin(1e-15));
  CHECK(fuzzy::membership(jfl, 5.5) == Approx((std::cos(3.5 * pi / 5) + 1) / 2).margin(1e-12));
  CHECK(fuzzy::membership(fl, 0.0) == 0.0);
  CHECK(fuzzy::membership(jfl, 0.0) == Approx((std::cos(-2 * pi / 5) + 1) / 2).margin(1e-12));
}
