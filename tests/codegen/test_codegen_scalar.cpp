// The float and fixed-point code (docs/codegen.md, "Float and fixed point"): the paper's gain
// schedulers generated in float, q15 and q31, compiled with cc and clang under the strict flags,
// run on 10^5 seeded points plus the cells' corners and peaks; every |generated - exact| must stay
// within the header's certified bound (exact: fuzzy::Engine in double at the same input), and the
// bound must not be vacuous. The analysis itself is checked on a case with a known answer.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "codegen_harness.hpp"
#include "fuzzy/codegen.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "../../fuzzy/src/codegen/codegen.hpp"
#include "../../fuzzy/src/codegen/scalar.hpp"

namespace {

namespace cg = fuzzy::detail::codegen;
namespace fs = std::filesystem;
const std::string source_dir = FUZZYTRACK_SOURCE_DIR;

// The generated files (generate_c) and the bound their header states.
struct Files {
  fuzzy::GeneratedC c;
  double bound;
};

Files generate(const fuzzy::Engine& engine, const std::string& name, fuzzy::CScalar scalar) {
  fuzzy::CodegenOptions opt;
  opt.name = name;
  opt.scalar = scalar;
  Files f{fuzzy::generate_c(engine, opt), 0.0};
  std::string upper = name;
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  const std::string key = "#define " + upper + "_ERROR_BOUND ";
  const std::size_t at = f.c.header.find(key);
  REQUIRE(at != std::string::npos);
  f.bound = std::strtod(f.c.header.c_str() + at + key.size(), nullptr);
  REQUIRE(f.bound > 0.0);
  return f;
}

cg::scalar::Model model_of(const fuzzy::Engine& engine, const std::string& name, fuzzy::CScalar scalar) {
  fuzzy::CodegenOptions opt;
  opt.name = name;
  opt.scalar = scalar;
  const fuzzy::detail::Plan& plan = fuzzy::detail::plan_of(engine);
  const cg::Context c{plan, opt, name, name, false};
  return cg::scalar::build_model(c);
}

struct Check {
  double max_err = 0.0;
  std::size_t points = 0;
};

// Compiles the generated files with `cc` (and `fp`, the contraction flags) and the harness's
// driver, runs them on `rows` and compares each with fuzzy::Engine at the same real input.
Check check_against_engine(const fuzzy::Engine& engine, const Files& f, const std::string& name, fuzzy::CScalar scalar,
                           const std::string& cc, const std::vector<std::vector<double>>& rows,
                           const std::string& fp = "-ffp-contract=off") {
  const bool fixed = scalar != fuzzy::CScalar::float_;
  const std::string type = scalar == fuzzy::CScalar::float_ ? "float" : scalar == fuzzy::CScalar::q15 ? "int16_t" : "int32_t";
  const fs::path dir = codegen_test::fresh_dir("scalar_" + name + "_" + type + "_" + std::to_string(std::hash<std::string>{}(cc + fp)));
  codegen_test::write_generated(dir, name, f.c);
  codegen_test::DriverOptions o;
  o.name = name;
  o.type = type;
  o.stateful = fuzzy::detail::plan_of(engine).stateful;
  o.extra = fp;
  const fs::path exe = codegen_test::build_driver(cc, dir, o);
  const std::size_t ni = engine.input_count();
  std::vector<double> flat;
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  const std::vector<codegen_test::Row> got = codegen_test::run_driver(exe, dir, flat, ni, 1);
  const cg::scalar::Model m = model_of(engine, name, scalar);
  std::vector<double> real = flat;
  if (fixed) {
    for (std::size_t k = 0; k < real.size(); ++k) real[k] = std::ldexp(real[k], -m.inputs[k % ni].frac);
  }
  const std::vector<codegen_test::Row> want = codegen_test::engine_rows(engine, real);
  Check out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    REQUIRE(got[k].status == want[k].status);
    if (want[k].status != 0) continue;
    const double g = fixed ? std::ldexp(got[k].out[0], -m.out_frac) : got[k].out[0];
    const double err = std::fabs(g - want[k].out[0]);
    if (!(err <= f.bound)) {
      INFO("row " << k << ": generated " << g << ", exact " << want[k].out[0]);
      CHECK(err <= f.bound);
    }
    out.max_err = std::max(out.max_err, err);
    ++out.points;
  }
  fs::remove_all(dir);
  return out;
}

