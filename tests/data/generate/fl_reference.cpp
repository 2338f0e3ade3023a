// Reference values computed by fuzzylite 6.0 (libfuzzylite-dev), for tests/data/.
//
// Build (Debian 12: apt-get install libfuzzylite-dev):
//   g++ -std=c++17 -O2 -o fl_reference fl_reference.cpp -lfuzzylite
// Use:
//   fl_reference membership CASES.csv          CASES: type,params,x (our long names and order)
//   fl_reference operators                     t-norms, s-norms and hedges on a grid
//   fl_reference engines POINTS.csv RESOLUTION ENGINE.fll=DEFUZZIFIER,... ...
//                                              POINTS: e,de; DEFUZZIFIER: centroid bisector mom som lom
// Output is CSV on stdout, every number printed with %.17g (reads back to the same double).
//
// Nothing here computes a value itself: each value is fuzzylite's. This program only maps our type
// names, parameter orders and enum names onto fuzzylite's classes (the mapping is the point of the
// file, so it is written out explicitly below).
#include <fl/Headers.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  for (const std::string& w : split(s, ' '))
    if (!w.empty()) out.push_back(std::strtod(w.c_str(), nullptr));
  return out;
}

[[noreturn]] void die(const std::string& m) {
  std::fprintf(stderr, "fl_reference: %s\n", m.c_str());
  std::exit(1);
}

// Our long type name and parameters (our order) -> the fuzzylite term.
std::unique_ptr<fl::Term> make_term(const std::string& t, const std::vector<double>& p) {
  auto need = [&](std::size_t n) {
    if (p.size() != n) die(t + ": expected " + std::to_string(n) + " parameters");
  };
  if (t == "triangle") { need(3); return std::make_unique<fl::Triangle>("", p[0], p[1], p[2]); }
  if (t == "trapezoid") { need(4); return std::make_unique<fl::Trapezoid>("", p[0], p[1], p[2], p[3]); }
  if (t == "rectangle") { need(2); return std::make_unique<fl::Rectangle>("", p[0], p[1]); }
  if (t == "gaussian") { need(2); return std::make_unique<fl::Gaussian>("", p[0], p[1]); }
  // ours: mean1 sigma1 mean2 sigma2; fuzzylite: meanA standardDeviationA meanB standardDeviationB
  if (t == "gaussian2") { need(4); return std::make_unique<fl::GaussianProduct>("", p[0], p[1], p[2], p[3]); }
  if (t == "bell") { need(3); return std::make_unique<fl::Bell>("", p[0], p[1], p[2]); }
  if (t == "sigmoid") { need(2); return std::make_unique<fl::Sigmoid>("", p[0], p[1]); }
  // ours and fuzzylite: left rising falling right
  if (t == "dsigmoid") { need(4); return std::make_unique<fl::SigmoidDifference>("", p[0], p[1], p[2], p[3]); }
  if (t == "psigmoid") { need(4); return std::make_unique<fl::SigmoidProduct>("", p[0], p[1], p[2], p[3]); }
  if (t == "sshape") { need(2); return std::make_unique<fl::SShape>("", p[0], p[1]); }
  if (t == "zshape") { need(2); return std::make_unique<fl::ZShape>("", p[0], p[1]); }
  if (t == "pishape") { need(4); return std::make_unique<fl::PiShape>("", p[0], p[1], p[2], p[3]); }
  if (t == "ramp") { need(2); return std::make_unique<fl::Ramp>("", p[0], p[1]); }
  if (t == "cosine") { need(2); return std::make_unique<fl::Cosine>("", p[0], p[1]); }
  if (t == "concave") { need(2); return std::make_unique<fl::Concave>("", p[0], p[1]); }
  if (t == "spike") { need(2); return std::make_unique<fl::Spike>("", p[0], p[1]); }
  if (t == "binary") { need(2); return std::make_unique<fl::Binary>("", p[0], p[1]); }
  if (t == "points") {
    if (p.size() < 2 || p.size() % 2) die("points: expected x y pairs");
    std::vector<fl::Discrete::Pair> xy;
    for (std::size_t i = 0; i < p.size(); i += 2) xy.emplace_back(p[i], p[i + 1]);
    return std::make_unique<fl::Discrete>("", xy);
  }
  die("no fuzzylite class for type '" + t + "'");
}

int membership(const char* path) {
  std::ifstream in(path);
  if (!in) die(std::string("cannot read ") + path);
  std::string line;
  std::getline(in, line);  // header type,params,x
  std::printf("source,type,params,x,mu\n");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != 3) die("bad line: " + line);
    const auto term = make_term(f[0], numbers(f[1]));
    const double x = std::strtod(f[2].c_str(), nullptr);
    // Parameters and x are echoed as read (they are the shortest round-trip decimals).
    std::printf("fuzzylite,%s,%s,%s,%.17g\n", f[0].c_str(), f[1].c_str(), f[2].c_str(),
                term->membership(x));
  }
  return 0;
}

