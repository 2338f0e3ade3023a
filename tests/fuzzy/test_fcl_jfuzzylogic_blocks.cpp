// Tests of the jFuzzyLogic constructs beyond test_fcl_jfuzzylogic.cpp (docs/formats-fcl.md,
// "jFuzzyLogic's dialect"): several FUNCTION_BLOCKs in one file, COGF and FUNCTION terms, point
// TRIAN / TRAPE, DSIGM on its domain, parameters naming variables (refused), and an output without
// DEFAULT when no rule fires. The small files of tests/data/fcl_wild/ are checked against
// jFuzzyLogic's semantics as its source defines them (github.com/pcingola/jFuzzyLogic: FIS.java,
// FunctionBlock.java, rule/Variable.java, membership/MembershipFunction{Triangular,Trapetzoidal,
// DifferenceSigmoidal,Funcion}.java and functions/Mff*.java, defuzzifier/
// DefuzzifierCenterOfGravity{Functions,Singletons}.java), as closed forms derived in the comments.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <limits>
#include <map>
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

fuzzy::EngineSpec read(const std::string& name, const std::string& compat = "", const std::string& block = "") {
  return fuzzy::read_fcl_file(dir + name, fuzzy::ReadOptions{compat, "", block});
}

double eval1(const fuzzy::EngineSpec& spec, const std::map<std::string, double>& in) {
  return fuzzy::Engine(spec).evaluate(in).begin()->second;
}

using test::has_note;

std::string error_of(const std::string& text, const fuzzy::ReadOptions& options = {}) {
  try {
    fuzzy::read_fcl(text, "t.fcl", options);
  } catch (const fuzzy::Error& e) {
    return std::string(e.what());
  }
  return "";
}

double sig(double gain, double t0, double x) { return 1.0 / (1.0 + std::exp(-gain * (x - t0))); }

/// One input x (the given FUZZIFY body) and an output y of triangles on [0, 10].
std::string wrap(const std::string& fuzzify) {
  return "FUNCTION_BLOCK t\nVAR_INPUT\n  x : REAL;\nEND_VAR\nVAR_OUTPUT\n  y : REAL;\nEND_VAR\nFUZZIFY x\n" + fuzzify +
         "\nEND_FUZZIFY\nDEFUZZIFY y\n  RANGE := (0 .. 10);\n  TERM a := TRIAN 0 2 4;\n  METHOD : COG;\n"
         "  DEFAULT := 0;\nEND_DEFUZZIFY\nRULEBLOCK No1\n  RULE 1 : IF x IS v THEN y IS a;\nEND_RULEBLOCK\n"
         "END_FUNCTION_BLOCK\n";
}

}  // namespace

TEST_CASE("Several FUNCTION_BLOCKs: the first by default with a note, another by name", "[fcl][jfuzzylogic]") {
  // first: y = (0 (1 - x) + 10 x) / 1 = 10 x; second: v = (3 (1 - u) + 1 u) / 1 = 3 - 2 u.
  const fuzzy::EngineSpec first = read("several_blocks.fcl");
  CHECK(first.name == "first");
  CHECK(first.dialect == "jFuzzyLogic FCL");
  REQUIRE(first.notes.size() == 1);
  CHECK(has_note(first, "2 function blocks: read 'first' (the first), not 'second'", 2));
  CHECK(eval1(first, {{"x", 0.25}}) == Approx(2.5).epsilon(1e-15));

  const fuzzy::EngineSpec second = read("several_blocks.fcl", "", "second");
  CHECK(second.name == "second");
  CHECK(second.inputs.at(0).name == "u");
  CHECK(has_note(second, "read 'second', not 'first'", 25));
  CHECK(eval1(second, {{"u", 0.25}}) == Approx(2.5).epsilon(1e-15));
  CHECK(eval1(second, {{"u", 0.75}}) == Approx(1.5).epsilon(1e-15));

  CHECK_THAT(error_of("FUNCTION_BLOCK a\nEND_FUNCTION_BLOCK\n", fuzzy::ReadOptions{"", "", "b"}),
             Catch::Contains("no FUNCTION_BLOCK 'b'") && Catch::Contains("'a'"));
  try {
    read("several_blocks.fcl", "", "secnd");
    FAIL("an unknown block name must be an error");
  } catch (const fuzzy::Error& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("several_blocks.fcl") && Catch::Contains("no FUNCTION_BLOCK 'secnd'") &&
                         Catch::Contains("'first', 'second'") && Catch::Contains("did you mean 'second'?"));
  }
  // A single block named is read without a note; what follows a block must be another one.
  CHECK(read("cogf_function.fcl", "", "functions").notes.empty());
  CHECK_THAT(error_of("FUNCTION_BLOCK a\nEND_FUNCTION_BLOCK\nVAR_INPUT\n"),
             Catch::Contains("t.fcl:3:1") && Catch::Contains("expected another FUNCTION_BLOCK"));
}

