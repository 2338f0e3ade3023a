// Tests of fuzzy/io/fcl.hpp: fuzzylite's 18 example .fcl files (read at test time from the Debian
// package, never copied) against fuzzylite's own import of them (its CLI exporting .fll) and against
// the .fll twins shipped next to them; a file in the standard's syntax (tests/data/fcl/standard.fcl)
// against the numbers written in it; read -> write -> read identity to the bit; fuzzylite reading and
// evaluating what we write; the writer's refusals; malformed inputs with their line and column.
#include <algorithm>
#include <array>
#include <bit>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/membership.hpp"
#include "postfix.hpp"

namespace {

namespace fs = std::filesystem;

const std::string data_dir = FUZZYTRACK_DATA_DIR;
const std::string source_dir = FUZZYTRACK_SOURCE_DIR;
const fs::path examples_dir = "/usr/share/doc/fuzzylite/examples";
const fs::path fuzzylite_cli = "/usr/bin/fuzzylite";

std::vector<fs::path> example_files() {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(examples_dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(examples_dir)) {
    if (e.is_regular_file() && e.path().extension() == ".fcl") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A scratch directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = fs::temp_directory_path() / ("fuzzytrack_fcl_" + std::to_string(stamp));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

/// Runs a command and returns its standard output (stderr discarded); nullopt when it fails.
std::optional<std::string> run(const std::string& command) {
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return std::nullopt;
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  if (status != 0) return std::nullopt;
  return out;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// ------------------------------------------------------------------------------------------------
// Field-by-field comparison of two specs, doubles to the bit (positions and rule texts excluded:
// they describe the file, not the engine).

bool same_double(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

void check_same_doubles(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  INFO(what);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("parameter " << i << ": " << a[i] << " vs " << b[i]);
    CHECK(same_double(a[i], b[i]));
  }
}

void check_same_terms(const std::vector<fuzzy::Term>& a, const std::vector<fuzzy::Term>& b,
                      const std::string& who) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(who << " term " << a[i].name);
    CHECK(a[i].name == b[i].name);
    REQUIRE(a[i].mf.index() == b[i].mf.index());
    check_same_doubles(fuzzy::parameters(a[i].mf), fuzzy::parameters(b[i].mf), who + "." + a[i].name);
    if (const auto* f = std::get_if<fuzzy::Function>(&a[i].mf))
      CHECK(f->formula == std::get<fuzzy::Function>(b[i].mf).formula);
  }
}

void check_same_hedges(const std::vector<fuzzy::Hedge>& a, const std::vector<fuzzy::Hedge>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].kind() == b[i].kind());
    CHECK(same_double(a[i].exponent(), b[i].exponent()));
  }
}

void check_same_spec(const fuzzy::EngineSpec& a, const fuzzy::EngineSpec& b) {
  CHECK(a.name == b.name);
  CHECK(a.conjunction == b.conjunction);
  CHECK(a.disjunction == b.disjunction);
  CHECK(a.implication == b.implication);
  CHECK(a.aggregation == b.aggregation);
  CHECK(a.out_of_range == b.out_of_range);
  CHECK(a.integration == b.integration);
  CHECK(a.resolution == b.resolution);
  CHECK(a.sugeno == b.sugeno);
  CHECK(a.conclusion_hedges == b.conclusion_hedges);
  REQUIRE(a.inputs.size() == b.inputs.size());
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    const fuzzy::InputVariable& x = a.inputs[i];
    const fuzzy::InputVariable& y = b.inputs[i];
    INFO("input " << x.name);
    CHECK(x.name == y.name);
    CHECK(same_double(x.min, y.min));
    CHECK(same_double(x.max, y.max));
    CHECK(x.out_of_range == y.out_of_range);
    check_same_terms(x.terms, y.terms, x.name);
  }
  REQUIRE(a.outputs.size() == b.outputs.size());
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    const fuzzy::OutputVariable& x = a.outputs[i];
    const fuzzy::OutputVariable& y = b.outputs[i];
    INFO("output " << x.name);
    CHECK(x.name == y.name);
    CHECK(same_double(x.min, y.min));
    CHECK(same_double(x.max, y.max));
    CHECK(x.defuzzifier == y.defuzzifier);
    REQUIRE(x.default_value.has_value() == y.default_value.has_value());
    if (x.default_value) CHECK(same_double(*x.default_value, *y.default_value));
    CHECK(x.aggregation == y.aggregation);
    CHECK(x.resolution == y.resolution);
    CHECK(x.lock_previous == y.lock_previous);
    CHECK(x.lock_range == y.lock_range);
    check_same_terms(x.terms, y.terms, x.name);
  }
  REQUIRE(a.blocks.size() == b.blocks.size());
  for (std::size_t i = 0; i < a.blocks.size(); ++i) {
    CHECK(a.blocks[i].name == b.blocks[i].name);
    CHECK(a.blocks[i].conjunction == b.blocks[i].conjunction);
    CHECK(a.blocks[i].disjunction == b.blocks[i].disjunction);
    CHECK(a.blocks[i].implication == b.blocks[i].implication);
  }
  REQUIRE(a.rules.size() == b.rules.size());
  for (std::size_t i = 0; i < a.rules.size(); ++i) {
    const fuzzy::Rule& x = a.rules[i];
    const fuzzy::Rule& y = b.rules[i];
    INFO("rule " << i + 1 << ": " << x.text);
    CHECK(x.block == y.block);
    CHECK(same_double(x.weight, y.weight));
    REQUIRE(test::postfix(x.antecedent).size() == test::postfix(y.antecedent).size());
    for (std::size_t s = 0; s < test::postfix(x.antecedent).size(); ++s) {
      const test::Step p = test::postfix(x.antecedent)[s];
      const test::Step q = test::postfix(y.antecedent)[s];
      REQUIRE(p.kind == q.kind);
      if (p.kind == test::Step::Kind::connective) {
        CHECK(p.connective == q.connective);
      } else {
        CHECK(p.proposition.variable == q.proposition.variable);
        CHECK(p.proposition.term == q.proposition.term);
        CHECK(p.proposition.output == q.proposition.output);
        check_same_hedges(p.proposition.hedges, q.proposition.hedges);
      }
    }
    REQUIRE(x.consequent.size() == y.consequent.size());
    for (std::size_t c = 0; c < x.consequent.size(); ++c) {
      CHECK(x.consequent[c].variable == y.consequent[c].variable);
      CHECK(x.consequent[c].term == y.consequent[c].term);
      check_same_hedges(x.consequent[c].hedges, y.consequent[c].hedges);
    }
  }
}

// ------------------------------------------------------------------------------------------------
// fuzzylite's .fll export, read line by line into the facts the test compares.

