#pragma once
// What the name and note tests look at in a read spec (test_encoding.cpp, test_fis_wild.cpp,
// test_round_trips.cpp, test_fcl_jfuzzylogic*.cpp).
#include <algorithm>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"

namespace test {

/// Whether a reading note of `spec` contains `part`.
inline bool has_note(const fuzzy::EngineSpec& spec, const std::string& part) {
  return std::any_of(spec.notes.begin(), spec.notes.end(),
                     [&](const fuzzy::ReadingNote& n) { return n.message.find(part) != std::string::npos; });
}

/// Whether a reading note of `spec` at line `line` contains `part`.
inline bool has_note(const fuzzy::EngineSpec& spec, const std::string& part, int line) {
  return std::any_of(spec.notes.begin(), spec.notes.end(), [&](const fuzzy::ReadingNote& n) {
    return n.message.find(part) != std::string::npos && n.where.line == line;
  });
}

/// `name_of(x)` for every input, its terms, every output and its terms, in order.
template <class NameOf>
std::vector<std::string> each_name(const fuzzy::EngineSpec& spec, NameOf name_of) {
  std::vector<std::string> out;
  for (const auto& v : spec.inputs) {
    out.push_back(name_of(v));
    for (const auto& t : v.terms) out.push_back(name_of(t));
  }
  for (const auto& v : spec.outputs) {
    out.push_back(name_of(v));
    for (const auto& t : v.terms) out.push_back(name_of(t));
  }
  return out;
}

/// The names users see (display_name()).
inline std::vector<std::string> shown_names(const fuzzy::EngineSpec& spec) {
  return each_name(spec, [](const auto& x) { return x.display_name(); });
}

/// The identifiers (`name`).
inline std::vector<std::string> identifiers(const fuzzy::EngineSpec& spec) {
  return each_name(spec, [](const auto& x) { return x.name; });
}

}  // namespace test
