// Tests of fuzzy/analysis.hpp: the warnings of `fuzzy check` on small crafted engines, the
// coverage scan, surface sampling and the text views.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/rule_parser.hpp"

namespace {

using Kind = fuzzy::Diagnostic::Kind;

const std::string source_dir = FUZZYTRACK_SOURCE_DIR;

fuzzy::InputVariable input(const std::string& name, std::vector<fuzzy::Term> terms, double lo = 0.0,
                           double hi = 10.0) {
  fuzzy::InputVariable v;
  v.name = name;
  v.min = lo;
  v.max = hi;
  v.terms = std::move(terms);
  return v;
}

/// x on [0, 10] with the given terms, z on [0, 10] with a and b, output y with small and big.
fuzzy::EngineSpec engine(std::vector<fuzzy::Term> x_terms, const std::string& rules) {
  fuzzy::EngineSpec s;
  s.inputs.push_back(input("x", std::move(x_terms)));
  s.inputs.push_back(input("z", {{"a", fuzzy::Triangle{0, 0, 10}}, {"b", fuzzy::Triangle{0, 10, 10}}}));
  fuzzy::OutputVariable y;
  y.name = "y";
  y.terms = {{"small", fuzzy::Triangle{0, 0, 1}}, {"big", fuzzy::Triangle{0, 1, 1}}};
  s.outputs.push_back(y);
  s.rules = fuzzy::parse_rules(rules, "<test>", s.inputs, s.outputs);
  return s;
}

std::vector<fuzzy::Term> low_high(double low_end, double high_start) {
  return {{"low", fuzzy::Triangle{0, 0, low_end}}, {"high", fuzzy::Triangle{high_start, 10, 10}}};
}

std::vector<fuzzy::Diagnostic> of_kind(const std::vector<fuzzy::Diagnostic>& all, Kind k) {
  std::vector<fuzzy::Diagnostic> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out),
               [k](const fuzzy::Diagnostic& d) { return d.kind == k; });
  return out;
}

/// Rules that use every term of x (low, high), z (a, b) and y (small, big), one per table cell.
const char* full_table =
    "if x is low and z is a then y is small\n"
    "if x is low and z is b then y is small\n"
    "if x is high and z is a then y is big\n"
    "if x is high and z is b then y is big\n";

}  // namespace

TEST_CASE("the shipped engines have no warnings", "[fuzzy][analysis]") {
  for (const char* name : {"paper/kp", "paper/ki", "paper/kd", "paper/flc", "examples/tipper"}) {
    INFO(name);
    const fuzzy::EngineSpec spec = fuzzy::read_engine_spec(source_dir + "/rules/" + name + ".ini");
    const auto warnings = fuzzy::check_engine(spec);
    for (const auto& w : warnings) UNSCOPED_INFO(fuzzy::format(w));
    CHECK(warnings.empty());
  }
}

TEST_CASE("a well-formed crafted engine has no warnings", "[fuzzy][analysis]") {
  CHECK(fuzzy::check_engine(engine(low_high(6, 4), full_table)).empty());
}

TEST_CASE("uncovered input regions: intervals and single points", "[fuzzy][analysis][coverage]") {
  // low reaches 0 at 3, high starts at 7: nothing covers [3, 7]
  const auto gap = fuzzy::uncovered_regions(input("x", low_high(3, 7)));
  REQUIRE(gap.size() == 1);
  CHECK(gap[0].first == 3.0);
  CHECK(gap[0].second == 7.0);
  // the feet touch at 5: only that point is uncovered
  const auto point = fuzzy::uncovered_regions(input("x", low_high(5, 5)));
  REQUIRE(point.size() == 1);
  CHECK(point[0].first == 5.0);
  CHECK(point[0].second == 5.0);
  // overlapping terms, and gaussians that never vanish
  CHECK(fuzzy::uncovered_regions(input("x", low_high(6, 4))).empty());
  CHECK(fuzzy::uncovered_regions(input("x", {{"g", fuzzy::Gaussian{5, 2}}})).empty());
  // a term starting inside the range leaves its left part uncovered
  const auto left = fuzzy::uncovered_regions(input("x", {{"t", fuzzy::Triangle{2, 10, 10}}}));
  REQUIRE(left.size() == 1);
  CHECK(left[0].first == 0.0);
  CHECK(left[0].second == 2.0);

  const auto warnings =
      of_kind(fuzzy::check_engine(engine(low_high(3, 7), full_table)), Kind::uncovered_input);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0].message, Catch::Contains("input 'x'") && Catch::Contains("[3, 7]"));
}

