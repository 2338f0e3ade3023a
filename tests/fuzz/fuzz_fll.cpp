/// Fuzz harness: the .fll reader and writer (fuzzy/io/fll.hpp).
#include "interchange_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::interchange(data, size, fuzzy::read_fll, fuzzy::write_fll, "fuzz.fll");
}
