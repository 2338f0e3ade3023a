/// \file fuzzy_main.cpp
/// The `fuzzy` command-line tool (docs/cli.md): flags and I/O only; the algorithms are in
/// fuzzy/analysis.hpp (check, explain, surface) and fuzzy/io/description.hpp (engine files).
///
///     fuzzy eval rules/paper/kp.ini points.csv      # CSV in, CSV out
///     fuzzy check rules/paper/kp.ini                # summary and warnings
///     fuzzy explain rules/paper/kp.ini e=0.3 de=-0.7
///     fuzzy surface rules/paper/kp.ini --out plots/
///     fuzzy convert rules/paper/kp.ini kp.json         # between formats, by extension
///     fuzzy compile rules/paper/kp.ini --grid 33 --out kp_table.h   # certified C lookup table
///     fuzzy codegen rules/paper/kp.ini --out gen/     # the engine as C99: gen/kp.h, gen/kp.c
///
/// Exit codes: 0 success, 1 error (engine, data, I/O; or warnings with check --werror), 2 usage.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common.hpp"
#include "csv_eval.hpp"
#include "fuzzy_codegen.hpp"
#include "fuzzy/analysis.hpp"
#include "fuzzy/fuzzy.hpp"
#include "fuzzy/io/encoding.hpp"

namespace {

namespace fs = std::filesystem;

/// A mistake on the command line (exit code 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using fuzzy_cli::input_names;
using fuzzy_cli::join;

/// "" when `s` is an integer in [lo, hi] (stored in `v`), else why not: "'2x' is not a number",
/// "-5 is not in [0, 100000]".
std::string integer_in(const std::string& s, long long lo, long long hi, long long& v) {
  const char* last = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), last, v);
  if (s.empty() || p != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
    return "'" + fuzzy_cli::printable(s) + "' is not a number";
  if (ec == std::errc::result_out_of_range || v < lo || v > hi) {
    return fuzzy_cli::printable(s) + " is not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  return "";
}

/// A CLI11 check of an integer option: integer_in's words.
CLI::Validator integer_range(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) {
        long long v = 0;
        return integer_in(s, lo, hi, v);
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// A CLI11 check of a number option >= 0.
CLI::Validator non_negative_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        const fuzzy_cli::Number r = fuzzy_cli::read_value(s, v);
        if (r == fuzzy_cli::Number::invalid) return "'" + fuzzy_cli::printable(s) + "' is not a number";
        if (r != fuzzy_cli::Number::ok) return fuzzy_cli::number_error("the option", s, r);
        if (!(v >= 0.0) || std::isinf(v)) return fuzzy_cli::printable(s) + " is not a finite number >= 0";
        return "";
      },
      "NUMBER >= 0");
}

/// Reads an engine file of any known format (by extension) and builds it. `notes`: print the
/// reader's notes (EngineSpec::notes) on standard error as warnings; check lists them itself.
/// --encoding: the character encoding of every engine file read ("" detects it).
std::string file_encoding;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
/// --block: the FUNCTION_BLOCK of an .fcl file that holds several ("" the first).
std::string function_block;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

fuzzy::Engine load_any(const std::string& path, const fuzzy::ReadOptions& options = {}, bool notes = true) {
  fuzzy::ReadOptions read = options;
  if (read.encoding.empty()) read.encoding = file_encoding;
  if (read.function_block.empty()) read.function_block = function_block;
  fuzzy::EngineSpec spec = fuzzy::read_any_engine(path, read);
  if (notes) {
    for (const fuzzy::ReadingNote& n : spec.notes)
      std::cerr << fuzzy::format({fuzzy::Diagnostic::Kind::reading, n.message, n.where}) << "\n";
  }
  try {
    return fuzzy::Engine(std::move(spec));
  } catch (const fuzzy::Error& e) {
    throw e.at(fuzzy::SourceLocation{path, 0, 0, {}});  // errors without a position name the file
  }
}

