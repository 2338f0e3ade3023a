#pragma once
/// \file io/fis.hpp
/// MATLAB / Octave Fuzzy Inference System files (.fis), read and written. Full description in
/// docs/formats-fis.md.
///
///     [System]
///     Name='tipper'
///     Type='mamdani'                 % mamdani | sugeno (fuzzylite also writes hybrid, tsukamoto)
///     Version=2.0
///     NumInputs=2
///     NumOutputs=1
///     NumRules=3
///     AndMethod='min'
///     OrMethod='max'
///     ImpMethod='min'
///     AggMethod='max'
///     DefuzzMethod='centroid'
///
///     [Input1]
///     Name='Food-Quality'            % label Food-Quality, identifier Food__Quality (fis_name_alias)
///     Range=[0 10]
///     NumMFs=2
///     MF1='Bad':'trapmf',[0 0 3 7]
///     MF2='Good':'trapmf',[3 7 10 10]
///     ...
///     [Rules]
///     1 -2.2, 1 (0.5) : 1            % Food is Bad and Service is not very Good -> Tip is 1, weight 0.5
///
///     fuzzy::EngineSpec spec = fuzzy::read_fis_file("tipper.fis");
///     std::string text = fuzzy::write_fis(spec);
///
/// The reader applies MATLAB's documented reading of the file: a Sugeno output averages every
/// rule's (degree, value) (SugenoSemantics::rules), hedges on conclusions reshape the output term
/// (ConclusionHedges::reshape), an input outside its range is evaluated where it is
/// (OutOfRange::extrapolate), an output where no rule fires is the midpoint of its range
/// (default_value unset). ReadOptions::compat "octave" gives the Octave fuzzy-logic-toolkit's
/// reading instead (SugenoSemantics::locations, OutOfRange::error, default_value = NaN), and
/// "fuzzylite" fuzzylite's FisImporter's (rules, ConclusionHedges::degree, extrapolate, NaN).
/// docs/formats-fis.md, "Semantics chosen by the reader".
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/read_options.hpp"

namespace fuzzy {

/// Parses .fis text. `file` names the source in diagnostics and in spec.sources.
/// @throws fuzzy::Error with file, line and column (1-based) at the first error, with a
/// suggestion for unknown keys, membership types and operators.
EngineSpec read_fis(std::string_view text, const std::string& file, const ReadOptions& options = {});

/// Reads and parses a .fis file. @throws fuzzy::Error (also when the file cannot be read).
EngineSpec read_fis_file(const std::string& path, const ReadOptions& options = {});

/// Writes the spec as a .fis that MATLAB and Octave read (plus fuzzylite's extra keys Default,
/// LockPrevious, LockRange when the spec needs them). Numbers are written to the last bit.
/// @throws fuzzy::Error naming the feature and the engine element when the format cannot express
/// it (several rule blocks, conditions on outputs, nested and/or, hedges other than not, very,
/// somewhat and power(e) with e a multiple of 0.1 in (0, 10), Function terms, per-output
/// aggregation or defuzzifiers the single [System] line cannot hold, ...).
std::string write_fis(const EngineSpec& spec);

/// The identifier a .fis name is read as: '-' becomes "__" ("Food-Quality" -> "Food__Quality"), a
/// leading digit gets a '_' before it ("1st" -> "_1st"), a rule-language keyword gets a '_' after it
/// ("not" -> "not_"). Reversed exactly by identifier_to_fis_name.
/// @throws fuzzy::Error (no position) when the name is empty or has a character other than
/// letters, digits, '_' and '-'.
std::string fis_name_to_identifier(std::string_view name);

/// The identifier a .fis name is known by in rules without quotes, for any name MATLAB accepts:
/// fis_name_to_identifier's when it has one; otherwise each run of other characters (spaces, dots,
/// '*', '/', parentheses, a non-ASCII letter) becomes one '_' ("far left" -> far_left, "Neg.Big" ->
/// Neg_Big, "Sıcaklık" -> S_cakl_k), with the same digit and keyword rules. The name as written
/// stays the variable's or term's label. @throws fuzzy::Error (no position) when `name` is empty.
std::string fis_name_alias(std::string_view name);

/// The .fis name written for an identifier (the inverse of fis_name_to_identifier).
std::string identifier_to_fis_name(std::string_view identifier);

}  // namespace fuzzy
