#pragma once
/// \file csv_eval.hpp
/// The CSV side of `fuzzy eval` (docs/cli.md), apart from main() so that the fuzz harness and the
/// tests drive the same code as the command line.
///
///     std::istringstream in("e,de\n0,0\n");
///     std::ostringstream out, err;
///     int rc = fuzzy_cli::eval_csv(engine, in, "points.csv", out, err);   // out: "e,de,kp\n0,0,0.666...\n"
#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/number.hpp"

namespace fuzzy_cli {

using Number = fuzzy::NumberText;

/// A CSV cell or the VALUE of NAME=VALUE: fuzzy::read_number.
inline Number read_value(std::string_view s, double& out) { return fuzzy::read_number(s, out); }

/// The message for a value `text` of `what` (e.g. "'de'") that read_value refused: "expected a
/// number for 'de', found '0.2x'", or "'1e-400' for 'de' is out of range for a double (...)".
std::string number_error(const std::string& what, std::string_view text, Number why);

/// User text for a message: control bytes and bytes that are not UTF-8 written as \xNN, and
/// cut after `limit` characters with "…".
std::string printable(std::string_view s, std::size_t limit = 40);

/// The strings joined with `sep` between them.
std::string join(const std::vector<std::string>& v, const char* sep);

/// The engine's input names as users see them (display_name()), in order.
std::vector<std::string> input_names(const fuzzy::Engine& engine);

/// The input that `name` names (its identifier or its file's spelling), or npos.
std::size_t find_input(const fuzzy::Engine& engine, std::string_view name);

/// The input that made Engine::evaluate return `status` (not ok): the first NaN one, or the first
/// outside its range whose out_of_range is error.
std::size_t refused_input(const fuzzy::Engine& engine, std::span<const double> inputs, fuzzy::Status status);

/// "input 'de' is nan: the outputs are nan" (or "... is outside its range (out_of_range = error)...").
std::string refusal(const fuzzy::Engine& engine, std::size_t input, fuzzy::Status status);

/// Reads the header and rows of `in`, writes the header plus the outputs' names, then one line per
/// row (inputs, outputs) to `out`. Columns are named as the engine's file names the variables
/// (either spelling is accepted in the header, display_name() is written). A row whose input is NaN
/// or rejected as out of range is written with NaN outputs and reported on `err`
/// (file:line:column); the result is then 1, else 0.
/// @throws fuzzy::Error naming file:line:column at the first malformed line (header, field count,
///         number); nothing is written for that line, the lines before it are written.
int eval_csv(const fuzzy::Engine& engine, std::istream& in, const std::string& file, std::ostream& out,
             std::ostream& err);

}  // namespace fuzzy_cli
