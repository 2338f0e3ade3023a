#pragma once
/// \file analysis.hpp
/// Static checks of an engine and the text and plot views of the `fuzzy` tool (docs/cli.md):
/// what `fuzzy check`, `fuzzy explain` and `fuzzy surface` compute, callable from code and tests.
///
///     fuzzy::EngineSpec spec = fuzzy::read_engine_spec("rules/paper/kp.ini");
///     for (const fuzzy::Diagnostic& d : fuzzy::check_engine(spec))
///       std::cerr << fuzzy::format(d) << '\n';   // "kp.rules:4:9: warning: ... [-Wduplicate-rule]"
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/variable.hpp"

namespace fuzzy {

/// One finding of check_engine. Warnings only: an engine that builds is valid.
struct Diagnostic {
  enum class Kind {
    uncovered_input,      ///< part of an input's range where every term is 0
    rule_never_fires,     ///< an antecedent that is 0 for every input (or a rule of weight 0)
    duplicate_rule,       ///< same antecedent and consequent as an earlier rule
    contradicting_rules,  ///< same antecedent as an earlier rule, another term for the same output
    unused_input_term,    ///< an input term no rule mentions
    unused_output_term,   ///< an output term no rule concludes
    missing_combination,  ///< two-input engine of and-rules: a (row, column) cell with no rule
    no_rules,             ///< an engine without rules: every output is always its default
    unconcluded_output,   ///< an output no rule concludes: it is always its default
    reading,              ///< a ReadingNote of the reader: read as the home tool reads it
  };
  Kind kind = Kind::uncovered_input;
  std::string message;
  SourceLocation where{};  ///< the rule, term or variable concerned; line 0 when unknown
};

/// Stable names of the kinds, as printed after a warning: "uncovered-input", "rule-never-fires",
/// "duplicate-rule", "contradicting-rules", "unused-input-term", "unused-output-term",
/// "missing-combination", "no-rules", "unconcluded-output", "reading".
std::string_view name(Diagnostic::Kind kind) noexcept;

/// Checks what users get wrong in an engine that is otherwise valid (variables validated and rules
/// resolved, as read_engine_spec returns them). Input regions are scanned on a fine grid of each
/// range plus every term's vertices and the midpoints between them, so gaps between piecewise-linear
/// terms are found exactly; a rule "never fires" only when that is certain for any t-norm. An engine
/// without rules gets the one warning no_rules (not one per unused term), an output no rule
/// concludes the one warning unconcluded_output. The reader's notes (EngineSpec::notes) come first,
/// as warnings of kind reading.
std::vector<Diagnostic> check_engine(const EngineSpec& spec);

/// "file:line:col: warning: message [-Wkind]" with the line and a caret, like a compiler; without
/// the position parts when they are unknown.
std::string format(const Diagnostic& d);

/// Abscissae covering [lo, hi]: `n` equal steps, every term's vertices and support ends inside the
/// range, and the midpoint of each pair of neighbours. Sorted, without duplicates.
std::vector<double> sample_points(std::span<const Term> terms, double lo, double hi, int n = 1000);

/// The closed intervals of [v.min, v.max] where every term of v is 0, as found on sample_points;
/// a single point has first == second.
std::vector<std::pair<double, double>> uncovered_regions(const InputVariable& v);

/// The control surface of a one- or two-input engine.
struct Surface {
  std::vector<std::string> columns;       ///< input names, then output names (display_name())
  std::vector<std::vector<double>> rows;  ///< one row per point, values in column order
  std::size_t inputs = 0;                 ///< 1 or 2
  int grid = 0;                           ///< points per input
};

/// Evaluates the engine at `grid` equally spaced points of each input's range (both ends
/// included): a curve for one input, grid × grid points for two (the second input varies fastest).
/// @throws fuzzy::Error when the engine has more than two inputs or grid < 2.
Surface sample_surface(const Engine& engine, int grid = 41);

/// The summary `fuzzy check` prints: variables with ranges and terms, operators, defuzzifiers,
/// rule count.
std::string summary(const EngineSpec& spec);

/// The rule viewer of `fuzzy explain`: each input's memberships (nonzero ones marked '*'), the rules
/// that fire with their strengths and positions, each output term's activation, an ASCII plot of
/// the aggregated set (`width` × `height` characters) and the result.
/// @throws fuzzy::Error when inputs.size() differs from the engine's input count.
std::string explain(const Engine& engine, std::span<const double> inputs, int width = 60, int height = 12);

/// The aggregated set of `output` after evaluating `inputs`, drawn in `width` × `height` characters
/// over the output's range, with the result marked below the axis.
std::string plot_aggregated(const Engine& engine, std::span<const double> inputs, std::size_t output,
                            double result, int width = 60, int height = 12);

/// gnuplot terminals to draw with: the PNG terminal ("pngcairo" or "png", "" for none) and
/// whether "svg" exists.
struct PlotTerminals {
  std::string png;
  bool svg = false;
};

/// A self-contained gnuplot script (data inline) drawing output `output` of `surface` as a 3-D
/// surface (pm3d, its colour bar named after the output, with contour lines on the base labelled
/// with their levels) for two inputs or a curve for one, into
/// `stem`.png and `stem`.svg (relative to gnuplot's working directory).
std::string gnuplot_surface_script(const Surface& surface, std::size_t output, const std::string& stem,
                                   const PlotTerminals& terminals);

/// A gnuplot script drawing the terms of a variable over [lo, hi] into `stem`.png and `stem`.svg.
std::string gnuplot_terms_script(const std::string& variable, double lo, double hi,
                                 std::span<const Term> terms, const std::string& stem,
                                 const PlotTerminals& terminals);

}  // namespace fuzzy
