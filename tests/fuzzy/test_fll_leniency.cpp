// Tests of fuzzylite 6.0's reading of a weighted output's terms that it does not invert
// (docs/formats.md "Checks beyond fuzzylite's importer"): a Triangle or Gaussian in a
// WeightedAverage/WeightedSum output, or any term under TakagiSugeno, gives the rule the value
// z = μ(w) at its degree w. tests/data/fll_wild/weighted_nonmonotonic.fll is read, noted and
// evaluated in every mode against fuzzylite's own outputs (fll_wild/weighted_nonmonotonic.csv, made
// by tests/data/generate/fll_wild.sh with the fuzzylite CLI); the writers that cannot say it refuse.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "csv_reader.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"

namespace {

using fuzzytrack::test::data_path;

const std::string wild = "fll_wild/weighted_nonmonotonic";

std::vector<double> eval(const fuzzy::Engine& e, double x) {
  fuzzy::Workspace ws = e.make_workspace();
  const double in[1] = {x};
  std::vector<double> out(3);
  (void)e.evaluate(in, out, ws);
  return out;
}

// `merged`: x → y where Octave's toolkit merges two conclusions with the same z (see below).
void check_against_fuzzylite(const fuzzy::Engine& e, const std::vector<std::pair<double, double>>& merged = {}) {
  const auto table = fuzzytrack::test::read_csv(data_path(wild + ".csv"));
  REQUIRE(table.rows.size() == 21);
  const char* const names[3] = {"y", "ys", "yt"};
  for (const auto& row : table.rows) {
    const double x = table.number(row, "x");
    const std::vector<double> got = eval(e, x);
    for (std::size_t j = 0; j < 3; ++j) {
      double want = table.number(row, names[j]);
      for (const auto& [mx, my] : merged)
        if (j == 0 && x == mx) want = my;
      INFO(table.where(row) << " output " << names[j]);
      CHECK(std::fabs(got[j] - want) <= 1e-9 * std::max(1.0, std::fabs(want)));
    }
  }
}

}  // namespace

TEST_CASE("fll leniency: the reader notes each term read as fuzzylite reads it", "[fll][leniency]") {
  const fuzzy::EngineSpec spec = fuzzy::read_fll_file(data_path(wild + ".fll"));
  REQUIRE(spec.outputs.size() == 3);
  CHECK(spec.outputs[0].weighted_terms == fuzzy::WeightedTerms::invert_or_degree);
  CHECK(spec.outputs[1].weighted_terms == fuzzy::WeightedTerms::invert_or_degree);
  CHECK(spec.outputs[2].weighted_terms == fuzzy::WeightedTerms::degree);
  REQUIRE(spec.notes.size() == 3);
  CHECK(spec.notes[0].message ==
        "output 'y' term 'mid' is a triangle in a weighted-average output: read as fuzzylite 6.0 does, "
        "z = μ(w) at the rule's degree");
  CHECK(spec.notes[0].where.line == 20);
  CHECK(spec.notes[0].where.column > 0);
  CHECK(spec.notes[1].message ==
        "output 'ys' term 'bell' is a gaussian in a weighted-sum output: read as fuzzylite 6.0 does, "
        "z = μ(w) at the rule's degree");
  CHECK(spec.notes[2].message ==
        "output 'yt' term 'up' is a ramp in a weighted-average output of type TakagiSugeno: read as "
        "fuzzylite 6.0 does, z = μ(w) at the rule's degree");
}

TEST_CASE("fll leniency: a triangle next to a constant, by hand", "[fll][leniency]") {
  // x = 0.25: low fires at 0.75 (y: Triangle 0 0.5 1, μ(0.75) = 0.5), high at 0.25 (y: Constant 7),
  // mid at 0.5 (y: Ramp 0 10 inverted: 5). (0.75·0.5 + 0.25·7 + 0.5·5) / 1.5 = 4.625 / 1.5.
  // yt (TakagiSugeno): the Ramp's μ(0.75) = 0.075, then (0.75·0.075 + 0.25·3) / 1 = 0.80625.
  const fuzzy::Engine e(fuzzy::read_fll_file(data_path(wild + ".fll")));
  const std::vector<double> y = eval(e, 0.25);
  CHECK(y[0] == Approx(4.625 / 1.5).epsilon(1e-14));
  CHECK(y[2] == Approx(0.80625).epsilon(1e-14));
}

