#pragma once
/// \file read_options.hpp
/// How the readers of fuzzy/io read a file beyond its format's own definition: the peer whose
/// reading wins where a dialect's home tool and the format's text differ (`fuzzy eval --compat`),
/// the file's character encoding (`--encoding`), and which of several function blocks an FCL file
/// holds to read (`--block`). docs/formats.md, "Dialects".
#include <string>

namespace fuzzy {

struct ReadOptions {
  /// "" (the format's own definition: IEC 61131-7 for FCL, MATLAB's documentation for .fis),
  /// "fuzzylite", "octave" or "jfuzzylogic": read a construct that tool's way where readings differ.
  std::string compat{};
  /// "" detects the encoding from the content; otherwise the name of the encoding to read.
  std::string encoding{};
  /// FCL: the name of the FUNCTION_BLOCK to read when the file holds several ("" the first); a
  /// name the file does not hold is an error listing the blocks it has. Other formats ignore it.
  std::string function_block{};
};

}  // namespace fuzzy
