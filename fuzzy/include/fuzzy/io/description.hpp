#pragma once
/// \file io/description.hpp
/// Engine description files, read with Boost.PropertyTree. INI is the documented format
/// (docs/engine-files.md); JSON (.json) and XML (.xml) hold the same tree.
///
///     ; kp.ini
///     [engine]
///     name = kp
///     conjunction = min
///     disjunction = max
///     implication = min
///     aggregation = max
///     out_of_range = clamp          ; clamp | extrapolate | error
///     integration = exact           ; exact | fuzzylite | octave
///     rules = kp.rules              ; one or more files, comma-separated, relative to this file
///
///     [input e]
///     range = -1 1
///     term NB = triangle -1 -1 -0.5
///     term NS = triangle -1 -0.5 0
///
///     [output kp]
///     range = 0 1
///     defuzzifier = centroid
///     default = 0.5                 ; when no rule fires (nan allowed)
///     term ZE = triangle 0 0 0.333333333333333333
///
///     fuzzy::Engine e = fuzzy::load_engine("rules/paper/kp.ini");
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Reads a description (by extension: .ini, .json, .xml) and the rule files it names into a spec.
/// @throws fuzzy::Error naming the file, line and column of the offending key (INI) or the file and
/// key path (JSON, XML), with a suggestion for unknown keys and names.
EngineSpec read_engine_spec(const std::string& path);

/// The same on text already in memory; `path` gives the format (extension), the name in messages
/// and the directory rule files are read from.
///
///     fuzzy::EngineSpec s = fuzzy::parse_engine_spec(text, "rules/paper/kp.ini");
EngineSpec parse_engine_spec(std::string_view text, const std::string& path);

/// read_engine_spec + Engine construction.
Engine load_engine(const std::string& path);

}  // namespace fuzzy
