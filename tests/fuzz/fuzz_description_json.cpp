/// Fuzz harness: engine description files in JSON (fuzzy/io/description.hpp).
#include "description_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::description(data, size, ".json");
}