TEST_CASE("rules that can never fire", "[fuzzy][analysis][rules]") {
  std::vector<fuzzy::Term> terms = low_high(3, 7);
  terms.push_back({"far", fuzzy::Triangle{20, 25, 30}});  // outside the range [0, 10]
  const std::string rules = std::string(full_table) +
                            "if x is far then y is big\n"                     // line 5: 0 everywhere
                            "if x is low and x is high then y is small\n"     // line 6: disjoint supports
                            "if x is not far then y is small\n"               // line 7: fires (not 0 = 1)
                            "if x is far or z is a then y is big\n"           // line 8: fires through z
                            "if x is low and z is a then y is big with 0\n";  // line 9: weight 0
  const auto warnings = of_kind(fuzzy::check_engine(engine(terms, rules)), Kind::rule_never_fires);
  REQUIRE(warnings.size() == 3);
  CHECK(warnings[0].where.line == 5);
  CHECK_THAT(warnings[0].message, Catch::Contains("'x is far' is 0 over the whole range"));
  CHECK(warnings[1].where.line == 6);
  CHECK_THAT(warnings[1].message, Catch::Contains("disjoint"));
  CHECK(warnings[2].where.line == 9);
  CHECK_THAT(warnings[2].message, Catch::Contains("weight is 0"));

  // overlapping supports: the conjunction can fire
  const auto overlap =
      engine(low_high(6, 4), std::string(full_table) + "if x is low and x is high then y is big\n");
  CHECK(of_kind(fuzzy::check_engine(overlap), Kind::rule_never_fires).empty());
}

TEST_CASE("duplicate and contradicting rules", "[fuzzy][analysis][rules]") {
  const std::string rules = std::string(full_table) +
                            "if z is a and x is low then y is small\n"   // line 5: duplicate of line 1
                            "if x is high and z is b then y is small\n"  // line 6: contradicts line 4
                            "if x is low or z is b then y is big\n"      // line 7
                            "if z is b or x is low then y is big\n";     // line 8: duplicate of line 7
  const auto all = fuzzy::check_engine(engine(low_high(6, 4), rules));
  const auto duplicates = of_kind(all, Kind::duplicate_rule);
  REQUIRE(duplicates.size() == 2);
  CHECK(duplicates[0].where.line == 5);
  CHECK_THAT(duplicates[0].message, Catch::Contains("<test>:1:"));
  CHECK(duplicates[1].where.line == 8);
  const auto contradictions = of_kind(all, Kind::contradicting_rules);
  REQUIRE(contradictions.size() == 1);
  CHECK(contradictions[0].where.line == 6);
  CHECK_THAT(contradictions[0].message, Catch::Contains("'y is small' here but 'y is big' there"));
}

TEST_CASE("terms no rule uses", "[fuzzy][analysis][terms]") {
  std::vector<fuzzy::Term> terms = low_high(6, 4);
  terms.push_back({"mid", fuzzy::Triangle{2, 5, 8}});
  fuzzy::EngineSpec s = engine(terms, full_table);
  s.outputs[0].terms.push_back({"huge", fuzzy::Triangle{0.5, 1, 1}});
  const auto all = fuzzy::check_engine(s);
  const auto in = of_kind(all, Kind::unused_input_term);
  REQUIRE(in.size() == 1);
  CHECK_THAT(in[0].message, Catch::Contains("'mid' of input 'x'"));
  const auto out = of_kind(all, Kind::unused_output_term);
  REQUIRE(out.size() == 1);
  CHECK_THAT(out[0].message, Catch::Contains("'huge' of output 'y'"));
}

TEST_CASE("missing combinations of a two-input table", "[fuzzy][analysis][table]") {
  const auto all = fuzzy::check_engine(engine(low_high(6, 4),
                                              "if x is low and z is a then y is small\n"
                                              "if z is b and x is low then y is small\n"
                                              "if x is high and z is a then y is big\n"));
  const auto missing = of_kind(all, Kind::missing_combination);
  REQUIRE(missing.size() == 1);
  CHECK_THAT(missing[0].message, Catch::Contains("'x is high and z is b'"));
  // a rule that is not a plain and of the two inputs: no table to check
  const auto mixed = fuzzy::check_engine(engine(low_high(6, 4),
                                                "if x is low and z is a then y is small\n"
                                                "if x is high or z is b then y is big\n"));
  CHECK(of_kind(mixed, Kind::missing_combination).empty());
}

TEST_CASE("warnings print like a compiler's", "[fuzzy][analysis]") {
  const auto all = fuzzy::check_engine(engine(low_high(6, 4), std::string(full_table) + full_table));
  REQUIRE(all.size() == 4);
  const std::string text = fuzzy::format(all[0]);
  CHECK_THAT(text, Catch::StartsWith("<test>:5:1: warning: duplicate rule"));
  CHECK_THAT(text, Catch::Contains("[-Wduplicate-rule]"));
  CHECK_THAT(text, Catch::Contains("\n    if x is low and z is a then y is small\n    ^"));
  CHECK(fuzzy::name(Kind::uncovered_input) == "uncovered-input");
}

