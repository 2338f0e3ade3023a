// The general C backend (fuzzy/src/codegen/general*.cpp; docs/codegen.md, "The general backend"):
// engines that are not the grid path, generated in double, compiled with cc and clang under the
// strict flags and run on seeded points (plus NaN, infinite, boundary and out-of-range rows) against
// fuzzy::Engine, which is verified against fuzzylite, Octave and closed forms elsewhere:
// |generated - engine| <= 1e-12 max(1, |engine|), the same statuses, NaN where it gives NaN.
// The engines are listed in tests/codegen/general/engines.txt (the one list; a script may run
// the same tests with FUZZYTRACK_CODEGEN_POINTS=N to use N points on every engine).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "codegen_harness.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/membership.hpp"

namespace {

namespace fs = std::filesystem;
using codegen_test::Row;

struct Listed {
  std::string path;    // as listed
  fs::path file;       // where it is read
  std::size_t points;  // seeded points
  bool peer;           // a peer's installed example (absolute path; skipped when absent)
};

std::vector<Listed> listed_engines() {
  std::istringstream in(codegen_test::read_file(codegen_test::source_path("tests/codegen/general/engines.txt")));
  std::vector<Listed> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Listed e;
    ls >> e.path >> e.points;
    REQUIRE(!ls.fail());
    e.peer = !e.path.empty() && e.path[0] == '/';
    e.file = e.peer ? fs::path(e.path) : codegen_test::source_path(e.path);
    if (const char* n = std::getenv("FUZZYTRACK_CODEGEN_POINTS")) e.points = std::strtoul(n, nullptr, 10);
    out.push_back(e);
  }
  REQUIRE(out.size() >= 10);
  return out;
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Rows beyond the seeded ones: each input NaN, infinite, at its range's ends and outside it, with
// the other inputs at their midpoints; and a NaN with another input out of range (NaN wins).
std::vector<double> special_rows(const fuzzy::Engine& e) {
  const auto& ins = e.spec().inputs;
  std::vector<double> mid;
  for (const auto& v : ins) mid.push_back(0.5 * (v.min + v.max));
  std::vector<double> rows;
  for (std::size_t i = 0; i < ins.size(); ++i) {
    const double w = ins[i].max - ins[i].min;
    for (double x : {nan, inf, -inf, ins[i].min, ins[i].max, ins[i].min - 0.5 * w, ins[i].max + 0.5 * w}) {
      std::vector<double> r = mid;
      r[i] = x;
      rows.insert(rows.end(), r.begin(), r.end());
    }
    for (std::size_t j = 0; j < ins.size(); ++j) {
      if (j == i) continue;
      std::vector<double> r = mid;
      r[i] = ins[i].max + w;
      r[j] = nan;
      rows.insert(rows.end(), r.begin(), r.end());
    }
  }
  return rows;
}

bool agrees(double generated, double engine) {
  if (std::isnan(engine) || std::isnan(generated)) return std::isnan(engine) && std::isnan(generated);
  if (generated == engine) return true;  // infinities
  return std::fabs(generated - engine) <= 1e-12 * std::max(1.0, std::fabs(engine));
}

// Generates `e` (as `name`), compiles it with each C compiler found and compares it on the rows.
// Returns how many rows gave each status (0, 1, 2) in the engine.
std::vector<std::size_t> check_engine(const fuzzy::Engine& e, const std::string& tag, std::size_t points) {
  const std::string name = "gen";
  const fuzzy::GeneratedC g = fuzzy::generate_c(e, {name});
  std::vector<double> rows = codegen_test::seeded_points(e, points, 20261218);
  const std::vector<double> special = special_rows(e);
  rows.insert(rows.end(), special.begin(), special.end());
  const std::vector<Row> want = codegen_test::engine_rows(e, rows);
  bool stateful = false;
  for (const auto& ov : e.spec().outputs) stateful = stateful || ov.lock_previous;
  std::vector<std::size_t> statuses(3);
  for (const Row& r : want) ++statuses.at(static_cast<std::size_t>(r.status));
  for (const char* which : {"cc", "clang"}) {
    const auto cc = codegen_test::compiler(which);
    if (!cc) {
      WARN("skipped: " << which << " not found");
      continue;
    }
    const fs::path dir = codegen_test::fresh_dir("general_" + tag + "_" + which);
    codegen_test::write_generated(dir, name, g);
    codegen_test::DriverOptions opt;
    opt.name = name;
    opt.stateful = stateful;
    const fs::path exe = codegen_test::build_driver(*cc, dir, opt);
    const std::vector<Row> got = codegen_test::run_driver(exe, dir, rows, e.input_count(), e.output_count());
    REQUIRE(got.size() == want.size());
    std::size_t bad = 0;
    std::string first;
    for (std::size_t k = 0; k < got.size(); ++k) {
      bool ok = got[k].status == want[k].status;
      for (std::size_t o = 0; o < want[k].out.size(); ++o) ok = ok && agrees(got[k].out[o], want[k].out[o]);
      if (ok) continue;
      if (bad++ == 0) {
        std::ostringstream s;
        s.precision(17);
        s << "row " << k << ": in";
        for (std::size_t i = 0; i < e.input_count(); ++i) s << " " << rows[k * e.input_count() + i];
        s << "; generated " << got[k].status;
        for (double v : got[k].out) s << " " << v;
        s << "; engine " << want[k].status;
        for (double v : want[k].out) s << " " << v;
        first = s.str();
      }
    }
    INFO(tag << " with " << which << ": " << bad << " of " << got.size() << " rows differ; first: " << first);
    CHECK(bad == 0);
  }
  return statuses;
}

std::string tag_of(const std::string& path) {
  std::string t = fs::path(path).parent_path().filename().string() + "_" + fs::path(path).stem().string();
  for (char& ch : t)
    if (std::isalnum(static_cast<unsigned char>(ch)) == 0) ch = '_';
  return t;
}

}  // namespace