TEST_CASE("fll leniency: every mode matches fuzzylite 6.0's outputs", "[fll][leniency]") {
  const fuzzy::Engine exact(fuzzy::read_fll_file(data_path(wild + ".fll")));
  SECTION("exact") { check_against_fuzzylite(exact); }
  SECTION("--compat fuzzylite") { check_against_fuzzylite(exact.emulating(fuzzy::Integration::fuzzylite)); }
  SECTION("--compat octave: fuzzylite's values but where equal z merge") {
    // Octave's toolkit merges conclusions with the same z by the aggregation (max) before
    // averaging (docs/defuzzification.md). x = 0.35: (0.65, μ(0.65) = 0.7), (0.35, 7) and the Ramp
    // inverted at 0.7, z = 7, merge into (0.7, 7): (0.65·0.7 + 0.7·7) / 1.35. x = 0.65: (0.35, 0.7),
    // (0.65, 7), (0.7, 7): (0.35·0.7 + 0.7·7) / 1.05 = 4.9.
    check_against_fuzzylite(exact.emulating(fuzzy::Integration::octave),
                            {{0.34999999999999998, 5.355 / 1.35}, {0.65000000000000002, 4.9}});
  }
}

TEST_CASE("fll leniency: the default reading still refuses a triangle in a weighted output",
          "[fll][leniency]") {
  fuzzy::EngineSpec spec = fuzzy::read_fll_file(data_path(wild + ".fll"));
  spec.outputs[0].weighted_terms = fuzzy::WeightedTerms::invert;
  CHECK_THROWS_WITH(fuzzy::Engine(spec), Catch::Contains("term 'mid' is a triangle"));
}

TEST_CASE("fll leniency: .fll writes the reading back; the other formats refuse it", "[fll][leniency]") {
  const fuzzy::EngineSpec spec = fuzzy::read_fll_file(data_path(wild + ".fll"));
  const std::string text = fuzzy::write_fll(spec);
  CHECK(text.find("defuzzifier: WeightedAverage TakagiSugeno") != std::string::npos);
  const fuzzy::EngineSpec back = fuzzy::read_fll(text, "back.fll");
  for (std::size_t j = 0; j < 3; ++j) CHECK(back.outputs[j].weighted_terms == spec.outputs[j].weighted_terms);
  check_against_fuzzylite(fuzzy::Engine(back));

  const std::string why = "as fuzzylite 6.0 does (z = μ(w) at the rule's degree)";
  CHECK_THROWS_WITH(fuzzy::write_fis(spec), Catch::Contains("cannot write a .fis: output 'y'") &&
                                                Catch::Contains(why) && Catch::Contains("a .fis cannot express"));
  CHECK_THROWS_WITH(fuzzy::write_fcl(spec), Catch::Contains("cannot write FCL: output 'y'") && Catch::Contains(why));
  CHECK_THROWS_WITH(fuzzy::write_ini(spec), Catch::Contains("cannot write INI") && Catch::Contains(why));
  CHECK_THROWS_WITH(fuzzy::write_json(spec), Catch::Contains("cannot write JSON") && Catch::Contains(why));
  CHECK_THROWS_WITH(fuzzy::write_xml(spec), Catch::Contains("cannot write XML") && Catch::Contains(why));
  fuzzy::EngineSpec only_t = spec;
  only_t.outputs[0].weighted_terms = only_t.outputs[1].weighted_terms = fuzzy::WeightedTerms::invert;
  CHECK_THROWS_WITH(fuzzy::write_fis(only_t), Catch::Contains("output 'yt' reads its terms as fuzzylite"));
}