/// --compat and --resolution applied to a loaded engine.
fuzzy::Engine with_mode(fuzzy::Engine engine, const std::string& compat, int resolution) {
  // --compat: compute as the peer would if it read this engine (its sampling, tolerances, Sugeno
  // averaging, conclusion hedges, out-of-range rule).
  if (!compat.empty()) return engine.emulating(fuzzy::parse_integration(compat), resolution);
  if (resolution > 0) {
    if (engine.spec().integration == fuzzy::Integration::exact) {
      std::cerr
          << "fuzzy: warning: --resolution has no effect with exact integration (add --compat fuzzylite, "
             "octave or jfuzzylogic)\n";
      return engine;
    }
    return engine.with_integration(engine.spec().integration, resolution);
  }
  return engine;
}

// ------------------------------------------------------------------------------------------------
// eval

int run_eval(const std::string& engine_path, const std::string& csv_path, const std::string& compat,
             int resolution) {
  const fuzzy::Engine engine = with_mode(load_any(engine_path, fuzzy::ReadOptions{compat, ""}), compat, resolution);
  const std::string file = csv_path.empty() || csv_path == "-" ? "<stdin>" : csv_path;
  std::istringstream in_file;
  if (file != "<stdin>") in_file.str(fuzzy::read_text_file(csv_path, "CSV file"));
  std::istream& in = file == "<stdin>" ? std::cin : in_file;

  return fuzzy_cli::eval_csv(engine, in, file, std::cout, std::cerr);
}

// ------------------------------------------------------------------------------------------------
// check

int run_check(const std::string& engine_path, bool werror) {
  const fuzzy::Engine engine = load_any(engine_path, {}, false);  // validates everything
  std::cout << fuzzy::summary(engine.spec()) << std::flush;
  const std::vector<fuzzy::Diagnostic> warnings = fuzzy::check_engine(engine.spec());
  for (const fuzzy::Diagnostic& d : warnings) std::cerr << fuzzy::format(d) << "\n";
  std::cerr << std::flush;
  if (warnings.empty()) {
    std::cout << "valid, no warnings\n";
    return 0;
  }
  std::cout << "valid, " << warnings.size() << (warnings.size() == 1 ? " warning" : " warnings")
            << (werror ? " (errors with --werror)" : "") << "\n";
  return werror ? 1 : 0;
}

// ------------------------------------------------------------------------------------------------
// explain

int run_explain(const std::string& engine_path, const std::vector<std::string>& assignments,
                const std::string& compat, int resolution, int width, int height) {
  const fuzzy::Engine engine = with_mode(load_any(engine_path, fuzzy::ReadOptions{compat, ""}), compat, resolution);
  const std::vector<std::string> known = input_names(engine);
  std::vector<std::optional<double>> values(known.size());
  std::vector<std::size_t> argument(known.size());  // input -> its argument (1-based)
  for (std::size_t n = 0; n < assignments.size(); ++n) {
    const std::string& a = assignments[n];
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos) {
      throw UsageError("expected NAME=VALUE, found '" + fuzzy_cli::printable(a) + "' (inputs: " + join(known, ", ") +
                       ")");
    }
    const std::string name = a.substr(0, eq);
    const std::size_t i = fuzzy_cli::find_input(engine, name);
    if (i == std::string::npos)
      throw UsageError("unknown input '" + fuzzy_cli::printable(name) + "'" + fuzzy::suggest(name, known));
    double v = 0.0;
    if (const fuzzy_cli::Number r = fuzzy_cli::read_value(a.substr(eq + 1), v); r != fuzzy_cli::Number::ok)
      throw UsageError(fuzzy_cli::number_error("input '" + known[i] + "'", a.substr(eq + 1), r));
    if (values[i]) throw UsageError("input '" + known[i] + "' given twice");
    values[i] = v;
    argument[i] = n + 1;
  }
  std::vector<double> inputs;
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (!values[i])
      throw UsageError("missing value for input '" + known[i] + "' (give " + known[i] + "=VALUE)");
    inputs.push_back(*values[i]);
  }
  std::cout << fuzzy::explain(engine, inputs, width, height) << std::flush;
  // As in eval: an input the engine refuses (NaN, or outside its range with out_of_range = error)
  // is an error of that argument once the explanation (with its NaN outputs) is written.
  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<double> outputs(engine.output_count());
  const fuzzy::Status status = engine.evaluate(inputs, outputs, ws);
  if (status == fuzzy::Status::ok) return 0;
  const std::size_t i = fuzzy_cli::refused_input(engine, inputs, status);
  std::cerr << "fuzzy: error: argument " << argument[i] << " ('" << fuzzy_cli::printable(assignments[argument[i] - 1])
            << "'): " << fuzzy_cli::refusal(engine, i, status) << "\n";
  return 1;
}