TEST_CASE("general backend: the repository's engines agree with fuzzy::Engine", "[codegen][general]") {
  std::size_t n = 0;
  for (const Listed& l : listed_engines()) {
    if (l.peer) continue;
    INFO(l.path);
    const fuzzy::Engine e = fuzzy::load_engine(l.file.string());
    const std::vector<std::size_t> st = check_engine(e, tag_of(l.path), l.points);
    CHECK(st[1] > 0);  // the NaN rows
    bool error_input = false;
    for (const auto& v : e.spec().inputs)
      error_input = error_input || v.out_of_range.value_or(e.spec().out_of_range) == fuzzy::OutOfRange::error;
    if (error_input) CHECK(st[2] > 0);
    ++n;
  }
  CHECK(n >= 10);
}

TEST_CASE("general backend: fuzzylite's examples and Octave's demos agree with fuzzy::Engine",
          "[codegen][general][peers]") {
  std::size_t n = 0;
  for (const Listed& l : listed_engines()) {
    if (!l.peer || !fs::exists(l.file)) continue;
    INFO(l.path);
    check_engine(fuzzy::load_engine(l.file.string()), tag_of(l.path), l.points);
    ++n;
  }
  if (n == 0) WARN("skipped: neither fuzzylite's examples nor Octave's fuzzy-logic-toolkit demos are installed");
}

TEST_CASE("general backend: every membership type is generated", "[codegen][general]") {
  // every_term.ini has each type of fuzzy::Membership as an input term (Linear in its output;
  // Function is refused, below): a type added to the variant without a C spelling fails here.
  const fuzzy::Engine e = fuzzy::load_engine(codegen_test::source_path("tests/codegen/general/every_term.ini").string());
  std::set<std::size_t> seen;
  for (const auto& v : e.spec().inputs)
    for (const auto& t : v.terms) seen.insert(t.mf.index());
  for (const auto& v : e.spec().outputs)
    for (const auto& t : v.terms) seen.insert(t.mf.index());
  const fuzzy::GeneratedC g = fuzzy::generate_c(e, {"gen"});
  for (std::size_t k = 0; k < std::variant_size_v<fuzzy::Membership>; ++k) {
    if (k == fuzzy::Membership(fuzzy::Function{"x"}).index()) continue;
    INFO("variant alternative " << k);
    CHECK(seen.count(k) == 1);
  }
  for (const auto& t : e.spec().inputs[0].terms) {
    const std::string call = "gen_mf_" + std::string(fuzzy::type_name(t.mf));
    INFO(call);
    CHECK(g.source.find(call) != std::string::npos);
  }
  check_engine(e, "every_term_types", 2000);
}

TEST_CASE("general backend: Function terms are refused with a clear message", "[codegen][general]") {
  const fs::path dir = codegen_test::fresh_dir("general_function");
  codegen_test::write_file(dir / "f.ini",
                           "[engine]\nrule = if x is low then y is f\n[input x]\nrange = 0 1\n"
                           "term low = ramp 1 0\n[output y]\nrange = 0 2\ndefuzzifier = weighted_average\n"
                           "term f = function x * x + 1\n");
  const fuzzy::Engine e = fuzzy::load_engine((dir / "f.ini").string());
  REQUIRE_THROWS_AS(fuzzy::generate_c(e, {"f"}), fuzzy::Error);
  try {
    (void)fuzzy::generate_c(e, {"f"});
  } catch (const fuzzy::Error& err) {
    const std::string what = err.what();
    INFO(what);
    CHECK(what.find("cannot generate") != std::string::npos);
    CHECK(what.find("Function") != std::string::npos);
  }
}
