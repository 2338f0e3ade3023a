// Hedges against fuzzylite 6.0 (tests/data/norms_hedges_fuzzylite.csv, made by
// tests/data/generate/fl_reference.cpp) and against their defining properties.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <set>
#include <string>

#include "csv_reader.hpp"
#include "fuzzy/hedge.hpp"

using fuzzytrack::test::data_path;
using fuzzytrack::test::read_csv;

namespace {
constexpr double kTolerance = 1e-15;
constexpr std::array kHedges{fuzzy::Hedge::not_,      fuzzy::Hedge::very,   fuzzy::Hedge::somewhat,
                             fuzzy::Hedge::extremely, fuzzy::Hedge::seldom, fuzzy::Hedge::any};
}  // namespace

TEST_CASE("hedges agree with fuzzylite 6.0", "[fuzzy][hedge]") {
  const auto table = read_csv(data_path("norms_hedges_fuzzylite.csv"));
  std::set<std::string> seen;
  for (const auto& row : table.rows) {
    if (table.text(row, "kind") != "hedge") continue;
    const std::string& word = table.text(row, "name");
    const double mu = table.number(row, "a");
    const double expected = table.number(row, "value");
    INFO(table.where(row) << ": " << word << "(" << mu << "), fuzzylite " << expected);
    fuzzy::Hedge h{};
    REQUIRE(fuzzy::parse_hedge(word, h));
    CHECK(fuzzy::name(h) == word);
    CHECK(std::abs(fuzzy::apply(h, mu) - expected) <= kTolerance);
    seen.insert(word);
  }
  CHECK(seen == std::set<std::string>{"not", "very", "somewhat", "extremely", "seldom", "any"});
}

TEST_CASE("hedge keywords", "[fuzzy][hedge]") {
  fuzzy::Hedge h = fuzzy::Hedge::very;
  CHECK(fuzzy::parse_hedge("not", h));
  CHECK(h == fuzzy::Hedge::not_);
  CHECK(fuzzy::name(fuzzy::Hedge::not_) == "not");
  CHECK_FALSE(fuzzy::parse_hedge("rather", h));
  CHECK_FALSE(fuzzy::parse_hedge("", h));
  CHECK_FALSE(fuzzy::parse_hedge("PS", h));
}

TEST_CASE("hedge properties", "[fuzzy][hedge]") {
  for (int i = 0; i <= 40; ++i) {
    const double mu = i / 40.0;
    INFO("mu = " << mu);
    using fuzzy::apply;
    using H = fuzzy::Hedge;
    CHECK(std::abs(apply(H::not_, apply(H::not_, mu)) - mu) <= kTolerance);
    CHECK(apply(H::very, mu) <= mu + kTolerance);  // concentration
    CHECK(apply(H::somewhat, mu) >= mu - kTolerance);  // dilation
    CHECK(std::abs(apply(H::very, apply(H::somewhat, mu)) - mu) <= kTolerance);
    // extremely and seldom are inverse S-curves of each other
    CHECK(std::abs(apply(H::extremely, apply(H::seldom, mu)) - mu) <= 1e-14);
    CHECK(std::abs(apply(H::seldom, apply(H::extremely, mu)) - mu) <= 1e-14);
    CHECK(apply(H::any, mu) == 1.0);
    for (const H h : kHedges) {
      const double v = apply(h, mu);
      CHECK(v >= 0.0);
      CHECK(v <= 1.0);
    }
  }
  // fixed points and the middle of the S-curves
  for (const auto h : {fuzzy::Hedge::very, fuzzy::Hedge::somewhat, fuzzy::Hedge::extremely,
                       fuzzy::Hedge::seldom}) {
    CHECK(fuzzy::apply(h, 0.0) == 0.0);
    CHECK(fuzzy::apply(h, 1.0) == 1.0);
  }
  CHECK(fuzzy::apply(fuzzy::Hedge::extremely, 0.5) == 0.5);
  CHECK(fuzzy::apply(fuzzy::Hedge::seldom, 0.5) == 0.5);
}
