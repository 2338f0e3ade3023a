#pragma once
/// \file io/fcl.hpp
/// IEC 61131-7 Fuzzy Control Language (.fcl), as the standard writes it, as fuzzylite 6.0's
/// FclImporter reads and its FclExporter writes it, and in jFuzzyLogic's dialect (its membership
/// keywords, operators and comments; ReadOptions::compat "jfuzzylogic" for its readings where they
/// differ from the IEC text) (docs/formats-fcl.md).
///
///     FUNCTION_BLOCK tipper
///     VAR_INPUT  service : REAL; END_VAR
///     VAR_OUTPUT tip : REAL; END_VAR
///     FUZZIFY service
///       RANGE := (0 .. 10);
///       TERM poor := (0, 1) (4, 0);              (* standard point list *)
///       TERM good := Triangle 2.5 5 7.5;         // fuzzylite's named form
///     END_FUZZIFY
///     DEFUZZIFY tip
///       RANGE := (0 .. 30);
///       TERM cheap := Triangle 0 5 10;
///       METHOD : COG;  ACCU : MAX;  DEFAULT := 15;
///     END_DEFUZZIFY
///     RULEBLOCK rules
///       AND : MIN;  ACT : MIN;
///       RULE 1 : IF service IS NOT good THEN tip IS cheap WITH 0.5;
///     END_RULEBLOCK
///     END_FUNCTION_BLOCK
///
///     fuzzy::EngineSpec spec = fuzzy::read_fcl_file("tipper.fcl");
///     std::string text = fuzzy::write_fcl(spec);   // reads back to the same spec
///
/// Reading sets what fuzzylite's import implies: inputs extrapolate unless `LOCK : RANGE`,
/// conclusion hedges act on the rule degree, Sugeno outputs average over rules, integral
/// defuzzifiers sample at resolution 100, and a missing DEFAULT is NaN.
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/read_options.hpp"

namespace fuzzy {

/// Parses FCL text. `file` names the source in diagnostics (and is recorded in spec.sources).
/// A text of several FUNCTION_BLOCKs (jFuzzyLogic's files) is read whole and gives the block
/// `options.function_block` names, else the first, with a ReadingNote naming the others; an
/// unknown name is an error naming the file and its blocks.
/// @throws fuzzy::Error at the first problem, with file, line and column (1-based), and a
/// suggestion for unknown names and keywords.
EngineSpec read_fcl(std::string_view text, const std::string& file, const ReadOptions& options = {});

/// Reads and parses an .fcl file. @throws fuzzy::Error (also when the file cannot be read).
EngineSpec read_fcl_file(const std::string& path, const ReadOptions& options = {});

/// Writes the spec as FCL: standard constructs where the standard has them, fuzzylite 6.0's
/// dialect otherwise (named membership functions, hedges, the extra norms and methods).
/// Numbers are written to the last bit. @throws fuzzy::Error naming the feature and the engine
/// element when FCL cannot express something (power hedges, an out-of-range policy of `error`,
/// reshaping conclusion hedges, Octave's Sugeno semantics, a sampling resolution other than
/// fuzzylite's 100, ...).
std::string write_fcl(const EngineSpec& spec);

}  // namespace fuzzy
