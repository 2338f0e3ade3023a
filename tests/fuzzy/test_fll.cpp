// Tests of fuzzy/io/fll.hpp: every example .fll of the fuzzylite package (read at test time from
// /usr/share/doc/fuzzylite/examples/, counted and checked against the file's own lines), the round
// trip read -> write -> read (identical spec, doubles to the bit), the written file read back by
// the fuzzylite 6.0 CLI (its own export of our file reads back to the same spec, and it computes
// the same outputs from our file as from the original), the writer's refusals, and malformed input
// with the expected line:column.
#include <bit>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/membership.hpp"
#include "postfix.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path examples_dir = "/usr/share/doc/fuzzylite/examples";
const char* const fuzzylite_cli = "/usr/bin/fuzzylite";

std::vector<fs::path> example_files() {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(examples_dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(examples_dir))
    if (e.is_regular_file() && e.path().extension() == ".fll") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TempDir {
  fs::path path;
  TempDir() {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = fs::temp_directory_path() /
           ("fuzzytrack_fll_" + std::to_string(stamp) + "_" + std::to_string(std::random_device{}()));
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

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

bool same_opt(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || same_bits(*a, *b);
}

void check_same_terms(const std::vector<fuzzy::Term>& a, const std::vector<fuzzy::Term>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("term " << a[i].name);
    CHECK(a[i].name == b[i].name);
    CHECK(a[i].mf.index() == b[i].mf.index());
    CHECK(same_bits(fuzzy::parameters(a[i].mf), fuzzy::parameters(b[i].mf)));
    if (const auto* f = std::get_if<fuzzy::Function>(&a[i].mf)) {
      const auto* g = std::get_if<fuzzy::Function>(&b[i].mf);
      REQUIRE(g != nullptr);
      CHECK(f->formula == g->formula);
    }
  }
}

/// Every field of the data model except the positions, the sources and Rule::text (which keep
/// where and how each spec was written).
void check_same_spec(const fuzzy::EngineSpec& a, const fuzzy::EngineSpec& b) {
  CHECK(a.name == b.name);
  REQUIRE(a.inputs.size() == b.inputs.size());
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    INFO("input " << a.inputs[i].name);
    CHECK(a.inputs[i].name == b.inputs[i].name);
    CHECK(same_bits(a.inputs[i].min, b.inputs[i].min));
    CHECK(same_bits(a.inputs[i].max, b.inputs[i].max));
    CHECK(a.inputs[i].out_of_range == b.inputs[i].out_of_range);
    check_same_terms(a.inputs[i].terms, b.inputs[i].terms);
  }
  REQUIRE(a.outputs.size() == b.outputs.size());
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    const auto& x = a.outputs[i];
    const auto& y = b.outputs[i];
    INFO("output " << x.name);
    CHECK(x.name == y.name);
    CHECK(same_bits(x.min, y.min));
    CHECK(same_bits(x.max, y.max));
    CHECK(x.defuzzifier == y.defuzzifier);
    CHECK(same_opt(x.default_value, y.default_value));
    CHECK(x.aggregation == y.aggregation);
    CHECK(x.resolution == y.resolution);
    CHECK(x.lock_previous == y.lock_previous);
    CHECK(x.lock_range == y.lock_range);
    check_same_terms(x.terms, y.terms);
  }
  REQUIRE(a.blocks.size() == b.blocks.size());
  for (std::size_t i = 0; i < a.blocks.size(); ++i) {
    INFO("block " << i);
    CHECK(a.blocks[i].name == b.blocks[i].name);
    CHECK(a.blocks[i].conjunction == b.blocks[i].conjunction);
    CHECK(a.blocks[i].disjunction == b.blocks[i].disjunction);
    CHECK(a.blocks[i].implication == b.blocks[i].implication);
  }
  REQUIRE(a.rules.size() == b.rules.size());
  for (std::size_t i = 0; i < a.rules.size(); ++i) {
    const auto& r = a.rules[i];
    const auto& s = b.rules[i];
    INFO("rule " << r.text);
    CHECK(same_bits(r.weight, s.weight));
    CHECK(r.block == s.block);
    REQUIRE(test::postfix(r.antecedent).size() == test::postfix(s.antecedent).size());
    for (std::size_t k = 0; k < test::postfix(r.antecedent).size(); ++k) {
      CHECK(test::postfix(r.antecedent)[k].kind == test::postfix(s.antecedent)[k].kind);
      CHECK(test::postfix(r.antecedent)[k].connective == test::postfix(s.antecedent)[k].connective);
      CHECK(test::postfix(r.antecedent)[k].proposition.variable == test::postfix(s.antecedent)[k].proposition.variable);
      CHECK(test::postfix(r.antecedent)[k].proposition.term == test::postfix(s.antecedent)[k].proposition.term);
      CHECK(test::postfix(r.antecedent)[k].proposition.output == test::postfix(s.antecedent)[k].proposition.output);
      CHECK(test::postfix(r.antecedent)[k].proposition.hedges == test::postfix(s.antecedent)[k].proposition.hedges);
    }
    REQUIRE(r.consequent.size() == s.consequent.size());
    for (std::size_t k = 0; k < r.consequent.size(); ++k) {
      CHECK(r.consequent[k].variable == s.consequent[k].variable);
      CHECK(r.consequent[k].term == s.consequent[k].term);
      CHECK(r.consequent[k].hedges == s.consequent[k].hedges);
    }
  }
  CHECK(a.conjunction == b.conjunction);
  CHECK(a.disjunction == b.disjunction);
  CHECK(a.implication == b.implication);
  CHECK(a.aggregation == b.aggregation);
  CHECK(a.out_of_range == b.out_of_range);
  CHECK(a.integration == b.integration);
  CHECK(a.resolution == b.resolution);
  CHECK(a.sugeno == b.sugeno);
  CHECK(a.conclusion_hedges == b.conclusion_hedges);
}

