// Membership functions against values computed by other programs (tests/data/README.md):
// fuzzylite 6.0 for every long name, Octave's fuzzy-logic-toolkit for the MATLAB aliases (in
// MATLAB's parameter order), the definition for the singleton; and make_membership's validation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "csv_reader.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"

using fuzzytrack::test::data_path;
using fuzzytrack::test::read_csv;

namespace {

constexpr double kTolerance = 1e-12;

// Every row of a membership table: make_membership(type, params), then membership(mf, x).
// Returns the type names seen.
std::set<std::string> check_table(const std::string& file, std::size_t min_rows) {
  const auto table = read_csv(data_path(file));
  REQUIRE(table.rows.size() >= min_rows);
  std::set<std::string> types;
  for (const auto& row : table.rows) {
    const std::string& type = table.text(row, "type");
    const std::vector<double> params = table.numbers(row, "params");
    const double x = table.number(row, "x");
    const double expected = table.number(row, "mu");
    types.insert(type);
    INFO(table.where(row) << ": " << table.text(row, "source") << " " << type << " ["
                          << table.text(row, "params") << "] at x = " << table.text(row, "x"));
    try {
      const fuzzy::Membership mf = fuzzy::make_membership(type, params);
      const double mu = fuzzy::membership(mf, x);
      INFO("expected " << expected << ", got " << mu);
      CHECK(std::abs(mu - expected) <= kTolerance);
    } catch (const fuzzy::Error& e) {
      FAIL_CHECK("make_membership threw: " << e.what());
    }
  }
  return types;
}

fuzzy::Membership make(std::string_view type, std::vector<double> params) {
  return fuzzy::make_membership(type, params);
}

}  // namespace

TEST_CASE("every membership function agrees with fuzzylite 6.0", "[fuzzy][membership]") {
  const auto types = check_table("membership_fuzzylite.csv", 900);
  // every long name but singleton (fuzzylite has no singleton membership function)
  const std::set<std::string> long_names{"triangle", "trapezoid", "rectangle", "gaussian", "gaussian2",
                                         "bell",     "sigmoid",   "dsigmoid",  "psigmoid", "sshape",
                                         "zshape",   "pishape",   "ramp",      "cosine",   "concave",
                                         "spike",    "binary",    "points"};
  CHECK(types == long_names);
}

TEST_CASE("the MATLAB aliases agree with Octave's fuzzy-logic-toolkit", "[fuzzy][membership]") {
  const auto types = check_table("membership_octave.csv", 500);
  const std::set<std::string> aliases{"trimf", "trapmf", "gaussmf", "gauss2mf", "gbellmf", "sigmf",
                                      "dsigmf", "psigmf", "smf",    "zmf",      "pimf"};
  CHECK(types == aliases);
}

TEST_CASE("singleton: 1 at its value, 0 elsewhere", "[fuzzy][membership]") {
  const auto types = check_table("membership_closed_form.csv", 10);
  CHECK(types == std::set<std::string>{"singleton"});
}

TEST_CASE("every documented type name is accepted", "[fuzzy][membership]") {
  const auto names = fuzzy::membership_type_names();
  for (const char* n : {"triangle", "trapezoid", "rectangle", "gaussian", "gaussian2", "bell", "sigmoid",
                        "dsigmoid", "psigmoid", "sshape", "zshape", "pishape", "ramp", "cosine", "concave",
                        "spike", "binary", "points", "singleton", "trimf", "trapmf", "gaussmf", "gauss2mf",
                        "gbellmf", "sigmf", "dsigmf", "psigmf", "smf", "zmf", "pimf"}) {
    INFO(n);
    CHECK(std::find(names.begin(), names.end(), std::string(n)) != names.end());
  }
}

TEST_CASE("type names are case-insensitive", "[fuzzy][membership]") {
  // trimf [-1 0 1] at -0.5 is 0.5 by definition
  CHECK(fuzzy::membership(make("TriMF", {-1, 0, 1}), -0.5) == 0.5);
  CHECK(fuzzy::membership(make("TRIANGLE", {-1, 0, 1}), -0.5) == 0.5);
}

