#pragma once
// The pieces general_defuzzify.cpp (closed-form centroid, exact walk) and
// general_defuzzify_adaptive.cpp (adaptive integration) share. In the C text they assemble, `@`
// stands for the engine's prefix (NAME_); dz_text() replaces it.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "codegen.hpp"

namespace fuzzy::detail::codegen {

/// The C expression NAME_defuzzify_<o> returns where Engine::Impl::fallback returns: the output's
/// default (or the middle of its range); NaN for a lock_previous output, whose caller substitutes
/// the state's previous value when it has one (fallback() reads it from the workspace).
std::string fallback_text(const OutputVariable& ov);

/// Sizes of one output's block-local scratch arrays, from the plan: the activated sets gather() can
/// list (distinct sets under max aggregation, every conclusion otherwise), the exact walk's
/// breakpoints, the pairs of sets (crossings) and the adaptive's initial points.
struct Bounds {
  std::size_t active = 1, points = 2, pairs = 1, split = 2;
};
Bounds bounds_of(const Plan& plan, std::size_t o);

/// The piecewise-linear shapes of output o's sets as static const tables named d + x, yl, yr (the
/// nodes) and d + off, cnt, first, last (per slot of the plan; 0 for the other outputs' slots).
std::string shape_tables(const Plan& plan, std::size_t o, const std::string& d);

/// NAME_defuzzify_<o> for an exact or adaptive output: the defuzzifier's passes (integral() in
/// exact.cpp) over `walk`, a C function void walk(@dz_vis *, size_t n, const size_t slot[], const double degree[]).
std::string emit_integral(const Context& c, std::size_t o, const std::string& walk);

/// The adaptive output's tables, functions and NAME_defuzzify_<o> (general_defuzzify_adaptive.cpp).
std::string emit_adaptive(const Context& c, std::size_t o);
/// The adaptive integration's shared C (Gauss-Kronrod, kinks, the walk and the visitors' smooth
/// pieces), as (identifiers it defines, text) chunks in dependency order; `area`, `max`: some
/// output is defuzzified by the bisector / a maximum.
std::vector<std::pair<std::string, std::string>> adaptive_support(const Context& c, bool area, bool max);

/// `text` with every `@` replaced by the prefix NAME_.
std::string dz_text(const Context& c, std::string text);

}  // namespace fuzzy::detail::codegen