// ------------------------------------------------------------------------------------------------
// surface

int run_surface(const std::string& engine_path, int grid, const std::string& out_dir) {
  const fuzzy::Engine engine = load_any(engine_path);
  const fuzzy::Surface s = fuzzy::sample_surface(engine, grid);
  std::string csv = join(s.columns, ",") + "\n";
  for (const auto& row : s.rows) {
    for (std::size_t c = 0; c < row.size(); ++c)
      csv += fuzzy::format_number(row[c]) + (c + 1 < row.size() ? "," : "\n");
  }
  if (out_dir.empty()) {
    std::fputs(csv.c_str(), stdout);
    return 0;
  }
  const fs::path dir(out_dir);
  fuzzy::make_output_directory(dir);
  fuzzy::write_text_file(dir / "surface.csv", csv);
  std::cout << "wrote " << (dir / "surface.csv").string() << "\n";

  bool has_svg = false;
  const std::optional<std::string> png = report::gnuplot_png_terminal(has_svg);
  if (!png) {
    std::cerr << "fuzzy: warning: gnuplot not found in PATH: wrote the CSV only (apt-get install gnuplot)\n";
    return 0;
  }
  const fuzzy::PlotTerminals terminals{*png, has_svg};
  if (terminals.png.empty() && !terminals.svg) {
    std::cerr
        << "fuzzy: warning: gnuplot has neither a png nor an svg terminal: wrote the CSV and scripts only\n";
  }
  const fuzzy::EngineSpec& spec = engine.spec();
  std::vector<std::pair<std::string, std::string>> scripts;  // stem, text
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const std::string stem = spec.outputs.size() == 1 ? "surface" : "surface_" + spec.outputs[o].display_name();
    scripts.emplace_back(stem, fuzzy::gnuplot_surface_script(s, o, stem, terminals));
  }
  auto add_terms = [&](const auto& v) {
    const std::string stem = "terms_" + v.display_name();
    scripts.emplace_back(stem, fuzzy::gnuplot_terms_script(v.display_name(), v.min, v.max, v.terms, stem, terminals));
  };
  for (const auto& v : spec.inputs) add_terms(v);
  for (const auto& v : spec.outputs) add_terms(v);
  int failures = 0;
  for (const auto& [stem, text] : scripts) {
    fuzzy::write_text_file(dir / (stem + ".gp"), text);
    if (terminals.png.empty() && !terminals.svg) continue;
    std::string log;
    if (!report::run_gnuplot(dir / (stem + ".gp"), log)) {
      std::cerr << "fuzzy: warning: gnuplot failed on " << (dir / (stem + ".gp")).string() << "\n";
      ++failures;
      continue;
    }
    for (const char* ext : {".png", ".svg"}) {
      if (fs::exists(dir / (stem + ext))) std::cout << "wrote " << (dir / (stem + ext)).string() << "\n";
    }
  }
  return failures > 0 ? 1 : 0;
}

// ------------------------------------------------------------------------------------------------
// convert

