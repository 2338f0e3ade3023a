#pragma once
// The I/O pieces every program of apps/ shares (flags and I/O only, docs/architecture.md):
// number formatting, column padding, writing files, running gnuplot, printing an error.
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

/// Writes `text` to `p` (binary). @throws std::runtime_error "cannot write p".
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

/// Prints an error on stderr and returns exit code 1: a located fuzzy::Error (robot::ConfigError
/// too) as its compiler-style diagnostic, any other as "<program>: error: <message>".
int print_error(std::string_view program, const std::exception& e);

}  // namespace report