// The inputs where the errors peak: each input's range ends, peaks and feet, with their
// neighbouring floats (or q values), in every combination; then `count` seeded points over the
// range and a tenth beyond it on each side (clamped there).
std::vector<std::vector<double>> points(const fuzzy::Engine& engine, const cg::scalar::Model& m, std::size_t count) {
  const fuzzy::detail::Plan& plan = fuzzy::detail::plan_of(engine);
  const std::size_t n = engine.input_count();
  std::vector<std::vector<double>> axis(n);
  for (std::size_t i = 0; i < n; ++i) {
    const fuzzy::detail::InputPlan& g = plan.input[i];
    std::vector<double> marks{g.lo, g.hi, g.a0, g.cl};
    for (std::size_t t = 0; t < g.nt; ++t) marks.push_back(plan.peak[g.off + t]);
    for (const double v : marks) {
      if (m.fixed) {
        const double q = std::ldexp(v, m.inputs[i].frac);
        for (const double d : {-1.0, 0.0, 1.0}) {
          axis[i].push_back(std::floor(q) + d);
          axis[i].push_back(std::ceil(q) + d);
        }
      } else {
        const float f = static_cast<float>(v);
        axis[i].insert(axis[i].end(), {static_cast<double>(f), static_cast<double>(std::nextafter(f, -HUGE_VALF)),
                                       static_cast<double>(std::nextafter(f, HUGE_VALF))});
      }
    }
  }
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> idx(n, 0);
  for (;;) {
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = axis[i][idx[i]];
    rows.push_back(r);
    std::size_t i = n;
    while (i-- > 0 && ++idx[i] == axis[i].size()) idx[i] = 0;
    if (i == static_cast<std::size_t>(-1)) break;
  }
  std::mt19937_64 rng(13);
  for (std::size_t k = 0; k < count; ++k) {
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double lo = plan.input[i].lo, hi = plan.input[i].hi, pad = 0.1 * (hi - lo);
      std::uniform_real_distribution<double> u(lo - pad, hi + pad);
      const double x = u(rng);
      r[i] = m.fixed ? std::nearbyint(std::ldexp(x, m.inputs[i].frac)) : static_cast<double>(static_cast<float>(x));
    }
    rows.push_back(r);
  }
  if (m.fixed) {  // inside the I/O type
    const double qmax = std::ldexp(1.0, m.qbits) - 1.0;
    for (auto& r : rows)
      for (double& x : r) x = std::clamp(x, -qmax - 1.0, qmax);
  }
  return rows;
}

// The compilers CMake found (FUZZYTRACK_CC, FUZZYTRACK_CLANG); a missing one is reported.
std::vector<std::string> compilers() {
  std::vector<std::string> c;
  for (const std::string& cc : {std::string(FUZZYTRACK_CC), std::string(FUZZYTRACK_CLANG)}) {
    if (!cc.empty()) c.push_back(cc);
  }
  return c;
}

// Whether this machine's processor fuses multiply-adds (x86-64 `fma`), so that code compiled with
// -mfma -ffp-contract=fast runs here.
bool have_fma() {
  std::ifstream in("/proc/cpuinfo");
  std::string word;
  while (in >> word)
    if (word == "fma") return true;
  return false;
}

