// The C code generator's driver and grid backend (docs/codegen.md): the paper's grid engines
// generated, compiled with cc and clang under the strict flags and run on 10^5 seeded points against
// fuzzy::Engine (within 1 ulp, the differing points counted), statuses for NaN and out-of-range
// inputs, the header in C++, two engines in one program, the refusals, SHA-256 against FIPS 180-4's
// vectors, and `fuzzy codegen` end to end.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "codegen_harness.hpp"
#include "fuzzy/fuzzy.hpp"

namespace {

namespace fs = std::filesystem;
using namespace codegen_test;

fuzzy::Engine paper(const std::string& stem) {
  return fuzzy::Engine(fuzzy::read_any_engine(source_path("rules/paper/" + stem + ".ini").string()));
}

fuzzy::CodegenOptions options(const std::string& name) {
  fuzzy::CodegenOptions o;
  o.name = name;
  return o;
}

// Compares the driver's rows with the engine's: statuses equal, outputs within `ulps` (NaN where
// the engine gives NaN). Returns how many outputs differ at all.
std::size_t compare(const std::vector<Row>& got, const std::vector<Row>& want, std::uint64_t ulps,
                    const std::vector<double>& rows, std::size_t ni) {
  REQUIRE(got.size() == want.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    INFO("row " << k << ": inputs " << rows[k * ni] << (ni > 1 ? ", " + std::to_string(rows[k * ni + 1]) : ""));
    REQUIRE(got[k].status == want[k].status);
    for (std::size_t o = 0; o < want[k].out.size(); ++o) {
      const std::uint64_t d = ulp_distance(got[k].out[o], want[k].out[o]);
      INFO("output " << o << ": generated " << got[k].out[o] << ", engine " << want[k].out[o]);
      REQUIRE(d <= ulps);
      if (d != 0) ++differ;
    }
  }
  return differ;
}

// NaN rows (each input in turn) appended to seeded rows.
std::vector<double> with_nan_rows(std::vector<double> rows, std::size_t ni) {
  for (std::size_t i = 0; i < ni; ++i) {
    for (std::size_t j = 0; j < ni; ++j) rows.push_back(j == i ? std::numeric_limits<double>::quiet_NaN() : 0.25);
  }
  return rows;
}

}  // namespace

TEST_CASE("generated paper engines agree with fuzzy::Engine within 1 ulp (cc and clang)", "[codegen][grid]") {
  for (const std::string which : {"cc", "clang"}) {
    const auto cc = compiler(which);
    if (!cc) {
      WARN("skipped: " << which << " not found");
      continue;
    }
    for (const std::string stem : {"kp", "ki", "kd"}) {
      const fuzzy::Engine engine = paper(stem);
      const fs::path dir = fresh_dir(stem + "_" + which);
      write_generated(dir, stem, fuzzy::generate_c(engine, options(stem)));
      const fs::path exe = build_driver(*cc, dir, {stem});
      const std::vector<double> rows = with_nan_rows(seeded_points(engine, 100000, 13), engine.input_count());
      const std::vector<Row> got = run_driver(exe, dir, rows, engine.input_count(), engine.output_count());
      const std::vector<Row> want = engine_rows(engine, rows);
      const std::size_t differ = compare(got, want, 1, rows, engine.input_count());
      std::size_t nan_rows = 0;
      for (const Row& r : got) nan_rows += r.status == 1 && std::isnan(r.out[0]) ? 1 : 0;
      CHECK(nan_rows == engine.input_count());
      WARN(stem << " (" << which << "): " << differ << " of " << want.size() << " outputs differ from the engine (all within 1 ulp)");
    }
  }
}

TEST_CASE("out_of_range = error: status 2 and NaN, a NaN input first", "[codegen][grid]") {
  const auto cc = compiler("cc");
  if (!cc) {
    WARN("skipped: cc not found");
    return;
  }
  fuzzy::EngineSpec spec = paper("kp").spec();
  spec.out_of_range = fuzzy::OutOfRange::error;
  const fuzzy::Engine engine(spec);
  const fs::path dir = fresh_dir("kp_error");
  write_generated(dir, "kp", fuzzy::generate_c(engine, options("kp")));
  const fs::path exe = build_driver(*cc, dir, {"kp"});
  std::vector<double> rows = seeded_points(engine, 20000, 7, 0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {2.0, -2.0, nan}) rows.insert(rows.end(), {v, 0.0, 0.0, v, 3.0, nan, nan, 3.0});
  const std::vector<Row> got = run_driver(exe, dir, rows, 2, 1);
  const std::vector<Row> want = engine_rows(engine, rows);
  compare(got, want, 1, rows, 2);
  std::size_t out_of_range = 0;
  for (const Row& r : got) out_of_range += r.status == 2 ? 1 : 0;
  CHECK(out_of_range > 1000);  // the box is twice the range: many points outside
  CHECK(got[got.size() - 1].status == 1);  // (3, NaN) and (NaN, 3): the NaN wins
  CHECK(got[got.size() - 2].status == 1);
}

