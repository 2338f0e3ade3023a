#pragma once
/// \file surface_table.hpp
/// A compiled form of a two-input engine: one output's control surface as a table of exact values
/// on a grid, evaluated by bilinear interpolation, with a certified maximum error against
/// the exact engine over the whole input box (docs/surface-table.md).
///
///     fuzzy::Engine kp = fuzzy::load_engine("rules/paper/kp.ini");
///     fuzzy::SurfaceTable t = fuzzy::SurfaceTable::compile(kp, {.grid_x = 33, .grid_y = 33});
///     double k = t(0.1, -0.4);        // noexcept, no allocation, a few ns
///     t.certified_error();            // |t(x, y) − kp(x, y)| ≤ this for every (x, y) in the box
///     std::string c = t.to_c_header("kp_table");   // for a microcontroller
///
/// The certificate is computed, not estimated: over boxes of the input space, each rule's firing
/// degree is enclosed in an interval (membership functions are bounded on an interval from their
/// critical points; t-norms, s-norms and hedges are monotone), and because the aggregated set grows
/// pointwise with the firing degrees, the centroid over a box is enclosed by the roots of two
/// shifted moments (the lowest set on one side of c, the highest on the other). Boxes are split
/// where the bound is loosest until it is within `tolerance` of an error actually attained at a
/// point, so the certificate is both safe and tight.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Bounds on an output over the box [x0, x1] × [y0, y1] of a two-input engine: every value the
/// exact engine takes there lies in [first, second] (up to floating-point rounding; a margin of
/// 64 ulps of the output range is included). The same conditions as SurfaceTable::compile apply.
/// @throws fuzzy::Error when the engine is outside what can be bounded (see SurfaceTable::compile).
std::pair<double, double> output_bounds(const Engine& engine, std::size_t output, double x0, double x1,
                                        double y0, double y1);

class SurfaceTable {
 public:
  /// Where the nodes go along each input.
  enum class Placement {
    /// Both of the others, keeping the table with the smaller certified error (uniform on a tie).
    automatic,
    /// The range ends and the input terms' vertices (and other critical points) first, then
    /// midpoints inserted one at a time where the interpolation is worst (a column or row at
    /// once): nodes crowd where the surface bends. Lookup through a bucket index (one
    /// multiplication, one table read, one comparison) and one division.
    graded,
    uniform,  ///< equally spaced; lookup by one multiplication
  };
  struct Options {
    std::size_t output = 0;   ///< which output of the engine
    std::size_t grid_x = 33;  ///< nodes along the first input (≥ 2), both range ends included
    std::size_t grid_y = 33;  ///< nodes along the second input (≥ 2)
    Placement placement = Placement::automatic;
    /// Stop refining when the certified bound is within this relative distance of the largest
    /// error attained at an evaluated point (0.01: the certificate is at most 1 % above the truth).
    double tolerance = 0.01;
    std::size_t max_boxes = 2'000'000;  ///< refinement budget (boxes bounded in all)
  };

  /// Tabulates the exact engine at the grid's nodes and certifies the interpolation error.
  /// Conditions: two inputs; the output is Mamdani with the centroid, exact integration,
  /// piecewise-linear terms, minimum or product implication and maximum aggregation, no
  /// conclusion hedges, no lock_previous, no conditions on outputs; input terms of the shapes
  /// whose extremes on an interval are known (all but dsigmoid, psigmoid and formulas).
  /// @throws fuzzy::Error naming the first condition the engine does not meet.
  static SurfaceTable compile(const Engine& engine, const Options& options);
  static SurfaceTable compile(const Engine& engine) { return compile(engine, Options{}); }

  /// The interpolated value; inputs outside their ranges are clamped to them, NaN gives NaN.
  double operator()(double x, double y) const noexcept;

  /// max over the box of |table − engine|, certified (an upper bound).
  double certified_error() const noexcept { return certified_; }
  /// The largest |table − engine| found at an evaluated point (a lower bound of the true maximum).
  double attained_error() const noexcept { return attained_; }
  /// Where the attained error was found.
  std::pair<double, double> worst_point() const noexcept { return worst_; }
  /// Boxes bounded while certifying.
  std::size_t boxes() const noexcept { return boxes_; }

  Placement placement() const noexcept { return uniform_ ? Placement::uniform : Placement::graded; }
  /// The nodes along each input, ascending, both range ends included.
  const std::vector<double>& nodes_x() const noexcept { return xs_; }
  const std::vector<double>& nodes_y() const noexcept { return ys_; }
  std::size_t grid_x() const noexcept { return nx_; }
  std::size_t grid_y() const noexcept { return ny_; }
  std::pair<double, double> range_x() const noexcept { return {x0_, x1_}; }
  std::pair<double, double> range_y() const noexcept { return {y0_, y1_}; }
  /// Node values, row-major: value(i, j) = values()[i * grid_y() + j] at
  /// (nodes_x()[i], nodes_y()[j]).
  const std::vector<double>& values() const noexcept { return values_; }
  const std::string& input_x() const noexcept { return names_[0]; }
  const std::string& input_y() const noexcept { return names_[1]; }
  const std::string& output_name() const noexcept { return names_[2]; }

  /// A self-contained C99 header (also valid C++) with the table as `static const double` data and
  /// an inline function `double <name>(double x, double y)` computing exactly what operator()
  /// computes, the certificate in its comment. `name` must be a C identifier.
  /// @throws fuzzy::Error when `name` is not an identifier.
  std::string to_c_header(const std::string& name) const;

 private:
  SurfaceTable() = default;
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
  double inv_hx_ = 1, inv_hy_ = 1;
  std::size_t nx_ = 2, ny_ = 2;
  std::vector<double> values_;
  std::vector<double> xs_, ys_;
  bool uniform_ = false;
  // Graded lookup: buckets of equal width, each no wider than the narrowest cell, holding the cell
  // that contains the bucket's start.
  std::vector<unsigned short> map_x_, map_y_;
  double inv_bx_ = 1, inv_by_ = 1;
  double certified_ = 0, attained_ = 0;
  std::pair<double, double> worst_{0, 0};
  std::size_t boxes_ = 0;
  std::vector<std::string> names_{"x", "y", "z"};
};

}  // namespace fuzzy
