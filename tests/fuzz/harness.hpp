#pragma once
/// \file harness.hpp
/// What every fuzz harness in tests/fuzz/ shares. A harness is one file defining
/// LLVMFuzzerTestOneInput; it returns 0 for every input, lets fuzzy::Error (a diagnosed bad input)
/// pass, and calls FUZZ_CHECK for invariants: a failed check aborts, which libFuzzer reports as a
/// crash and the replay test (replay_main.cpp) as a failure. Any other exception escaping the
/// harness is a bug too (libFuzzer reports the abort of an uncaught exception).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzzy/error.hpp"

#define FUZZ_CHECK(cond)                                                                   \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)

namespace fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A diagnosed error must point somewhere sensible: no negative positions, a message.
inline void check_error(const fuzzy::Error& e) {
  FUZZ_CHECK(!e.message().empty());
  if (e.location()) {
    FUZZ_CHECK(e.location()->line >= 0);
    FUZZ_CHECK(e.location()->column >= 0);
    FUZZ_CHECK(e.location()->line > 0 || e.location()->column == 0);
  }
}

}  // namespace fuzz
