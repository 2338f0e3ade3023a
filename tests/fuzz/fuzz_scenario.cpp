/// Fuzz harness: scenario files of the tracking demo (robot/scenario.hpp), parsed as if they were
/// in rules/scenarios/ so that the shipped engines they name are found.
#include <cmath>
#include <string>

#include "harness.hpp"
#include "robot/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path path = FUZZYTRACK_SOURCE_DIR "/rules/scenarios/fuzz.ini";
  try {
    const robot::Scenario s = robot::parse_scenario(fuzz::text(data, size), path);
    const robot::SimulationConfig& sim = s.simulation;
    FUZZ_CHECK(std::isfinite(sim.step) && sim.step > 0.0);
    FUZZ_CHECK(std::isfinite(sim.horizon) && sim.horizon > 0.0);
    FUZZ_CHECK(std::isfinite(sim.v_max) && std::isfinite(sim.w_max));
    FUZZ_CHECK(!s.cases.empty());
  } catch (const fuzzy::Error& e) {
    fuzz::check_error(e);
  }
  return 0;
}
