#pragma once
/// \file csv_eval.hpp
/// The CSV side of `fuzzy eval` (docs/cli.md), apart from main() so that the fuzz harness and the
/// tests drive the same code as the command line.
///
///     std::istringstream in("e,de\n0,0\n");
///     std::ostringstream out, err;
///     int rc = fuzzy_cli::eval_csv(engine, in, "points.csv", out, err);   // out: "e,de,kp\n0,0,0.666...\n"
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"

namespace fuzzy_cli {

/// A decimal number, nan or inf ("+" allowed), as in CSV cells and NAME=VALUE arguments.
bool parse_value(std::string_view s, double& out);

/// The strings joined with `sep` between them.
std::string join(const std::vector<std::string>& v, const char* sep);

/// The engine's input names, in order.
std::vector<std::string> input_names(const fuzzy::Engine& engine);

/// Reads the header and rows of `in`, writes the header plus the outputs' names, then one line per
/// row (inputs, outputs) to `out`. A row whose input is NaN or rejected as out of range is written
/// with NaN outputs and reported on `err` (file:line:column); the result is then 1, else 0.
/// @throws fuzzy::Error naming file:line:column at the first malformed line (header, field count,
///         number); nothing is written for that line, the lines before it are written.
int eval_csv(const fuzzy::Engine& engine, std::istream& in, const std::string& file, std::ostream& out,
             std::ostream& err);

}  // namespace fuzzy_cli
