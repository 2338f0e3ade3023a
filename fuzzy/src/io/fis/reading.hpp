#pragma once
// Private to the .fis reader: what a .fis means where MATLAB's documentation and the peers'
// readings differ (docs/formats-fis.md, "Semantics chosen by the reader").
#include <string_view>

#include "fuzzy/engine.hpp"

namespace fuzzy::fis_format {

/// Whose reading a .fis gets: MATLAB's documented one (the default, and `--compat jfuzzylogic`,
/// a tool without a .fis reader), Octave's fuzzy-logic-toolkit 0.4.6 (`--compat octave`) or
/// fuzzylite 6.0's FisImporter (`--compat fuzzylite`).
enum class Reading { matlab, octave, fuzzylite };

/// The reading of ReadOptions::compat.
Reading reading_of(std::string_view compat) noexcept;

/// Sets the engine-wide fields a .fis has no key for: Sugeno averaging, conclusion hedges and
/// inputs outside their range.
void set_reading(EngineSpec& spec, Reading reading);

/// An output's value when no rule fires and the file has no `Default=`: MATLAB's midpoint of the
/// range (unset), NaN for Octave and fuzzylite.
void set_no_rule_value(OutputVariable& v, Reading reading);

/// In MATLAB's reading (and unless a fuzzytrack line set another), a reading note for each Sugeno output where two rules conclude the same
/// value and AggMethod is not `sum`: Octave's toolkit merges them first, which changes the average.
void note_octave_differences(EngineSpec& spec, Reading reading);

}  // namespace fuzzy::fis_format
