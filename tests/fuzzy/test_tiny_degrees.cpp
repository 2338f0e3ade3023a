// Every defuzzifier at tiny firing degrees (docs/defuzzification.md, "Tiny degrees"): one input
// whose term gives the degree h exactly (μ(x) = x on [0, 1]), output triangles clipped or scaled
// at h, checked against closed forms for h = 1, 1e-8, 1e-14, 1e-18, 1e-100, 1e-300 and the
// smallest normal double. For a triangle [0 1 2] clipped at h the set is symmetric about 1 (centroid,
// bisector and mean of maximum 1) and its plateau is [h, 2 - h] (smallest and largest of maximum);
// scaled by h its only maximiser is 1.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fis.hpp"

namespace {

const std::vector<double> degrees{1.0, 1e-8, 1e-14, 1e-18, 1e-100, 1e-300,
                                  std::numeric_limits<double>::min()};

/// A MATLAB .fis: input x on [0, 1] with the term r = trimf [0 1 2] (μ(x) = x there), output y on
/// [0, 5] with `terms`, one rule per output term "if x is r then y is term_k".
std::string fis(const std::string& type, const std::string& imp, const std::string& defuzz,
                const std::vector<std::string>& terms) {
  std::string s = "[System]\nName='tiny'\nType='" + type + "'\nVersion=2.0\nNumInputs=1\nNumOutputs=1\nNumRules=" +
                  std::to_string(terms.size()) + "\nAndMethod='min'\nOrMethod='max'\nImpMethod='" + imp +
                  "'\nAggMethod='max'\nDefuzzMethod='" + defuzz + "'\n\n[Input1]\nName='x'\nRange=[0 1]\n"
                  "NumMFs=1\nMF1='r':'trimf',[0 1 2]\n\n[Output1]\nName='y'\nRange=[0 5]\nNumMFs=" +
                  std::to_string(terms.size()) + "\n";
  for (std::size_t k = 0; k < terms.size(); ++k) s += "MF" + std::to_string(k + 1) + "=" + terms[k] + "\n";
  s += "\n[Rules]\n";
  for (std::size_t k = 0; k < terms.size(); ++k) s += "1, " + std::to_string(k + 1) + " (1) : 1\n";
  return s;
}

double eval(const std::string& text, double h) {
  const fuzzy::Engine engine(fuzzy::read_fis(text, "tiny.fis"));
  fuzzy::Workspace ws = engine.make_workspace();
  const std::vector<double> in{h};
  std::vector<double> out(1);
  engine.evaluate(in, out, ws);
  return out[0];
}

bool close(double got, double want) { return std::fabs(got - want) <= 1e-12 * std::max(std::fabs(want), 1e-300); }

}  // namespace

TEST_CASE("one triangle [0 1 2] on [0, 5] clipped at any positive degree", "[tiny]") {
  const std::vector<std::string> tri{"'t':'trimf',[0 1 2]"};
  for (const double h : degrees) {
    INFO("h = " << h);
    CHECK(close(eval(fis("mamdani", "min", "centroid", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "min", "bisector", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "min", "mom", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "min", "som", tri), h), h));
    CHECK(close(eval(fis("mamdani", "min", "lom", tri), h), 2.0 - h));
  }
}

TEST_CASE("one triangle [0 1 2] on [0, 5] scaled by any positive degree", "[tiny]") {
  const std::vector<std::string> tri{"'t':'trimf',[0 1 2]"};
  for (const double h : degrees) {
    INFO("h = " << h);
    CHECK(close(eval(fis("mamdani", "prod", "centroid", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "prod", "bisector", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "prod", "mom", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "prod", "som", tri), h), 1.0));
    CHECK(close(eval(fis("mamdani", "prod", "lom", tri), h), 1.0));
  }
}

