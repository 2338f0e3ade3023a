#pragma once
// The harness of the code generator's tests (tests/codegen): generated files written to a fresh
// directory, compiled with the C compilers found at configure time (together with the generic
// driver tests/codegen/driver.c), run on rows of inputs, and their hex-float outputs read back for
// comparison with fuzzy::Engine.
//
//     const auto cc = codegen_test::compiler("cc");          // nullopt: WARN("skipped: cc not found")
//     const auto dir = codegen_test::fresh_dir("kp_cc");
//     codegen_test::write_generated(dir, "kp", fuzzy::generate_c(engine, {"kp"}));
//     const auto exe = codegen_test::build_driver(*cc, dir, {"kp"});   // REQUIREs a clean compile
//     const auto rows = codegen_test::run_driver(exe, dir, points, 2); // status and outputs per row
#include <catch2/catch.hpp>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <sys/wait.h>
#include <vector>

#include "fuzzy/codegen.hpp"
#include "fuzzy/engine.hpp"

#ifndef FUZZYTRACK_CC
#define FUZZYTRACK_CC ""
#endif
#ifndef FUZZYTRACK_CLANG
#define FUZZYTRACK_CLANG ""
#endif

namespace codegen_test {

namespace fs = std::filesystem;

/// The flags every generated file must compile cleanly with (docs/codegen.md).
inline const std::string strict_flags = "-std=c99 -pedantic -Wall -Wextra -Wconversion -Werror -ffp-contract=off";

/// The path of a C compiler found at configure time: "cc" (gcc) or "clang"; nullopt when it was not found.
inline std::optional<std::string> compiler(std::string_view which) {
  const std::string path = which == "clang" ? FUZZYTRACK_CLANG : FUZZYTRACK_CC;
  if (path.empty()) return std::nullopt;
  return path;
}

/// The source directory's file (engines, the driver).
inline fs::path source_path(const std::string& relative) { return fs::path(FUZZYTRACK_SOURCE_DIR) / relative; }

/// An empty directory for one test's files under the build tree (removed first if it exists).
inline fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::path(FUZZYTRACK_CODEGEN_WORK) / tag;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  REQUIRE(f.good());
}

inline std::string read_file(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Writes dir/NAME.h and dir/NAME.c.
inline void write_generated(const fs::path& dir, const std::string& name, const fuzzy::GeneratedC& g) {
  write_file(dir / (name + ".h"), g.header);
  write_file(dir / (name + ".c"), g.source);
}

/// A shell-quoted word.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Result {
  int status = -1;  ///< the command's exit status (-1: did not run or was killed)
  std::string output;  ///< its standard output and error together
};

/// Runs `command` with sh, its output (stdout and stderr, where the command does not redirect them)
/// captured through a file in `dir`.
inline Result run(const std::string& command, const fs::path& dir) {
  const fs::path log = dir / "command.log";
  const int rc = std::system(("{ " + command + "; } > " + quote(log.string()) + " 2>&1").c_str());
  Result r;
  r.output = read_file(log);
  if (rc != -1 && WIFEXITED(rc)) r.status = WEXITSTATUS(rc);
  return r;
}

/// How to build the driver of one generated engine.
struct DriverOptions {
  std::string name;              ///< the generated name (NAME.h, NAME.c in the directory)
  std::string type = "double";   ///< CG_T: double, float, int16_t, int32_t
  bool stateful = false;         ///< lock_previous: NAME_evaluate takes a state
  std::string extra = "";        ///< more flags, e.g. "-DCG_FROM_DOUBLE=KP_FROM_DOUBLE -O0"
  std::string optimise = "-O2";
  std::vector<std::string> more_sources{};  ///< other C files to compile in (paths)
};

