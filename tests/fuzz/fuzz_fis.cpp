/// Fuzz harness: the .fis reader and writer (fuzzy/io/fis.hpp).
#include "interchange_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::interchange(data, size, fuzzy::read_fis, fuzzy::write_fis, "fuzz.fis");
}
