#pragma once
/// \file malformed_manifest.hpp
/// Reads tests/data/malformed.tsv, the malformed-input corpus (docs/reliability.md): the library
/// tests check each input's error position and message, tests/apps the command line's exit code.
///
///     for (const malformed::Row& row : malformed::rows("rules")) ...
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace malformed {

struct Row {
  std::string format;    ///< rules, description, scenario, csv
  std::string input;     ///< relative to tests/data
  std::string reported;  ///< the file the error points into, relative to tests/data
  int line = 0;          ///< 1-based; 0: no position
  int column = 0;
  std::string message;   ///< a substring of the message
};

inline std::vector<Row> rows(const std::string& format) {
  std::ifstream in(FUZZYTRACK_DATA_DIR "/malformed.tsv");
  if (!in) throw std::runtime_error("cannot read " FUZZYTRACK_DATA_DIR "/malformed.tsv");
  std::vector<Row> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, '\t');) f.push_back(x);
    if (f.size() != 7) throw std::runtime_error("malformed.tsv: expected 7 fields in '" + line + "'");
    if (f[0] != format) continue;
    out.push_back({f[0], f[1], f[2] == "-" ? f[1] : f[2], std::stoi(f[3]), std::stoi(f[4]), f[5]});
  }
  return out;
}

}  // namespace malformed
