// The generated defuzzification (fuzzy/src/codegen/general_defuzzify*.cpp) against fuzzy::Engine:
// NAME_defuzzify_<o> alone, called from a C driver with the activations of the engine's own
// rules (Engine::trace), for Mamdani outputs with max aggregation (where the activated sets are
// the terms' levels, in any order); each engine under every integral defuzzifier and both
// implications, compiled with cc and clang under the strict flags and run on seeded points. The
// engine itself is checked against fuzzylite and Octave elsewhere (tests/conformance).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/codegen.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"
#include "../../fuzzy/src/codegen/codegen.hpp"

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string label;
  fuzzy::Engine engine;
};

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The engines: the project's own, and the peers' Mamdani examples where installed.
std::vector<std::pair<std::string, fuzzy::EngineSpec>> base_engines() {
  std::vector<std::pair<std::string, fuzzy::EngineSpec>> out;
  const fs::path src = FUZZYTRACK_SOURCE_DIR;
  std::vector<fs::path> files = {src / "rules/paper/kp.ini", src / "rules/paper/flc.ini",
                                 src / "tests/data/engines/kp_gauss.ini"};
  for (const char* f : {"mamdani/SimpleDimmer.fll", "mamdani/AllTerms.fll", "mamdani/Laundry.fll",
                        "mamdani/ObstacleAvoidance.fll", "mamdani/octave/mamdani_tip_calculator.fll",
                        "mamdani/octave/investment_portfolio.fll"}) {
    const fs::path p = fs::path("/usr/share/doc/fuzzylite/examples") / f;
    if (fs::exists(p)) files.push_back(p);
  }
  for (const char* f : {"mamdani_tip_calculator.fis", "investment_portfolio.fis"}) {
    const fs::path p = fs::path("/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6") / f;
    if (fs::exists(p)) files.push_back(p);
  }
  for (const fs::path& p : files) {
    fuzzy::EngineSpec s = fuzzy::read_any_engine(p.string());
    s.integration = fuzzy::Integration::exact;
    out.emplace_back(p.filename().string(), std::move(s));
  }
  return out;
}

// The engine with every Mamdani output under `d` and implication `t`.
fuzzy::EngineSpec variant(fuzzy::EngineSpec s, fuzzy::Defuzzifier d, fuzzy::TNorm t) {
  s.implication = t;
  for (auto& b : s.blocks) b.implication = t;
  for (auto& o : s.outputs) {
    if (!fuzzy::is_weighted(o.defuzzifier)) o.defuzzifier = d;
    o.lock_previous = false;
  }
  return s;
}

bool mine(fuzzy::detail::Method m) {
  using fuzzy::detail::Method;
  return m == Method::fast_centroid || m == Method::exact || m == Method::adaptive;
}

std::string hex(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

int run(const std::string& cmd) { return std::system(cmd.c_str()); }

const char* kFlags = "-std=c99 -pedantic -Wall -Wextra -Wconversion -Werror -ffp-contract=off -O2";

}  // namespace

