// The paper's engines (rules/paper/{kp,ki,kd,flc}.ini) on the 11x11 grid over [-1, 1]^2 and 200
// seeded random points (tests/data/paper_points.csv), against values computed by other programs
// (tests/data/README.md):
//   paper_exact.csv        exact rational computation (generate/paper_reference.py)
//   paper_fuzzylite100.csv fuzzylite 6.0, resolution 100 (generate/fl_reference.cpp)
//   paper_octave101.csv    Octave fuzzy-logic-toolkit evalfis, 101 points (generate/octave_paper.m)
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "csv_reader.hpp"
#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/membership.hpp"

using fuzzytrack::test::data_path;
using fuzzytrack::test::read_csv;
using fuzzytrack::test::source_path;

namespace {

constexpr std::size_t kPoints = 11 * 11 + 200;
constexpr double kExactTolerance = 1e-12;
constexpr double kPeerTolerance = 1e-9;

std::string ini(const std::string& engine) { return source_path("rules/paper/" + engine + ".ini"); }

struct Reference {
  double e, de, value;
  std::string where;
};
using Key = std::pair<std::string, std::string>;  // engine, defuzzifier
using References = std::map<Key, std::vector<Reference>>;

References load(const std::string& file) {
  const auto table = read_csv(data_path(file));
  References refs;
  for (const auto& row : table.rows)
    refs[{table.text(row, "engine"), table.text(row, "defuzzifier")}].push_back(
        {table.number(row, "e"), table.number(row, "de"), table.number(row, "value"), table.where(row)});
  return refs;
}

// The engine of rules/paper/NAME.ini with the output's defuzzifier replaced and the given
// integration mode (resolution 0 = that mode's default).
fuzzy::Engine build(const std::string& engine, const std::string& defuzzifier,
                    fuzzy::Integration mode = fuzzy::Integration::exact, int resolution = 0) {
  fuzzy::EngineSpec spec = fuzzy::read_engine_spec(ini(engine));
  REQUIRE(spec.outputs.size() == 1);
  spec.outputs[0].defuzzifier = fuzzy::parse_defuzzifier(defuzzifier);
  spec.integration = mode;
  spec.resolution = resolution;
  return fuzzy::Engine(std::move(spec));
}

// Evaluates every reference point and checks |output - reference| <= tolerance.
void check(const fuzzy::Engine& engine, const std::vector<Reference>& refs, double tolerance) {
  REQUIRE(refs.size() == kPoints);
  REQUIRE(engine.input_count() == 2);
  REQUIRE(engine.output_count() == 1);
  const std::size_t ie = engine.input_index("e");
  const std::size_t ide = engine.input_index("de");
  fuzzy::Workspace ws = engine.make_workspace();
  double in[2] = {0.0, 0.0};
  double out[1] = {0.0};
  for (const Reference& r : refs) {
    in[ie] = r.e;
    in[ide] = r.de;
    const fuzzy::Status status = engine.evaluate(in, out, ws);
    INFO(r.where << ": e = " << r.e << ", de = " << r.de << ": expected " << r.value << ", got "
                 << out[0] << " (difference " << out[0] - r.value << ")");
    CHECK(status == fuzzy::Status::ok);
    CHECK(std::abs(out[0] - r.value) <= tolerance);
  }
}

const std::vector<Reference>& group(const References& refs, const std::string& engine,
                                    const std::string& defuzzifier) {
  const auto it = refs.find({engine, defuzzifier});
  INFO(engine << " " << defuzzifier);
  REQUIRE(it != refs.end());
  return it->second;
}

double evaluate(const fuzzy::Engine& engine, double e, double de) {
  const std::map<std::string, double> out = engine.evaluate({{"e", e}, {"de", de}});
  REQUIRE(out.size() == 1);
  return out.begin()->second;
}

}  // namespace