TEST_CASE("sample_points includes the vertices and the midpoints", "[fuzzy][analysis][coverage]") {
  const std::vector<fuzzy::Term> terms{{"t", fuzzy::Triangle{0.3, 0.31, 0.7}}};
  const auto xs = fuzzy::sample_points(terms, 0.0, 1.0, 4);
  CHECK(std::is_sorted(xs.begin(), xs.end()));
  CHECK(xs.size() == 8 + 7);  // 5 grid points and 3 vertices, plus a midpoint in each of the 7 gaps
  for (double v : {0.0, 0.25, 0.3, 0.31, 0.5, 0.7, 1.0})
    CHECK(std::find(xs.begin(), xs.end(), v) != xs.end());
}

TEST_CASE("control surface of the K_P engine", "[fuzzy][analysis][surface]") {
  const fuzzy::Engine kp = fuzzy::load_engine(source_dir + "/rules/paper/kp.ini");
  const fuzzy::Surface s = fuzzy::sample_surface(kp, 3);
  CHECK(s.columns == std::vector<std::string>{"e", "de", "kp"});
  REQUIRE(s.rows.size() == 9);
  // the second input varies fastest; both ends of the ranges are included
  CHECK(s.rows[0][0] == -1.0);
  CHECK(s.rows[0][1] == -1.0);
  CHECK(s.rows[1][1] == 0.0);
  CHECK(s.rows[8][0] == 1.0);
  CHECK(s.rows[8][1] == 1.0);
  CHECK(s.rows[0][2] == Approx(1.0 / 9.0).epsilon(1e-12));  // F_KP(-1, -1) = 1/9
  CHECK(s.rows[4][2] == Approx(2.0 / 3.0).epsilon(1e-12));  // F_KP(0, 0) = 2/3
  CHECK_THROWS_AS(fuzzy::sample_surface(kp, 1), fuzzy::Error);

  fuzzy::EngineSpec one;
  one.inputs.push_back(input("x", low_high(6, 4)));
  fuzzy::OutputVariable y;
  y.name = "y";
  y.terms = {{"small", fuzzy::Triangle{0, 0, 1}}, {"big", fuzzy::Triangle{0, 1, 1}}};
  one.outputs.push_back(y);
  one.rules = fuzzy::parse_rules("if x is low then y is small\nif x is high then y is big\n", "<test>",
                                 one.inputs, one.outputs);
  const fuzzy::Surface curve = fuzzy::sample_surface(fuzzy::Engine(one), 11);
  CHECK(curve.inputs == 1);
  CHECK(curve.rows.size() == 11);
  CHECK(curve.rows[5][0] == 5.0);

  fuzzy::EngineSpec three = engine(low_high(6, 4), full_table);
  three.inputs.push_back(input("w", {{"any_", fuzzy::Triangle{0, 5, 10}}}));
  CHECK_THROWS_AS(fuzzy::sample_surface(fuzzy::Engine(three), 5), fuzzy::Error);
}

TEST_CASE("format_number gives the shortest round trip", "[fuzzy][analysis]") {
  CHECK(fuzzy::format_number(2.0 / 3.0) == "0.6666666666666666");
  CHECK(fuzzy::format_number(0.1) == "0.1");
  CHECK(fuzzy::format_number(-1.0) == "-1");
  CHECK(fuzzy::format_number(1e-300) == "1e-300");
  CHECK(fuzzy::format_number(std::nan("")) == "nan");
  for (double v : {1.0 / 3.0, 1.0 / 9.0, 0.1 + 0.2, 123456.789e10})
    CHECK(std::stod(fuzzy::format_number(v)) == v);
}

