#pragma once
// The six formats' writers and text readers side by side, for the conversion tests
// (test_interop_roundtrip.cpp, test_round_trips.cpp).
#include <functional>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"

namespace test {

struct Codec {
  std::string name;  ///< the extension without its dot
  std::function<std::string(const fuzzy::EngineSpec&)> write;
  std::function<fuzzy::EngineSpec(const std::string&)> read;
};

inline const std::vector<Codec>& codecs() {
  using namespace fuzzy;
  static const std::vector<Codec> all = {
      {"ini", write_ini, [](const std::string& t) { return read_ini(t, "roundtrip.ini"); }},
      {"json", write_json, [](const std::string& t) { return read_json(t, "roundtrip.json"); }},
      {"xml", write_xml, [](const std::string& t) { return read_xml(t, "roundtrip.xml"); }},
      {"fll", write_fll, [](const std::string& t) { return read_fll(t, "roundtrip.fll"); }},
      {"fis", write_fis, [](const std::string& t) { return read_fis(t, "roundtrip.fis"); }},
      {"fcl", write_fcl, [](const std::string& t) { return read_fcl(t, "roundtrip.fcl"); }},
  };
  return all;
}

}  // namespace test