// A one-input engine: x in [0, 1] with two terms crossing, y's two sets forming one cell.
fuzzy::Engine two_term_engine(const std::string& input_term, const std::string& engine_extra = "") {
  const fs::path dir = codegen_test::fresh_dir("scalar_one");
  codegen_test::write_file(dir / "one.rules", "if x is lo then y is A\nif x is hi then y is B\n");
  codegen_test::write_file(dir / "one.ini", "[engine]\nname = one\nrules = one.rules\n" + engine_extra + "[input x]\nrange = 0 1\nterm lo = " + input_term +
                             "\nterm hi = triangle 0 1 2\n[output y]\nrange = 0 1\ndefuzzifier = centroid\n"
                             "term A = triangle -1 0 1\nterm B = triangle 0 1 2\n");
  fuzzy::Engine e = fuzzy::load_engine((dir / "one.ini").string());
  fs::remove_all(dir);
  return e;
}

}  // namespace

TEST_CASE("scalar: the paper's engines in float, q15 and q31 stay within the certified bound", "[codegen][scalar]") {
  const std::vector<std::string> ccs = compilers();
  if (ccs.empty()) {
    WARN("skipped: no C compiler found");
    return;
  }
  // The paper's three gain schedulers and its FLC baseline (the same shape, output in [-1, 1]).
  for (const std::string name : {"kp", "ki", "kd", "flc"}) {
    const fuzzy::Engine engine = fuzzy::load_engine(source_dir + "/rules/paper/" + name + ".ini");
    const fuzzy::OutputVariable& ov = engine.spec().outputs[0];
    const double range = ov.max - ov.min;
    for (const fuzzy::CScalar scalar : {fuzzy::CScalar::float_, fuzzy::CScalar::q15, fuzzy::CScalar::q31}) {
      const Files f = generate(engine, name, scalar);
      const cg::scalar::Model m = model_of(engine, name, scalar);
      const std::vector<std::vector<double>> rows = points(engine, m, 100000);
      for (const std::string& cc : ccs) {
        const Check k = check_against_engine(engine, f, name, scalar, cc, rows);
        const double quantum = m.fixed ? std::ldexp(1.0, -m.out_frac) : 0.0;
        std::printf("%s %s %s: bound %.3e, worst observed %.3e (%.0f%% of it) on %zu points%s\n", name.c_str(),
                    scalar == fuzzy::CScalar::float_ ? "float" : scalar == fuzzy::CScalar::q15 ? "q15" : "q31",
                    cc.c_str(), f.bound, k.max_err, 100.0 * k.max_err / f.bound, k.points,
                    m.fixed ? (", output quantum " + std::to_string(quantum)).c_str() : "");
        CHECK(k.points >= 100000);
        if (scalar == fuzzy::CScalar::float_ && cc == ccs.front() && have_fma()) {
          // The bound holds with contraction too (each fused operation drops a rounding).
          const Check fused = check_against_engine(engine, f, name, scalar, cc, rows, "-mfma -ffp-contract=fast");
          std::printf("%s float %s -mfma -ffp-contract=fast: worst observed %.3e\n", name.c_str(), cc.c_str(), fused.max_err);
          CHECK(fused.max_err <= f.bound);
        }
        CHECK(k.max_err <= f.bound);
        if (scalar == fuzzy::CScalar::float_) {
          CHECK(f.bound <= 1e-4 * range);
        } else {
          // Not vacuous: the output's rounding (half a quantum) and a little more.
          CHECK(f.bound <= 0.6 * quantum + 1e-6 * range);
        }
      }
    }
  }
}

TEST_CASE("scalar: the fixed-point bound of a one-input engine is the output's half quantum (exhaustive q15)",
          "[codegen][scalar]") {
  // Degrees, cell sums and constants carry 30 fraction bits or more, so every error but the output's
  // rounding to the nearest q (half a quantum, 2^-15 here: F = 14) is below 2^-26: the bound must be
  // that half quantum to 1%, and some of the 16385 inputs in range must come within 10% of it.
  const std::vector<std::string> ccs = compilers();
  if (ccs.empty()) {
    WARN("skipped: no C compiler found");
    return;
  }
  const fuzzy::Engine engine = two_term_engine("triangle -1 0 1");
  const Files f = generate(engine, "one", fuzzy::CScalar::q15);
  const cg::scalar::Model m = model_of(engine, "one", fuzzy::CScalar::q15);
  REQUIRE(m.out_frac == 14);
  REQUIRE(m.inputs[0].frac == 14);
  const double half = std::ldexp(1.0, -15);
  CHECK(f.bound >= half);
  CHECK(f.bound <= 1.01 * half);
  std::vector<std::vector<double>> rows;
  for (int q = -32768; q <= 32767; ++q) rows.push_back({static_cast<double>(q)});
  const Check k = check_against_engine(engine, f, "one", fuzzy::CScalar::q15, ccs.front(), rows);
  CHECK(k.points == rows.size());
  CHECK(k.max_err <= f.bound);
  CHECK(k.max_err >= 0.9 * half);
}

