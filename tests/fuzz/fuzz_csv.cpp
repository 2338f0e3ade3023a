/// Fuzz harness: the CSV input of `fuzzy eval` (apps/csv_eval.hpp) on the K_P engine.
/// Invariants: every line written has one field per column and output; a malformed line stops
/// the run before anything is written for it.
#include <algorithm>
#include <sstream>
#include <string>

#include "csv_eval.hpp"
#include "fuzzy/io/description.hpp"
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzzy::Engine engine = fuzzy::load_engine(FUZZYTRACK_SOURCE_DIR "/rules/paper/kp.ini");
  std::istringstream in{std::string(fuzz::text(data, size))};
  std::ostringstream out;
  std::ostringstream err;
  try {
    const int rc = fuzzy_cli::eval_csv(engine, in, "fuzz.csv", out, err);
    FUZZ_CHECK(rc == 0 || rc == 1);
    FUZZ_CHECK((rc == 1) == !err.str().empty());
  } catch (const fuzzy::Error& e) {
    fuzz::check_error(e);
  }
  const std::string written = out.str();
  FUZZ_CHECK(written.empty() || written.back() == '\n');
  std::istringstream lines(written);
  std::string line;
  while (std::getline(lines, line))
    FUZZ_CHECK(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) == 2);
  return 0;
}
