// compare_eval REF ENGINE DEFUZZIFIER OUT TOL
// Compares the CSV written by `fuzzy eval` (columns e, de, <output>) with a reference table
// (engine,defuzzifier,e,de,value) computed by another program; prints the largest difference and
// exits 1 when it exceeds TOL or when a point of the reference is missing from the output.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: compare_eval REF ENGINE DEFUZZIFIER OUT TOL\n");
    return 2;
  }
  const std::string engine = argv[2], defuzzifier = argv[3];
  const double tol = std::strtod(argv[5], nullptr);
  std::map<std::pair<double, double>, double> out;
  {
    std::ifstream f(argv[4]);
    std::string line;
    if (!std::getline(f, line)) {
      std::fprintf(stderr, "compare_eval: %s is empty\n", argv[4]);
      return 1;
    }
    const auto header = split(line);
    if (header.size() != 3 || header[0] != "e" || header[1] != "de") {
      std::fprintf(stderr, "compare_eval: unexpected header '%s'\n", line.c_str());
      return 1;
    }
    while (std::getline(f, line)) {
      const auto c = split(line);
      if (c.size() != 3) continue;
      out[{std::strtod(c[0].c_str(), nullptr), std::strtod(c[1].c_str(), nullptr)}] =
          std::strtod(c[2].c_str(), nullptr);
    }
  }
  std::ifstream f(argv[1]);
  std::string line;
  std::getline(f, line);
  double worst = 0.0;
  std::size_t n = 0;
  while (std::getline(f, line)) {
    const auto c = split(line);
    if (c.size() != 5 || c[0] != engine || c[1] != defuzzifier) continue;
    const std::pair<double, double> key{std::strtod(c[2].c_str(), nullptr), std::strtod(c[3].c_str(), nullptr)};
    const auto it = out.find(key);
    if (it == out.end()) {
      std::fprintf(stderr, "compare_eval: point (%s, %s) missing from the output\n", c[2].c_str(), c[3].c_str());
      return 1;
    }
    const double d = std::fabs(it->second - std::strtod(c[4].c_str(), nullptr));
    if (!(d <= worst)) worst = d;  // NaN counts as worst
    ++n;
  }
  std::printf("%s %s: %zu points, max |fuzzy eval - reference| = %.3g (tolerance %.3g)\n", engine.c_str(),
              defuzzifier.c_str(), n, worst, tol);
  return n > 0 && worst <= tol ? 0 : 1;
}