int operators() {
  const double grid[] = {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0};
  // Our enum names (fuzzy/norms.hpp, fuzzy/hedge.hpp) -> fuzzylite classes.
  std::vector<std::pair<std::string, std::unique_ptr<fl::TNorm>>> tnorms;
  tnorms.emplace_back("minimum", std::make_unique<fl::Minimum>());
  tnorms.emplace_back("product", std::make_unique<fl::AlgebraicProduct>());
  tnorms.emplace_back("bounded_difference", std::make_unique<fl::BoundedDifference>());
  tnorms.emplace_back("drastic", std::make_unique<fl::DrasticProduct>());
  tnorms.emplace_back("einstein", std::make_unique<fl::EinsteinProduct>());
  tnorms.emplace_back("hamacher", std::make_unique<fl::HamacherProduct>());
  tnorms.emplace_back("nilpotent_minimum", std::make_unique<fl::NilpotentMinimum>());
  std::vector<std::pair<std::string, std::unique_ptr<fl::SNorm>>> snorms;
  snorms.emplace_back("maximum", std::make_unique<fl::Maximum>());
  snorms.emplace_back("probabilistic_sum", std::make_unique<fl::AlgebraicSum>());
  snorms.emplace_back("bounded_sum", std::make_unique<fl::BoundedSum>());
  snorms.emplace_back("drastic", std::make_unique<fl::DrasticSum>());
  snorms.emplace_back("einstein", std::make_unique<fl::EinsteinSum>());
  snorms.emplace_back("hamacher", std::make_unique<fl::HamacherSum>());
  snorms.emplace_back("nilpotent_maximum", std::make_unique<fl::NilpotentMaximum>());
  snorms.emplace_back("normalized_sum", std::make_unique<fl::NormalizedSum>());
  snorms.emplace_back("unbounded_sum", std::make_unique<fl::UnboundedSum>());
  std::vector<std::pair<std::string, std::unique_ptr<fl::Hedge>>> hedges;
  hedges.emplace_back("not", std::make_unique<fl::Not>());
  hedges.emplace_back("very", std::make_unique<fl::Very>());
  hedges.emplace_back("somewhat", std::make_unique<fl::Somewhat>());
  hedges.emplace_back("extremely", std::make_unique<fl::Extremely>());
  hedges.emplace_back("seldom", std::make_unique<fl::Seldom>());
  hedges.emplace_back("any", std::make_unique<fl::Any>());

  std::printf("kind,name,a,b,value\n");
  for (const auto& [name, t] : tnorms)
    for (double a : grid)
      for (double b : grid) std::printf("tnorm,%s,%.17g,%.17g,%.17g\n", name.c_str(), a, b, t->compute(a, b));
  for (const auto& [name, s] : snorms)
    for (double a : grid)
      for (double b : grid) std::printf("snorm,%s,%.17g,%.17g,%.17g\n", name.c_str(), a, b, s->compute(a, b));
  for (const auto& [name, h] : hedges)
    for (double a : grid) std::printf("hedge,%s,%.17g,,%.17g\n", name.c_str(), a, h->hedge(a));
  return 0;
}

fl::Defuzzifier* make_defuzzifier(const std::string& d, int resolution) {
  if (d == "centroid") return new fl::Centroid(resolution);
  if (d == "bisector") return new fl::Bisector(resolution);
  if (d == "mom") return new fl::MeanOfMaximum(resolution);
  if (d == "som") return new fl::SmallestOfMaximum(resolution);
  if (d == "lom") return new fl::LargestOfMaximum(resolution);
  die("unknown defuzzifier " + d);
}

std::vector<std::pair<std::string, std::string>> read_points(const char* points) {
  std::ifstream in(points);
  if (!in) die(std::string("cannot read ") + points);
  std::vector<std::pair<std::string, std::string>> pts;
  std::string line;
  std::getline(in, line);
  if (line != "e,de") die(std::string(points) + ": expected the header e,de");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = split(line, ',');
    if (f.size() != 2) die("bad point: " + line);
    pts.emplace_back(f[0], f[1]);
  }
  return pts;
}

// One engine (.fll), evaluated on every point with each defuzzifier at the given resolution.
void engine(const std::string& fll, const std::vector<std::pair<std::string, std::string>>& pts,
            int resolution, const std::vector<std::string>& defuzz) {
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromFile(fll));
  std::string status;
  if (!engine->isReady(&status)) die(fll + ": " + status);
  if (engine->numberOfInputVariables() != 2 || engine->numberOfOutputVariables() != 1)
    die("expected two inputs and one output");
  fl::InputVariable* e = engine->getInputVariable(0);
  fl::InputVariable* de = engine->getInputVariable(1);
  if (e->getName() != "e" || de->getName() != "de") die(fll + ": expected inputs e, de");
  fl::OutputVariable* out = engine->getOutputVariable(0);
  for (const std::string& d : defuzz) {
    out->setDefuzzifier(make_defuzzifier(d, resolution));  // the variable owns it
    for (const auto& [se, sde] : pts) {
      const double ve = std::strtod(se.c_str(), nullptr);
      const double vde = std::strtod(sde.c_str(), nullptr);
      e->setValue(ve);
      de->setValue(vde);
      engine->process();
      std::printf("%s,%s,%.17g,%.17g,%.17g\n", engine->getName().c_str(), d.c_str(), ve, vde,
                  out->getValue());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "membership" && argc == 3) return membership(argv[2]);
  if (mode == "operators" && argc == 2) return operators();
  if (mode == "engines" && argc >= 5) {
    const auto pts = read_points(argv[2]);
    const int resolution = std::atoi(argv[3]);
    std::printf("engine,defuzzifier,e,de,value\n");
    for (int i = 4; i < argc; ++i) {  // ENGINE.fll=centroid,bisector,...
      const std::string arg = argv[i];
      const auto eq = arg.find('=');
      if (eq == std::string::npos) die("expected ENGINE.fll=DEFUZZIFIER,...: " + arg);
      engine(arg.substr(0, eq), pts, resolution, split(arg.substr(eq + 1), ','));
    }
    return 0;
  }
  std::fprintf(stderr,
               "usage: fl_reference membership CASES.csv\n"
               "       fl_reference operators\n"
               "       fl_reference engines POINTS.csv RESOLUTION ENGINE.fll=DEFUZZIFIER,... ...\n");
  return 2;
}
