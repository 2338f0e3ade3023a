#pragma once
// The C code generator (docs/codegen.md): a backend of the engine's plan (engine/plan.hpp), as the
// evaluator is. driver.cpp writes NAME.h and the start of NAME.c and picks the backend:
//   grid.cpp      the grid path (Path::grid) in double, straight-line code;
//   general*.cpp  every other plan the exact mode evaluates, in double;
//   scalar*.cpp   float, q15 and q31, with the certified error bound written into the header.
// c_text.cpp holds the C spellings of numbers and names that every backend uses.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/codegen.hpp"
#include "../engine/plan.hpp"

namespace fuzzy::detail::codegen {

struct Context {
  const Plan& plan;
  const CodegenOptions& options;
  std::string name;   // the C prefix, e.g. "kp"
  std::string upper;  // the same upper-cased, e.g. "KP" (KP_INPUTS, KP_OUTPUTS)
  bool stateful;      // plan.stateful: NAME_evaluate takes a NAME_state* first
};

// Each backend returns the definitions of NAME.c that follow the driver's preamble (a comment,
// `#include "NAME.h"`, <math.h>, <stdint.h>, <stddef.h>): its static const data, its static functions and
// the public NAME_evaluate with the signature NAME.h declares. No mutable globals, no allocation.
//
// The header's state type, for an engine with lock_previous (Context::stateful), is
//   typedef struct NAME_state { double previous[NAME_OUTPUTS]; } NAME_state;
// (the last finite value per output; float for --scalar float), set to NaN by NAME_init, which the driver writes.
std::string emit_grid(const Context& c);     // Path::grid, double
std::string emit_general(const Context& c);  // any other exact-mode plan, double

// --- the general backend's pieces (general*.cpp) --------------------------------------------
// Terms and hedges in C (general_terms.cpp). emit_term_support writes the static functions the
// expressions below call, only those the plan's terms and hedges use.
std::string emit_term_support(const Context& c);
/// A C expression (type double) of the membership of `mf` at `x`, the value
/// fuzzy::membership(mf, x, c.plan.eps) computes; `x` is a side-effect-free C expression of type double.
/// @throws fuzzy::Error for a term the generator does not admit (Function).
std::string c_membership(const Context& c, const Membership& mf, std::string_view x);
/// `mu` with `hedges` applied as Engine::Impl::slot_membership applies them (the last first).
std::string c_hedged(const Context& c, const std::vector<Hedge>& hedges, std::string_view mu);
/// `mu` with one hedge applied (hedge.hpp's apply), or its inverse (apply_inverse).
std::string c_hedge(const Context& c, Hedge h, std::string_view mu, bool inverse);
/// apply(t, a, b), apply(s, a, b) and implicate(t, mu, degree) of norms.hpp as C expressions; the
/// operands are side-effect-free C expressions (implicate's `degree` may appear twice).
std::string c_tnorm(const Context& c, TNorm t, std::string_view a, std::string_view b);
std::string c_snorm(const Context& c, SNorm s, std::string_view a, std::string_view b);
std::string c_implicate(const Context& c, TNorm t, std::string_view mu, std::string_view degree);
/// Tsukamoto's z where the monotonic term `mf` reaches `w` (fuzzy::tsukamoto, or
/// tsukamoto_fuzzylite under Integration::fuzzylite), given the output range; "NAN" for others.
std::string c_tsukamoto(const Context& c, const Membership& mf, std::string_view w, double lo, double hi);
// Defuzzification of one Mamdani output (general_defuzzify*.cpp): the definition of
//   static double NAME_defuzzify_<o>(size_t n, const size_t slot[], const double degree[])
// returning what Engine::Impl::defuzzify(o, ws) returns when gather(o, ws) has left the n
// activated (consequent set, degree) pairs in slot[] and degree[] (Method fast_centroid, exact,
// adaptive; scratch arrays are block-local, sized from the plan).
std::string emit_defuzzify(const Context& c, std::size_t o);

// What the header says for float / q15 / q31, and the source (scalar.cpp).
struct ScalarHeader {
  std::string c_type;      // "float", "int16_t", "int32_t"
  std::string declarations;  // format description, conversion macros, the certified bound (#define NAME_ERROR_BOUND ...)
  double bound;            // the certified bound on |generated - exact| in output units
};
ScalarHeader scalar_header(const Context& c);
std::string emit_scalar(const Context& c);

// --- C spellings (c_text.cpp) ------------------------------------------------------------------
/// A double as a C99 constant expression that denotes it exactly: a hexadecimal floating literal
/// ("0x1.8p+1", "-0x0p+0"), HUGE_VAL / -HUGE_VAL for infinities, NAN for a NaN (needs <math.h>).
std::string c_double(double v);
/// A float the same way, with the f suffix ("0x1.99999ap-4f", HUGE_VALF, NAN).
std::string c_float(float v);
/// The least float >= v and the greatest float <= v (for comparisons: for every float x,
/// x < v <=> x < float_up(v) and x > v <=> x > float_down(v)).
float float_up(double v) noexcept;
float float_down(double v) noexcept;
/// `s` as a C comment's text: no "*/", no line breaks, ASCII only (other bytes as \xNN).
std::string c_comment(std::string_view s);
/// A valid C identifier from `s` (letters, digits, _; a leading digit prefixed with _).
std::string c_identifier(std::string_view s);

}  // namespace fuzzy::detail::codegen
