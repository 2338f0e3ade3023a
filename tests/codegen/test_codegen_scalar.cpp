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

struct Files {
  std::string header, source;
  double bound;
};

// NAME.h and NAME.c from the scalar backend, with the preamble generate_c writes around it.
Files generate(const fuzzy::Engine& engine, const std::string& name, fuzzy::CScalar scalar) {
  fuzzy::CodegenOptions opt;
  opt.name = name;
  opt.scalar = scalar;
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
  const fuzzy::detail::Plan& plan = fuzzy::detail::plan_of(engine);
  const cg::Context c{plan, opt, name, upper, plan.stateful};
  const cg::ScalarHeader h = cg::scalar_header(c);
  Files f;
  f.bound = h.bound;
  f.header = "#ifndef " + upper + "_H\n#define " + upper + "_H\n#include <stdint.h>\n#define " + upper + "_INPUTS " +
             std::to_string(plan.spec.inputs.size()) + "\n#define " + upper + "_OUTPUTS 1\n" + h.declarations +
             "int " + name + "_evaluate(const " + h.c_type + " in[], " + h.c_type + " out[]);\n#endif\n";
  f.source = "#if defined(__clang__)\n#pragma STDC FP_CONTRACT OFF\n#endif\n#include \"" + name +
             ".h\"\n#include <math.h>\n#include <stdint.h>\n#include <stddef.h>\n" + cg::emit_scalar(c);
  return f;
}

fs::path scratch(const std::string& tag) {
  fs::path dir = fs::temp_directory_path() / ("fuzzytrack_cg_scalar_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

int run(const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); }

// The driver: reads rows of inputs (hex floats, or integers) from argv[1], writes each row's
// status and output (hex float, or integer) to stdout.
std::string driver_c(const std::string& name, const std::string& type, bool fixed, std::size_t ni) {
  const std::string N = std::to_string(ni);
  std::string s = "#include <stdio.h>\n#include <stdlib.h>\n#include \"" + name + ".h\"\n";
  s += "int main(int argc, char **argv) {\n  FILE *f = fopen(argv[1], \"r\");\n";
  s += fixed ? "  long long v;\n" : "  double v;\n";
  s += "  (void)argc;\n  for (;;) {\n    " + type + " in[" + N + "], out[1];\n    size_t i;\n    int st;\n";
  s += "    for (i = 0; i < " + N + "; ++i) {\n";
  s += std::string("      if (fscanf(f, ") + (fixed ? "\"%lld\"" : "\"%la\"") + ", &v) != 1) return 0;\n";
  s += "      in[i] = (" + type + ")v;\n    }\n";
  s += "    st = " + name + "_evaluate(in, out);\n";
  s += fixed ? "    printf(\"%d %lld\\n\", st, (long long)out[0]);\n" : "    printf(\"%d %a\\n\", st, (double)out[0]);\n";
  s += "  }\n}\n";
  return s;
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

// Compiles the generated files with `cc` (C compiler command) and runs them on `rows`.
Check check_against_engine(const fuzzy::Engine& engine, const Files& f, const std::string& name, fuzzy::CScalar scalar,
                           const std::string& cc, const std::vector<std::vector<double>>& rows,
                           const std::string& fp = "-ffp-contract=off") {
  const bool fixed = scalar != fuzzy::CScalar::float_;
  const std::string type = scalar == fuzzy::CScalar::float_ ? "float" : scalar == fuzzy::CScalar::q15 ? "int16_t" : "int32_t";
  const fs::path dir = scratch(name + "_" + std::to_string(std::hash<std::string>{}(cc + fp)));
  write(dir / (name + ".h"), f.header);
  write(dir / (name + ".c"), f.source);
  write(dir / "driver.c", driver_c(name, type, fixed, engine.input_count()));
  const std::string flags = "-std=c99 -pedantic -Wall -Wextra -Wconversion -Werror -O2 " + fp;
  const std::string obj = (dir / (name + ".o")).string(), exe = (dir / "driver").string();
  INFO(cc << " on " << name << ".c");
  REQUIRE(run(cc + " " + flags + " -c " + (dir / (name + ".c")).string() + " -o " + obj) == 0);
  REQUIRE(run(cc + " -std=c99 -O2 -I" + dir.string() + " " + (dir / "driver.c").string() + " " + obj + " -o " + exe + " -lm") == 0);
  {
    std::ofstream in(dir / "points.txt");
    char buf[64];
    for (const auto& r : rows) {
      for (const double x : r) {
        if (fixed) std::snprintf(buf, sizeof buf, "%lld ", static_cast<long long>(x));
        else std::snprintf(buf, sizeof buf, "%a ", x);
        in << buf;
      }
      in << "\n";
    }
  }
  FILE* p = ::popen((exe + " " + (dir / "points.txt").string()).c_str(), "r");
  REQUIRE(p != nullptr);
  Check out;
  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<double> x(engine.input_count());
  double y = 0.0;
  const cg::scalar::Model m = model_of(engine, name, scalar);
  for (const auto& r : rows) {
    int st = -1;
    char val[128];
    REQUIRE(std::fscanf(p, "%d %127s", &st, val) == 2);
    for (std::size_t i = 0; i < r.size(); ++i) x[i] = fixed ? std::ldexp(r[i], -m.inputs[i].frac) : r[i];
    const fuzzy::Status es = engine.evaluate(x, std::span<double>(&y, 1), ws);
    REQUIRE(st == static_cast<int>(es));
    if (es != fuzzy::Status::ok) continue;
    const double g = fixed ? std::ldexp(std::strtod(val, nullptr), -m.out_frac) : std::strtod(val, nullptr);
    const double err = std::fabs(g - y);
    if (!(err <= f.bound)) {
      INFO("inputs " << r[0] << " " << (r.size() > 1 ? r[1] : 0.0) << ": generated " << g << ", exact " << y);
      CHECK(err <= f.bound);
    }
    out.max_err = std::max(out.max_err, err);
    ++out.points;
  }
  ::pclose(p);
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
fuzzy::Engine two_term_engine(const std::string& input_term) {
  const fs::path dir = scratch("one");
  write(dir / "one.rules", "if x is lo then y is A\nif x is hi then y is B\n");
  write(dir / "one.ini", "[engine]\nname = one\nrules = one.rules\n[input x]\nrange = 0 1\nterm lo = " + input_term +
                             "\nterm hi = triangle 0 1 2\n[output y]\nrange = 0 1\ndefuzzifier = centroid\n"
                             "term A = triangle -1 0 1\nterm B = triangle 0 1 2\n");
  fuzzy::Engine e = fuzzy::load_engine((dir / "one.ini").string());
  fs::remove_all(dir);
  return e;
}

}  // namespace

TEST_CASE("the paper's gain schedulers in float, q15 and q31 stay within the certified bound", "[codegen][scalar]") {
  const std::vector<std::string> ccs = compilers();
  if (ccs.empty()) {
    WARN("skipped: no C compiler found");
    return;
  }
  for (const std::string name : {"kp", "ki", "kd"}) {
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

TEST_CASE("the fixed-point bound of a one-input engine is the output's half quantum (exhaustive q15)",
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

TEST_CASE("float and fixed point refuse a plan off the grid path with a clear message", "[codegen][scalar]") {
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