struct FllTerm {
  std::string name, cls;
  std::vector<double> params;
  std::string formula;  // Function
};
struct FllVariable {
  bool output = false;
  std::string name;
  double min = 0, max = 0;
  bool lock_range = false;
  std::string aggregation, defuzzifier;
  int resolution = 0;
  std::string default_value;
  bool lock_previous = false;
  std::vector<FllTerm> terms;
};
struct FllBlock {
  std::string name, conjunction, disjunction, implication;
  std::vector<std::string> rules;
};
struct Fll {
  std::string name;
  std::vector<FllVariable> variables;
  std::vector<FllBlock> blocks;
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

Fll parse_fll(const std::string& text) {
  Fll f;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(0, key.find_first_not_of(' '));
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    const std::vector<std::string> w = words(value);
    if (key == "Engine") {
      f.name = value;
    } else if (key == "InputVariable" || key == "OutputVariable") {
      f.variables.push_back({});
      f.variables.back().output = key == "OutputVariable";
      f.variables.back().name = value;
    } else if (key == "RuleBlock") {
      f.blocks.push_back({});
      f.blocks.back().name = value;
    } else if (!f.blocks.empty() && key == "conjunction") {
      f.blocks.back().conjunction = value;
    } else if (!f.blocks.empty() && key == "disjunction") {
      f.blocks.back().disjunction = value;
    } else if (!f.blocks.empty() && key == "implication") {
      f.blocks.back().implication = value;
    } else if (!f.blocks.empty() && key == "rule") {
      f.blocks.back().rules.push_back(value);
    } else if (!f.variables.empty() && f.blocks.empty()) {
      FllVariable& v = f.variables.back();
      if (key == "range") {
        v.min = std::strtod(w.at(0).c_str(), nullptr);
        v.max = std::strtod(w.at(1).c_str(), nullptr);
      } else if (key == "lock-range") {
        v.lock_range = value == "true";
      } else if (key == "aggregation") {
        v.aggregation = value;
      } else if (key == "defuzzifier") {
        v.defuzzifier = w.at(0);
        if (w.size() > 1 && std::isdigit(static_cast<unsigned char>(w[1][0])))
          v.resolution = std::atoi(w[1].c_str());
      } else if (key == "default") {
        v.default_value = value;
      } else if (key == "lock-previous") {
        v.lock_previous = value == "true";
      } else if (key == "term") {
        FllTerm t;
        t.name = w.at(0);
        t.cls = w.at(1);
        if (t.cls == "Function") {
          t.formula = value.substr(value.find("Function") + 9);
        } else {
          for (std::size_t i = 2; i < w.size(); ++i) t.params.push_back(std::strtod(w[i].c_str(), nullptr));
        }
        v.terms.push_back(t);
      }
    }
  }
  return f;
}

/// fuzzylite's class name of each of our membership types.
std::string fll_class(const fuzzy::Membership& mf) {
  static const std::map<std::string, std::string> names = {{"triangle", "Triangle"},
                                                           {"trapezoid", "Trapezoid"},
                                                           {"rectangle", "Rectangle"},
                                                           {"gaussian", "Gaussian"},
                                                           {"gaussian2", "GaussianProduct"},
                                                           {"bell", "Bell"},
                                                           {"sigmoid", "Sigmoid"},
                                                           {"dsigmoid", "SigmoidDifference"},
                                                           {"psigmoid", "SigmoidProduct"},
                                                           {"sshape", "SShape"},
                                                           {"zshape", "ZShape"},
                                                           {"pishape", "PiShape"},
                                                           {"ramp", "Ramp"},
                                                           {"cosine", "Cosine"},
                                                           {"concave", "Concave"},
                                                           {"spike", "Spike"},
                                                           {"binary", "Binary"},
                                                           {"points", "Discrete"},
                                                           {"singleton", "Constant"},
                                                           {"linear", "Linear"},
                                                           {"function", "Function"}};
  return names.at(std::string(fuzzy::type_name(mf)));
}

std::string fll_tnorm(const std::optional<fuzzy::TNorm>& t) {
  if (!t) return "none";
  switch (*t) {
    case fuzzy::TNorm::minimum:
      return "Minimum";
    case fuzzy::TNorm::product:
      return "AlgebraicProduct";
    case fuzzy::TNorm::bounded_difference:
      return "BoundedDifference";
    case fuzzy::TNorm::drastic:
      return "DrasticProduct";
    case fuzzy::TNorm::einstein:
      return "EinsteinProduct";
    case fuzzy::TNorm::hamacher:
      return "HamacherProduct";
    case fuzzy::TNorm::nilpotent_minimum:
      return "NilpotentMinimum";
  }
  return "?";
}

std::string fll_snorm(const std::optional<fuzzy::SNorm>& s) {
  if (!s) return "none";
  switch (*s) {
    case fuzzy::SNorm::maximum:
      return "Maximum";
    case fuzzy::SNorm::probabilistic_sum:
      return "AlgebraicSum";
    case fuzzy::SNorm::bounded_sum:
      return "BoundedSum";
    case fuzzy::SNorm::drastic:
      return "DrasticSum";
    case fuzzy::SNorm::einstein:
      return "EinsteinSum";
    case fuzzy::SNorm::hamacher:
      return "HamacherSum";
    case fuzzy::SNorm::nilpotent_maximum:
      return "NilpotentMaximum";
    case fuzzy::SNorm::normalized_sum:
      return "NormalizedSum";
    case fuzzy::SNorm::unbounded_sum:
      return "UnboundedSum";
  }
  return "?";
}

std::string fll_defuzzifier(fuzzy::Defuzzifier d) {
  switch (d) {
    case fuzzy::Defuzzifier::centroid:
      return "Centroid";
    case fuzzy::Defuzzifier::bisector:
      return "Bisector";
    case fuzzy::Defuzzifier::mean_of_maximum:
      return "MeanOfMaximum";
    case fuzzy::Defuzzifier::smallest_of_maximum:
      return "SmallestOfMaximum";
    case fuzzy::Defuzzifier::largest_of_maximum:
      return "LargestOfMaximum";
    case fuzzy::Defuzzifier::weighted_average:
      return "WeightedAverage";
    case fuzzy::Defuzzifier::weighted_sum:
      return "WeightedSum";
    case fuzzy::Defuzzifier::weighted_average_custom:
      return "WeightedAverageCustom";
    case fuzzy::Defuzzifier::weighted_sum_custom:
      return "WeightedSumCustom";
  }
  return "?";
}