TEST_CASE("COGF and FUNCTION terms: jFuzzyLogic's formula grammar, its weighted average", "[fcl][jfuzzylogic]") {
  // DefuzzifierCenterOfGravityFunctions: sum x y / sum y over the (value, degree) pairs; the
  // rules fire lo(x) = 1 - x and hi(x) = x (AND with 'all' = 1), so z = (1 - x) f1 + x f2 with
  // jFuzzyLogic's f1 = (y^2)^3 - 2x (fun_mp is left-associative) and f2 = ln y + (log10(100) % 3) / 4
  // = ln y + 0.5 (MffLn is Math.log, MffLog Math.log10, MffModulus Java's %).
  for (const std::string compat : {"", "jfuzzylogic"}) {
    const fuzzy::EngineSpec spec = read("cogf_function.fcl", compat);
    INFO("compat " << compat);
    CHECK(spec.dialect == "jFuzzyLogic FCL");
    CHECK(spec.notes.empty());
    CHECK(spec.outputs.at(0).defuzzifier == fuzzy::Defuzzifier::weighted_average);
    REQUIRE(std::holds_alternative<fuzzy::Function>(spec.outputs[0].terms.at(0).mf));
    for (double x : {0.0, 0.25, 0.6, 1.0}) {
      for (double y : {0.5, 1.5, 3.0}) {
        const double f1 = std::pow(std::pow(y, 2.0), 3.0) - 2.0 * x;
        const double f2 = std::log(y) + std::fmod(std::log10(100.0), 3.0) / 4.0;
        INFO("x = " << x << ", y = " << y);
        CHECK(eval1(spec, {{"x", x}, {"y", y}}) == Approx((1.0 - x) * f1 + x * f2).epsilon(1e-14));
      }
    }
  }
  // The formula's errors point into it; FUNCTION belongs to outputs.
  const std::string text = "FUNCTION_BLOCK t\nVAR_INPUT\n  x : REAL;\nEND_VAR\nVAR_OUTPUT\n  y : REAL;\nEND_VAR\n"
                           "FUZZIFY x\n  TERM lo := (0, 1) (1, 0);\nEND_FUZZIFY\nDEFUZZIFY y\n  TERM f := FUNCTION 2 * w;\n"
                           "  METHOD : COGF;\nEND_DEFUZZIFY\nRULEBLOCK r\n  RULE 1 : IF x IS lo THEN y IS f;\n"
                           "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
  CHECK_THAT(error_of(text), Catch::Contains("t.fcl:12:26") && Catch::Contains("unknown variable 'w'"));
  std::string bad = text;
  bad.replace(bad.find("2 * w"), 5, "sqrt(x)");
  CHECK_THAT(error_of(bad), Catch::Contains("t.fcl:12:22") && Catch::Contains("unknown function 'sqrt'"));
  CHECK_THAT(error_of(wrap("  TERM v := FUNCTION 2 * x;")), Catch::Contains("t.fcl:9:13") && Catch::Contains("outputs"));
  // Formulas past the Function language's nesting are refused, not built (nor a crash).
  for (const std::string& huge : {std::string(5000, '(') + "x" + std::string(5000, ')'), "x" + [] {
         std::string t;
         for (int i = 0; i < 5000; ++i) t += " + 1";
         return t;
       }()}) {
    std::string deep = text;
    deep.replace(deep.find("2 * w"), 5, huge);
    CHECK_THAT(error_of(deep), Catch::Contains("t.fcl:12:") && Catch::Contains("limit of nesting"));
  }
}

