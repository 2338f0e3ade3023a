// What a .fis means where MATLAB's documentation and Octave's toolkit differ (docs/formats-fis.md,
// "Semantics chosen by the reader"): by default MATLAB's reading, checked against its documented
// formulas (closed forms below); under ReadOptions::compat "octave" the toolkit's, checked against
// its readfis + evalfis (tests/data/fis_readings/octave.csv, generate/octave_fis_readings.m). The
// files are tests/data/fis_readings/*.fis, one per construct.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fis.hpp"

namespace {

const std::string dir = std::string(FUZZYTRACK_SOURCE_DIR) + "/tests/data/fis_readings/";
const double nan = std::numeric_limits<double>::quiet_NaN();

fuzzy::EngineSpec read(const std::string& file, const std::string& compat = "") {
  return fuzzy::read_fis_file(dir + file + ".fis", fuzzy::ReadOptions{compat, ""});
}

/// evaluate() at x: the status and the output.
std::pair<fuzzy::Status, double> at(const fuzzy::Engine& engine, double x) {
  fuzzy::Workspace ws = engine.make_workspace();
  double y = 0.0;
  const double in[1] = {x};
  const fuzzy::Status s = engine.evaluate(in, std::span<double>(&y, 1), ws);
  return {s, y};
}

void check_value(double got, double want, double tol) {
  if (std::isnan(want)) {
    CHECK(std::isnan(got));
  } else {
    CHECK(std::fabs(got - want) <= tol * std::max(1.0, std::fabs(want)));
  }
}

/// Octave's rows for `file`: (x, y), y = NaN for NaN; "error" rows have error = true.
struct Row {
  double x, y;
  bool error;
};
std::vector<Row> octave_rows(const std::string& file) {
  std::ifstream in(dir + "octave.csv");
  std::string line;
  std::vector<Row> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, x, y;
    std::getline(ss, name, ',');
    std::getline(ss, x, ',');
    std::getline(ss, y, ',');
    if (name != file) continue;
    out.push_back(Row{std::strtod(x.c_str(), nullptr), y == "NaN" ? nan : std::strtod(y.c_str(), nullptr), y == "error"});
  }
  return out;
}

/// The default (MATLAB) reading of `file` at each (x, closed-form y).
void check_matlab(const std::string& file, const std::vector<std::pair<double, double>>& points) {
  const fuzzy::Engine engine(read(file));
  for (const auto& [x, y] : points) {
    INFO(file << " at x = " << x);
    const auto [status, got] = at(engine, x);
    CHECK(status == fuzzy::Status::ok);
    check_value(got, y, 1e-12);
  }
}

/// The --compat octave reading of `file`, computed as the toolkit (Integration::octave), against
/// its `rows` rows of octave.csv: an "error" row is Status::out_of_range with NaN.
void check_octave(const std::string& file, std::size_t rows, double tol) {
  const fuzzy::Engine engine = fuzzy::Engine(read(file, "octave")).emulating(fuzzy::Integration::octave);
  const std::vector<Row> want = octave_rows(file);
  REQUIRE(want.size() == rows);
  for (const Row& r : want) {
    INFO(file << " at x = " << r.x);
    const auto [status, got] = at(engine, r.x);
    CHECK(status == (r.error ? fuzzy::Status::out_of_range : fuzzy::Status::ok));
    check_value(got, r.error ? nan : r.y, tol);
  }
}

bool has_note(const fuzzy::EngineSpec& spec, const std::string& part) {
  return std::any_of(spec.notes.begin(), spec.notes.end(),
                     [&](const fuzzy::ReadingNote& n) { return n.message.find(part) != std::string::npos; });
}

}  // namespace

TEST_CASE("fis readings: MATLAB's by default, each field", "[fis][fis_readings]") {
  const fuzzy::EngineSpec s = read("sugeno_same_value");
  CHECK(s.sugeno == fuzzy::SugenoSemantics::rules);
  CHECK(s.conclusion_hedges == fuzzy::ConclusionHedges::reshape);
  CHECK(s.out_of_range == fuzzy::OutOfRange::extrapolate);
  CHECK_FALSE(s.outputs[0].default_value.has_value());  // the midpoint of the range
  for (const std::string compat : {"jfuzzylogic", "exact"}) CHECK(read("sugeno_same_value", compat) == s);
  const fuzzy::EngineSpec o = read("sugeno_same_value", "octave");
  CHECK(o.sugeno == fuzzy::SugenoSemantics::locations);
  CHECK(o.conclusion_hedges == fuzzy::ConclusionHedges::reshape);
  CHECK(o.out_of_range == fuzzy::OutOfRange::error);
  REQUIRE(o.outputs[0].default_value.has_value());
  CHECK(std::isnan(*o.outputs[0].default_value));
  // fuzzylite's FisImporter: rules averaged, hedges on the degree, inputs evaluated where they are,
  // NaN when no rule fires.
  const fuzzy::EngineSpec f = read("sugeno_same_value", "fuzzylite");
  CHECK(f.sugeno == fuzzy::SugenoSemantics::rules);
  CHECK(f.conclusion_hedges == fuzzy::ConclusionHedges::degree);
  CHECK(f.out_of_range == fuzzy::OutOfRange::extrapolate);
  REQUIRE(f.outputs[0].default_value.has_value());
  CHECK(std::isnan(*f.outputs[0].default_value));
}