std::string without_spaces(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

/// Compares our reading of an .fcl with fuzzylite's reading of it, exported as .fll with 25
/// decimals (enough for every double of these files to read back exactly).
template <class Var>
void check_variable(const Var& ours, const FllVariable& theirs) {
  INFO("variable " << ours.name);
  CHECK(ours.name == theirs.name);
  CHECK(ours.min == theirs.min);
  CHECK(ours.max == theirs.max);
  REQUIRE(ours.terms.size() == theirs.terms.size());
  for (std::size_t t = 0; t < ours.terms.size(); ++t) {
    const fuzzy::Term& a = ours.terms[t];
    const FllTerm& b = theirs.terms[t];
    INFO("term " << a.name << " (" << b.cls << ")");
    CHECK(a.name == b.name);
    CHECK(fll_class(a.mf) == b.cls);
    if (const auto* f = std::get_if<fuzzy::Function>(&a.mf)) {
      CHECK(without_spaces(f->formula) == without_spaces(b.formula));  // fuzzylite drops the spaces
    } else {
      const std::vector<double> p = fuzzy::parameters(a.mf);
      REQUIRE(p.size() == b.params.size());
      for (std::size_t i = 0; i < p.size(); ++i) CHECK(same_double(p[i], b.params[i]));
    }
  }
}

/// `twin`: `fll` is the .fll shipped next to the .fcl, written from the same engine by fuzzylite's
/// .fll exporter. Its FCL exporter drops two things the .fll keeps (the resolution of integral
/// defuzzifiers, e.g. `Centroid 500`, and an input's `lock-range: true`), so there the .fcl can only
/// give what fuzzylite's own import of it gives: 100 and extrapolation.
void check_against_fuzzylite(const fuzzy::EngineSpec& spec, const Fll& fll, bool twin = false) {
  CHECK(spec.name == fll.name);
  CHECK(spec.out_of_range == fuzzy::OutOfRange::extrapolate);
  CHECK(spec.conclusion_hedges == fuzzy::ConclusionHedges::degree);
  CHECK(spec.sugeno == fuzzy::SugenoSemantics::rules);
  std::size_t in = 0, out = 0;
  for (const FllVariable& v : fll.variables) {
    if (!v.output) {
      REQUIRE(in < spec.inputs.size());
      const fuzzy::InputVariable& x = spec.inputs[in++];
      check_variable(x, v);
      CHECK(x.out_of_range.value_or(spec.out_of_range) ==
            (v.lock_range && !twin ? fuzzy::OutOfRange::clamp : fuzzy::OutOfRange::extrapolate));
      continue;
    }
    REQUIRE(out < spec.outputs.size());
    const fuzzy::OutputVariable& y = spec.outputs[out++];
    check_variable(y, v);
    INFO("output " << y.name);
    CHECK(fll_defuzzifier(y.defuzzifier) == v.defuzzifier);
    CHECK(y.resolution == (twin && v.resolution ? 100 : v.resolution));
    CHECK(fll_snorm(y.aggregation) == v.aggregation);
    REQUIRE(y.default_value.has_value());
    if (v.default_value == "nan") {
      CHECK(std::isnan(*y.default_value));
    } else {
      CHECK(*y.default_value == std::strtod(v.default_value.c_str(), nullptr));
    }
    CHECK(y.lock_previous == v.lock_previous);
    CHECK(y.lock_range == v.lock_range);
  }
  CHECK(in == spec.inputs.size());
  CHECK(out == spec.outputs.size());
  REQUIRE(spec.blocks.size() == fll.blocks.size());
  std::size_t rule = 0;
  for (std::size_t b = 0; b < fll.blocks.size(); ++b) {
    const FllBlock& fb = fll.blocks[b];
    INFO("rule block " << fb.name);
    CHECK(spec.blocks[b].name == fb.name);
    CHECK(fll_tnorm(spec.blocks[b].conjunction) == fb.conjunction);
    CHECK(fll_snorm(spec.blocks[b].disjunction) == fb.disjunction);
    CHECK(fll_tnorm(spec.blocks[b].implication) == fb.implication);
    for (const std::string& text : fb.rules) {
      REQUIRE(rule < spec.rules.size());
      const fuzzy::Rule& r = spec.rules[rule++];
      INFO("rule " << text);
      CHECK(r.block == b);
      // Structure from fuzzylite's text: propositions before "then", conclusions after, weight.
      const std::size_t then = text.find(" then ");
      REQUIRE(then != std::string::npos);
      const std::size_t with = text.find(" with ");
      const std::string antecedent = text.substr(0, then);
      const std::string consequent =
          text.substr(then, with == std::string::npos ? std::string::npos : with - then);
      std::size_t props = 0;
      for (const test::Step& s : test::postfix(r.antecedent)) props += s.kind == test::Step::Kind::proposition;
      CHECK(props == count_of(antecedent, " is "));
      CHECK(r.consequent.size() == count_of(consequent, " is "));
      const double w = with == std::string::npos ? 1.0 : std::strtod(text.c_str() + with + 6, nullptr);
      CHECK(r.weight == w);
    }
  }
  CHECK(rule == spec.rules.size());
}

fuzzy::Error read_error(const std::string& text) {
  try {
    (void)fuzzy::read_fcl(text, "bad.fcl");
  } catch (const fuzzy::Error& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  return fuzzy::Error("unreachable");
}

/// A small valid engine to break in the malformed-input tests (line numbers below refer to it).
const char* const good = R"(FUNCTION_BLOCK small
VAR_INPUT
  x : REAL;
END_VAR
VAR_OUTPUT
  y : REAL;
END_VAR
FUZZIFY x
  RANGE := (0 .. 1);
  TERM low := Triangle 0 0 1;
  TERM high := (0, 0) (1, 1);
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 10);
  TERM small := Triangle 0 0 10;
  TERM big := Triangle 0 10 10;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := 5;
END_DEFUZZIFY
RULEBLOCK rules
  AND : MIN;
  ACT : MIN;
  RULE 1 : IF x IS low THEN y IS small;
  RULE 2 : IF x IS high THEN y IS big;
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("fcl: every fuzzylite example reads, with the rule count written in it", "[fcl][peers]") {
  const std::vector<fs::path> files = example_files();
  if (files.empty()) {
    WARN("skipped: " << examples_dir << " not found (install the Debian package 'fuzzylite')");
    return;
  }
  CHECK(files.size() == 18);
  for (const fs::path& p : files) {
    INFO(p);
    fuzzy::EngineSpec spec;
    REQUIRE_NOTHROW(spec = fuzzy::read_fcl_file(p.string()));
    const std::string text = slurp(p);
    std::size_t rule_lines = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) rule_lines += line.rfind("  RULE ", 0) == 0;
    CHECK(spec.rules.size() == rule_lines);
    CHECK(count_of(text, "\nFUZZIFY ") == spec.inputs.size());
    CHECK(count_of(text, "\nDEFUZZIFY ") == spec.outputs.size());
    CHECK(spec.sources == std::vector<std::string>{p.string()});
  }
}

TEST_CASE("fcl: each example reads as fuzzylite's own import of it (CLI -> .fll)", "[fcl][peers]") {
  const std::vector<fs::path> files = example_files();
  if (files.empty() || !fs::exists(fuzzylite_cli)) {
    WARN("skipped: needs " << examples_dir << " and " << fuzzylite_cli << " (Debian package 'fuzzylite')");
    return;
  }
  for (const fs::path& p : files) {
    INFO(p);
    const std::optional<std::string> fll =
        run(fuzzylite_cli.string() + " -i " + quoted(p.string()) + " -of fll -decimals 25");
    REQUIRE(fll.has_value());
    check_against_fuzzylite(fuzzy::read_fcl_file(p.string()), parse_fll(*fll));
  }
}

TEST_CASE("fcl: each example reads as its shipped .fll twin says", "[fcl][peers]") {
  const std::vector<fs::path> files = example_files();
  if (files.empty()) {
    WARN("skipped: " << examples_dir << " not found (install the Debian package 'fuzzylite')");
    return;
  }
  std::size_t twins = 0;
  for (const fs::path& p : files) {
    fs::path twin = p;
    twin.replace_extension(".fll");
    if (!fs::exists(twin)) continue;
    INFO(p << " against " << twin);
    ++twins;
    check_against_fuzzylite(fuzzy::read_fcl_file(p.string()), parse_fll(slurp(twin)), true);
  }
  CHECK(twins == files.size());
}