TEST_CASE("explain shows memberships, fired rules, activations and the result",
          "[fuzzy][analysis][explain]") {
  const fuzzy::Engine kp = fuzzy::load_engine(source_dir + "/rules/paper/kp.ini");
  const std::vector<double> in{0.3, -0.7};
  const std::string text = fuzzy::explain(kp, in);
  INFO(text);
  CHECK_THAT(text, Catch::Contains("input e = 0.3\n"));
  CHECK_THAT(text, Catch::Contains("input de = -0.7\n"));
  // e = 0.3 is Z to 0.4 and PS to 0.6; de = -0.7 is NB to 0.4 and NS to 0.6: 4 rules fire
  CHECK_THAT(text, Catch::Contains("  * Z   0.4 "));
  CHECK_THAT(text, Catch::Contains("  * PS  0.6 "));
  CHECK_THAT(text, Catch::Contains("    NB  0\n"));
  CHECK_THAT(text, Catch::Contains("rules fired: 4 of 25"));
  CHECK_THAT(text, Catch::Contains("kp.rules:7:13: if e is PS and de is NS then kp is PM"));
  CHECK_THAT(text, Catch::Contains("  * PM  0.6 "));
  CHECK_THAT(text, Catch::Contains("kp = " +
                                   fuzzy::format_number(kp.evaluate({{"e", 0.3}, {"de", -0.7}}).at("kp"))));
  CHECK_THROWS_AS(fuzzy::explain(kp, std::vector<double>{0.3}), fuzzy::Error);

  // the plot: height rows, the axis, the labels and the marker of the result
  const std::string plot = fuzzy::plot_aggregated(kp, in, 0, 0.5, 30, 6);
  CHECK(std::count(plot.begin(), plot.end(), '\n') == 6 + 3);
  CHECK_THAT(plot, Catch::Contains("    0 +------------------------------\n"));
  CHECK_THAT(plot, Catch::Contains("^ kp = 0.5"));

  // outside the range and NaN
  CHECK_THAT(fuzzy::explain(kp, std::vector<double>{3.0, 0.0}), Catch::Contains("clamped to 1"));
  CHECK_THAT(fuzzy::explain(kp, std::vector<double>{std::nan(""), 0.0}), Catch::Contains("kp = nan"));
}

TEST_CASE("summary lists variables, terms, operators and rules", "[fuzzy][analysis]") {
  const std::string text = fuzzy::summary(fuzzy::read_engine_spec(source_dir + "/rules/paper/kp.ini"));
  CHECK_THAT(text, Catch::StartsWith("engine 'kp' from "));
  CHECK_THAT(text, Catch::Contains("input  e on [-1, 1], 5 terms"));
  CHECK_THAT(text, Catch::Contains("NB  triangle -1.5 -1 -0.5"));
  CHECK_THAT(text, Catch::Contains(
                       "output kp on [0, 1], 4 terms, defuzzifier centroid, default 0.6666666666666666"));
  CHECK_THAT(text, Catch::Contains(
                       "conjunction minimum, disjunction maximum, implication minimum, aggregation maximum"));
  CHECK_THAT(text, Catch::Contains("rules: 25"));
}

TEST_CASE("gnuplot scripts carry their data and name their outputs", "[fuzzy][analysis][surface]") {
  const fuzzy::Engine kp = fuzzy::load_engine(source_dir + "/rules/paper/kp.ini");
  const fuzzy::Surface s = fuzzy::sample_surface(kp, 3);
  const std::string script = fuzzy::gnuplot_surface_script(s, 0, "surface", {"pngcairo", true});
  CHECK_THAT(script, Catch::Contains("$surface << EOD\n-1 -1 "));
  CHECK_THAT(script, Catch::Contains("with pm3d"));
  CHECK_THAT(script, Catch::Contains("set contour base"));
  CHECK_THAT(script, Catch::Contains("set terminal pngcairo"));
  CHECK_THAT(script, Catch::Contains("set output 'surface.png'"));
  CHECK_THAT(script, Catch::Contains("set output 'surface.svg'"));
  // a blank line between the blocks of the first input, as pm3d needs
  CHECK_THAT(script, Catch::Contains("\n\n0 -1 "));
  const auto& e = kp.spec().inputs[0];
  const std::string terms =
      fuzzy::gnuplot_terms_script(e.name, e.min, e.max, e.terms, "terms_e", {"png", false});
  CHECK_THAT(terms, Catch::Contains("$terms << EOD\ne NB NS Z PS PB\n-1 "));
  CHECK_THAT(terms, Catch::Contains("set output 'terms_e.png'"));
  CHECK_THAT(terms, !Catch::Contains("svg"));
}

TEST_CASE("a reader's notes come first as warnings of kind reading; summary names the dialect",
          "[fuzzy][analysis]") {
  fuzzy::EngineSpec spec = engine(low_high(6, 4), full_table);
  spec.sources = {"f.fcl"};
  spec.dialect = "jFuzzyLogic FCL";
  spec.notes.push_back({"read as jFuzzyLogic does", {"f.fcl", 3, 7, "  ACCU : SUM;"}});
  const auto warnings = fuzzy::check_engine(spec);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].kind == Kind::reading);
  CHECK(fuzzy::name(Kind::reading) == "reading");
  CHECK(fuzzy::format(warnings[0]).rfind("f.fcl:3:7: warning: read as jFuzzyLogic does [-Wreading]\n", 0) == 0);
  CHECK(fuzzy::summary(spec).rfind("engine 'engine' from f.fcl, read as jFuzzyLogic FCL\n", 0) == 0);
}