/// The file's own lines, split into key and words (independently of the reader).
struct FileLine {
  std::string key;
  std::vector<std::string> words;
  std::string rest;  // the value after the key
};

std::vector<FileLine> file_lines(const std::string& text) {
  std::vector<FileLine> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    FileLine fl;
    std::istringstream k(line.substr(0, colon));
    k >> fl.key;
    fl.rest = line.substr(colon + 1);
    std::istringstream v(fl.rest);
    for (std::string w; v >> w;) fl.words.push_back(w);
    out.push_back(fl);
  }
  return out;
}

/// Reads an example; a failure is reported and the loop goes on with the next file.
bool read_or_fail(const fs::path& path, fuzzy::EngineSpec& spec) {
  try {
    spec = fuzzy::read_fll_file(path.string());
    return true;
  } catch (const std::exception& e) {
    FAIL_CHECK("cannot read " << path.string() << ": " << e.what());
    return false;
  }
}

bool has_cli() {
  std::error_code ec;
  return fs::exists(fuzzylite_cli, ec);
}

int run(const std::string& command) {
  return std::system((command + " > /dev/null 2>&1").c_str());
}

const char* base = R"(Engine: base
InputVariable: x
  enabled: true
  range: 0.000 10.000
  lock-range: false
  term: low Triangle 0 0 10
  term: high Triangle 0 10 10
