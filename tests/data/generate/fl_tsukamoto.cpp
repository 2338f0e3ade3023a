// fuzzylite 6.0's Term::tsukamoto for its monotonic terms, on a grid of degrees, for
// tests/fuzzy/test_inference_types.cpp: tsukamoto_fuzzylite.csv (type,p1,p2,w,lo,hi,z).
//   g++ -std=c++17 fl_tsukamoto.cpp -lfuzzylite -o fl_tsukamoto && ./fl_tsukamoto > ../tsukamoto_fuzzylite.csv
#include <fl/Headers.h>

#include <cstdio>
#include <memory>

int main() {
  struct Case {
    const char* type;
    double p1, p2;
    std::unique_ptr<fl::Term> term;
  };
  Case cases[] = {
      {"ramp", 0.6, 0.4, std::make_unique<fl::Ramp>("", 0.6, 0.4)},
      {"ramp", 0.0, 0.25, std::make_unique<fl::Ramp>("", 0.0, 0.25)},
      {"sigmoid", 0.5, -30.0, std::make_unique<fl::Sigmoid>("", 0.5, -30.0)},
      {"sigmoid", 0.13, 30.0, std::make_unique<fl::Sigmoid>("", 0.13, 30.0)},
      {"zshape", 0.3, 0.6, std::make_unique<fl::ZShape>("", 0.3, 0.6)},
      {"sshape", 0.0, 0.25, std::make_unique<fl::SShape>("", 0.0, 0.25)},
      {"concave", 0.5, 0.4, std::make_unique<fl::Concave>("", 0.5, 0.4)},
      {"concave", 0.24, 0.25, std::make_unique<fl::Concave>("", 0.24, 0.25)},
  };
  const double lo = 0.02, hi = 1.0;
  std::printf("type,p1,p2,w,lo,hi,z\n");
  for (const Case& c : cases) {
    for (double w : {0.0, 0.05, 0.1, 0.25, 0.3, 0.5, 0.7, 0.75, 0.9, 1.0}) {
      std::printf("%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", c.type, c.p1, c.p2, w, lo, hi,
                  c.term->tsukamoto(w, lo, hi));
    }
  }
}