TEST_CASE("paper engines: closed forms", "[fuzzy][paper][closed_form]") {
  const fuzzy::Engine kp = fuzzy::load_engine(ini("kp"));
  const fuzzy::Engine ki = fuzzy::load_engine(ini("ki"));
  const fuzzy::Engine kd = fuzzy::load_engine(ini("kd"));
  // Only rule (Z, Z) fires at (0, 0): the full middle triangle, centroid at its peak.
  CHECK(std::abs(evaluate(kp, 0, 0) - 2.0 / 3.0) <= 1e-15);
  CHECK(std::abs(evaluate(ki, 0, 0) - 0.5) <= 1e-15);
  CHECK(std::abs(evaluate(kd, 0, 0) - 0.5) <= 1e-15);
  // Only (NB, NB) fires at (-1, -1): ZE truncated at 0, a right triangle of base w: centroid w/3.
  CHECK(std::abs(evaluate(kp, -1, -1) - 1.0 / 9.0) <= 1e-15);
  CHECK(std::abs(evaluate(ki, -1, -1) - 1.0 / 6.0) <= 1e-15);
}

TEST_CASE("paper engines: exact centroid", "[fuzzy][paper][exact]") {
  const References refs = load("paper_exact.csv");
  for (const std::string name : {"kp", "ki", "kd", "flc"}) {
    INFO("engine " << name);
    const fuzzy::Engine engine = fuzzy::load_engine(ini(name));  // as shipped: centroid, exact
    CHECK(engine.spec().integration == fuzzy::Integration::exact);
    CHECK(engine.spec().outputs.at(0).defuzzifier == fuzzy::Defuzzifier::centroid);
    check(engine, group(refs, name, "centroid"), kExactTolerance);
  }
}

TEST_CASE("paper engines: exact bisector, mean, smallest and largest of maximum (K_P)",
          "[fuzzy][paper][exact][defuzzifier]") {
  const References refs = load("paper_exact.csv");
  for (const std::string d : {"bisector", "mom", "som", "lom"}) {
    INFO("kp " << d);
    check(build("kp", d), group(refs, "kp", d), kExactTolerance);
  }
}

TEST_CASE("paper engines: fuzzylite-compatible centroid against fuzzylite 6.0 at resolution 100",
          "[fuzzy][paper][compat][fuzzylite]") {
  const References refs = load("paper_fuzzylite100.csv");
  for (const std::string name : {"kp", "ki", "kd", "flc"}) {
    INFO("engine " << name);
    const fuzzy::Engine engine = fuzzy::load_engine(ini(name)).with_integration(fuzzy::Integration::fuzzylite, 100);
    check(engine, group(refs, name, "centroid"), kPeerTolerance);
  }
  // resolution 0 is the mode's default, 100
  check(build("kp", "centroid", fuzzy::Integration::fuzzylite, 0), group(refs, "kp", "centroid"),
        kPeerTolerance);
}

TEST_CASE("paper engines: fuzzylite-compatible bisector and maxima against fuzzylite 6.0 (K_P)",
          "[fuzzy][paper][compat][fuzzylite][defuzzifier]") {
  const References refs = load("paper_fuzzylite100.csv");
  for (const std::string d : {"bisector", "mom", "som", "lom"}) {
    INFO("kp " << d);
    check(build("kp", d, fuzzy::Integration::fuzzylite, 100), group(refs, "kp", d), kPeerTolerance);
  }
}

TEST_CASE("paper engines: Octave-compatible centroid against the fuzzy-logic-toolkit at 101 points",
          "[fuzzy][paper][compat][octave]") {
  const References refs = load("paper_octave101.csv");
  for (const std::string name : {"kp", "ki", "kd", "flc"}) {
    INFO("engine " << name);
    const fuzzy::Engine engine = fuzzy::load_engine(ini(name)).with_integration(fuzzy::Integration::octave, 101);
    check(engine, group(refs, name, "centroid"), kPeerTolerance);
  }
  // resolution 0 is the mode's default, 101
  check(build("kp", "centroid", fuzzy::Integration::octave, 0), group(refs, "kp", "centroid"),
        kPeerTolerance);
}

