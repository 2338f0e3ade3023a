#pragma once
// The float and fixed-point backend (docs/codegen.md, "Float and fixed point"): grid-path plans
// whose output cells are partition cells (Grid::cells). scalar.cpp builds the model below from the
// plan and writes the C; scalar_bound.cpp computes the certified bound on |generated - exact| by a
// forward error analysis of the same operations over sub-boxes of the inputs' cells.
//
// Both read the operation sequence of one output cell from cell_sums() below, written once over an
// "arithmetic": the emitter's (C text) and the analysis's (enclosures with error bounds), so the
// analysis follows the code the emitter writes, operation by operation.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "codegen.hpp"

namespace fuzzy::detail::codegen::scalar {

constexpr int degree_bits = 30;  // fixed point: degrees and the cells' sums carry 30 fraction bits

// One branch of an input's cell search, in the order of the evaluator's tests (evaluator.hpp,
// partition_degrees). `test` is the branch's upper end: x < edge (lt) or x <= edge (le); the last
// branch has none. Degrees: below/above (the input clamped) the evaluator's values at the range's
// end; zero: both 0; rise: lo = (x - b0) / (b1 - b0); inner: lo = (b1 - x) / w, hi = (x - b0) / w;
// fall: hi = x == b0 ? 1 : (b1 - x) / (b1 - b0).
struct Piece {
  enum Type { below, above, zero, rise, inner, fall } type = zero;
  enum Test { lt, le, none } test = none;
  double edge = 0.0;
  std::size_t k = 0;                // the cell: terms k and k + 1
  double x0 = 0.0, x1 = 0.0;        // the real inputs reaching it (a closed hull inside the range)
  double b0 = 0.0, b1 = 0.0;        // the line's ends (rise: a0, peak 0; fall: last peak, c)
  double dlo = 0.0, dhi = 0.0;      // below/above: the evaluator's degrees at the range's end
  // Fixed point: the degree is ((X * 2^E - B) * R + 2^(S-1)) >> S (rise, inner) or
  // ((B - X * 2^E) * R + 2^(S-1)) >> S (fall), with B = floor or ceil of b * 2^(frac + E).
  int E = 0, S = 0;
  std::int64_t B = 0, R = 0;
  double rho = 0.0;                 // |R / R_real - 1|
};

struct Input {
  double lo = 0.0, hi = 0.0;
  OutOfRange oor = OutOfRange::clamp;
  std::size_t stride = 0;
  int frac = 0;                     // fixed point: real = q * 2^-frac
  std::int64_t qlo = 0, qhi = 0;    // the range in q: ceil(lo 2^frac), floor(hi 2^frac)
  std::vector<Piece> pieces;        // below, above, then the reachable branches in order
};

struct Cell {
  double p, w;                      // the output cell [p, p + w]
  std::uint32_t falling, rising;
};

struct Model {
  bool fixed = false;               // q15 / q31
  int qbits = 0;                    // 15 or 31: the I/O type's value bits
  std::string c_type;               // "float", "int16_t", "int32_t"
  std::vector<Input> inputs;
  std::vector<Cell> cells;
  double out_lo = 0.0, out_hi = 0.0;
  double fallback = 0.0;            // the output's value when nothing fires (lock_range applied)
  double zref = 0.0;                // fixed point: the cells' positions are taken from zref
  int out_frac = 0;                 // fixed point: real = q * 2^-out_frac
  int G = 0;                        // fixed point: fraction bits of the cells' positions and sums
  std::int64_t out_qlo = 0, out_qhi = 0;
};

/// The model of `c.plan` for c.options.scalar. @throws fuzzy::Error "cannot generate NAME in
/// TYPE: ...; use --scalar double" when the plan is not of the admitted shape.
Model build_model(const Context& c);

// The result of the analysis (scalar_bound.cpp).
struct Bound {
  double value = 0.0;               // the certified bound, output units
  std::size_t boxes = 0;            // sub-boxes of the finest subdivision used
  bool fallback_reached = false;    // some input may fire nothing (the fallback is written)
};
Bound certify(const Context& c, const Model& m);

// One output cell's area and moment in s (evaluator.hpp, partition_cell), operation by operation,
// on an arithmetic `ar` whose values have type Ar::T. Constants come from ar.constant(real value).
// nonneg() marks the results the fixed-point code keeps >= 0 (their real values are >= 0).
template <class Ar>
void cell_sums(Ar& ar, const typename Ar::T& A, const typename Ar::T& B, typename Ar::T& area,
               typename Ar::T& moment) {
  using T = typename Ar::T;
  const T half = ar.constant(0.5), one = ar.constant(1.0);
  const T c = ar.sub(one, A);
  const T area_a = ar.sub(A, ar.mul(ar.mul(half, A), A));
  const T moment_a = ar.add(ar.mul(ar.mul(ar.mul(half, A), c), c),
                            ar.mul(ar.mul(ar.mul(A, A), ar.sub(ar.constant(3.0), ar.mul(ar.constant(2.0), A))),
                                   ar.constant(1.0 / 6.0, 6)));
  const T area_b = ar.sub(B, ar.mul(ar.mul(half, B), B));
  const T moment_b = ar.add(ar.mul(ar.mul(ar.mul(B, B), B), ar.constant(1.0 / 3.0, 3)),
                            ar.mul(ar.mul(half, B), ar.sub(one, ar.mul(B, B))));
  const T t = ar.min(ar.min(A, B), half);
  const T area_m = ar.sub(t, ar.mul(t, t));
  area = ar.nonneg(ar.sub(ar.add(area_a, area_b), area_m));
  moment = ar.nonneg(ar.sub(ar.add(moment_a, moment_b), ar.mul(half, area_m)));
}

}  // namespace fuzzy::detail::codegen::scalar