TEST_CASE("emit_defuzzify alone computes the evaluator's defuzzified values", "[codegen][defuzz]") {
  using fuzzy::detail::codegen::Context;
  const fs::path dir = fs::temp_directory_path() / ("fuzzy_defuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::string> compilers = {"cc", "clang"};
  std::mt19937_64 rng(20261218);
  int checked = 0, exact = 0;
  std::map<std::string, int> methods;  // outputs generated, by method and defuzzifier
  for (const auto& [label, base] : base_engines()) {
    if (base.aggregation != fuzzy::SNorm::maximum) continue;
    for (const auto d : {fuzzy::Defuzzifier::centroid, fuzzy::Defuzzifier::bisector, fuzzy::Defuzzifier::mean_of_maximum,
                         fuzzy::Defuzzifier::smallest_of_maximum, fuzzy::Defuzzifier::largest_of_maximum}) {
      for (const auto t : {fuzzy::TNorm::minimum, fuzzy::TNorm::product}) {
        const fuzzy::Engine engine(variant(base, d, t));
        const fuzzy::detail::Plan& plan = fuzzy::detail::plan_of(engine);
        const std::string what = label + " " + std::string(fuzzy::name(d)) + " " + std::string(fuzzy::name(t));
        INFO(what);
        std::vector<std::size_t> outs;
        for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
          const auto& ov = plan.spec.outputs[o];
          if (mine(plan.outputs[o].method) && ov.aggregation.value_or(plan.spec.aggregation) == fuzzy::SNorm::maximum)
            outs.push_back(o);
        }
        if (outs.empty()) continue;
        for (std::size_t o : outs) ++methods[std::string(fuzzy::detail::name(plan.outputs[o].method)) + " " + std::string(fuzzy::name(d))];
        fuzzy::CodegenOptions opt;
        opt.name = "dz";
        const Context c{plan, opt, "dz", "DZ", false};
        std::string src = "#include <math.h>\n#include <stdint.h>\n#include <stddef.h>\n#include <stdio.h>\n#include <stdlib.h>\n";
        src += fuzzy::detail::codegen::emit_term_support(c);
        for (std::size_t o : outs) src += fuzzy::detail::codegen::emit_defuzzify(c, o);
        src += "int main(int argc, char **argv) {\n  FILE *f;\n  unsigned o;\n  size_t n, k, slot[256];\n"
               "  double deg[256], y;\n  char tok[64];\n  if (argc < 2 || !(f = fopen(argv[1], \"r\"))) return 3;\n"
               "  while (fscanf(f, \"%u %zu\", &o, &n) == 2) {\n    for (k = 0; k < n; ++k) {\n"
               "      if (fscanf(f, \"%zu %63s\", &slot[k], tok) != 2) return 4;\n      deg[k] = strtod(tok, 0);\n    }\n"
               "    switch (o) {\n";
        for (std::size_t o : outs) src += "      case " + std::to_string(o) + ": y = dz_defuzzify_" + std::to_string(o) + "(n, slot, deg); break;\n";
        src += "      default: return 5;\n    }\n    printf(\"%a\\n\", y);\n  }\n  fclose(f);\n  return 0;\n}\n";
        std::ofstream(dir / "dz.c") << src;
        // Seeded inputs over each input's range; the activations the engine's rules give there.
        std::string list;
        std::vector<double> expect;
        std::vector<std::size_t> which;
        const int points = 400;
        for (int p = 0; p < points; ++p) {
          std::vector<double> in;
          for (const auto& iv : plan.spec.inputs) in.push_back(std::uniform_real_distribution<double>(iv.min, iv.max)(rng));
          const fuzzy::Trace tr = engine.trace(in);
          for (std::size_t o : outs) {
            std::string line;
            std::size_t n = 0;
            for (std::size_t t = 0; t < tr.term_activation[o].size(); ++t) {
              const double level = tr.term_activation[o][t];
              if (!(level > 0.0)) continue;
              std::size_t s = 0;
              while (s < plan.slots.size() && !(plan.slots[s].output == o && plan.slots[s].term == t && plan.slots[s].hedges.empty())) ++s;
              REQUIRE(s < plan.slots.size());
              line += " " + std::to_string(s) + " " + hex(level);
              ++n;
            }
            list += std::to_string(o) + " " + std::to_string(n) + line + "\n";
            double y = tr.outputs[o];
            (void)y;
            expect.push_back(tr.outputs[o]);
            which.push_back(o);
          }
        }
        std::ofstream(dir / "points.txt") << list;
        for (const std::string& cc : compilers) {
          INFO(cc);
          const std::string exe = (dir / ("dz_" + cc)).string();
          const std::string compile = cc + " " + kFlags + " -o " + exe + " " + (dir / "dz.c").string() + " -lm 2> " +
                                      (dir / "cc.log").string();
          if (run(compile) != 0) {
            FAIL_CHECK("compile failed: " << read_text(dir / "cc.log"));
            continue;
          }
          REQUIRE(run(exe + " " + (dir / "points.txt").string() + " > " + (dir / "out.txt").string()) == 0);
          std::ifstream outf(dir / "out.txt");
          std::string tok;
          std::size_t i = 0;
          while (outf >> tok) {
            REQUIRE(i < expect.size());
            double y = std::strtod(tok.c_str(), nullptr);
            const auto& ov = plan.spec.outputs[which[i]];
            if (ov.lock_range && !std::isnan(y)) y = std::clamp(y, ov.min, ov.max);
            const double e = expect[i];
            const bool same = (std::isnan(e) && std::isnan(y)) || std::fabs(y - e) <= 1e-12 * std::max(1.0, std::fabs(e));
            if (!same) FAIL_CHECK("point " << i / outs.size() << " output " << which[i] << ": generated " << hex(y) << " engine " << hex(e));
            ++checked;
            if (y == e || (std::isnan(e) && std::isnan(y))) ++exact;
            ++i;
          }
          CHECK(i == expect.size());
        }
      }
    }
  }
  for (const auto& [m, k] : methods) WARN(m << ": " << k << " outputs");
  WARN("defuzz alone: " << checked << " values, " << exact << " bit-identical");
  CHECK(checked > 0);
  fs::remove_all(dir);
}
