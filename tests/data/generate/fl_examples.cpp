// fuzzylite 6.0 on its own example engines (/usr/share/doc/fuzzylite/examples, package
// `fuzzylite`), at a very high resolution, on the inputs of each example's .fld table: the
// reference that the exact mode is checked against (tests/conformance/).
//
//   g++ -std=c++17 -O2 fl_examples.cpp -lfuzzylite -o fl_examples
//   ./fl_examples EXAMPLE.fll EXAMPLE.fld RESOLUTION STRIDE > out.csv
//
// Writes a CSV with the input columns then the output columns (header: the variables' names),
// one row for every STRIDE-th row of the .fld, values printed to 17 digits. Every integral
// defuzzifier (centroid, bisector, maxima) is set to RESOLUTION; the others are exact anyway.
// The engine is evaluated on every row of the .fld in order (lock-previous outputs depend on the
// previous row); only the printed rows are subsampled and computed at RESOLUTION.
#include <fl/Headers.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: fl_examples ENGINE.fll DATA.fld RESOLUTION STRIDE\n");
    return 2;
  }
  fl::FllImporter importer;
  std::unique_ptr<fl::Engine> engine(importer.fromFile(argv[1]));
  const int resolution = std::atoi(argv[3]);
  const int stride = std::atoi(argv[4]);
  // Rows that are not printed are evaluated at the default resolution (they matter only through
  // lock-previous outputs, which none of the Mamdani examples has).
  auto set_resolution = [&](int n) {
    for (std::size_t o = 0; o < engine->numberOfOutputVariables(); ++o) {
      fl::Defuzzifier* d = engine->getOutputVariable(o)->getDefuzzifier();
      if (auto* integral = dynamic_cast<fl::IntegralDefuzzifier*>(d)) integral->setResolution(n);
    }
  };
  std::ifstream fld(argv[2]);
  std::string line;
  std::getline(fld, line);  // header
  const std::size_t ni = engine->numberOfInputVariables(), no = engine->numberOfOutputVariables();
  for (std::size_t i = 0; i < ni; ++i) std::printf("%s,", engine->getInputVariable(i)->getName().c_str());
  for (std::size_t o = 0; o < no; ++o)
    std::printf("%s%s", engine->getOutputVariable(o)->getName().c_str(), o + 1 < no ? "," : "\n");
  int row = 0;
  while (std::getline(fld, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::vector<double> x(ni);
    for (std::size_t i = 0; i < ni; ++i) {
      std::string cell;
      in >> cell;
      x[i] = fl::Op::toScalar(cell);
      engine->getInputVariable(i)->setValue(x[i]);
    }
    const bool printed = row++ % stride == 0;
    set_resolution(printed ? resolution : fl::IntegralDefuzzifier::defaultResolution());
    engine->process();
    if (!printed) continue;
    for (std::size_t i = 0; i < ni; ++i) std::printf("%.17g,", x[i]);
    for (std::size_t o = 0; o < no; ++o)
      std::printf("%.17g%s", engine->getOutputVariable(o)->getValue(), o + 1 < no ? "," : "\n");
  }
}