TEST_CASE("scalar: float and fixed point refuse a plan off the grid path with a clear message", "[codegen][scalar]") {
  const fuzzy::Engine engine = two_term_engine("gaussian 0 0.4");
  for (const fuzzy::CScalar scalar : {fuzzy::CScalar::float_, fuzzy::CScalar::q15, fuzzy::CScalar::q31}) {
    const std::string type = scalar == fuzzy::CScalar::float_ ? "float" : scalar == fuzzy::CScalar::q15 ? "q15" : "q31";
    try {
      (void)generate(engine, "one", scalar);
      FAIL("generated " << type << " for a plan off the grid path");
    } catch (const fuzzy::Error& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(msg.find("cannot generate one in " + type + ": ") != std::string::npos);
      CHECK(msg.find("use --scalar double") != std::string::npos);
    }
  }
}

TEST_CASE("scalar: float with lock_previous writes the last output where no rule fires", "[codegen][scalar]") {
  // Inputs below -1.5 fire nothing: the output is the previous one (the default before any). The
  // bound is the output's span here (the area vanishes continuously towards the foot at -1.5), so
  // the rows are also held to the float code's accuracy.
  const std::vector<std::string> ccs = compilers();
  if (ccs.empty()) {
    WARN("skipped: no C compiler found");
    return;
  }
  const fs::path dir = codegen_test::fresh_dir("scalar_prev");
  codegen_test::write_file(dir / "prev.rules", "if x is lo then y is A\nif x is hi then y is B\n");
  codegen_test::write_file(dir / "prev.ini", "[engine]\nname = prev\nrules = prev.rules\n[input x]\nrange = -2 1\n"
                                             "term lo = triangle -1.5 -1 1\nterm hi = triangle -1 1 3\n[output y]\n"
                                             "range = 0 1\ndefuzzifier = centroid\nlock_previous = true\n"
                                             "term A = triangle -1 0 1\nterm B = triangle 0 1 2\n");
  const fuzzy::Engine engine = fuzzy::load_engine((dir / "prev.ini").string());
  REQUIRE(fuzzy::detail::plan_of(engine).stateful);
  const Files f = generate(engine, "prev", fuzzy::CScalar::float_);
  CHECK(f.c.header.find("prev_state *state") != std::string::npos);
  std::vector<std::vector<double>> rows{{-1.9}, {-0.25}, {-1.9}, {-1.6}, {0.75}, {-2.5}, {std::nan("")}, {-1.7}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.2, 1.2);
  for (int k = 0; k < 20000; ++k) rows.push_back({static_cast<double>(static_cast<float>(u(rng)))});
  for (auto& r : rows) r[0] = static_cast<double>(static_cast<float>(r[0]));
  for (const std::string& cc : ccs) {
    const Check k = check_against_engine(engine, f, "prev", fuzzy::CScalar::float_, cc, rows);
    CHECK(k.max_err <= f.bound);
    CHECK(k.max_err <= 1e-6);
  }
  fs::remove_all(dir);
}

