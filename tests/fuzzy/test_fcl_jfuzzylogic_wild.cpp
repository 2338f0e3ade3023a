// Tests of three constructs of jFuzzyLogic's grammar found in public .fcl files (docs/formats-fcl.md,
// "jFuzzyLogic's dialect"): the FUNCTION_BLOCK's name on a later line, a piecewise-linear term of one
// point, and two rules of a block with the same number. The small files of tests/data/fcl_wild/ are
// checked against jFuzzyLogic's semantics as its source defines them (github.com/pcingola/jFuzzyLogic:
// fcl/Fcl.g `function_block : FUNCTION_BLOCK^ (ID)? (declaration)*` and `piece_wise_linear :
// (points)+`; membership/MembershipFunctionPieceWiseLinear.java, whose membership is y[0] for
// x <= x[0] and y[n-1] for x > x[n-1]; rule/RuleBlock.java, whose rules are an ArrayList every rule
// of which is evaluated), as closed forms derived in the comments. COGS is the singletons' weighted
// average sum(value × degree) / sum(degree).
#include <catch2/catch.hpp>
#include <map>
#include <string>
#include <variant>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/membership.hpp"
#include "spec_names.hpp"

namespace {

const std::string dir = std::string(FUZZYTRACK_DATA_DIR) + "/fcl_wild/";

fuzzy::EngineSpec read(const std::string& name, const std::string& compat = "") {
  return fuzzy::read_fcl_file(dir + name, fuzzy::ReadOptions{compat, ""});
}

double eval1(const fuzzy::EngineSpec& spec, double x) {
  return fuzzy::Engine(spec).evaluate(std::map<std::string, double>{{"x", x}}).begin()->second;
}

using test::has_note;

}  // namespace

TEST_CASE("The FUNCTION_BLOCK's name may stand on the line after the keyword", "[fcl][jfuzzylogic]") {
  for (const std::string compat : {"", "jfuzzylogic"}) {
    INFO("compat " << compat);
    const fuzzy::EngineSpec spec = read("name_next_line.fcl", compat);
    CHECK(spec.name == "tipper");
    // low = 1 - x/10; COGS: (2 low + 6 (1 - low)) / 1
    CHECK(eval1(spec, 0.0) == Approx(2.0).epsilon(1e-15));
    CHECK(eval1(spec, 2.5) == Approx(3.0).epsilon(1e-15));
    CHECK(eval1(spec, 10.0) == Approx(6.0).epsilon(1e-15));
  }
  // No name: the next word is a block's keyword, and the engine is named after the file.
  const std::string anonymous =
      "FUNCTION_BLOCK\nVAR_INPUT\n  x : REAL;\nEND_VAR\nVAR_OUTPUT\n  y : REAL;\nEND_VAR\nFUZZIFY x\n"
      "  TERM low := (0, 1) (10, 0);\nEND_FUZZIFY\nDEFUZZIFY y\n  TERM a := 2;\n  TERM b := 6;\n  METHOD : COGS;\n"
      "  DEFAULT := 0;\nEND_DEFUZZIFY\nRULEBLOCK No1\n  RULE 1 : IF x IS low THEN y IS a;\nEND_RULEBLOCK\n"
      "END_FUNCTION_BLOCK\n";
  const fuzzy::EngineSpec spec = fuzzy::read_fcl(anonymous, "dir/anonymous.fcl");
  CHECK(spec.name == "anonymous");
  CHECK(spec.inputs.at(0).name == "x");
  CHECK(eval1(spec, 5.0) == Approx(2.0).epsilon(1e-15));  // only a fires
  // A misspelt keyword there is not taken for the name: the error suggests the keyword.
  std::string misspelt = anonymous;
  misspelt.replace(misspelt.find("VAR_INPUT"), 9, "VAR_INPT");
  CHECK_THROWS_WITH(fuzzy::read_fcl(misspelt, "t.fcl"),
                    Catch::Contains("t.fcl:2:1:") && Catch::Contains("did you mean 'VAR_INPUT'?"));
}

TEST_CASE("A piecewise-linear term of one point (x, y) is y everywhere, as jFuzzyLogic evaluates it", "[fcl][jfuzzylogic]") {
  for (const std::string compat : {"", "jfuzzylogic"}) {
    INFO("compat " << compat);
    const fuzzy::EngineSpec spec = read("one_point.fcl", compat);
    const auto& terms = spec.inputs.at(0).terms;
    for (double x : {-100.0, 0.0, 1.0, 5.0, 10.0, 100.0}) {
      INFO("x = " << x);
      CHECK(fuzzy::membership(terms.at(0).mf, x) == 0.0);
      CHECK(fuzzy::membership(terms.at(1).mf, x) == 0.5);
    }
    CHECK(has_note(spec, "term 'never' of input 'x' has one point: read as 0 everywhere", 10));
    CHECK(has_note(spec, "term 'half' of input 'x' has one point: read as 0.5 everywhere", 11));
    // never = 0, half = 0.5, up = x/10; COGS: (9·0 + 2·0.5 + 6·x/10) / (0 + 0.5 + x/10)
    CHECK(eval1(spec, 0.0) == Approx(2.0).epsilon(1e-15));
    CHECK(eval1(spec, 5.0) == Approx(4.0).epsilon(1e-15));
    CHECK(eval1(spec, 10.0) == Approx(14.0 / 3.0).epsilon(1e-15));
  }
  // The point's y is a degree, in [0, 1], as for more points.
  const std::string bad =
      "FUNCTION_BLOCK t\nVAR_INPUT\n  x : REAL;\nEND_VAR\nVAR_OUTPUT\n  y : REAL;\nEND_VAR\nFUZZIFY x\n"
      "  TERM p := (1, 2);\nEND_FUZZIFY\nDEFUZZIFY y\n  TERM a := 2;\n  METHOD : COGS;\nEND_DEFUZZIFY\n"
      "RULEBLOCK No1\n  RULE 1 : IF x IS p THEN y IS a;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
  CHECK_THROWS_WITH(fuzzy::read_fcl(bad, "t.fcl"), Catch::Contains("t.fcl:9:") && Catch::Contains("[0, 1]"));
}

TEST_CASE("Two rules of a block with one number are both read, with a note", "[fcl][jfuzzylogic]") {
  for (const std::string compat : {"", "jfuzzylogic"}) {
    INFO("compat " << compat);
    const fuzzy::EngineSpec spec = read("duplicate_rule_numbers.fcl", compat);
    CHECK(spec.rules.size() == 2);
    CHECK(has_note(spec, "duplicate rule number 1 in RULEBLOCK 'No1' (first at line 20): both rules are read", 21));
    // low = 1 - x/10, high = x/10; COGS: (2 low + 6 high) / 1 = 2 + 0.4 x
    CHECK(eval1(spec, 0.0) == Approx(2.0).epsilon(1e-15));
    CHECK(eval1(spec, 5.0) == Approx(4.0).epsilon(1e-15));
    CHECK(eval1(spec, 7.5) == Approx(5.0).epsilon(1e-15));
  }
}