/// Compiles dir/NAME.c and the driver with `cc` and the strict flags into dir/NAME_driver; REQUIREs
/// a clean compile (the compiler's output is shown otherwise). Returns the program's path.
inline fs::path build_driver(const std::string& cc, const fs::path& dir, const DriverOptions& o) {
  std::string upper = o.name;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const fs::path exe = dir / (o.name + "_driver");
  std::string cmd = quote(cc) + " " + strict_flags + " " + o.optimise + " -I" + quote(dir.string()) +
                    " -DCG_NAME=" + o.name + " -DCG_UPPER=" + upper + " -DCG_T=" + o.type +
                    " -DCG_STATEFUL=" + (o.stateful ? "1" : "0") + " " + o.extra + " " +
                    quote((dir / (o.name + ".c")).string()) + " " +
                    quote(source_path("tests/codegen/driver.c").string());
  for (const std::string& s : o.more_sources) cmd += " " + quote(s);
  cmd += " -o " + quote(exe.string()) + " -lm";
  const Result r = run(cmd, dir);
  INFO(cmd << "\n" << r.output);
  REQUIRE(r.status == 0);
  REQUIRE(r.output.empty());  // not a warning
  return exe;
}

/// One row of the driver's output.
struct Row {
  int status = -1;
  std::vector<double> out;
};

/// Runs the driver `exe` on `rows` (each of `inputs` numbers, row-major), written as hex floats to
/// a file in `dir`, and reads back its rows of `outputs` outputs. REQUIREs that it ran and printed
/// one well-formed row per input row.
inline std::vector<Row> run_driver(const fs::path& exe, const fs::path& dir, const std::vector<double>& rows,
                                   std::size_t inputs, std::size_t outputs, const std::string& runner = "") {
  const fs::path in = dir / "inputs.txt", out = dir / "outputs.txt";
  {
    std::string text;
    char buf[64];
    for (std::size_t k = 0; k < rows.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%a", rows[k]);
      text += buf;
      text += (k + 1) % inputs == 0 ? '\n' : ' ';
    }
    write_file(in, text);
  }
  const std::string cmd = (runner.empty() ? "" : runner + " ") + quote(exe.string()) + " " + quote(in.string()) +
                          " > " + quote(out.string());
  const Result r = run(cmd, dir);
  INFO(cmd << "\n" << r.output);
  REQUIRE(r.status == 0);
  std::vector<Row> result;
  std::istringstream s(read_file(out));
  std::string line;
  while (std::getline(s, line)) {
    std::istringstream ls(line);
    Row row;
    std::string word;
    ls >> row.status;
    while (ls >> word) row.out.push_back(std::strtod(word.c_str(), nullptr));
    REQUIRE(row.out.size() == outputs);
    result.push_back(std::move(row));
  }
  REQUIRE(result.size() * inputs == rows.size());
  return result;
}

/// The distance in units in the last place between two doubles (0 for equal values and for two
/// NaNs; a huge number when only one is NaN).
inline std::uint64_t ulp_distance(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : UINT64_MAX;
  if (a == b) return 0;
  auto key = [](double v) {
    const auto u = std::bit_cast<std::uint64_t>(v);
    constexpr std::uint64_t sign = std::uint64_t{1} << 63;  // -m below +m, -0 == +0
    return (u & sign) != 0 ? sign - (u & ~sign) : sign + u;
  };
  const std::uint64_t ka = key(a), kb = key(b);
  return ka > kb ? ka - kb : kb - ka;
}

/// `count` seeded points, uniform in each input's range widened by `widen` of its width on each side
/// (so that clamping is exercised), row-major.
inline std::vector<double> seeded_points(const fuzzy::Engine& engine, std::size_t count, unsigned seed,
                                         double widen = 0.1) {
  std::mt19937_64 rng(seed);
  const auto& ins = engine.spec().inputs;
  std::vector<std::uniform_real_distribution<double>> dist;
  for (const auto& v : ins) {
    const double w = v.max - v.min;
    dist.emplace_back(v.min - widen * w, v.max + widen * w);
  }
  std::vector<double> rows;
  rows.reserve(count * ins.size());
  for (std::size_t k = 0; k < count; ++k) {
    for (auto& d : dist) rows.push_back(d(rng));
  }
  return rows;
}

/// The engine on the same rows, in order, through one workspace: the status and outputs of each.
inline std::vector<Row> engine_rows(const fuzzy::Engine& engine, const std::vector<double>& rows) {
  const std::size_t ni = engine.input_count(), no = engine.output_count();
  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<Row> result;
  std::vector<double> out(no);
  for (std::size_t k = 0; k * ni < rows.size(); ++k) {
    const fuzzy::Status st = engine.evaluate(std::span<const double>(rows.data() + k * ni, ni), out, ws);
    result.push_back({static_cast<int>(st), out});
  }
  return result;
}

}  // namespace codegen_test
