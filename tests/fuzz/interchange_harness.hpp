#pragma once
/// \file interchange_harness.hpp
/// The body of the .fll, .fis and .fcl harnesses: the text is read; a spec that reads is built
/// into an Engine; and whatever the writer accepts must read back (the writer never writes what
/// its own reader refuses).
#include <string>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "harness.hpp"

namespace fuzz {

using Read = fuzzy::EngineSpec (*)(std::string_view, const std::string&, const fuzzy::ReadOptions&);
using Write = std::string (*)(const fuzzy::EngineSpec&);

inline int interchange(const std::uint8_t* data, std::size_t size, Read read, Write write,
                       const char* name) {
  fuzzy::EngineSpec spec;
  try {
    spec = read(text(data, size), name, {});
    const fuzzy::Engine engine(spec);
    FUZZ_CHECK(engine.output_count() == spec.outputs.size());
  } catch (const fuzzy::Error& e) {
    check_error(e);
    return 0;
  }
  std::string written;
  try {
    written = write(spec);
  } catch (const fuzzy::Error& e) {
    check_error(e);  // refused: fine, with a message
    return 0;
  }
  try {
    (void)read(written, name, {});
  } catch (const fuzzy::Error&) {
    FUZZ_CHECK(!"the writer wrote a file its reader refuses");
  }
  return 0;
}

}  // namespace fuzz
