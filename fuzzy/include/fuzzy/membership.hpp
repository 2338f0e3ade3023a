#pragma once
/// \file membership.hpp
/// Membership functions as value types: a std::variant of small structs, evaluated without virtual
/// calls or allocation.
///
///     auto mf = fuzzy::make_membership("trimf", {-1.0, -0.5, 0.0});   // MATLAB alias of triangle
///     fuzzy::membership(mf, -0.75);                                    // 0.5
///
/// Parameter conventions follow fuzzylite's and MATLAB's (documented per type below and in
/// docs/membership-functions.md). make_membership validates and throws fuzzy::Error.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace fuzzy {

/// Triangle with feet a, c and peak b (a ≤ b ≤ c, a < c). a == b or b == c gives a shoulder.
struct Triangle {
  double a, b, c;
  bool operator==(const Triangle&) const = default;
};
/// Trapezoid with feet a, d and plateau [b, c] (a ≤ b ≤ c ≤ d, a < d).
struct Trapezoid {
  double a, b, c, d;
  bool operator==(const Trapezoid&) const = default;
};
/// 1 on [start, end], 0 elsewhere.
struct Rectangle {
  double start, end;
  bool operator==(const Rectangle&) const = default;
};
/// exp(-(x-mean)²/(2σ²)), σ > 0.
struct Gaussian {
  double mean, sigma;
  bool operator==(const Gaussian&) const = default;
};
/// Left gaussian (mean1, sigma1) below mean1, 1 on [mean1, mean2], right gaussian above mean2
/// (MATLAB gauss2mf: parameters sigma1 mean1 sigma2 mean2 there; here stored by meaning).
struct Gaussian2 {
  double mean1, sigma1, mean2, sigma2;
  bool operator==(const Gaussian2&) const = default;
};
/// Generalized bell 1/(1+|(x-center)/width|^(2·slope)), width ≠ 0.
struct Bell {
  double center, width, slope;
  bool operator==(const Bell&) const = default;
};
/// 1/(1+exp(-slope·(x-inflection))).
struct Sigmoid {
  double inflection, slope;
  bool operator==(const Sigmoid&) const = default;
};
/// Difference of sigmoids |sig(left, rising) − sig(right, falling)| (fuzzylite's; Octave's dsigmf
/// clips the difference to [0, 1] instead), each sig = 1/(1+exp(-slope(x-inflection))).
struct SigmoidDifference {
  double left, rising, falling, right;
  bool operator==(const SigmoidDifference&) const = default;
};
/// Product of sigmoids: sig(left, rising) · sig(right, falling).
struct SigmoidProduct {
  double left, rising, falling, right;
  bool operator==(const SigmoidProduct&) const = default;
};
/// S-shaped spline from 0 at start to 1 at end (MATLAB smf), start < end.
struct SShape {
  double start, end;
  bool operator==(const SShape&) const = default;
};
/// Z-shaped spline from 1 at start to 0 at end (MATLAB zmf), start < end.
struct ZShape {
  double start, end;
  bool operator==(const ZShape&) const = default;
};
/// Pi-shaped: S from bottom_left to top_left, 1, Z from top_right to bottom_right (MATLAB pimf).
struct PiShape {
  double bottom_left, top_left, top_right, bottom_right;
  bool operator==(const PiShape&) const = default;
};
/// Ramp from 0 at start to 1 at end (falling when end < start); start ≠ end.
struct Ramp {
  double start, end;
  bool operator==(const Ramp&) const = default;
};
/// Raised cosine centred at center with support width: 0.5(1+cos(2π(x-center)/width)) on |x-c| ≤ w/2.
struct Cosine {
  double center, width;
  bool operator==(const Cosine&) const = default;
};
/// Concave: (end-inflection)/(2·end-inflection-x) for inflection ≤ end and x < end, 1 beyond
/// (mirrored when inflection > end), as fuzzylite's Concave.
struct Concave {
  double inflection, end;
  bool operator==(const Concave&) const = default;
};
/// Spike: exp(-|10(x-center)/width|), width > 0 (fuzzylite's Spike).
struct Spike {
  double center, width;
  bool operator==(const Spike&) const = default;
};
/// Binary (fuzzylite 6.0 semantics): 1 for x ≥ start when direction > start (e.g. +inf), 1 for
/// x ≤ start when direction < start (e.g. -inf), else 0. direction ≠ start.
struct Binary {
  double start, direction;
  bool operator==(const Binary&) const = default;
};
/// Piecewise-linear through points (x non-decreasing, y in [0, 1]): linear interpolation inside
/// [x_first, x_last] and the end values held outside, as fuzzylite's Discrete.
struct PiecewiseLinear {
  std::vector<std::pair<double, double>> points;
  bool operator==(const PiecewiseLinear&) const = default;
};
/// Singleton at value: membership 1 at exactly value, 0 elsewhere. In a Mamdani output it acts as a
/// weighted-average location; in a weighted-average/sum output it is the Sugeno constant.
struct Singleton {
  double value;
  bool operator==(const Singleton&) const = default;
};
/// First-order Takagi-Sugeno output term: c_1·x_1 + … + c_n·x_n + c_0 over the engine's n inputs
/// (coefficients in input order, then the constant: MATLAB's `linear` [c1 … cn c0], fuzzylite's
/// Linear). Only in weighted-average / weighted-sum outputs; membership() gives NaN (it needs the
/// inputs, which only the engine has).
struct Linear {
  std::vector<double> coefficients;
  bool operator==(const Linear&) const = default;
};
/// A formula over the engine's input and output variables (fuzzylite's Function term), e.g.
/// "fabs(outputFx - trueFx)"; see fuzzy/expression.hpp for the grammar. Only in weighted-average /
/// weighted-sum outputs, where it gives the rule's value; membership() gives NaN.
struct Function {
  std::string formula;
  bool operator==(const Function&) const = default;
};