OutputVariable: y
  enabled: true
  range: 0 1
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: small Triangle 0 0 1
  term: big Triangle 0 1 1
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is low then y is small
  rule: if x is high then y is big
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  text.replace(pos, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("fll: every example of the fuzzylite package reads, counted against its lines", "[fll][peers]") {
  const auto files = example_files();
  if (files.empty()) {
    WARN("skipped: " << examples_dir << " not found (apt-get install fuzzylite)");
    return;
  }
  CHECK(files.size() == 31);
  for (const auto& path : files) {
    INFO(path.string());
    const std::string text = slurp(path);
    // Chained systems (an output in a condition: mamdani/Laundry, SimpleDimmerChained,
    // SimpleDimmerInverse) need the rule parser's Proposition::output.
    fuzzy::EngineSpec spec;
    if (!read_or_fail(path, spec)) continue;
    std::size_t inputs = 0, outputs = 0, blocks = 0, rules = 0, input_terms = 0, output_terms = 0;
    bool in_input = false;
    for (const auto& l : file_lines(text)) {
      if (l.key == "InputVariable") {
        ++inputs;
        in_input = true;
      }
      if (l.key == "OutputVariable") {
        ++outputs;
        in_input = false;
      }
      if (l.key == "RuleBlock") {
        ++blocks;
        in_input = false;
      }
      if (l.key == "rule") ++rules;
      if (l.key == "term") (in_input ? input_terms : output_terms)++;
    }
    CHECK(spec.inputs.size() == inputs);
    CHECK(spec.outputs.size() == outputs);
    CHECK(spec.blocks.size() == blocks);
    CHECK(spec.rules.size() == rules);
    std::size_t ti = 0, to = 0;
    for (const auto& v : spec.inputs) ti += v.terms.size();
    for (const auto& v : spec.outputs) to += v.terms.size();
    CHECK(ti == input_terms);
    CHECK(to == output_terms);

    // Values against the file's lines, variable by variable and term by term.
    std::size_t iv = 0, ov = 0, bl = 0;
    int section = 0;  // 1 input, 2 output, 3 block
    std::size_t term_index = 0;
    for (const auto& l : file_lines(text)) {
      if (l.key == "Engine") CHECK(spec.name == (l.words.empty() ? "" : l.words[0]));
      if (l.key == "InputVariable") {
        section = 1;
        ++iv;
        term_index = 0;
        CHECK(spec.inputs[iv - 1].name == l.words[0]);
      }
      if (l.key == "OutputVariable") {
        section = 2;
        ++ov;
        term_index = 0;
        CHECK(spec.outputs[ov - 1].name == l.words[0]);
      }
      if (l.key == "RuleBlock") {
        section = 3;
        ++bl;
      }
      if (section == 1 && l.key == "range") {
        CHECK(spec.inputs[iv - 1].min == std::stod(l.words[0]));
        CHECK(spec.inputs[iv - 1].max == std::stod(l.words[1]));
      }
      if (section == 1 && l.key == "lock-range")
        CHECK(spec.inputs[iv - 1].out_of_range ==
              (l.words[0] == "true" ? fuzzy::OutOfRange::clamp : fuzzy::OutOfRange::extrapolate));
      if (section == 2) {
        const auto& o = spec.outputs[ov - 1];
        if (l.key == "range") {
          CHECK(o.min == std::stod(l.words[0]));
          CHECK(o.max == std::stod(l.words[1]));
        }
        if (l.key == "default") {
          REQUIRE(o.default_value.has_value());
          if (l.words[0] == "nan")
            CHECK(std::isnan(*o.default_value));
          else
            CHECK(*o.default_value == std::stod(l.words[0]));
        }
        if (l.key == "lock-previous") CHECK(o.lock_previous == (l.words[0] == "true"));
        if (l.key == "lock-range") CHECK(o.lock_range == (l.words[0] == "true"));
        if (l.key == "defuzzifier") {
          const std::string& d = l.words[0];
          if (d == "Centroid") CHECK(o.defuzzifier == fuzzy::Defuzzifier::centroid);
          if (d == "MeanOfMaximum") CHECK(o.defuzzifier == fuzzy::Defuzzifier::mean_of_maximum);
          if (d == "WeightedAverage") CHECK(o.defuzzifier == fuzzy::Defuzzifier::weighted_average);
          if (d == "Centroid" || d == "MeanOfMaximum" || d == "Bisector")
            CHECK(o.resolution == (l.words.size() > 1 ? std::stoi(l.words[1]) : 100));
        }
        if (l.key == "aggregation") {
          if (l.words[0] == "Maximum") CHECK(o.aggregation == fuzzy::SNorm::maximum);
          if (l.words[0] == "AlgebraicSum") CHECK(o.aggregation == fuzzy::SNorm::probabilistic_sum);
          if (l.words[0] == "EinsteinSum") CHECK(o.aggregation == fuzzy::SNorm::einstein);
          if (l.words[0] == "none") CHECK(!o.aggregation.has_value());  // only on weighted outputs here
        }
      }
      if (section == 3) {
        const auto& b = spec.blocks[bl - 1];
        if (l.key == "conjunction") {
          if (l.words[0] == "none") CHECK(!b.conjunction);
          if (l.words[0] == "Minimum") CHECK(b.conjunction == fuzzy::TNorm::minimum);
          if (l.words[0] == "AlgebraicProduct") CHECK(b.conjunction == fuzzy::TNorm::product);
          if (l.words[0] == "EinsteinProduct") CHECK(b.conjunction == fuzzy::TNorm::einstein);
        }
        if (l.key == "implication") {
          if (l.words[0] == "none") CHECK(!b.implication);
          if (l.words[0] == "Minimum") CHECK(b.implication == fuzzy::TNorm::minimum);
          if (l.words[0] == "AlgebraicProduct") CHECK(b.implication == fuzzy::TNorm::product);
        }
        if (l.key == "disjunction" && l.words[0] == "AlgebraicSum")
          CHECK(b.disjunction == fuzzy::SNorm::probabilistic_sum);
      }
      if (l.key == "term" && (section == 1 || section == 2)) {
        const auto& terms = section == 1 ? spec.inputs[iv - 1].terms : spec.outputs[ov - 1].terms;
        REQUIRE(term_index < terms.size());
        const fuzzy::Term& t = terms[term_index++];
        INFO("term line:" << l.rest);
        CHECK(t.name == l.words[0]);
        const std::string& cls = l.words[1];
        if (cls == "Function") {
          REQUIRE(std::holds_alternative<fuzzy::Function>(t.mf));
          CHECK(std::get<fuzzy::Function>(t.mf).formula == l.rest.substr(l.rest.find("Function") + 9));
          continue;
        }
        std::vector<double> numbers;
        for (std::size_t k = 2; k < l.words.size(); ++k) numbers.push_back(std::stod(l.words[k]));
        std::vector<double> p = fuzzy::parameters(t.mf);
        if (cls == "Linear") {
          REQUIRE(std::holds_alternative<fuzzy::Linear>(t.mf));
          CHECK(p.size() == spec.inputs.size() + 1);
          numbers.resize(spec.inputs.size() + 1, 0.0);  // fuzzylite: missing coefficients are 0
        }
        if (cls == "Constant") CHECK(std::holds_alternative<fuzzy::Singleton>(t.mf));
        if (cls == "Discrete") CHECK(std::holds_alternative<fuzzy::PiecewiseLinear>(t.mf));
        if (cls == "GaussianProduct") CHECK(std::holds_alternative<fuzzy::Gaussian2>(t.mf));
        if (cls == "Triangle") CHECK(std::holds_alternative<fuzzy::Triangle>(t.mf));
        if (cls == "Bell") CHECK(std::holds_alternative<fuzzy::Bell>(t.mf));
        if (cls == "SigmoidDifference") CHECK(std::holds_alternative<fuzzy::SigmoidDifference>(t.mf));
        if (cls == "Concave") CHECK(std::holds_alternative<fuzzy::Concave>(t.mf));
        CHECK(p == numbers);
      }
    }

    // fuzzylite's semantics.
    CHECK(spec.out_of_range == fuzzy::OutOfRange::extrapolate);
    CHECK(spec.conclusion_hedges == fuzzy::ConclusionHedges::degree);
    CHECK(spec.sugeno == fuzzy::SugenoSemantics::rules);
    for (const auto& r : spec.rules) CHECK(r.block < spec.blocks.size());
  }
}

TEST_CASE("fll: read -> write -> read gives the same spec for every example", "[fll][peers]") {
  const auto files = example_files();
  if (files.empty()) {
    WARN("skipped: " << examples_dir << " not found (apt-get install fuzzylite)");
    return;
  }
  for (const auto& path : files) {
    INFO(path.string());
    fuzzy::EngineSpec a;
    if (!read_or_fail(path, a)) continue;
    const std::string written = fuzzy::write_fll(a);
    INFO(written);
    fuzzy::EngineSpec b;
    REQUIRE_NOTHROW(b = fuzzy::read_fll(written, "written.fll"));
    check_same_spec(a, b);
    CHECK(fuzzy::write_fll(b) == written);
  }
}

TEST_CASE("fll: the fuzzylite CLI reads the written files back to the same spec and outputs",
          "[fll][peers]") {
  const auto files = example_files();
  if (files.empty() || !has_cli()) {
    WARN("skipped: fuzzylite examples or " << fuzzylite_cli << " not found (apt-get install fuzzylite)");
    return;
  }
  TempDir dir;
  int index = 0;
  for (const auto& path : files) {
    INFO(path.string());
    fuzzy::EngineSpec a;
    if (!read_or_fail(path, a)) continue;
    const std::string stem = "e" + std::to_string(index++);
    const std::string ours = dir.write(stem + ".fll", fuzzy::write_fll(a));
    const std::string theirs = (dir.path / (stem + "_fl.fll")).string();
    // fuzzylite re-exports our file; 17 decimals read back to the same doubles.
    REQUIRE(run(std::string(fuzzylite_cli) + " -i " + ours + " -of fll -o " + theirs + " -decimals 17") == 0);
    fuzzy::EngineSpec b;
    REQUIRE_NOTHROW(b = fuzzy::read_fll_file(theirs));
    check_same_spec(a, b);
    // And it computes the same outputs from our file as from the original.
    const std::string fld_original = (dir.path / (stem + "_orig.fld")).string();
    const std::string fld_ours = (dir.path / (stem + "_ours.fld")).string();
    REQUIRE(run(std::string(fuzzylite_cli) + " -i " + path.string() + " -of fld -o " + fld_original +
                " -values 7 -decimals 12") == 0);
    REQUIRE(run(std::string(fuzzylite_cli) + " -i " + ours + " -of fld -o " + fld_ours +
                " -values 7 -decimals 12") == 0);
    const std::string x = slurp(fld_original), y = slurp(fld_ours);
    CHECK(!x.empty());
    CHECK(x == y);
  }
}

TEST_CASE(
    "fll: rules with parentheses, hedges, weights and several conclusions round-trip, also through fuzzylite",
    "[fll]") {
  const std::string text = replace(
      replace(
          base, "  rule: if x is low then y is small\n",
          "  rule: if (x is low or x is very high) and x is not somewhat low then y is small with 0.25\n"
          "  rule: if x is low and (x is high and x is any) then y is very big\n"
          "  rule: if x is extremely low or (x is seldom high or x is low) then y is small and z is one\n"),
      "RuleBlock: rules",
      "OutputVariable: z\n  enabled: true\n  range: -1 1\n  lock-range: true\n  aggregation: none\n"
      "  defuzzifier: WeightedSum TakagiSugeno\n  default: 0.1\n  lock-previous: true\n"
      "  term: one Linear 0.1\n  term: two Function x / 10 - 0.1\nRuleBlock: rules");
  const fuzzy::EngineSpec a = fuzzy::read_fll(text, "mine.fll");
  REQUIRE(a.rules.size() == 4);
  CHECK(a.rules[0].weight == 0.25);
  CHECK(test::postfix(a.rules[0].antecedent).size() == 5);
  CHECK(a.rules[1].consequent[0].hedges.size() == 1);
  CHECK(a.rules[2].consequent.size() == 2);
  // "Linear 0.1" with one input: c1 = 0.1 and no constant (fuzzylite), padded with c0 = 0.
  const auto& lin = std::get<fuzzy::Linear>(a.outputs[1].terms[0].mf);
  CHECK(lin.coefficients == std::vector<double>{0.1, 0.0});
  CHECK(std::get<fuzzy::Function>(a.outputs[1].terms[1].mf).formula == "x / 10 - 0.1");
  CHECK(a.outputs[1].defuzzifier == fuzzy::Defuzzifier::weighted_sum);
  CHECK(a.outputs[1].default_value == 0.1);
  CHECK(a.outputs[1].lock_previous);
  CHECK(a.outputs[1].lock_range);
  CHECK(!a.outputs[1].aggregation);

  const std::string written = fuzzy::write_fll(a);
  INFO(written);
  const fuzzy::EngineSpec b = fuzzy::read_fll(written, "written.fll");
  check_same_spec(a, b);

  if (!has_cli()) {
    WARN("skipped: the fuzzylite part, " << fuzzylite_cli << " not found");
    return;
  }
  TempDir dir;
  const std::string original = dir.write("mine.fll", text);
  const std::string ours = dir.write("ours.fll", written);
  const std::string theirs = (dir.path / "theirs.fll").string();
  REQUIRE(run(std::string(fuzzylite_cli) + " -i " + ours + " -of fll -o " + theirs + " -decimals 17") == 0);
  check_same_spec(a, fuzzy::read_fll_file(theirs));
  const std::string f1 = (dir.path / "1.fld").string(), f2 = (dir.path / "2.fld").string();
  REQUIRE(run(std::string(fuzzylite_cli) + " -i " + original + " -of fld -o " + f1 + " -values 11") == 0);
  REQUIRE(run(std::string(fuzzylite_cli) + " -i " + ours + " -of fld -o " + f2 + " -values 11") == 0);
  CHECK(slurp(f1) == slurp(f2));
  CHECK(!slurp(f1).empty());
}

TEST_CASE("fll: numbers are written to the last bit", "[fll]") {
  fuzzy::EngineSpec a = fuzzy::read_fll(base, "base.fll");
  a.inputs[0].terms[0].mf = fuzzy::Triangle{0.0, 1.0 / 3.0, 10.0};
  a.outputs[0].terms[1].mf = fuzzy::Triangle{0.1 + 0.2, 2.0 / 3.0, 1.0};
  a.rules[0].weight = 0.7000000000000001;
  const std::string written = fuzzy::write_fll(a);
  CHECK(written.find("0.3333333333333333") != std::string::npos);
  CHECK(written.find("0.30000000000000004") != std::string::npos);
  CHECK(written.find("with 0.7000000000000001") != std::string::npos);
  check_same_spec(a, fuzzy::read_fll(written, "w.fll"));
}

TEST_CASE("fll: a spec built in code is written with the engine's operators", "[fll]") {
  fuzzy::EngineSpec s = fuzzy::read_fll(base, "base.fll");
  s.blocks.clear();  // one implicit block with the engine's operators
  s.conjunction = fuzzy::TNorm::product;
  s.implication = fuzzy::TNorm::product;
  s.outputs[0].aggregation.reset();
  s.aggregation = fuzzy::SNorm::bounded_sum;
  s.outputs[0].default_value.reset();  // the midpoint
  s.outputs[0].resolution = 0;
  s.inputs[0].out_of_range.reset();
  s.out_of_range = fuzzy::OutOfRange::clamp;
  const std::string w = fuzzy::write_fll(s);
  INFO(w);
  CHECK(w.find("conjunction: AlgebraicProduct") != std::string::npos);
  CHECK(w.find("implication: AlgebraicProduct") != std::string::npos);
  CHECK(w.find("aggregation: BoundedSum") != std::string::npos);
  CHECK(w.find("default: 0.5") != std::string::npos);
  CHECK(w.find("defuzzifier: Centroid 100") != std::string::npos);
  CHECK(w.find("lock-range: true") != std::string::npos);
  const fuzzy::EngineSpec r = fuzzy::read_fll(w, "w.fll");
  REQUIRE(r.blocks.size() == 1);
  CHECK(r.blocks[0].conjunction == fuzzy::TNorm::product);
  CHECK(r.outputs[0].aggregation == fuzzy::SNorm::bounded_sum);
  CHECK(r.inputs[0].out_of_range.value_or(r.out_of_range) == fuzzy::OutOfRange::clamp);
}

TEST_CASE("fll: the writer refuses what .fll cannot express", "[fll]") {
  const fuzzy::EngineSpec good = fuzzy::read_fll(base, "base.fll");
  const auto refused = [](const fuzzy::EngineSpec& s, const std::string& needle) {
    try {
      (void)fuzzy::write_fll(s);
      FAIL("expected a refusal mentioning '" << needle << "'");
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
  };
  {
    auto s = good;
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::power(3.0)};
    refused(s, "power hedge");
  }
  {
    auto s = good;  // power(2) and power(0.5) are very and somewhat
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::power(2.0), fuzzy::Hedge::power(0.5)};
    const std::string w = fuzzy::write_fll(s);
    CHECK(w.find("if x is very somewhat low") != std::string::npos);
  }
  {
    auto s = good;
    s.rules[0].consequent[0].hedges = {fuzzy::Hedge::very};
    s.conclusion_hedges = fuzzy::ConclusionHedges::reshape;
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fll(fuzzy::write_fll(s), "kept.fll");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    auto s = good;
    s.inputs[0].out_of_range = fuzzy::OutOfRange::error;
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fll(fuzzy::write_fll(s), "kept.fll");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    auto s = good;
    s.outputs[0].defuzzifier = fuzzy::Defuzzifier::weighted_average;
    s.outputs[0].terms[0].mf = fuzzy::Singleton{0.0};
    s.outputs[0].terms[1].mf = fuzzy::Singleton{1.0};
    s.sugeno = fuzzy::SugenoSemantics::locations;
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fll(fuzzy::write_fll(s), "kept.fll");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    auto s = good;
    s.inputs[0].terms[0].mf = fuzzy::Singleton{1.0};
    refused(s, "term 'low' of input 'x'");
  }
  {
    auto s = good;
    s.outputs[0].terms[0].mf = fuzzy::Singleton{0.5};  // in a Centroid output
    refused(s, "term 'small' of output 'y'");
  }
  {
    auto s = good;
    s.name = "two\nlines";
    refused(s, "line break");
  }
  {
    auto s = good;
    s.rules[1].block = 3;
    refused(s, "rule block 3");
  }
}