TEST_CASE("A point TRIAN / TRAPE is 1 at its value and 0 elsewhere, as jFuzzyLogic evaluates it", "[fcl][jfuzzylogic]") {
  // MembershipFunctionTriangular: 0 outside [min, max], 1 at mid; Trapetzoidal: 1 on [midLow,
  // midHigh]. TRIAN 0 0 4 is 1 at 0 and 1 - x/4 above. COGS: sum of value × degree / sum of degrees.
  const fuzzy::EngineSpec spec = read("point_trian.fcl");
  const auto& terms = spec.inputs.at(0).terms;
  for (double x : {1.0, 2.0 - 1e-12, 2.0, 2.0 + 1e-12, 3.0, 3.5}) {
    INFO("x = " << x);
    CHECK(fuzzy::membership(terms.at(0).mf, x) == (x == 2.0 ? 1.0 : 0.0));
    CHECK(fuzzy::membership(terms.at(1).mf, x) == (x == 3.0 ? 1.0 : 0.0));
  }
  CHECK(fuzzy::membership(terms.at(2).mf, 0.0) == 1.0);
  CHECK(eval1(spec, {{"x", 2.0}}) == Approx(1.0 / 1.5).epsilon(1e-15));  // (1·1 + 0·0.5) / 1.5
  CHECK(eval1(spec, {{"x", 3.0}}) == Approx(2.0 / 1.25).epsilon(1e-15));  // (2·1 + 0·0.25) / 1.25
  CHECK(eval1(spec, {{"x", 2.5}}) == 0.0);                                 // only s: 0.375 at 0
  CHECK(eval1(spec, {{"x", 5.0}}) == -1.0);                                // nothing: the DEFAULT
}

TEST_CASE("DSIGM is read where |sig1 - sig2| is jFuzzyLogic's max(0, sig1 - sig2) on the domain", "[fcl][jfuzzylogic]") {
  // MembershipFunctionDifferenceSigmoidal: max(sig(a1, c1) - sig(a2, c2), 0). sig(1, 2) - sig(3, 8)
  // changes sign where x - 2 = 3 (x - 8), x = 11: above both ranges [0, 10].
  const fuzzy::EngineSpec spec = read("dsigm_domain.fcl");
  const fuzzy::Membership& in = spec.inputs.at(0).terms.at(0).mf;
  const fuzzy::Membership& eq = spec.inputs.at(0).terms.at(1).mf;
  const fuzzy::Membership& out = spec.outputs.at(0).terms.at(0).mf;
  for (double x = 0.0; x <= 10.0; x += 0.25) {
    INFO("x = " << x);
    const double jfl = std::max(sig(1, 2, x) - sig(3, 8, x), 0.0);
    CHECK(fuzzy::membership(in, x) == Approx(jfl).margin(1e-15));
    CHECK(fuzzy::membership(out, x) == Approx(jfl).margin(1e-15));
    CHECK(fuzzy::membership(eq, x) == Approx(std::max(sig(2, 1, x) - sig(2, 5, x), 0.0)).margin(1e-15));
  }
  // Refused where the two differ: an unclamped input (any x), a range reaching the negative part.
  CHECK_THAT(error_of(wrap("  RANGE := (0 .. 10);\n  TERM v := DSIGM 1 2 3 8;")),
             Catch::Contains("t.fcl:10:13") && Catch::Contains("max(0, sig(a1, c1) - sig(a2, c2))") &&
                 Catch::Contains("not clamped"));
  CHECK_THAT(error_of(wrap("  RANGE := (0 .. 10);\n  TERM v := DSIGM 1 8 5 9;\n  LOCK : RANGE;")),
             Catch::Contains("t.fcl:10:13") && Catch::Contains("on [0, 10]"));
  CHECK_NOTHROW(fuzzy::read_fcl(wrap("  RANGE := (0 .. 9);\n  TERM v := DSIGM 1 8 5 9;\n  LOCK : RANGE;"), "t.fcl"));
}