using Membership = std::variant<Triangle, Trapezoid, Rectangle, Gaussian, Gaussian2, Bell, Sigmoid,
                                SigmoidDifference, SigmoidProduct, SShape, ZShape, PiShape, Ramp,
                                Cosine, Concave, Spike, Binary, PiecewiseLinear, Singleton, Linear,
                                Function>;

/// μ(x) ∈ [0, 1]. NaN gives NaN. `eps` is the absolute tolerance used in comparisons of x against
/// vertices: 0 for exact semantics, 1e-6 to reproduce fuzzylite 6.0 (a triangle returns exactly 1
/// within eps of its peak).
double membership(const Membership& mf, double x, double eps = 0.0) noexcept;

/// Builds a membership function from a type name and its parameters, in the order of the type's
/// documentation above. Accepts the long names (triangle, trapezoid, rectangle, gaussian, gaussian2,
/// bell, sigmoid, dsigmoid, psigmoid, sshape, zshape, pishape, ramp, cosine, concave, spike, binary,
/// points, singleton) and the MATLAB/Octave aliases (trimf, trapmf, gaussmf, gauss2mf, gbellmf,
/// sigmf, dsigmf, psigmf, smf, zmf, pimf), case-insensitively. MATLAB aliases take MATLAB's
/// parameter order (gaussmf: sigma mean; gauss2mf: sigma1 mean1 sigma2 mean2; gbellmf: a b c;
/// sigmf: a c; dsigmf/psigmf: a1 c1 a2 c2). "constant" is an alias of singleton; "linear" takes
/// c_1 … c_n c_0 (its arity is checked by the engine against the input count). A Function is
/// built directly: `fuzzy::Function{"sin(x) / x"}`.
/// @throws fuzzy::Error naming the type and the bad parameter (no position: callers attach it).
Membership make_membership(std::string_view type, std::span<const double> params);

/// Canonical (long) type name of a membership function, e.g. "triangle".
std::string_view type_name(const Membership& mf) noexcept;
/// The parameters in the canonical order of the long name (points are flattened x0 y0 x1 y1 ...;
/// a Function has none: its formula is the text).
std::vector<double> parameters(const Membership& mf);
/// All long names and aliases accepted by make_membership (for diagnostics and --help).
std::span<const std::string> membership_type_names();

/// True when μ is piecewise linear (triangle, trapezoid, rectangle, ramp, points, binary): the
/// exact centroid path applies.
bool is_piecewise_linear(const Membership& mf) noexcept;
/// For piecewise-linear functions: the abscissae where the slope may change (vertices), ascending.
/// Rectangle and binary jumps are reported as vertices too. Empty for other types.
std::vector<double> vertices(const Membership& mf);
/// The closed interval outside which μ is 0 ([-inf, inf] when it never vanishes).
std::pair<double, double> support(const Membership& mf) noexcept;

/// True for the terms Tsukamoto inference can invert (monotonic: ramp, sigmoid, sshape, zshape,
/// concave), as fuzzylite's.
bool is_monotonic(const Membership& mf) noexcept;
/// Tsukamoto: the z where a monotonic term reaches degree w ∈ (0, 1] (the exact inverse), given
/// the output range [lo, hi] for a sigmoid's unbounded ends. NaN for other types.
double tsukamoto(const Membership& mf, double w, double lo, double hi) noexcept;
/// The same as fuzzylite 6.0 computes it, for its compatibility mode: its SShape, ZShape and
/// Concave inverses are not inverses (SShape/ZShape above one half add where they should
/// subtract, Concave divides by μ(w) instead of w); docs/defuzzification.md shows by how much.
double tsukamoto_fuzzylite(const Membership& mf, double w, double lo, double hi) noexcept;

}  // namespace fuzzy