TEST_CASE("fcl: numbers and names written in two example files", "[fcl][peers]") {
  const fs::path all_terms = examples_dir / "mamdani/AllTerms.fcl";
  const fs::path approximation = examples_dir / "takagi-sugeno/approximation.fcl";
  if (!fs::exists(all_terms) || !fs::exists(approximation)) {
    WARN("skipped: fuzzylite's examples not found (Debian package 'fuzzylite')");
    return;
  }
  const fuzzy::EngineSpec a = fuzzy::read_fcl_file(all_terms.string());
  CHECK(a.name == "AllTerms");
  REQUIRE(a.inputs.size() == 1);
  CHECK(a.inputs[0].min == 0.0);
  CHECK(a.inputs[0].max == 6.5);
  REQUIRE(a.inputs[0].terms.size() == 20);
  // TERM K := GaussianProduct 3.500 0.100 3.300 0.300;
  const auto& k = std::get<fuzzy::Gaussian2>(a.inputs[0].terms[10].mf);
  CHECK(k.mean1 == 3.5);
  CHECK(k.sigma1 == 0.1);
  CHECK(k.mean2 == 3.3);
  CHECK(k.sigma2 == 0.3);
  // TERM H := (2.000, 0.000) (2.250, 1.000) (2.500, 0.500) (2.750, 1.000) (3.000, 0.000);
  const auto& h = std::get<fuzzy::PiecewiseLinear>(a.inputs[0].terms[7].mf);
  REQUIRE(h.points.size() == 5);
  CHECK(h.points[2] == std::pair<double, double>{2.5, 0.5});
  CHECK(a.outputs[0].defuzzifier == fuzzy::Defuzzifier::centroid);
  CHECK(a.outputs[0].aggregation == fuzzy::SNorm::maximum);
  CHECK(a.outputs[0].resolution == 100);
  CHECK(std::isnan(*a.outputs[0].default_value));
  REQUIRE(a.blocks.size() == 1);
  CHECK(a.blocks[0].name.empty());
  CHECK(a.blocks[0].conjunction == fuzzy::TNorm::minimum);

  const fuzzy::EngineSpec s = fuzzy::read_fcl_file(approximation.string());
  REQUIRE(s.outputs.size() == 3);
  CHECK(std::get<fuzzy::Singleton>(s.outputs[0].terms[3].mf).value == -0.18);  // TERM f4 := -0.180;
  CHECK(s.outputs[0].defuzzifier == fuzzy::Defuzzifier::weighted_average);
  CHECK(s.outputs[0].lock_previous);  // DEFAULT := nan | NC;
  CHECK(!s.outputs[2].lock_previous);
  CHECK(s.outputs[0].resolution == 0);
  CHECK(!s.outputs[0].aggregation);
  CHECK(std::get<fuzzy::Function>(s.outputs[1].terms[0].mf).formula == "sin(inputX)/inputX");
  CHECK(std::get<fuzzy::Function>(s.outputs[2].terms[0].mf).formula == "fabs(outputFx-trueFx)");
  // RULE 10 : if inputX is any  then trueFx is fx and diffFx is diff
  const fuzzy::Rule& r = s.rules[9];
  REQUIRE(test::postfix(r.antecedent).size() == 1);
  CHECK(test::postfix(r.antecedent)[0].proposition.term == fuzzy::no_term);
  CHECK(r.consequent.size() == 2);
  CHECK(r.where.line == 67);
  CHECK(r.where.column == 13);
}

TEST_CASE("fcl: a chained engine's conditions on outputs", "[fcl][peers]") {
  const fs::path chained = examples_dir / "mamdani/SimpleDimmerChained.fcl";
  if (!fs::exists(chained)) {
    WARN("skipped: fuzzylite's examples not found (Debian package 'fuzzylite')");
    return;
  }
  const fuzzy::EngineSpec s = fuzzy::read_fcl_file(chained.string());
  REQUIRE(s.rules.size() == 6);
  // RULE 4 : if Power is LOW then InversePower is HIGH
  const fuzzy::Proposition p = test::postfix(s.rules[3].antecedent)[0].proposition;
  CHECK(p.output);
  CHECK(p.variable == 0);  // Power
  CHECK(p.term == 0);      // LOW
  CHECK(s.rules[3].consequent[0].variable == 1);
  CHECK(!test::postfix(s.rules[0].antecedent)[0].proposition.output);
}

TEST_CASE("fcl: read -> write -> read gives the same spec, every example", "[fcl][peers]") {
  const std::vector<fs::path> files = example_files();
  if (files.empty()) {
    WARN("skipped: " << examples_dir << " not found (install the Debian package 'fuzzylite')");
    return;
  }
  for (const fs::path& p : files) {
    INFO(p);
    const fuzzy::EngineSpec first = fuzzy::read_fcl_file(p.string());
    const std::string text = fuzzy::write_fcl(first);
    const fuzzy::EngineSpec second = fuzzy::read_fcl(text, "rewritten.fcl");
    check_same_spec(first, second);
    CHECK(fuzzy::write_fcl(second) == text);  // and the writer is stable
  }
}

TEST_CASE("fcl: fuzzylite reads what we write and evaluates it as the original", "[fcl][peers]") {
  const std::vector<fs::path> files = example_files();
  if (files.empty() || !fs::exists(fuzzylite_cli)) {
    WARN("skipped: needs " << examples_dir << " and " << fuzzylite_cli << " (Debian package 'fuzzylite')");
    return;
  }
  TempDir tmp;
  for (const fs::path& p : files) {
    INFO(p);
    const std::string written =
        tmp.write(p.stem().string() + ".fcl", fuzzy::write_fcl(fuzzy::read_fcl_file(p.string())));
    const std::string cli = fuzzylite_cli.string();
    const auto ours = run(cli + " -i " + quoted(written) + " -of fll -decimals 25");
    const auto theirs = run(cli + " -i " + quoted(p.string()) + " -of fll -decimals 25");
    REQUIRE(ours.has_value());
    REQUIRE(theirs.has_value());
    // Same parameters: our reading of the original against fuzzylite's reading of our file.
    check_against_fuzzylite(fuzzy::read_fcl_file(p.string()), parse_fll(*ours));
    // The .fll texts agree line for line except rule weights ("with 1.0" is not written back,
    // "with 0.500" becomes "with 0.5") and spacing inside rules.
    const Fll a = parse_fll(*ours), b = parse_fll(*theirs);
    REQUIRE(a.blocks.size() == b.blocks.size());
    for (std::size_t i = 0; i < a.blocks.size(); ++i) {
      REQUIRE(a.blocks[i].rules.size() == b.blocks[i].rules.size());
      for (std::size_t r = 0; r < a.blocks[i].rules.size(); ++r) {
        // The rule without its weight and spaces, and the weight (1 when not written).
        auto split = [](std::string s) {
          const std::size_t with = s.find(" with ");
          double w = 1.0;
          if (with != std::string::npos) {
            w = std::strtod(s.c_str() + with + 6, nullptr);
            s.erase(with);
          }
          return std::make_pair(without_spaces(s), w);
        };
        CHECK(split(a.blocks[i].rules[r]) == split(b.blocks[i].rules[r]));
      }
    }
    // Same results on fuzzylite's grid of input values.
    const auto fld_ours = run(cli + " -i " + quoted(written) + " -of fld -values 7 -decimals 17");
    const auto fld_theirs = run(cli + " -i " + quoted(p.string()) + " -of fld -values 7 -decimals 17");
    REQUIRE(fld_ours.has_value());
    REQUIRE(fld_theirs.has_value());
    CHECK(*fld_ours == *fld_theirs);
  }
}

