/// Fuzz harness: the .fcl reader and writer (fuzzy/io/fcl.hpp).
#include "interchange_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::interchange(data, size, fuzzy::read_fcl, fuzzy::write_fcl, "fuzz.fcl");
}
