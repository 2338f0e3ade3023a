#pragma once
/// \file description_harness.hpp
/// The body of the three description harnesses (INI, JSON, XML): the format comes from the
/// extension of the name the text is parsed under. The name lies in rules/paper/, so that seeds
/// naming `kp.rules` read the shipped rule file. A spec that parses is also built into an Engine.
#include <string>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"
#include "harness.hpp"

namespace fuzz {

inline int description(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string path = std::string(FUZZYTRACK_SOURCE_DIR "/rules/paper/fuzz") + extension;
  try {
    fuzzy::EngineSpec spec = fuzzy::parse_engine_spec(text(data, size), path);
    FUZZ_CHECK(!spec.inputs.empty() || !spec.outputs.empty() || spec.rules.empty());
    const fuzzy::Engine engine(std::move(spec));
    FUZZ_CHECK(engine.input_count() == engine.spec().inputs.size());
  } catch (const fuzzy::Error& e) {
    check_error(e);
  }
  return 0;
}

}  // namespace fuzz