TEST_CASE("fcl: the standard's syntax, against the numbers written in the file", "[fcl]") {
  const fuzzy::EngineSpec s = fuzzy::read_fcl_file(data_dir + "/fcl/standard.fcl");
  CHECK(s.name == "tank");
  REQUIRE(s.inputs.size() == 2);
  REQUIRE(s.outputs.size() == 2);
  const fuzzy::InputVariable& level = s.inputs[0];
  CHECK(level.name == "level");
  CHECK(level.min == 0.0);  // no RANGE: the span of the points
  CHECK(level.max == 10.0);
  CHECK(!level.out_of_range);  // the engine's: extrapolate
  CHECK(s.out_of_range == fuzzy::OutOfRange::extrapolate);
  const auto& low = std::get<fuzzy::PiecewiseLinear>(level.terms[0].mf);
  CHECK(low.points == std::vector<std::pair<double, double>>{{0, 1}, {2.5, 1}, {5, 0}});
  const fuzzy::InputVariable& rate = s.inputs[1];
  CHECK(rate.min == -0.1);
  CHECK(rate.max == 0.1);
  CHECK(rate.out_of_range == fuzzy::OutOfRange::clamp);  // LOCK : RANGE
  const fuzzy::OutputVariable& valve = s.outputs[0];
  CHECK(valve.defuzzifier == fuzzy::Defuzzifier::weighted_average);  // CoGS
  CHECK(std::get<fuzzy::Singleton>(valve.terms[0].mf).value == -0.75);
  CHECK(*valve.default_value == 0.0);
  CHECK(!valve.lock_previous);
  const fuzzy::OutputVariable& alarm = s.outputs[1];
  CHECK(alarm.defuzzifier == fuzzy::Defuzzifier::centroid);
  CHECK(alarm.lock_previous);  // DEFAULT := NC
  CHECK(std::isnan(*alarm.default_value));
  // ACCU : BSUM in the RULEBLOCK: every output its rules conclude
  CHECK(valve.aggregation == fuzzy::SNorm::bounded_sum);
  CHECK(alarm.aggregation == fuzzy::SNorm::bounded_sum);
  REQUIRE(s.blocks.size() == 1);
  CHECK(s.blocks[0].name == "control");
  CHECK(s.blocks[0].conjunction == fuzzy::TNorm::product);
  CHECK(s.blocks[0].disjunction == fuzzy::SNorm::probabilistic_sum);
  CHECK(s.blocks[0].implication == fuzzy::TNorm::product);
  REQUIRE(s.rules.size() == 4);
  // RULE 1 : IF level IS low AND rate IS NOT rising THEN valve IS open, alarm IS on;
  const fuzzy::Rule& r1 = s.rules[0];
  REQUIRE(test::postfix(r1.antecedent).size() == 3);
  CHECK(test::postfix(r1.antecedent)[1].proposition.variable == 1);
  CHECK(test::postfix(r1.antecedent)[1].proposition.term == 2);
  REQUIRE(test::postfix(r1.antecedent)[1].proposition.hedges.size() == 1);
  CHECK(test::postfix(r1.antecedent)[1].proposition.hedges[0] == fuzzy::Hedge::not_);
  CHECK(test::postfix(r1.antecedent)[2].connective == fuzzy::Connective::and_);
  REQUIRE(r1.consequent.size() == 2);
  CHECK(r1.consequent[1].variable == 1);
  CHECK(r1.consequent[1].term == 1);
  CHECK(r1.where.line == 51);
  // RULE 3 : IF NOT (level IS low) AND <newline> NOT rate IS falling THEN valve IS close WITH 0.5;
  const fuzzy::Rule& r3 = s.rules[2];
  REQUIRE(test::postfix(r3.antecedent).size() == 3);
  CHECK(test::postfix(r3.antecedent)[0].proposition.hedges == std::vector<fuzzy::Hedge>{fuzzy::Hedge::not_});
  CHECK(test::postfix(r3.antecedent)[0].proposition.term == 0);
  CHECK(test::postfix(r3.antecedent)[1].proposition.hedges == std::vector<fuzzy::Hedge>{fuzzy::Hedge::not_});
  CHECK(test::postfix(r3.antecedent)[1].proposition.variable == 1);
  CHECK(test::postfix(r3.antecedent)[1].proposition.term == 0);
  CHECK(r3.weight == 0.5);
  // RULE 4 : IF (level IS high OR rate IS rising) AND level IS NOT low THEN alarm IS off;
  const fuzzy::Rule& r4 = s.rules[3];
  REQUIRE(test::postfix(r4.antecedent).size() == 5);
  CHECK(test::postfix(r4.antecedent)[2].connective == fuzzy::Connective::or_);
  CHECK(test::postfix(r4.antecedent)[4].connective == fuzzy::Connective::and_);
  REQUIRE_NOTHROW(fuzzy::Engine(s));

  // And it survives our writer to the bit.
  check_same_spec(s, fuzzy::read_fcl(fuzzy::write_fcl(s), "again.fcl"));
}

TEST_CASE("fcl: the example of docs/formats-fcl.md reads as it says", "[fcl]") {
  const std::string doc = slurp(source_dir + "/docs/formats-fcl.md");
  std::size_t at = doc.find("## A file");
  REQUIRE(at != std::string::npos);
  at = doc.find("```\n", at);
  REQUIRE(at != std::string::npos);
  const std::size_t end = doc.find("```", at + 4);
  const fuzzy::EngineSpec s = fuzzy::read_fcl(doc.substr(at + 4, end - at - 4), "formats-fcl.md");
  CHECK(s.name == "tipper");
  REQUIRE(s.inputs.size() == 2);
  CHECK(s.inputs[0].out_of_range == fuzzy::OutOfRange::clamp);
  CHECK(std::get<fuzzy::Triangle>(s.inputs[0].terms[1].mf).b == 5.0);
  REQUIRE(s.outputs.size() == 1);
  CHECK(std::get<fuzzy::PiecewiseLinear>(s.outputs[0].terms[1].mf).points[1] ==
        std::pair<double, double>{25, 1});
  CHECK(*s.outputs[0].default_value == 15.0);
  REQUIRE(s.rules.size() == 2);
  CHECK(s.rules[1].weight == 0.5);
  CHECK(test::postfix(s.rules[1].antecedent)[0].proposition.hedges == std::vector<fuzzy::Hedge>{fuzzy::Hedge::not_});
  REQUIRE_NOTHROW(fuzzy::Engine(s));
}