TEST_CASE("paper engines: Octave-compatible maxima against the fuzzy-logic-toolkit (K_P)",
          "[fuzzy][paper][compat][octave][defuzzifier]") {
  const References refs = load("paper_octave101.csv");
  for (const std::string d : {"mom", "som", "lom"}) {
    INFO("kp " << d);
    check(build("kp", d, fuzzy::Integration::octave, 101), group(refs, "kp", d), kPeerTolerance);
  }
}

// The reference data was generated from rules/paper: if those files change, it must be regenerated
// (tests/data/README.md). This catches stale data: the peers' engine files must carry the same terms.
TEST_CASE("paper reference data matches rules/paper", "[fuzzy][paper][data]") {
  for (const std::string name : {"kp", "ki", "kd", "flc"}) {
    INFO("engine " << name);
    const fuzzy::EngineSpec spec = fuzzy::read_engine_spec(ini(name));
    // the variables' terms as "variable term a b c", from the spec and from each peer file
    std::multiset<std::string> from_spec, from_fll, from_fis;
    auto fmt = [](const std::string& var, const std::string& term, const std::vector<double>& p) {
      std::ostringstream s;
      s.precision(17);
      s << var << " " << term;
      for (double v : p) s << " " << v;
      return s.str();
    };
    for (const auto& v : spec.inputs)
      for (const auto& t : v.terms) from_spec.insert(fmt(v.name, t.name, fuzzy::parameters(t.mf)));
    for (const auto& v : spec.outputs)
      for (const auto& t : v.terms) from_spec.insert(fmt(v.name, t.name, fuzzy::parameters(t.mf)));

    std::ifstream fll(data_path("engines/" + name + ".fll"));
    REQUIRE(fll);
    std::string line, var;
    while (std::getline(fll, line)) {
      std::istringstream in(line);
      std::string key;
      in >> key;
      if (key == "InputVariable:" || key == "OutputVariable:") in >> var;
      if (key != "term:") continue;
      std::string term, type;
      std::vector<double> p(3);
      in >> term >> type >> p[0] >> p[1] >> p[2];
      CHECK(type == "Triangle");
      from_fll.insert(fmt(var, term, p));
    }
    std::ifstream fis(data_path("engines/" + name + ".fis"));
    REQUIRE(fis);
    while (std::getline(fis, line)) {
      if (line.rfind("Name='", 0) == 0) var = line.substr(6, line.size() - 7);
      if (line.rfind("MF", 0) != 0) continue;
      const auto q1 = line.find('\''), q2 = line.find('\'', q1 + 1), lb = line.find('['), rb = line.find(']');
      REQUIRE(rb != std::string::npos);
      CHECK(line.find("'trimf'") != std::string::npos);
      std::istringstream in(line.substr(lb + 1, rb - lb - 1));
      std::vector<double> p(3);
      in >> p[0] >> p[1] >> p[2];
      from_fis.insert(fmt(var, line.substr(q1 + 1, q2 - q1 - 1), p));
    }
    CHECK(from_fll == from_spec);
    CHECK(from_fis == from_spec);
  }

  // every file covers exactly the points of paper_points.csv
  const auto points = read_csv(data_path("paper_points.csv"));
  REQUIRE(points.rows.size() == kPoints);
  std::set<std::pair<double, double>> expected;
  for (const auto& row : points.rows) expected.insert({points.number(row, "e"), points.number(row, "de")});
  REQUIRE(expected.size() == kPoints);
  for (const std::string file : {"paper_exact.csv", "paper_fuzzylite100.csv", "paper_fuzzylite1e6.csv",
                                 "paper_octave101.csv"}) {
    for (const auto& [key, refs] : load(file)) {
      INFO(file << ": " << key.first << " " << key.second);
      std::set<std::pair<double, double>> got;
      for (const Reference& r : refs) got.insert({r.e, r.de});
      CHECK(got == expected);
      CHECK(refs.size() == kPoints);
    }
  }
}