namespace {

void expect_error(const std::string& text, int line, int column, const std::string& needle) {
  try {
    (void)fuzzy::read_fll(text, "bad.fll");
    FAIL("expected an error at " << line << ":" << column << " mentioning '" << needle << "'");
  } catch (const fuzzy::Error& e) {
    INFO(e.what());
    REQUIRE(e.location().has_value());
    CHECK(e.location()->file == "bad.fll");
    CHECK(e.location()->line == line);
    CHECK(e.location()->column == column);
    CHECK(std::string(e.what()).find(needle) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("fll: malformed files give file:line:column", "[fll]") {
  // truncated: a file that stops inside the first section
  expect_error("Engine: t\nInputVariable: x\n  enabled: true\n", 2, 1, "missing 'range:'");
  // truncated rule
  expect_error(replace(base, "if x is high then y is big", "if x is high then"), 25, 26, "");
  // unknown term type, with a suggestion
  expect_error(replace(base, "term: high Triangle", "term: high Triangel"), 7, 14,
               "did you mean 'Triangle'?");
  // wrong parameter count
  expect_error(replace(base, "term: low Triangle 0 0 10", "term: low Triangle 0 10"), 6, 13,
               "Triangle takes 3 parameters");
  expect_error(replace(base, "term: low Triangle 0 0 10", "term: low Triangle 0 0 10 1 7"), 6, 31,
               "Triangle takes 3 parameters");
  // height other than 1; height 1 is accepted
  expect_error(replace(base, "term: low Triangle 0 0 10", "term: low Triangle 0 0 10 0.5"), 6, 29,
               "height 0.5");
  CHECK_NOTHROW(
      fuzzy::read_fll(replace(base, "term: low Triangle 0 0 10", "term: low Triangle 0 0 10 1.0"), "ok.fll"));
  // unknown variable in a rule, column mapped into the .fll line
  expect_error(replace(base, "if x is high then y is big", "if xx is high then y is big"), 25, 12, "unknown");
  // unknown term in a rule
  expect_error(replace(base, "if x is high then y is big", "if x is high then y is bigg"), 25, 32, "bigg");
  // a position quoted in a rule's message is the .fll's: the '(' is at line 25, column 12
  expect_error(replace(base, "if x is high then y is big", "if (x is high then y is big"), 25, 23,
               "missing ')' before 'then' to close the '(' at line 25, column 12");
  // bad number
  expect_error(replace(base, "range: 0.000 10.000", "range: 0.000 1o.000"), 4, 16, "expected a number");
  // NaN where not allowed (a range; "default: nan" is fine)
  expect_error(replace(base, "range: 0.000 10.000", "range: nan 10.000"), 4, 10, "must not be NaN");
  expect_error(replace(base, "term: small Triangle 0 0 1", "term: small Triangle 0 nan 1"), 16, 26,
               "must not be NaN");
  // duplicate names
  expect_error(replace(base, "term: high Triangle", "term: low Triangle"), 7, 9, "duplicate term name 'low'");
  expect_error(replace(base, "OutputVariable: y", "OutputVariable: x"), 8, 17, "duplicate variable name 'x'");
  // empty range
  expect_error(replace(base, "range: 0 1", "range: 1 1"), 10, 10, "empty range");
  // missing section
  expect_error("Engine: t\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 0 1\n", 5, 1,
               "no OutputVariable");
  expect_error("# just a comment\n", 2, 1, "no InputVariable and no OutputVariable");
  // binary garbage
  expect_error(std::string("Engine: t\nInputVariable: x\n  range: 0 1\x01\x02\xff\n"), 3, 13,
               "control character");
  expect_error(std::string("\x7f"
                           "ELF\x02\x01\x01",
                           7),
               1, 1, "not a text .fll file");
  // a key outside any section, an unknown key, a line without a colon
  expect_error("Engine: t\nrange: 0 1\n", 2, 1, "outside a section");
  expect_error(replace(base, "  lock-range: false\n  aggregation", "  lock-rnage: false\n  aggregation"), 11,
               3, "did you mean 'lock-range'?");
  expect_error(replace(base, "  enabled: true\n  range: 0 1", "  enabled true\n  range: 0 1"), 9, 3,
               "expected 'key: value'");
  // unsupported: disabled variable, activation other than General, custom defuzzifier
  expect_error(replace(base, "  enabled: true\n  range: 0 1", "  enabled: false\n  range: 0 1"), 9, 12,
               "'enabled: false' is not supported");
  expect_error(replace(base, "activation: General", "activation: Highest 2"), 23, 15,
               "activation 'Highest' is not supported");
  expect_error(replace(base, "defuzzifier: Centroid 200", "defuzzifier: Centroid 2.5"), 13, 25,
               "positive whole number");
  expect_error(replace(base, "aggregation: Maximum", "aggregation: Maximun"), 12, 16,
               "did you mean 'Maximum'?");
  expect_error(replace(base, "conjunction: Minimum", "conjunction: Min"), 20, 16, "unknown TNorm 'Min'");
  // an operator the rules need but the block leaves at none
  expect_error(replace(replace(base, "conjunction: Minimum", "conjunction: none"), "if x is low then",
                       "if x is low and x is high then"),
               24, 9, "uses 'and'");
  expect_error(replace(base, "implication: Minimum", "implication: none"), 24, 9, "implication: none");
  // a Function formula with an unknown variable, column inside the formula
  expect_error(replace(base, "RuleBlock: rules",
                       "OutputVariable: z\n  range: 0 1\n  defuzzifier: WeightedAverage\n  term: f Function "
                       "2 * xx + 1\nRuleBlock: rules"),
               21, 24, "unknown variable 'xx'");
  // too many Linear coefficients for one input
  expect_error(replace(base, "RuleBlock: rules",
                       "OutputVariable: z\n  range: 0 1\n  defuzzifier: WeightedAverage\n  term: f Linear 1 "
                       "2 3\nRuleBlock: rules"),
               21, 11, "at most 2");
  // a Triangle in a weighted output is read as fuzzylite reads it, with a note at the term
  // (test_fll_leniency.cpp); a Constant in a Centroid output is an error
  {
    const fuzzy::EngineSpec lenient =
        fuzzy::read_fll(replace(base, "defuzzifier: Centroid 200", "defuzzifier: WeightedAverage"), "t.fll");
    REQUIRE(lenient.notes.size() == 2);
    CHECK(lenient.notes[0].where.line == 16);
    CHECK(lenient.notes[0].where.column == 9);
    CHECK(lenient.notes[0].message.find("output 'y' term 'small' is a triangle") == 0);
  }
  expect_error(replace(base, "term: small Triangle 0 0 1", "term: small Constant 0.5"), 16, 9,
               "needs a WeightedAverage");
}

TEST_CASE("fll: read_fll_file reports a missing file", "[fll]") {
  try {
    (void)fuzzy::read_fll_file("/nonexistent/engine.fll");
    FAIL("expected an error");
  } catch (const fuzzy::Error& e) {
    REQUIRE(e.location().has_value());
    CHECK(e.location()->file == "/nonexistent/engine.fll");
  }
}

TEST_CASE("fll: every prefix of a file, and every byte replaced by garbage, reads or fails with a position",
          "[fll]") {
  const std::string text = base;
  const auto check = [](const std::string& t) {
    try {
      const fuzzy::EngineSpec s = fuzzy::read_fll(t, "cut.fll");
      CHECK_NOTHROW(fuzzy::read_fll(fuzzy::write_fll(s), "again.fll"));
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      REQUIRE(e.location().has_value());
      CHECK(e.location()->file == "cut.fll");
      CHECK(e.location()->line >= 1);
      CHECK(e.location()->column >= 1);
    }
  };
  for (std::size_t n = 0; n <= text.size(); ++n) check(text.substr(0, n));
  for (std::size_t i = 0; i < text.size(); i += 3) {
    for (const char c : {'\0', '#', ':', '(', '\xff'}) {
      std::string t = text;
      t[i] = c;
      check(t);
    }
  }
}

TEST_CASE("fll: a chained rule (an output in a condition) is written as fuzzylite reads it", "[fll]") {
  // The engine of `chained`, with the chained rule built in code (independent of the rule parser).
  const std::string output_z =
      "OutputVariable: z\n  enabled: true\n  range: 0 1\n  lock-range: false\n  aggregation: Maximum\n"
      "  defuzzifier: Centroid 100\n  default: nan\n  lock-previous: false\n"
      "  term: low Ramp 1 0\n  term: high Ramp 0 1\nRuleBlock: rules";
  const std::string plain = replace(base, "RuleBlock: rules", output_z);
  const std::string chained =
      replace(plain, "  rule: if x is high then y is big\n",
              "  rule: if x is high then y is big\n  rule: if y is big then z is high\n");
  fuzzy::EngineSpec spec = fuzzy::read_fll(plain, "plain.fll");
  fuzzy::Rule r;
  r.antecedent = fuzzy::Condition::output_is(0, 1);  // y is big (output 0)
  r.consequent = {{1, 1, {}}};                                             // z is high
  r.block = 0;
  spec.rules.push_back(r);
  const std::string written = fuzzy::write_fll(spec);
  INFO(written);
  CHECK(written.find("  rule: if y is big then z is high\n") != std::string::npos);
  if (!has_cli()) {
    WARN("skipped: the fuzzylite part, " << fuzzylite_cli << " not found");
    return;
  }
  TempDir dir;
  const std::string a = dir.write("hand.fll", chained), b = dir.write("ours.fll", written);
  const std::string fa = (dir.path / "a.fld").string(), fb = (dir.path / "b.fld").string();
  REQUIRE(run(std::string(fuzzylite_cli) + " -i " + a + " -of fld -o " + fa + " -values 9") == 0);
  REQUIRE(run(std::string(fuzzylite_cli) + " -i " + b + " -of fld -o " + fb + " -values 9") == 0);
  CHECK(!slurp(fa).empty());
  CHECK(slurp(fa) == slurp(fb));
}

TEST_CASE("fll: engine-wide operators come from the first block or output that names one", "[fll]") {
  const std::string text =
      replace(replace(replace(base, "conjunction: Minimum", "conjunction: none"), "aggregation: Maximum",
                      "aggregation: none"),
              "  rule: if x is high then y is big\n",
              "  rule: if x is high then y is big\nRuleBlock: second\n  conjunction: EinsteinProduct\n"
              "  disjunction: DrasticSum\n  implication: HamacherProduct\n  rule: if x is low and x is "
              "high then y is big\n");
  const fuzzy::EngineSpec s = fuzzy::read_fll(text, "two.fll");
  REQUIRE(s.blocks.size() == 2);
  CHECK(s.blocks[0].name == "rules");
  CHECK(s.blocks[1].name == "second");
  CHECK(!s.blocks[0].conjunction);
  CHECK(s.blocks[0].disjunction == fuzzy::SNorm::maximum);
  CHECK(s.blocks[0].implication == fuzzy::TNorm::minimum);
  CHECK(s.blocks[1].conjunction == fuzzy::TNorm::einstein);
  CHECK(s.blocks[1].disjunction == fuzzy::SNorm::drastic);
  CHECK(s.blocks[1].implication == fuzzy::TNorm::hamacher);
  CHECK(s.conjunction == fuzzy::TNorm::einstein);  // block 0 has none
  CHECK(s.disjunction == fuzzy::SNorm::maximum);
  CHECK(s.implication == fuzzy::TNorm::minimum);
  // "aggregation: none" on a Centroid output: fuzzylite sums the activated terms.
  CHECK(s.outputs[0].aggregation == fuzzy::SNorm::unbounded_sum);
  CHECK(s.aggregation == fuzzy::SNorm::unbounded_sum);
  REQUIRE(s.rules.size() == 3);
  CHECK(s.rules[0].block == 0);
  CHECK(s.rules[2].block == 1);
  CHECK(s.rules[2].where.line == 30);
  CHECK(s.rules[2].where.column == 9);
  // Written back: block 0's conjunction stays none (no rule of it needs one).
  const std::string w = fuzzy::write_fll(s);
  CHECK(w.find("RuleBlock: rules\n  enabled: true\n  conjunction: none\n") != std::string::npos);
  CHECK(w.find("aggregation: UnboundedSum") != std::string::npos);
  check_same_spec(s, fuzzy::read_fll(w, "w.fll"));
}
