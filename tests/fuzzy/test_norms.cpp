// T-norms and s-norms against fuzzylite 6.0 (tests/data/norms_hedges_fuzzylite.csv, made by
// tests/data/generate/fl_reference.cpp) and against the defining properties of the operators.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "csv_reader.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/norms.hpp"

using fuzzytrack::test::data_path;
using fuzzytrack::test::read_csv;

namespace {

constexpr double kTolerance = 1e-15;
// For the algebraic properties: the formulas (fuzzylite's, documented in norms.hpp) lose a few ulps
// in places, e.g. the Hamacher sum (a + b - 2ab) / (1 - ab) gives 1 - 1.1e-15 at (0.9, 1), exactly as
// fuzzylite does (norms_hedges_fuzzylite.csv). Properties are checked to 1e-14.
constexpr double kRounding = 1e-14;

constexpr std::array kTNorms{fuzzy::TNorm::minimum,  fuzzy::TNorm::product,  fuzzy::TNorm::bounded_difference,
                             fuzzy::TNorm::drastic,  fuzzy::TNorm::einstein, fuzzy::TNorm::hamacher,
                             fuzzy::TNorm::nilpotent_minimum};
constexpr std::array kSNorms{fuzzy::SNorm::maximum,        fuzzy::SNorm::probabilistic_sum,
                             fuzzy::SNorm::bounded_sum,    fuzzy::SNorm::drastic,
                             fuzzy::SNorm::einstein,       fuzzy::SNorm::hamacher,
                             fuzzy::SNorm::nilpotent_maximum, fuzzy::SNorm::normalized_sum,
                             fuzzy::SNorm::unbounded_sum};

// 0, 0.05, ..., 1 and the reference grid's values.
std::vector<double> grid() {
  std::vector<double> g;
  for (int i = 0; i <= 20; ++i) g.push_back(i / 20.0);
  for (double v : {0.1, 0.25, 0.75, 0.9}) g.push_back(v);
  return g;
}

}  // namespace

TEST_CASE("t-norms and s-norms agree with fuzzylite 6.0", "[fuzzy][norms]") {
  const auto table = read_csv(data_path("norms_hedges_fuzzylite.csv"));
  std::set<std::string> tnorms, snorms;
  std::size_t rows = 0;
  for (const auto& row : table.rows) {
    const std::string& kind = table.text(row, "kind");
    if (kind == "hedge") continue;
    const std::string& name = table.text(row, "name");
    const double a = table.number(row, "a");
    const double b = table.number(row, "b");
    const double expected = table.number(row, "value");
    INFO(table.where(row) << ": " << kind << " " << name << "(" << a << ", " << b << "), fuzzylite "
                          << expected);
    ++rows;
    if (kind == "tnorm") {
      tnorms.insert(name);
      const fuzzy::TNorm t = fuzzy::parse_tnorm(name);
      CHECK(fuzzy::name(t) == name);
      CHECK(std::abs(fuzzy::apply(t, a, b) - expected) <= kTolerance);
    } else {
      REQUIRE(kind == "snorm");
      snorms.insert(name);
      const fuzzy::SNorm s = fuzzy::parse_snorm(name);
      CHECK(fuzzy::name(s) == name);
      CHECK(std::abs(fuzzy::apply(s, a, b) - expected) <= kTolerance);
    }
  }
  CHECK(rows == (7 + 9) * 49);
  CHECK(tnorms.size() == kTNorms.size());
  CHECK(snorms.size() == kSNorms.size());
}

TEST_CASE("t-norms: commutative, 1 is the identity, 0 absorbs, monotone, below min",
          "[fuzzy][norms]") {
  const auto g = grid();
  for (const fuzzy::TNorm t : kTNorms) {
    INFO("t-norm " << fuzzy::name(t));
    for (double a : g) {
      INFO("a = " << a);
      CHECK(std::abs(fuzzy::apply(t, a, 1.0) - a) <= kTolerance);
      CHECK(std::abs(fuzzy::apply(t, 1.0, a) - a) <= kTolerance);
      CHECK(std::abs(fuzzy::apply(t, a, 0.0) - 0.0) <= kTolerance);
      for (double b : g) {
        INFO("b = " << b);
        const double v = fuzzy::apply(t, a, b);
        CHECK(std::abs(v - fuzzy::apply(t, b, a)) <= kTolerance);
        CHECK(v <= std::min(a, b) + kRounding);
        CHECK(v >= -kRounding);
        for (double a2 : g) {
          if (a2 >= a) CHECK(fuzzy::apply(t, a2, b) >= v - kRounding);
        }
      }
    }
  }
}

TEST_CASE("s-norms: commutative, 0 is the identity, monotone, above max", "[fuzzy][norms]") {
  const auto g = grid();
  for (const fuzzy::SNorm s : kSNorms) {
    INFO("s-norm " << fuzzy::name(s));
    for (double a : g) {
      INFO("a = " << a);
      CHECK(std::abs(fuzzy::apply(s, a, 0.0) - a) <= kTolerance);
      CHECK(std::abs(fuzzy::apply(s, 0.0, a) - a) <= kTolerance);
      if (s != fuzzy::SNorm::unbounded_sum) {  // a + 1 by definition
        CHECK(std::abs(fuzzy::apply(s, a, 1.0) - 1.0) <= kRounding);
      }
      for (double b : g) {
        INFO("b = " << b);
        const double v = fuzzy::apply(s, a, b);
        CHECK(std::abs(v - fuzzy::apply(s, b, a)) <= kTolerance);
        CHECK(v >= std::max(a, b) - kRounding);
        if (s != fuzzy::SNorm::unbounded_sum) {
          CHECK(v <= 1.0 + kRounding);
        }
        for (double a2 : g) {
          if (a2 >= a) CHECK(fuzzy::apply(s, a2, b) >= v - kRounding);
        }
      }
    }
  }
}

TEST_CASE("norm names: aliases, and a suggestion for an unknown name", "[fuzzy][norms]") {
  CHECK(fuzzy::parse_tnorm("min") == fuzzy::TNorm::minimum);
  CHECK(fuzzy::parse_tnorm("prod") == fuzzy::TNorm::product);
  CHECK(fuzzy::parse_snorm("max") == fuzzy::SNorm::maximum);
  CHECK(fuzzy::parse_snorm("probor") == fuzzy::SNorm::probabilistic_sum);
  CHECK(fuzzy::parse_snorm("sum") == fuzzy::SNorm::unbounded_sum);
  CHECK(fuzzy::parse_snorm("bsum") == fuzzy::SNorm::bounded_sum);
  CHECK_THROWS_AS(fuzzy::parse_tnorm("minimun"), fuzzy::Error);
  CHECK_THROWS_WITH(fuzzy::parse_tnorm("minimun"), Catch::Contains("did you mean 'minimum'"));
  CHECK_THROWS_WITH(fuzzy::parse_snorm("maximun"), Catch::Contains("did you mean 'maximum'"));
}