int run_convert(const std::string& in, const std::string& out) {
  const fuzzy::EngineSpec spec = fuzzy::read_any_engine(in, fuzzy::ReadOptions{"", file_encoding, function_block});
  try {
    const fuzzy::Engine engine(spec);  // the engine must be valid before it is written anywhere
  } catch (const fuzzy::Error& e) {
    throw e.at(fuzzy::SourceLocation{in, 0, 0, {}});
  }
  if (const fs::path dir = fs::path(out).parent_path(); !dir.empty()) fuzzy::make_output_directory(dir);
  for (const std::string& file : fuzzy::write_any_engine(spec, out)) std::cout << "wrote " << file << "\n";
  return 0;
}

// ------------------------------------------------------------------------------------------------
// compile

// "33" or "33x17": nodes per input.
std::pair<std::size_t, std::size_t> parse_grid(const std::string& g) {
  const std::size_t x = g.find_first_of("xX");
  auto one = [&](const std::string& s) {
    long long v = 0;
    const std::string why = integer_in(s, 2, 100000, v);
    if (!why.empty()) throw UsageError("--grid: '" + fuzzy_cli::printable(g) + "' is not N or NXxNY: " + why);
    return static_cast<std::size_t>(v);
  };
  if (x == std::string::npos) return {one(g), one(g)};
  return {one(g.substr(0, x)), one(g.substr(x + 1))};
}

