#pragma once
/// \file io/fll.hpp
/// The fuzzylite Language (.fll) of fuzzylite 6.0: read into an EngineSpec and written back.
/// What maps to what, and what is refused, is listed in docs/formats.md ("fuzzylite .fll").
///
///     Engine: SimpleDimmer
///     InputVariable: Ambient
///       enabled: true
///       range: 0.000 1.000
///       lock-range: false
///       term: DARK Triangle 0.000 0.250 0.500
///     OutputVariable: Power
///       enabled: true
///       range: 0.000 2.000
///       lock-range: false
///       aggregation: Maximum
///       defuzzifier: Centroid 200
///       default: nan
///       lock-previous: false
///       term: LOW Gaussian 1.000 0.200
///     RuleBlock:
///       enabled: true
///       conjunction: none
///       disjunction: none
///       implication: Minimum
///       activation: General
///       rule: if Ambient is DARK then Power is HIGH
///
///     fuzzy::EngineSpec spec = fuzzy::read_fll_file("SimpleDimmer.fll");
///     fuzzy::Engine engine(spec);
///
/// The spec carries fuzzylite's semantics: inputs extrapolate unless `lock-range: true` (clamp),
/// conclusion hedges act on the rule's degree, Sugeno outputs average every fired rule, and an
/// output's default is NaN unless the file says otherwise. The integration mode stays the
/// library's exact one; `Centroid 200` is kept as the output's resolution for
/// Integration::fuzzylite.
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/read_options.hpp"

namespace fuzzy {

/// Parses .fll text. `file` names the source in diagnostics.
/// @throws fuzzy::Error with file, line and column (1-based) at the first problem, with a
/// suggestion for unknown names; also for constructs this library does not support (disabled
/// variables or blocks, activation methods other than General, a term height other than 1, ...).
EngineSpec read_fll(std::string_view text, const std::string& file, const ReadOptions& options = {});

/// Reads and parses a .fll file. @throws fuzzy::Error (also when the file cannot be read).
EngineSpec read_fll_file(const std::string& path, const ReadOptions& options = {});

/// The spec in .fll, every field written, numbers in their shortest round-trip form.
/// @throws fuzzy::Error naming the feature and the element when the spec uses something .fll
/// cannot express (power hedges other than μ² and √μ, reshaping conclusion hedges, Sugeno
/// "locations" semantics, OutOfRange::error, Singleton/Linear/Function terms outside weighted
/// outputs, ...).
std::string write_fll(const EngineSpec& spec);

}  // namespace fuzzy
