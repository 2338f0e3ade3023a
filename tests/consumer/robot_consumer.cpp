// The robot component of the installed package: the paper's gain schedulers from the installed
// rule files give F(0, 0) = (2/3, 1/2, 1/2), the closed forms of docs/tracking.md.
#include <cmath>
#include <cstdio>
#include <robot/gain_scheduler.hpp>

int main() {
  try {
    const std::string dir = FUZZYTRACK_RULES_DIR "/paper/";
    auto s = robot::FuzzyGainScheduler::from_files(dir + "kp.ini", dir + "ki.ini", dir + "kd.ini");
    const robot::GainFactors f = s.factors(0.0, 0.0);
    std::printf("F(0, 0) = (%.17g, %.17g, %.17g)\n", f.kp, f.ki, f.kd);
    const bool ok = std::fabs(f.kp - 2.0 / 3.0) < 1e-15 && std::fabs(f.ki - 0.5) < 1e-15 && std::fabs(f.kd - 0.5) < 1e-15;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