int run_compile(const std::string& engine_path, const std::string& output, const std::string& grid,
                const std::string& placement, double tolerance, std::string name, const std::string& out) {
  const fuzzy::Engine engine = load_any(engine_path);
  fuzzy::SurfaceTable::Options o;
  if (!output.empty()) {
    const auto& outputs = engine.spec().outputs;
    const auto it = std::find_if(outputs.begin(), outputs.end(), [&](const auto& v) { return v.is_called(output); });
    o.output = it != outputs.end() ? static_cast<std::size_t>(it - outputs.begin()) : engine.output_index(output);
  }
  std::tie(o.grid_x, o.grid_y) = parse_grid(grid);
  using Placement = fuzzy::SurfaceTable::Placement;
  o.placement = placement == "uniform" ? Placement::uniform : placement == "graded" ? Placement::graded : Placement::automatic;
  o.tolerance = tolerance;
  fuzzy::SurfaceTable t = [&] {
    try {
      return fuzzy::SurfaceTable::compile(engine, o);
    } catch (const fuzzy::Error& e) {
      throw e.at(fuzzy::SourceLocation{engine_path, 0, 0, {}});
    }
  }();
  if (name.empty()) name = t.output_name() + "_table";
  const std::string header = t.to_c_header(name);
  std::ostream& info = out.empty() ? std::cerr : std::cout;
  info << name << ": output '" << t.output_name() << "', " << t.grid_x() << " x " << t.grid_y() << " "
       << (t.placement() == Placement::uniform ? "uniform" : "graded") << " nodes over "
       << t.input_x() << " x " << t.input_y() << "; certified max error " << fuzzy::format_number(t.certified_error())
       << " (attained " << fuzzy::format_number(t.attained_error()) << " at " << t.input_x() << " = "
       << fuzzy::format_number(t.worst_point().first) << ", " << t.input_y() << " = "
       << fuzzy::format_number(t.worst_point().second) << "; " << t.boxes() << " boxes bounded)\n";
  if (out.empty()) {
    std::cout << header;
    return 0;
  }
  fuzzy::write_text_file(out, header);
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace

static int run(int argc, char** argv) {  // main without its last catch
  const std::string version = "fuzzy " FUZZYTRACK_VERSION;
  CLI::App app{
      "Evaluate, check, explain, plot and convert fuzzy engines described in .ini/.json/.xml files "
      "(docs/cli.md, docs/engine-files.md).",
      "fuzzy"};
  app.set_version_flag("--version", version);
  app.require_subcommand(1);

  std::string engine_path;
  std::string compat;
  int resolution = 0;
  auto add_mode_options = [&](CLI::App* sub) {
    sub->add_option("--compat", compat,
                    "read and integrate like a peer: fuzzylite (midpoint rule, 100 samples), octave "
                    "(trapezoid rule, 101 samples) or jfuzzylogic (its readings of .fcl, 1000 samples); "
                    "exact by default")
        ->check(CLI::IsMember({"fuzzylite", "octave", "jfuzzylogic", "exact"}));
    sub->add_option("--resolution", resolution, "samples of the --compat mode (0 = its default)")
        ->check(integer_range(0, 100000000));
  };

  CLI::App* eval = app.add_subcommand("eval", "evaluate the engine on CSV rows (first line: input names)");
  std::string csv_path;
  eval->add_option("ENGINE", engine_path, "engine description (.ini, .json, .xml)")->required();
  eval->add_option("FILE", csv_path, "CSV input (default: standard input)");
  add_mode_options(eval);

  CLI::App* check = app.add_subcommand("check", "validate the engine, print a summary and warnings");
  bool werror = false;
  check->add_option("ENGINE", engine_path, "engine description (.ini, .json, .xml)")->required();
  check->add_flag("--werror", werror, "exit with status 1 when there are warnings");

  CLI::App* explain = app.add_subcommand("explain", "show how one evaluation comes about (text rule viewer)");
  std::vector<std::string> assignments;
  int width = 60;
  int height = 12;
  explain->add_option("ENGINE", engine_path, "engine description (.ini, .json, .xml)")->required();
  explain->add_option("INPUTS", assignments, "one NAME=VALUE per input, e.g. e=0.3 de=-0.7")->required();
  explain->add_option("--width", width, "columns of the plot of the aggregated set")
      ->check(integer_range(10, 400));
  explain->add_option("--height", height, "rows of the plot of the aggregated set")
      ->check(integer_range(2, 100));
  add_mode_options(explain);

  CLI::App* surface = app.add_subcommand("surface",
                                         "control surface of a one- or two-input engine as CSV, "
                                         "and with --out gnuplot PNG/SVG plots");
  int grid = 41;
  std::string out_dir;
  surface->add_option("ENGINE", engine_path, "engine description (.ini, .json, .xml)")->required();
  surface->add_option("--grid", grid, "points per input (default 41)")->check(integer_range(2, 10000));
  surface->add_option("--out", out_dir,
                      "directory for surface.csv, gnuplot scripts and plots "
                      "(default: CSV to standard output)");

  CLI::App* convert = app.add_subcommand(
      "convert",
      "convert an engine file to another format, chosen by OUT's extension: .ini (with its .rules "
      "files next to it), .json or .xml (self-contained, rules inline), .fis (MATLAB / Octave), .fll "
      "(fuzzylite) or .fcl (IEC 61131-7); what the target format cannot express is refused with an "
      "error naming it");
  std::string convert_out;
  convert->add_option("IN", engine_path, "engine file to read (.ini, .json, .xml, .fis, .fll, .fcl)")->required();
  convert->add_option("OUT", convert_out,
                      "file to write (.ini, .json, .xml, .fis, .fll, .fcl); existing files are replaced")
      ->required();

  CLI::App* compile = app.add_subcommand(
      "compile",
      "tabulate one output of a two-input engine on a grid for bilinear interpolation, certify the "
      "table's maximum error against the exact engine, and write it as a C header (docs/surface-table.md)");
  std::string compile_output, compile_grid = "33", compile_placement = "auto", compile_name, compile_out;
  double compile_tolerance = 0.01;
  compile->add_option("ENGINE", engine_path, "engine description (.ini, .json, .xml, .fll, .fis, .fcl)")->required();
  compile->add_option("--output", compile_output, "the output to tabulate (default: the first)");
  compile->add_option("--grid", compile_grid, "nodes per input: N or NXxNY (default 33)");
  compile->add_option("--placement", compile_placement,
                      "graded: nodes where the surface bends; uniform: equally spaced, faster lookup; auto: "
                      "whichever certifies the smaller error (default)")
      ->check(CLI::IsMember({"auto", "graded", "uniform"}));
  compile->add_option("--tolerance", compile_tolerance,
                      "refine the certificate until it is within this relative distance of an attained "
                      "error (default 0.01)")
      ->check(non_negative_number());
  compile->add_option("--name", compile_name, "C name of the function (default OUTPUT_table)");
  compile->add_option("--out", compile_out, "header file to write (default: standard output)");

  CLI::App* codegen = app.add_subcommand(
      "codegen", "generate the engine as dependency-free C99, DIR/NAME.h and DIR/NAME.c (docs/codegen.md)");
  std::string codegen_out, codegen_name, codegen_scalar = "double";
  codegen->add_option("ENGINE", engine_path, "engine description (.ini, .json, .xml, .fll, .fis, .fcl)")->required();
  codegen->add_option("--out", codegen_out, "directory for NAME.h and NAME.c (created if needed)")->required();
  codegen->add_option("--name", codegen_name, "prefix of the C identifiers (default: the engine file's stem)")
      ->check(CLI::Validator(
          [](std::string& n) -> std::string {
            return fuzzy_cli::codegen_default_name(n) == n ? "" : "'" + fuzzy_cli::printable(n) + "' is not a C identifier";
          },
          "C_IDENTIFIER"));
  codegen->add_option("--scalar", codegen_scalar, "arithmetic of the generated code: double (default), float, q15, q31")
      ->check(CLI::IsMember({"double", "float", "q15", "q31"}));

  for (CLI::App* sub : {eval, check, explain, surface, convert, compile, codegen}) {
    sub->set_version_flag("--version", version);
    sub->add_option("--encoding", file_encoding,
                    "character encoding of the engine file: utf-8, windows-1250, windows-1252, windows-1254 or "
                    "windows-1251 "
                    "(default: detected)")
        ->check(CLI::Validator(
            [](std::string& name) -> std::string {
              if (!fuzzy::canonical_encoding(name).empty()) return "";
              return "unknown encoding '" + name + "' (known: " + join(fuzzy::known_encodings(), ", ") + ")";
            },
            "NAME"));
    sub->add_option("--block", function_block,
                    "the FUNCTION_BLOCK to read from an .fcl file that holds several (default: the first)");
  }

  if (argc > 1 && argv[1][0] != '-') {
    const std::vector<std::string> commands{"eval", "check", "explain", "surface", "convert", "compile", "codegen"};
    if (std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
      std::cerr << "fuzzy: error: unknown command '" << argv[1] << "'" << fuzzy::suggest(argv[1], commands)
                << "\nRun with --help for more information.\n";
      return 2;
    }
  }
  // The parser's messages read like the others' ("fuzzy: error: ..."); --help states the exit status.
  if (const auto rc = report::parse_command_line(app, argc, argv,
                                                 "an error in the engine, the data or a file (also a NaN input)"))
    return *rc;

  try {
    if (eval->parsed()) return run_eval(engine_path, csv_path, compat, resolution);
    if (check->parsed()) return run_check(engine_path, werror);
    if (explain->parsed()) return run_explain(engine_path, assignments, compat, resolution, width, height);
    if (surface->parsed()) return run_surface(engine_path, grid, out_dir);
    if (convert->parsed()) return run_convert(engine_path, convert_out);
    if (codegen->parsed())
      return fuzzy_cli::run_codegen(load_any(engine_path), engine_path, codegen_out, codegen_name, codegen_scalar);
    if (compile->parsed()) {
      return run_compile(engine_path, compile_output, compile_grid, compile_placement, compile_tolerance, compile_name,
                         compile_out);
    }
  } catch (const UsageError& e) {
    std::cerr << "fuzzy: error: " << e.what() << "\nRun with --help for more information.\n";
    return 2;
  } catch (const std::exception& e) {
    return report::print_error("fuzzy", e);
  }
  return 2;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {  // setting up the options or writing an error message threw: still no abort
    std::fputs("fuzzy: error: unexpected failure\n", stderr);
    return 1;
  }
}
