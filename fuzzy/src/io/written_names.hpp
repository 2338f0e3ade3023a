#pragma once
// Private to the .fll and .fcl readers and writers: the names as written (display_name()) of the
// variables and terms of an engine whose format needs identifiers, kept in a comment line that
// fuzzylite and jFuzzyLogic skip and these readers read back (docs/formats.md, "Names as written"):
//
//     # fuzzytrack: names far_left='far left' far_left.Neg_Big='Neg.Big' S_cakl_k='Sıcaklık'
//
// Each entry is the identifier the file uses for a variable, or variable.term for a term, then
// '=' and the name as written quoted as fuzzy::rule_name() quotes it.
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"

namespace fuzzy::detail {

/// The identifier every reader gives a name as written that is not one (`far left`, `Низко`):
/// fis_name_alias's spelling, made distinct from the identifiers in `taken` (the first free of
/// id, id_2, id_3, ...), so that two different names never share an identifier.
/// @throws fuzzy::Error (fis_name_alias's) when `name` is empty.
std::string distinct_alias(const std::string& name, const std::vector<std::string>& taken);

/// The line's text after the comment marker ("fuzzytrack: names ..."), with an entry for every
/// variable and term whose label differs from its name; "" when there is none.
/// @throws fuzzy::Error (rule_name's) for a label a rule cannot hold (a line break, both quotes).
std::string written_names_line(const EngineSpec& spec);

/// Finds the lines "<marker> fuzzytrack: names ..." (marker "#", "%" or "//" at the start of a
/// line) in `text` and sets the labels they give. An element whose label is set gets the
/// identifier the other readers give that name (distinct_alias: `gauss` for the `gauss_` that an
/// FCL file needed, `_1st` for `1st`, numbered `_2`, `_3`, ... while another element has it). An entry that
/// names no variable or term of the spec, that is malformed, or whose name is already another variable's or
/// term's, is ignored with a ReadingNote (a file edited by a person still loads, with the names it defines).
void apply_written_names(std::string_view text, const std::string& file, EngineSpec& spec);

}  // namespace fuzzy::detail