TEST_CASE("fcl: the standard's De Morgan pairs complete a block that uses the unnamed connective", "[fcl]") {
  // AND : PROD and a rule with OR: the OR is ASUM, PROD's pair.
  const std::string with_or = replaced(replaced(good, "AND : MIN;", "AND : PROD;"), "IF x IS low THEN",
                                       "IF x IS low OR x IS high THEN");
  fuzzy::EngineSpec s = fuzzy::read_fcl(with_or, "pairs.fcl");
  CHECK(s.blocks[0].conjunction == fuzzy::TNorm::product);
  CHECK(s.blocks[0].disjunction == fuzzy::SNorm::probabilistic_sum);
  // OR : BSUM and a rule with AND: the AND is BDIF.
  const std::string with_and = replaced(replaced(good, "AND : MIN;", "OR : BSUM;"), "IF x IS low THEN",
                                        "IF x IS low AND x IS high THEN");
  s = fuzzy::read_fcl(with_and, "pairs.fcl");
  CHECK(s.blocks[0].conjunction == fuzzy::TNorm::bounded_difference);
  CHECK(s.blocks[0].disjunction == fuzzy::SNorm::bounded_sum);
  // No rule uses OR: left unset, as written (and as fuzzylite reads it).
  s = fuzzy::read_fcl(replaced(good, "AND : MIN;", "AND : PROD;"), "pairs.fcl");
  CHECK(!s.blocks[0].disjunction);
}

TEST_CASE("fcl: a spec with every feature FCL can hold round-trips to the bit", "[fcl]") {
  fuzzy::EngineSpec s;
  s.name = "everything";
  s.out_of_range = fuzzy::OutOfRange::extrapolate;
  s.conclusion_hedges = fuzzy::ConclusionHedges::degree;
  fuzzy::InputVariable a{"a", -0.0, 0.1 + 0.2, {}, {}, fuzzy::OutOfRange::clamp};
  const double third = 1.0 / 3.0;
  a.terms = {{"tri", fuzzy::Triangle{-0.0, third / 2, 0.3}},
             {"trap", fuzzy::Trapezoid{-std::numeric_limits<double>::infinity(), 0.0, 0.1, 0.2}},
             {"rect", fuzzy::Rectangle{0.1, 0.2}},
             {"gauss", fuzzy::Gaussian{0.15, 5e-324}},
             {"gauss2", fuzzy::Gaussian2{0.2, 0.01, 0.1, 0.02}},
             {"bell", fuzzy::Bell{0.1, 0.05, 2.5}},
             {"sig", fuzzy::Sigmoid{0.1, -30}},
             {"dsig", fuzzy::SigmoidDifference{0.1, 10, 20, 0.2}},
             {"psig", fuzzy::SigmoidProduct{0.1, 10, -20, 0.2}},
             {"s", fuzzy::SShape{0.1, 0.2}},
             {"z", fuzzy::ZShape{0.1, 0.2}},
             {"pi", fuzzy::PiShape{0.0, 0.1, 0.15, 0.3}},
             {"ramp", fuzzy::Ramp{0.3, 0.0}},
             {"cos", fuzzy::Cosine{0.15, 0.1}},
             {"concave", fuzzy::Concave{0.2, 0.1}},
             {"spike", fuzzy::Spike{0.15, 0.05}},
             {"bin", fuzzy::Binary{0.1, std::numeric_limits<double>::infinity()}},
             {"pts", fuzzy::PiecewiseLinear{{{0.0, 0.0}, {third, 1.0}, {third, 0.7}, {0.5, 1e-300}}}},
             {"one", fuzzy::Singleton{0.125}}};
  fuzzy::InputVariable b{"b", 1e-10, 1e10, {{"x", fuzzy::Triangle{1e-10, 1, 1e10}}}};
  s.inputs = {a, b};
  fuzzy::OutputVariable y{"y", 0, 1, {{"L", fuzzy::Triangle{0, 0.25, 0.5}}, {"H", fuzzy::Ramp{0.5, 1}}}};
  y.defuzzifier = fuzzy::Defuzzifier::mean_of_maximum;
  y.aggregation = fuzzy::SNorm::unbounded_sum;
  y.resolution = 100;
  y.default_value = 0.7;
  y.lock_previous = true;
  y.lock_range = true;
  fuzzy::OutputVariable z{"z",
                          -1,
                          1,
                          {{"k", fuzzy::Linear{{1.5, -2, third}}},
                           {"f", fuzzy::Function{"a * b + sin(a)"}},
                           {"c", fuzzy::Singleton{-third}}}};
  z.defuzzifier = fuzzy::Defuzzifier::weighted_sum;
  z.default_value = std::numeric_limits<double>::quiet_NaN();
  z.lock_previous = true;  // DEFAULT := nan | NC
  fuzzy::OutputVariable w{"w", 0, 1, {{"m", fuzzy::Triangle{0, 0.5, 1}}}};
  w.defuzzifier = fuzzy::Defuzzifier::bisector;
  w.resolution = 100;
  w.default_value = 0.25;
  w.lock_range = true;
  s.outputs = {y, z, w};
  s.blocks = {{"first", fuzzy::TNorm::hamacher, fuzzy::SNorm::nilpotent_maximum, fuzzy::TNorm::drastic},
              {"second", fuzzy::TNorm::nilpotent_minimum, fuzzy::SNorm::einstein, fuzzy::TNorm::einstein},
              {"", std::nullopt, std::nullopt, std::nullopt}};
  using fuzzy::Connective;
  using fuzzy::Hedge;
  using fuzzy::Condition;
  fuzzy::Rule r1;  // if (a is tri or a is very somewhat pts) and b is not x then y is L and z is k with 1/3
  r1.antecedent = (Condition::is(0, 0) || Condition::is(0, 17, {Hedge::very, Hedge::somewhat})) &&
                  Condition::is(1, 0, {Hedge::not_});
  r1.consequent = {{0, 0}, {1, 0}};
  r1.weight = third;
  fuzzy::Rule r2;  // if a is extremely seldom bin or (b is x and a is any) then w is very m
  r2.antecedent = Condition::is(0, 16, {Hedge::extremely, Hedge::seldom}) ||
                  (Condition::is(1, 0) && Condition::is(0, fuzzy::no_term, {Hedge::any}));
  r2.consequent = {{2, 0, {Hedge::very}}};
  r2.block = 1;
  fuzzy::Rule r3;  // if y is H and a is one then z is c with 0   (a condition on an output)
  r3.antecedent = Condition::output_is(0, 1) && Condition::is(0, 18);
  r3.consequent = {{1, 2}};
  r3.weight = 0.0;
  r3.block = 2;
  fuzzy::Rule r4;  // if a is tri and (b is x and a is rect) then y is H   (a right-nested and)
  r4.antecedent = Condition::is(0, 0) && (Condition::is(1, 0) && Condition::is(0, 2));
  r4.consequent = {{0, 1}};
  s.rules = {r1, r4, r2, r3};  // grouped by block, as FCL holds them

  const std::string text = fuzzy::write_fcl(s);
  INFO(text);
  CHECK(text.find("LOCK : PREVIOUS | RANGE;") != std::string::npos);
  CHECK(text.find("ACCU : UnboundedSum;") != std::string::npos);
  CHECK(text.find("TERM pts := (0, 0) (0.3333333333333333, 1) (0.3333333333333333, 0.7) (0.5, 1e-300);") !=
        std::string::npos);
  CHECK(text.find("RANGE := (-0 .. 0.30000000000000004);") != std::string::npos);
  CHECK(text.find("if (a is tri or a is very somewhat pts) and b is not x then y is L and z is k with "
                  "0.3333333333333333;") != std::string::npos);
  CHECK(text.find("if a is tri and (b is x and a is rect) then y is H;") != std::string::npos);
  const fuzzy::EngineSpec back = fuzzy::read_fcl(text, "everything.fcl");
  check_same_spec(s, back);
  CHECK(fuzzy::write_fcl(back) == text);
}