TEST_CASE("an alias takes MATLAB's parameter order, the long name ours", "[fuzzy][membership]") {
  // gaussmf: sigma mean; gaussian: mean sigma. exp(-(x-m)^2/(2 s^2)) with m = 1, s = 2 at x = 1 + 2:
  const double at_one_sigma = std::exp(-0.5);
  CHECK(std::abs(fuzzy::membership(make("gaussmf", {2, 1}), 3.0) - at_one_sigma) <= 1e-15);
  CHECK(std::abs(fuzzy::membership(make("gaussian", {1, 2}), 3.0) - at_one_sigma) <= 1e-15);
  // sigmf: slope inflection; sigmoid: inflection slope. 0.5 at the inflection.
  CHECK(std::abs(fuzzy::membership(make("sigmf", {4, 0.25}), 0.25) - 0.5) <= 1e-15);
  CHECK(std::abs(fuzzy::membership(make("sigmoid", {0.25, 4}), 0.25) - 0.5) <= 1e-15);
}

TEST_CASE("make_membership rejects bad parameters with fuzzy::Error", "[fuzzy][membership][errors]") {
  SECTION("wrong parameter count") {
    CHECK_THROWS_AS(make("triangle", {0, 1}), fuzzy::Error);
    CHECK_THROWS_AS(make("triangle", {0, 1, 2, 3}), fuzzy::Error);
    CHECK_THROWS_AS(make("trimf", {}), fuzzy::Error);
    CHECK_THROWS_AS(make("trapezoid", {0, 1, 2}), fuzzy::Error);
    CHECK_THROWS_AS(make("gaussian", {0, 1, 2}), fuzzy::Error);
    CHECK_THROWS_AS(make("gauss2mf", {1, 0, 1}), fuzzy::Error);
    CHECK_THROWS_AS(make("bell", {0, 1}), fuzzy::Error);
    CHECK_THROWS_AS(make("singleton", {}), fuzzy::Error);
    CHECK_THROWS_AS(make("points", {0, 0, 1}), fuzzy::Error);  // not x y pairs
  }
  SECTION("vertices out of order") {
    CHECK_THROWS_AS(make("triangle", {1, 0, 2}), fuzzy::Error);  // a > b
    CHECK_THROWS_AS(make("triangle", {0, 2, 1}), fuzzy::Error);  // b > c
    CHECK_THROWS_AS(make("trimf", {1, 0, 2}), fuzzy::Error);
    CHECK_THROWS_AS(make("triangle", {0, 0, 0}), fuzzy::Error);  // a == c
    CHECK_THROWS_AS(make("trapezoid", {0, 2, 1, 3}), fuzzy::Error);
    CHECK_THROWS_AS(make("points", {1, 0, 0, 1}), fuzzy::Error);  // x decreasing
  }
  SECTION("sigma <= 0") {
    CHECK_THROWS_AS(make("gaussian", {0, 0}), fuzzy::Error);
    CHECK_THROWS_AS(make("gaussian", {0, -1}), fuzzy::Error);
    CHECK_THROWS_AS(make("gaussmf", {0, 0.5}), fuzzy::Error);  // MATLAB order: sigma first
    CHECK_THROWS_AS(make("gaussian2", {0, 0, 1, 1}), fuzzy::Error);
    CHECK_THROWS_AS(make("gaussian2", {0, 1, 1, -1}), fuzzy::Error);
  }
  SECTION("other documented constraints") {
    CHECK_THROWS_AS(make("bell", {0, 0, 2}), fuzzy::Error);  // width 0
    CHECK_THROWS_AS(make("ramp", {1, 1}), fuzzy::Error);     // start == end
    CHECK_THROWS_AS(make("sshape", {1, 0}), fuzzy::Error);   // start > end
    CHECK_THROWS_AS(make("zmf", {1, 1}), fuzzy::Error);
    CHECK_THROWS_AS(make("points", {0, 0, 1, 1.5}), fuzzy::Error);  // y outside [0, 1]
  }
  SECTION("an unknown type name suggests the nearest known one") {
    CHECK_THROWS_AS(make("trianlge", {0, 1, 2}), fuzzy::Error);
    CHECK_THROWS_WITH(make("trianlge", {0, 1, 2}), Catch::Contains("did you mean 'triangle'"));
    CHECK_THROWS_WITH(make("gausmf", {1, 0}), Catch::Contains("did you mean 'gaussmf'"));
  }
}