TEST_CASE("Term parameters naming variables are refused at the name, with the reason", "[fcl][jfuzzylogic]") {
  for (const auto& [term, column] : std::vector<std::pair<std::string, int>>{
           {"TERM v := TRIAN 0 x 2;", 21}, {"TERM v := (0, 0) (x, 1) (3, 0);", 21}, {"TERM v := (0, x) (1, 0);", 17},
           {"TERM v := SINGLETONS (x, 1);", 25}, {"TERM v := x;", 13}}) {
    INFO(term);
    CHECK_THAT(error_of(wrap("  " + term)),
               Catch::Contains("t.fcl:9:" + std::to_string(column)) && Catch::Contains("naming a variable ('x'") &&
                   Catch::Contains("constant parameters"));
  }
}

TEST_CASE("No DEFAULT: NaN when no rule fires by default, jFuzzyLogic's kept value under its compat", "[fcl][jfuzzylogic]") {
  // Variable.defuzzify keeps value when the defuzzifier gives NaN (nothing fired), and reset()
  // restores only a DEFAULT that is not NaN: the output keeps its last value, NaN before any.
  // At x = 0.5 the rules fire 0.5 for 0 and 0.5 for 4: y = 2; at x = 1.5 none fires.
  const fuzzy::EngineSpec iec = read("no_default.fcl");
  const fuzzy::EngineSpec jfl = read("no_default.fcl", "jfuzzylogic");
  CHECK(has_note(iec, "names no DEFAULT", 14));
  CHECK(jfl.notes.empty());
  CHECK(jfl.outputs.at(0).lock_previous);
  for (const fuzzy::EngineSpec* spec : {&iec, &jfl}) {
    const fuzzy::Engine engine(*spec);
    fuzzy::Workspace ws = engine.make_workspace();
    std::vector<double> out(1);
    const bool kept = spec == &jfl;
    INFO((kept ? "jfuzzylogic" : "default"));
    engine.evaluate(std::vector<double>{1.5}, out, ws);
    CHECK(std::isnan(out[0]));  // nothing computed yet
    engine.evaluate(std::vector<double>{0.5}, out, ws);
    CHECK(out[0] == Approx(2.0).epsilon(1e-15));
    engine.evaluate(std::vector<double>{1.5}, out, ws);
    if (kept) {
      CHECK(out[0] == Approx(2.0).epsilon(1e-15));
    } else {
      CHECK(std::isnan(out[0]));
    }
  }
  // A DEFAULT (a value or NC) reads the same both ways: no note.
  CHECK(read("several_blocks.fcl").notes.size() == 1);
}

TEST_CASE("The files of these constructs read the same with CRLF line endings", "[fcl][jfuzzylogic]") {
  for (const char* name : {"several_blocks.fcl", "cogf_function.fcl", "point_trian.fcl", "dsigm_domain.fcl", "no_default.fcl",
                           "name_next_line.fcl", "one_point.fcl", "duplicate_rule_numbers.fcl"}) {
    INFO(name);
    std::ifstream in(dir + name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    std::string crlf;
    for (char c : text.str()) {
      if (c == '\n') crlf += '\r';
      crlf += c;
    }
    const fuzzy::Engine a(fuzzy::read_fcl(text.str(), name)), b(fuzzy::read_fcl(crlf, name));
    REQUIRE(a.spec().notes.size() == b.spec().notes.size());
    std::vector<double> x(a.input_count()), ya(a.output_count()), yb(b.output_count());
    fuzzy::Workspace wa = a.make_workspace(), wb = b.make_workspace();
    for (double v = 0.0; v <= 3.0; v += 0.125) {
      for (double& xi : x) xi = v;
      a.evaluate(x, ya, wa);
      b.evaluate(x, yb, wb);
      CHECK(((std::isnan(ya[0]) && std::isnan(yb[0])) || ya[0] == yb[0]));
    }
  }
}