TEST_CASE("fcl: a native spec is written with every operator stated", "[fcl]") {
  fuzzy::EngineSpec s;  // defaults: clamp, min/max/min/max, reshape, no rule blocks
  s.name = "native";
  s.inputs = {{"e", -1, 1, {{"N", fuzzy::Triangle{-2, -1, 0}}, {"P", fuzzy::Triangle{0, 1, 2}}}}};
  s.outputs = {{"u", 0, 1, {{"lo", fuzzy::Triangle{0, 0, 1}}, {"hi", fuzzy::Triangle{0, 1, 1}}}}};
  fuzzy::Rule r;
  r.antecedent = fuzzy::Condition::is(0, 0);
  r.consequent = {{0, 1}};
  s.rules = {r};
  const std::string text = fuzzy::write_fcl(s);
  INFO(text);
  CHECK(text.find("  LOCK : RANGE;\nEND_FUZZIFY") != std::string::npos);  // clamp
  CHECK(text.find("ACCU : MAX;") != std::string::npos);
  CHECK(text.find("DEFAULT := 0.5;") != std::string::npos);  // the midpoint, stated
  CHECK(text.find("AND : MIN;\n  OR : MAX;\n  ACT : MIN;") != std::string::npos);
  const fuzzy::EngineSpec back = fuzzy::read_fcl(text, "native.fcl");
  CHECK(back.inputs[0].out_of_range.value_or(back.out_of_range) == fuzzy::OutOfRange::clamp);
  CHECK(*back.outputs[0].default_value == 0.5);
  CHECK(back.outputs[0].aggregation == fuzzy::SNorm::maximum);
  REQUIRE(back.blocks.size() == 1);
  CHECK(back.blocks[0].implication == fuzzy::TNorm::minimum);
  CHECK(back.rules.size() == 1);
}

TEST_CASE("fcl: the writer refuses what FCL cannot express", "[fcl]") {
  fuzzy::EngineSpec base;
  base.name = "r";
  base.out_of_range = fuzzy::OutOfRange::extrapolate;
  base.conclusion_hedges = fuzzy::ConclusionHedges::degree;
  base.inputs = {{"e", -1, 1, {{"N", fuzzy::Triangle{-2, -1, 0}}}}};
  base.outputs = {{"u", 0, 1, {{"lo", fuzzy::Triangle{0, 0, 1}}}}};
  fuzzy::Rule r;
  r.antecedent = fuzzy::Condition::is(0, 0);
  r.consequent = {{0, 0}};
  base.rules = {r};
  REQUIRE_NOTHROW(fuzzy::write_fcl(base));

  auto refused = [](const fuzzy::EngineSpec& s, const std::string& words) {
    try {
      (void)fuzzy::write_fcl(s);
    } catch (const fuzzy::Error& e) {
      INFO(e.message());
      CHECK(e.message().find(words) != std::string::npos);
      return;
    }
    FAIL("written without error; expected: " << words);
  };
  {
    fuzzy::EngineSpec s = base;
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::power(3.0)};
    refused(s, "power hedge power(3)");
  }
  {
    fuzzy::EngineSpec s = base;
    s.inputs[0].out_of_range = fuzzy::OutOfRange::error;
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fcl(fuzzy::write_fcl(s), "kept.fcl");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    fuzzy::EngineSpec s = base;
    s.conclusion_hedges = fuzzy::ConclusionHedges::reshape;
    s.rules[0].consequent[0].hedges = {fuzzy::Hedge::very};
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fcl(fuzzy::write_fcl(s), "kept.fcl");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    fuzzy::EngineSpec s = base;
    s.outputs[0].terms = {{"c", fuzzy::Singleton{0.5}}};
    s.outputs[0].defuzzifier = fuzzy::Defuzzifier::weighted_average;
    s.sugeno = fuzzy::SugenoSemantics::locations;
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fcl(fuzzy::write_fcl(s), "kept.fcl");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    fuzzy::EngineSpec s = base;
    s.outputs[0].resolution = 200;
    refused(s, "output 'u': resolution 200");
  }
  {
    fuzzy::EngineSpec s = base;
    s.outputs[0].terms = {{"k", fuzzy::Linear{{1, 2, 3}}}};
    s.outputs[0].defuzzifier = fuzzy::Defuzzifier::weighted_average;
    refused(s, "term 'k' of output 'u': Linear has 3 coefficients but the engine has 1 inputs");
  }
  {
    fuzzy::EngineSpec s = base;
    s.outputs[0].terms = {{"f", fuzzy::Function{"e; 1"}}};
    s.outputs[0].defuzzifier = fuzzy::Defuzzifier::weighted_average;
    refused(s, "term 'f' of output 'u': the formula");
  }
  {
    fuzzy::EngineSpec s = base;
    s.outputs[0].name = "e";
    refused(s, "two variables are named 'e'");
  }
  {
    fuzzy::EngineSpec s = base;
    s.name = "two\nlines";
    refused(s, "engine name");
  }
  {
    fuzzy::EngineSpec s = base;
    s.inputs[0].terms.push_back({"f", fuzzy::Function{"e"}});
    refused(s, "term 'f' of input 'e'");
  }
}

