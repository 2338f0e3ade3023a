#pragma once
// The I/O pieces every program of apps/ shares (flags and I/O only, docs/architecture.md):
// number formatting, column padding, writing files, running gnuplot, the command line's
// conventions (exit statuses, parse errors, whole-number checks), printing an error.
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace report {

namespace fs = std::filesystem;

/// printf-formatted, "inf" / "-inf" for infinities.
std::string show(double v, const char* fmt = "%.4g");
/// %.17g: reads back to the same double.
std::string exact(double v);
/// `s` padded with spaces to `width` characters (UTF-8 aware), on the left when `right`.
std::string pad(const std::string& s, std::size_t width, bool right);
/// A number for JSON: non-finite values (+inf: never settled; NaN: diverged) have no JSON form
/// and are written as null.
nlohmann::ordered_json json_number(double v);

/// Writes `text` to `p` (binary), through fuzzy::write_text_file. @throws fuzzy::Error "cannot
/// write 'p': REASON".
void write_text(const fs::path& p, const std::string& text);

/// `s` in single quotes for /bin/sh.
std::string shell_quote(const std::string& s);
/// Runs a shell command with stdout and stderr captured in `output`; its exit status, -1 if it
/// could not start or did not exit.
int run_command(const std::string& cmd, std::string& output);
/// gnuplot's PNG terminal, "pngcairo", else "png", "" for none; nullopt when gnuplot cannot be
/// run. `has_svg` tells whether it has the svg terminal.
std::optional<std::string> gnuplot_png_terminal(bool& has_svg);
/// Runs `gnuplot` (by default the one on the PATH) on `script` from the script's folder, where the
/// relative paths of every script the programs write resolve; false when it failed (`log`: its
/// output).
bool run_gnuplot(const fs::path& script, std::string& log, const fs::path& gnuplot = "gnuplot");

/// The exit status of a mistake on the command line. Every program exits with 0 on success, 1
/// when the work fails (a bad input file, a failed run, an output that cannot be written) and 2
/// on a usage error.
inline constexpr int usage_status = 2;

/// "Exit status: 0 success, 1 <failure>, 2 usage error (...)": the --help footer of every program.
std::string exit_status_help(std::string_view failure);

/// Parses the command line with the conventions of every program: `--help` ends with
/// exit_status_help(failure), a parse error is printed as "<program>: error: <message>" and a
/// hint to run --help. Returns nullopt to go on, else the exit status: 0 after --help or
/// --version, usage_status after a parse error. `print` false: nothing printed (MPI ranks > 0).
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv,
                                      std::string_view failure, bool print = true);

/// A CLI11 check of a whole number in [lo, hi], with readable messages: "'2x' is not a whole
/// number", "0 is not in [1, 100000]".
CLI::Validator whole_number_in(long long lo, long long hi);

/// Prints an error on stderr and returns exit code 1: a located fuzzy::Error (robot::ConfigError
/// too) as its compiler-style diagnostic, any other as "<program>: error: <message>".
int print_error(std::string_view program, const std::exception& e);

}  // namespace report