TEST_CASE("the header compiles as C++ and two generated engines link into one program", "[codegen]") {
  const auto cc = compiler("cc");
  if (!cc) {
    WARN("skipped: cc not found");
    return;
  }
  const fs::path dir = fresh_dir("two_engines");
  write_generated(dir, "kp", fuzzy::generate_c(paper("kp"), options("kp")));
  write_generated(dir, "ki", fuzzy::generate_c(paper("ki"), options("ki")));
  write_file(dir / "both.cpp",
             "#include \"kp.h\"\n#include \"ki.h\"\n#include <cstdio>\n"
             "int main() {\n  const double in[KP_INPUTS] = {0.3, -0.7};\n  double a[KP_OUTPUTS], b[KI_OUTPUTS];\n"
             "  const int s = kp_evaluate(in, a) + ki_evaluate(in, b);\n"
             "  std::printf(\"%d %a %a\\n\", s, a[0], b[0]);\n  return 0;\n}\n");
  const std::string c = quote(*cc) + " " + strict_flags + " -O2 -c ";
  for (const std::string name : {"kp", "ki"}) {
    const Result r = run(c + quote((dir / (name + ".c")).string()) + " -o " + quote((dir / (name + ".o")).string()), dir);
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  const std::string cxx = "g++ -std=c++17 -Wall -Wextra -Werror -I" + quote(dir.string()) + " " +
                          quote((dir / "both.cpp").string()) + " " + quote((dir / "kp.o").string()) + " " +
                          quote((dir / "ki.o").string()) + " -o " + quote((dir / "both").string()) + " -lm";
  const Result built = run(cxx, dir);
  INFO(cxx << "\n" << built.output);
  REQUIRE(built.status == 0);
  const Result ran = run(quote((dir / "both").string()), dir);
  REQUIRE(ran.status == 0);
  const std::vector<double> point{0.3, -0.7};
  const auto kp = engine_rows(paper("kp"), point), ki = engine_rows(paper("ki"), point);
  char want[128];
  std::snprintf(want, sizeof want, "0 %a %a\n", kp[0].out[0], ki[0].out[0]);
  CHECK(ran.output == want);
}

TEST_CASE("the header documents the engine", "[codegen]") {
  fuzzy::CodegenOptions o = options("kp");
  o.source = "rules/paper/kp.ini";
  o.source_sha256 = fuzzy::sha256_hex(read_file(source_path("rules/paper/kp.ini")));
  const fuzzy::GeneratedC g = fuzzy::generate_c(paper("kp"), o);
  for (const std::string& part : std::vector<std::string>{"generated by fuzzytrack ", "Source: rules/paper/kp.ini", o.source_sha256, "in[0] e in [-1, 1]",
        "NB triangle -1.5 -1 -0.5", "out[0] kp in [0, 1], centroid, default 0.666", "Rules: 25", "evaluated as: ",
        "#define KP_INPUTS 2", "#define KP_OUTPUTS 1", "int kp_evaluate(const double in[], double out[]);",
        "extern \"C\"", "#ifndef FUZZYTRACK_KP_H"}) {
    INFO(part);
    CHECK(g.header.find(part) != std::string::npos);
  }
  CHECK(g.source.find("#pragma STDC FP_CONTRACT OFF") != std::string::npos);
}

TEST_CASE("what the exact mode cannot evaluate is refused with the reason", "[codegen]") {
  const fuzzy::Engine kp = paper("kp");
  auto message = [](const fuzzy::Engine& e, const fuzzy::CodegenOptions& o) -> std::string {
    try {
      (void)fuzzy::generate_c(e, o);
    } catch (const fuzzy::Error& err) {
      return err.what();
    }
    return "(not refused)";
  };
  CHECK_THAT(message(kp.with_integration(fuzzy::Integration::fuzzylite), options("kp")),
             Catch::Contains("cannot generate engine 'kp'") && Catch::Contains("sampled mode 'fuzzylite'") &&
                 Catch::Contains("default mode"));
  CHECK_THAT(message(kp, options("2kp")), Catch::Contains("cannot generate: the name '2kp' is not a C identifier"));
  CHECK_THAT(message(kp, options("")), Catch::Contains("is not a C identifier"));
  // A Function term (a Takagi-Sugeno output).
  fuzzy::EngineSpec spec;
  spec.name = "f";
  spec.inputs.push_back({"x", 0.0, 1.0, {{"lo", fuzzy::Triangle{-1, 0, 1}}, {"hi", fuzzy::Triangle{0, 1, 2}}}});
  fuzzy::OutputVariable out{"y", 0.0, 2.0, {{"twice", fuzzy::Function{"2 * x"}}}};
  out.defuzzifier = fuzzy::Defuzzifier::weighted_average;
  spec.outputs.push_back(out);
  spec.rules = fuzzy::parse_rules("if x is lo then y is twice", "<test>", spec.inputs, spec.outputs);
  CHECK_THAT(message(fuzzy::Engine(spec), options("f")),
             Catch::Contains("cannot generate engine 'f': output 'y' term 'twice' is a Function (\"2 * x\")"));
}

TEST_CASE("sha256_hex gives FIPS 180-4's example digests", "[codegen]") {
  CHECK(fuzzy::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(fuzzy::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(fuzzy::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // A million times "a" (the long message of the FIPS examples).
  CHECK(fuzzy::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