TEST_CASE("two overlapping triangles [0 1 2] and [1 2 3] at the same tiny degree", "[tiny]") {
  // Symmetric about 1.5. Clipped at h the maximising set is [h, 3 - h]; scaled, the two peaks 1 and 2.
  const std::vector<std::string> two{"'a':'trimf',[0 1 2]", "'b':'trimf',[1 2 3]"};
  for (const double h : degrees) {
    INFO("h = " << h);
    for (const std::string imp : {"min", "prod"}) {
      INFO(imp);
      CHECK(close(eval(fis("mamdani", imp, "centroid", two), h), 1.5));
      CHECK(close(eval(fis("mamdani", imp, "bisector", two), h), 1.5));
      CHECK(close(eval(fis("mamdani", imp, "mom", two), h), 1.5));
    }
    CHECK(close(eval(fis("mamdani", "min", "som", two), h), h));
    CHECK(close(eval(fis("mamdani", "min", "lom", two), h), 3.0 - h));
    CHECK(close(eval(fis("mamdani", "prod", "som", two), h), 1.0));
    CHECK(close(eval(fis("mamdani", "prod", "lom", two), h), 2.0));
  }
}

TEST_CASE("a gaussian output (adaptive integration) clipped at any positive degree", "[tiny]") {
  // gaussmf [0.5 2.5] on [0, 5]: symmetric about 2.5; clipped at h its plateau is
  // 2.5 ± 0.5·sqrt(-2 ln h), scaled its only maximiser is 2.5.
  const std::vector<std::string> g{"'g':'gaussmf',[0.5 2.5]"};
  for (const double h : degrees) {
    INFO("h = " << h);
    for (const std::string imp : {"min", "prod"}) {
      INFO(imp);
      CHECK(close(eval(fis("mamdani", imp, "centroid", g), h), 2.5));
      CHECK(close(eval(fis("mamdani", imp, "bisector", g), h), 2.5));
      CHECK(close(eval(fis("mamdani", imp, "mom", g), h), 2.5));
    }
    CHECK(close(eval(fis("mamdani", "prod", "som", g), h), 2.5));
    CHECK(close(eval(fis("mamdani", "prod", "lom", g), h), 2.5));
    const double half = std::min(2.5, 0.5 * std::sqrt(-2.0 * std::log(h)));
    CHECK(std::fabs(eval(fis("mamdani", "min", "som", g), h) - (2.5 - half)) <= 1e-9);
    CHECK(std::fabs(eval(fis("mamdani", "min", "lom", g), h) - (2.5 + half)) <= 1e-9);
  }
}

TEST_CASE("weighted average and sum at any positive degree", "[tiny]") {
  const std::vector<std::string> c{"'c':'constant',[1.5]"};
  for (const double h : degrees) {
    INFO("h = " << h);
    CHECK(close(eval(fis("sugeno", "prod", "wtaver", c), h), 1.5));
    CHECK(close(eval(fis("sugeno", "prod", "wtsum", c), h), 1.5 * h));
  }
}

TEST_CASE("a gaussian input deep in its tail (degrees down to 5e-32) against Octave's evalfis", "[tiny]") {
  // tests/data/tiny/deep_tail.fis: output triangle [1 1.5 2] on [0, 5], clipped at
  // h = exp(-x²/2). Octave's centroid and mean of maximum are 1.5 at every degree; its bisector
  // (an index, a bug of the toolkit) and its sampled smallest/largest of maximum (1.05, 1.95 on
  // 101 samples) are replaced by the closed forms 1.5, 1 + h/2 and 2 - h/2.
  const std::string data = FUZZYTRACK_DATA_DIR;
  const fuzzy::EngineSpec base = fuzzy::read_fis_file(data + "/tiny/deep_tail.fis");
  std::ifstream csv(data + "/tiny/deep_tail_octave.csv");
  REQUIRE(csv);
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string method, x_text, h_text, y_text;
    std::getline(row, method, ',');
    std::getline(row, x_text, ',');
    std::getline(row, h_text, ',');
    std::getline(row, y_text, ',');
    const double x = std::stod(x_text), h = std::stod(h_text), octave = std::stod(y_text);
    fuzzy::EngineSpec spec = base;
    spec.outputs[0].defuzzifier = fuzzy::parse_defuzzifier(method);
    const fuzzy::Engine engine(spec);
    const double got = engine.evaluate({{"distance", x}}).at("speed");
    INFO(method << " at x = " << x << " (degree " << h << ")");
    if (method == "centroid" || method == "mom") CHECK(std::fabs(got - octave) <= 1e-9);
    if (method == "bisector") CHECK(close(got, 1.5));
    if (method == "som") CHECK(close(got, 1.0 + 0.5 * h));
    if (method == "lom") CHECK(close(got, 2.0 - 0.5 * h));
    ++rows;
  }
  CHECK(rows == 70);
}
