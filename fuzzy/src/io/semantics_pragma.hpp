#pragma once
// The semantics line the .fll, .fis and .fcl writers add as a comment, and their readers apply:
//
//     # fuzzytrack: sugeno=rules conclusion_hedges=degree out_of_range=extrapolate inputs=clamp,-
//
// These formats have no key for what the engine's settings say about Sugeno averaging, conclusion
// hedges and inputs out of range; each format's reader implies its tool's reading (fuzzylite's for
// .fll and .fcl, MATLAB's for .fis). The line keeps a conversion from changing an
// engine's answers when it is read back here; other programs see a comment. `inputs` lists each
// input's own out_of_range ("-": the engine's). The .fis writer adds `defaults=nan,-` when an
// output returns NaN where no rule fires (its reader's default is MATLAB's midpoint of the range).
#include <cstddef>
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy::detail {

/// The line's text after the comment marker: "fuzzytrack: sugeno=... ...".
std::string semantics_pragma(const EngineSpec& spec);

/// The offset after "<marker> fuzzytrack:" and the blanks after it when `line` starts so (marker
/// "#", "%" or "//"), else npos.
std::size_t fuzzytrack_comment(std::string_view line) noexcept;

/// Finds a line "<marker> fuzzytrack: ..." (marker "#", "%" or "//", at the start of a line) in
/// `text` and applies it to `spec`. @throws fuzzy::Error at the offending word for a malformed line.
void apply_semantics_pragma(std::string_view text, const std::string& file, EngineSpec& spec);

}  // namespace fuzzy::detail