TEST_CASE("fcl: malformed inputs name the line and column", "[fcl]") {
  REQUIRE_NOTHROW(fuzzy::read_fcl(good, "good.fcl"));
  struct Case {
    std::string text;
    int line, column;
    std::string message;
  };
  const std::string g = good;
  const std::vector<Case> cases = {
      // truncated inside a FUZZIFY block
      {g.substr(0, g.find("END_FUZZIFY")), 12, 1, "missing END_FUZZIFY of 'x' (FUZZIFY at line 8)"},
      // truncated before END_FUNCTION_BLOCK
      {g.substr(0, g.find("END_FUNCTION_BLOCK")), 27, 1, "missing END_FUNCTION_BLOCK"},
      {replaced(g, "Triangle 0 0 1;", "Triangel 0 0 1;"), 10, 15,
       "unknown membership function type 'Triangel' (did you mean 'Triangle'?)"},
      {replaced(g, "Triangle 0 0 1;", "Triangle 0 1;"), 10, 15,
       "term 'low' of input 'x': Triangle takes 3 parameters (a b c) and an optional height, found 2"},
      {replaced(g, "IF x IS low", "IF xx IS low"), 24, 15, "unknown input variable 'xx' (did you mean 'x'?)"},
      {replaced(g, "THEN y IS big", "THEN y IS bigg"), 25, 35,
       "unknown term 'bigg' of output 'y' (did you mean 'big'?)"},
      {replaced(g, "Triangle 0 0 1;", "Triangle 0 0.5x 1;"), 10, 26,
       "expected a parameter of Triangle (a number), found '0.5x'"},
      {replaced(g, "Triangle 0 0 1;", "Triangle 0 nan 1;"), 10, 26,
       "term 'low' of input 'x': NaN is not allowed as a parameter"},
      {replaced(g, "TERM high := (0, 0) (1, 1);", "TERM low := (0, 0) (1, 1);"), 11, 8,
       "duplicate term 'low' in input 'x' (first at line 10)"},
      {replaced(g, "  y : REAL;\n", "  y : REAL;\n  x : REAL;\n"), 7, 3,
       "variable 'x' is declared twice (first at line 3)"},
      {replaced(g, "RANGE := (0 .. 1);", "RANGE := (1 .. 1);"), 9, 12,
       "empty range of input 'x': both ends are 1"},
      {replaced(g, "RANGE := (0 .. 10);", "RANGE := (10 .. 0);"), 14, 12,
       "inverted range of output 'y': 10 is above 0"},
      // missing section: a declared output without its DEFUZZIFY
      {replaced(g, "  y : REAL;\n", "  y : REAL;\n  z : REAL;\n"), 7, 3, "output 'z' has no DEFUZZIFY block"},
      {replaced(g, "FUZZIFY x\n", "FUZIFY x\n"), 8, 1, "(did you mean 'FUZZIFY'?)"},
      // binary garbage
      {std::string("FUNCTION_BLOCK junk\n\x01\xfe\xff\x00garbage", 29), 2, 1, "unexpected byte 0x01"},
      {std::string("\x7f"
                   "ELF\x02\x01\x01"),
       1, 1, "unexpected byte 0x7F"},
      {"", 1, 1, "empty file: expected FUNCTION_BLOCK"},
      {replaced(g, "IF x IS low THEN", "IF NOT (x IS low OR x IS high) THEN"), 24, 29,
       "NOT ( ... ) is supported around one condition"},
      // errors inside translated rules map back to the .fcl column
      {replaced(g, "IF x IS low THEN y IS small;", "IF NOT (x IS lowe) THEN y IS small;"), 24, 25,
       "unknown term 'lowe' of input 'x' (did you mean 'low'?)"},
      {replaced(g, "THEN y IS small;", "THEN y IS small, x IS low;"), 24, 41,
       "input variable 'x' used in a conclusion"},
      {replaced(g, "THEN y IS small;", "THEN y IS small WITH 2;"), 24, 45, "weight 2 is outside [0, 1]"},
      {replaced(g, "IF x IS low THEN", "IF x IS low, x IS high THEN"), 24, 23,
       "unexpected ',' in a condition"},
      {replaced(g, "THEN y IS small;", "THEN;"), 24, 28,
       "expected a conclusion 'output is term', found the end of the rule"},
      // a rule continued on the next line: the error is on its second line
      {replaced(g, "IF x IS low THEN", "IF x IS low AND\n      x IS hihg THEN"), 25, 12,
       "unknown term 'hihg' of input 'x' (did you mean 'high'?)"},
      // the position quoted inside the message is moved to the .fcl too
      {replaced(g, "IF x IS low THEN", "IF (x IS low THEN"), 24, 25,
       "unbalanced parentheses: missing ')' before 'THEN' to close the '(' at line 24, column 15"},
      {replaced(g, "THEN y IS small;", "THEN y IS small WITH 0.5 0.7;"), 24, 49,
       "unexpected '0.7' after the weight"},
      {replaced(g, "IF x IS low THEN", "IF x low THEN"), 24, 17, "missing 'is' after 'x', found 'low'"},
      {replaced(g, "Triangle 0 0 1;", "Triangle 0 0 1 0.5;"), 10, 30,
       "a height other than 1 (0.5) is not supported"},
      {replaced(g, "TERM small := Triangle 0 0 10;", "TERM small := Linear 1 2 3;"), 15, 17,
       "Linear takes one coefficient per input and a constant (2 numbers for the 1 inputs declared), found "
       "3"},
      {replaced(g, "TERM high := (0, 0) (1, 1);", "TERM high := Function x * 2;"), 11, 16,
       "Function terms are Takagi-Sugeno conclusions and belong to outputs"},
      {replaced(g, "METHOD : COG;", "METHOD : COGG;"), 17, 12,
       "unknown defuzzification method 'COGG' in METHOD (did you mean 'COG'?)"},
      {replaced(g, "ACCU : MAX;", "ACCU : MAXX;"), 18, 10,
       "unknown accumulation method 'MAXX' in ACCU (did you mean 'MAX'?)"},
      {replaced(g, "DEFAULT := 5;", "DEFAULT := inf;"), 19, 14, "the default value must be finite or nan"},
      {replaced(g, "RANGE := (0 .. 1);", "RANGE := (0 .. nan);"), 9, 18,
       "NaN is not allowed as the upper end of the range"},
      {replaced(g, "  RANGE := (0 .. 1);\n", "  RANGE := (0 .. 1); TERM a := 1; RANGE := (0 .. 2);\n"), 9, 35,
       "duplicate RANGE in input 'x' (first at line 9)"},
      {replaced(g, "ACCU : MAX;", "ACCU : MAX TERM"), 18, 14, "expected ';' after ACCU, found 'TERM'"},
      {replaced(g, "FUZZIFY x\n", "DEFUZZIFY x\n"), 8, 11,
       "x is declared in VAR_INPUT (line 3): use FUZZIFY"},
      {replaced(g, "  x : REAL;", "  x : BOOL;"), 3, 7, "unsupported type 'BOOL' (fuzzy variables are REAL)"},
      // a numeral beyond a double is said so (from_chars: result_out_of_range)
      {replaced(g, "RANGE := (0 .. 1);", "RANGE := (0 .. 1e999);"), 9, 18,
       "the upper end of the range: '1e999' is out of range for a double (its magnitude is above 1.8e308)"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const fuzzy::Error e = read_error(c.text);
    INFO(e.what());
    REQUIRE(e.location().has_value());
    CHECK(e.location()->file == "bad.fcl");
    CHECK(e.location()->line == c.line);
    CHECK(e.location()->column == c.column);
    CHECK(e.message().find(c.message) != std::string::npos);
  }
}

TEST_CASE("fcl: every truncation and every one-byte deletion gives a spec or a located error", "[fcl]") {
  const std::string g = good;
  auto check = [](const std::string& text) {
    try {
      (void)fuzzy::read_fcl(text, "cut.fcl");
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      REQUIRE(e.location().has_value());
      CHECK(e.location()->line >= 1);
      CHECK(e.location()->column >= 1);
    }
  };
  for (std::size_t n = 0; n < g.size(); ++n) {
    check(g.substr(0, n));
    check(g.substr(0, n) + g.substr(n + 1));
  }
}

TEST_CASE("fcl: comments, an unclosed comment and a missing file", "[fcl]") {
  const std::string commented =
      std::string("// fuzzylite's header comment\n# another\n(* and the standard's,\n   on two lines *)\n") +
      good;
  REQUIRE_NOTHROW(fuzzy::read_fcl(commented, "c.fcl"));
  const fuzzy::Error e = read_error(replaced(good, "END_FUNCTION_BLOCK", "(* open\nEND_FUNCTION_BLOCK"));
  REQUIRE(e.location());
  CHECK(e.location()->line == 27);
  CHECK(e.location()->column == 1);
  CHECK(e.message() == "comment '(*' is never closed with '*)'");
  CHECK_THROWS_WITH(fuzzy::read_fcl_file("/nonexistent/x.fcl"),
                    Catch::Contains("cannot read FCL file '/nonexistent/x.fcl'"));
}