TEST_CASE("fis readings: two Sugeno rules concluding the same constant", "[fis][fis_readings]") {
  // lo(x) = 1 - x/10, hi(x) = x/10 on [0, 10]; rules lo -> 10, hi -> 10, hi -> 90.
  // MATLAB (every rule's (w, z) averaged): y = (10 lo + 10 hi + 90 hi) / (lo + 2 hi)
  //   = (10 + 9x) / (1 + x/10): x = 0: 10, 2: 28/1.2, 5: 55/1.5, 8: 82/1.8, 10: 50.
  check_matlab("sugeno_same_value", {{0, 10.0}, {2, 28.0 / 1.2}, {5, 55.0 / 1.5}, {8, 82.0 / 1.8}, {10, 50.0}});
  // Octave: the two at 10 merged by max first: (10 max(lo, hi) + 90 hi) / (max(lo, hi) + hi).
  check_octave("sugeno_same_value", 5, 1e-12);
  // The readings differ at x = 2 (23.33 and 26): the default reading says so, the octave one not.
  CHECK(has_note(read("sugeno_same_value"), "rules 1 and 2 conclude the same value of output 'z'"));
  CHECK_FALSE(has_note(read("sugeno_same_value", "octave"), "conclude the same value"));
  // AggMethod = sum: merging by a sum changes nothing, no note.
  CHECK_FALSE(has_note(read("out_of_range"), "conclude the same value"));
}

TEST_CASE("fis readings: no rule fires", "[fis][fis_readings]") {
  // low = trimf [-5 0 5], high = trimf [8 10 12]; low -> two = trimf [0 2 4], high -> eight =
  // trimf [6 8 10] on [0, 10]. A clipped symmetric triangle's centroid is its peak: 2 for x < 5,
  // 8 for x > 8. For 5 <= x <= 8 no rule fires: MATLAB's evalfis returns the midpoint of the
  // output range, (0 + 10) / 2 = 5 (evalfisOptions, "no rules fire"); Octave's toolkit NaN.
  check_matlab("mamdani_no_rule", {{0, 2.0}, {2.5, 2.0}, {5, 5.0}, {6, 5.0}, {8, 5.0}, {9, 8.0}, {10, 8.0}});
  check_octave("mamdani_no_rule", 7, 1e-9);
}

TEST_CASE("fis readings: an input outside its range", "[fis][fis_readings]") {
  // lo = trimf [-20 0 20], hi = trimf [-10 10 30] on the range [0, 10]; lo -> 0, hi -> 100.
  // MATLAB evaluates the membership functions where the input is (evalfisOptions: out-of-range
  // inputs only warn): y = 100 hi / (lo + hi). x = -4: lo 0.8, hi 0.3: 300/11; x = 12: lo 0.4,
  // hi 0.9: 900/13 (a clamped x = 10 would give 200/3). x = 30: lo 0, hi 0, no rule fires: the
  // midpoint of the output range, 50, for a Sugeno output too.
  check_matlab("out_of_range", {{-4, 300.0 / 11.0}, {0, 100.0 / 3.0}, {5, 50.0}, {10, 200.0 / 3.0},
                                {12, 900.0 / 13.0}, {30, 50.0}});
  // Octave's evalfis stops with an error outside the range: Status::out_of_range, NaN.
  check_octave("out_of_range", 5, 1e-12);
}

TEST_CASE("fis readings: write_fis keeps either reading", "[fis][fis_readings]") {
  for (const std::string file : {"sugeno_same_value", "mamdani_no_rule", "out_of_range"}) {
    for (const std::string compat : {"", "octave", "fuzzylite"}) {
      INFO(file << " read with compat '" << compat << "'");
      const fuzzy::EngineSpec spec = read(file, compat);
      const std::string text = fuzzy::write_fis(spec);
      // No fuzzylite key: Octave's readfis still reads the written file.
      CHECK(text.find("Default=") == std::string::npos);
      const fuzzy::EngineSpec back = fuzzy::read_fis(text, file + ".fis");
      CHECK(back.sugeno == spec.sugeno);
      CHECK(back.conclusion_hedges == spec.conclusion_hedges);
      CHECK(back.out_of_range == spec.out_of_range);
      CHECK(back.outputs[0].default_value.has_value() == spec.outputs[0].default_value.has_value());
      const fuzzy::Engine a(spec), b(back);
      for (const double x : {-4.0, 0.0, 2.0, 6.0, 9.0, 12.0}) {
        const auto [sa, ya] = at(a, x);
        const auto [sb, yb] = at(b, x);
        CHECK(sa == sb);
        CHECK((std::isnan(ya) ? std::isnan(yb) : ya == yb));
      }
    }
  }
}
