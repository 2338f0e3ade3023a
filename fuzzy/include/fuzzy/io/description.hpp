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
/// Also: sugeno, conclusion_hedges in [engine]; out_of_range per [input]; aggregation, resolution,
/// lock_previous, lock_range per [output]; terms linear, constant, function; [block NAME] sections
/// with their own operators and rules (docs/engine-files.md).
///
///     fuzzy::Engine e = fuzzy::load_engine("rules/paper/kp.ini");
///     fuzzy::write_any_engine(e.spec(), "out/kp.json");   // or .ini (+ .rules), .xml
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/read_options.hpp"

namespace fuzzy {

// ------------------------------------------------------------------------------------------------
// Reading

/// Reads a description (by extension: .json, .xml, anything else INI) and the rule files it names
/// into a spec.
/// The encoding is detected as for every format (`options.encoding` names it instead; a JSON file
/// must be UTF-8 unless it is named). docs/formats.md, "Encoding".
/// @throws fuzzy::Error naming the file, line and column of the offending key (INI) or the file and
/// key path (JSON, XML), with a suggestion for unknown keys and names.
EngineSpec read_engine_spec(const std::string& path, const ReadOptions& options = {});

/// The same from text in memory. `file` names it in diagnostics, gives the default engine name
/// (its stem) and the directory that rule files named in it are relative to.
EngineSpec read_ini(std::string_view text, const std::string& file, const ReadOptions& options = {});
EngineSpec read_json(std::string_view text, const std::string& file, const ReadOptions& options = {});
EngineSpec read_xml(std::string_view text, const std::string& file, const ReadOptions& options = {});
/// The same on text already in memory; `path` gives the format (extension), the name in messages
/// and the directory rule files are read from.
///
///     fuzzy::EngineSpec s = fuzzy::parse_engine_spec(text, "rules/paper/kp.ini");
EngineSpec parse_engine_spec(std::string_view text, const std::string& path, const ReadOptions& options = {});

/// read_engine_spec + Engine construction.
Engine load_engine(const std::string& path);

// ------------------------------------------------------------------------------------------------
// Writing (every field of the data model; numbers as the shortest text that reads back to the same
// double; rules one per line through fuzzy::to_string, tables written as their rules). Reading the
// text back gives the same spec, except `where`, `sources` and Rule::text, and rules grouped by
// block in block order.
//
// The writers throw fuzzy::Error only for what no description can hold: an empty engine name, or
// a name, block name or formula with a line break, leading or trailing white space, or an INI
// comment (" ;", " #") in it; a rule that names a missing block, variable or term.

/// A self-contained description: the rules inline (`rule = ...` in [engine] or in each [block]).
std::string write_ini(const EngineSpec& spec);
std::string write_json(const EngineSpec& spec);
std::string write_xml(const EngineSpec& spec);

/// The rule files of a description written next to it: `rules_file_name` itself for an engine
/// without blocks ("kp.rules"); for each block, the name with the block's name (when it is an
/// identifier, unique among the blocks) or its 1-based index before the extension
/// ("kp_coarse.rules", "kp_2.rules"). One name per block, in block order.
std::vector<std::string> rule_file_names(const EngineSpec& spec, std::string_view rules_file_name);

/// The INI description naming its rule files (rule_file_names(spec, rules_file_name)), relative
/// to the description's directory.
std::string write_engine_description(const EngineSpec& spec, std::string_view rules_file_name);

/// The rule file of block `block` (0 for an engine without blocks): one rule per line.
std::string write_rules(const EngineSpec& spec, std::size_t block);

/// Writes NAME.ini at `ini_path` and its rule files next to it (NAME.rules, or one per block).
/// Returns the paths written, the description first. @throws fuzzy::Error when a file cannot be
/// written.
std::vector<std::string> write_native(const EngineSpec& spec, const std::string& ini_path);

// ------------------------------------------------------------------------------------------------
// Any format, by the file's extension (case-insensitive)

/// .ini, .json, .xml: read_engine_spec; .fis: read_fis_file; .fll: read_fll_file; .fcl: read_fcl_file,
/// each with `options`. @throws fuzzy::Error naming the path and the known extensions for any
/// other extension.
EngineSpec read_any_engine(const std::string& path, const ReadOptions& options = {});

/// .ini: write_native (the description and its rule files); .json, .xml: one self-contained file
/// (write_json, write_xml); .fis, .fll, .fcl: write_fis, write_fll, write_fcl. Returns the paths written. @throws fuzzy::Error for another extension
/// (naming the path and the known extensions), for what the format cannot express, and when a
/// file cannot be written.
std::vector<std::string> write_any_engine(const EngineSpec& spec, const std::string& path);

/// The extensions read_any_engine and write_any_engine know: .ini, .json, .xml, .fis, .fll, .fcl.
std::vector<std::string> engine_file_extensions();

}  // namespace fuzzy