TEST_CASE("scalar: three inputs with rule weights stay within the certified bound", "[codegen][scalar]") {
  // The weighted rule table (NAME_weight) and eight corners: 27 rules "if a is X and b is Y and c
  // is Z then y is T with W", weights from 0.55 to 1.
  const std::vector<std::string> ccs = compilers();
  if (ccs.empty()) {
    WARN("skipped: no C compiler found");
    return;
  }
  const fs::path dir = codegen_test::fresh_dir("scalar_three");
  const char* in_terms[] = {"N", "Z", "P"};
  const char* out_terms[] = {"L", "M", "H"};
  std::string rules;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        char w[16];
        std::snprintf(w, sizeof w, "%.2f", 0.55 + 0.05 * ((i * 9 + j * 3 + k) % 10));
        rules += std::string("if a is ") + in_terms[i] + " and b is " + in_terms[j] + " and c is " + in_terms[k] +
                 " then y is " + out_terms[(i + 2 * j + k) % 3] + " with " + w + "\n";
      }
  codegen_test::write_file(dir / "three.rules", rules);
  std::string ini = "[engine]\nname = three\nrules = three.rules\n";
  for (const char* v : {"a", "b", "c"})
    ini += std::string("[input ") + v + "]\nrange = -1 1\nterm N = triangle -2 -1 0\nterm Z = triangle -1 0 1\n"
           "term P = triangle 0 1 2\n";
  ini += "[output y]\nrange = 0 1\ndefuzzifier = centroid\nterm L = triangle -0.5 0 0.5\n"
         "term M = triangle 0 0.5 1\nterm H = triangle 0.5 1 1.5\n";
  codegen_test::write_file(dir / "three.ini", ini);
  const fuzzy::Engine engine = fuzzy::load_engine((dir / "three.ini").string());
  const fuzzy::detail::Plan& plan = fuzzy::detail::plan_of(engine);
  REQUIRE(plan.path == fuzzy::detail::Path::grid);
  REQUIRE(plan.grid.cells);
  REQUIRE_FALSE(plan.grid.unit);
  for (const fuzzy::CScalar scalar : {fuzzy::CScalar::float_, fuzzy::CScalar::q15, fuzzy::CScalar::q31}) {
    const Files f = generate(engine, "three", scalar);
    CHECK(f.c.source.find("three_weight[") != std::string::npos);
    const cg::scalar::Model m = model_of(engine, "three", scalar);
    const Check k = check_against_engine(engine, f, "three", scalar, ccs.front(), points(engine, m, 20000));
    std::printf("three inputs %s: bound %.3e, worst observed %.3e on %zu points\n",
                scalar == fuzzy::CScalar::float_ ? "float" : scalar == fuzzy::CScalar::q15 ? "q15" : "q31", f.bound,
                k.max_err, k.points);
    CHECK(k.max_err <= f.bound);
    if (scalar == fuzzy::CScalar::float_) CHECK(f.bound <= 1e-4);
    else CHECK(f.bound <= 0.6 * std::ldexp(1.0, -m.out_frac) + 1e-6);
  }
  fs::remove_all(dir);
}

TEST_CASE("scalar: out_of_range = error returns 2 where the engine does", "[codegen][scalar]") {
  const std::vector<std::string> ccs = compilers();
  if (ccs.empty()) {
    WARN("skipped: no C compiler found");
    return;
  }
  const fuzzy::Engine engine = two_term_engine("triangle -1 0 1", "out_of_range = error\n");
  for (const fuzzy::CScalar scalar : {fuzzy::CScalar::float_, fuzzy::CScalar::q15, fuzzy::CScalar::q31}) {
    const Files f = generate(engine, "one", scalar);
    const cg::scalar::Model m = model_of(engine, "one", scalar);
    std::vector<std::vector<double>> rows = points(engine, m, 2000);  // a tenth beyond each end
    if (scalar == fuzzy::CScalar::float_) rows.push_back({std::nan("")});
    std::size_t outside = 0;
    for (const auto& r : rows) {
      const double x = m.fixed ? std::ldexp(r[0], -m.inputs[0].frac) : r[0];
      outside += x < 0.0 || x > 1.0 ? 1 : 0;
    }
    CHECK(outside > 100);
    const Check k = check_against_engine(engine, f, "one", scalar, ccs.front(), rows);  // statuses compared
    CHECK(k.points + outside + (m.fixed ? 0 : 1) == rows.size());
    CHECK(k.max_err <= f.bound);
  }
}
