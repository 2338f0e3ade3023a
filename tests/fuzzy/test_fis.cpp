// Tests of fuzzy/io/fis.hpp: the Octave toolkit's six demo systems and fuzzylite's 29 example .fis
// files (read from the installed packages; skipped when absent), checked against the numbers written
// in each file; read -> write -> read round trips compared field by field (doubles bit for bit);
// Octave's evalfis on a rewritten demo against the original; the paper's engines as .fis against
// their description files; fuzzylite importing rewritten examples; the Sugeno demos by the toolkit's
// algorithm against tests/data/octave_demos; malformed inputs with their line and column; what the
// writer refuses.
#include <catch2/catch.hpp>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/membership.hpp"
#include "postfix.hpp"

namespace {

namespace fs = std::filesystem;

const std::string source_dir = FUZZYTRACK_SOURCE_DIR;
const std::string data_dir = FUZZYTRACK_DATA_DIR;
const std::string toolkit_dir = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6";
const std::string fuzzylite_dir = "/usr/share/doc/fuzzylite/examples";

const std::vector<std::string> demos{"cubic_approximator",    "heart_disease_risk",
                                     "investment_portfolio",  "linear_tip_calculator",
                                     "mamdani_tip_calculator", "sugeno_tip_calculator"};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> fuzzylite_fis_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(fuzzylite_dir)) {
    if (e.path().extension() == ".fis") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// ------------------------------------------------------------------------------------------------
// The file's own text, read independently of the reader: sections, names, MF types and numbers.

struct TextMf {
  std::string name, type;
  std::vector<double> params;
  std::string formula;
};
struct TextVar {
  std::string name;
  double lo = 0, hi = 0;
  std::vector<TextMf> mfs;
};
struct TextRule {
  std::vector<double> in, out;
  double weight = 1;
  int connective = 1;
};
struct TextFis {
  std::vector<TextVar> inputs, outputs;
  std::vector<TextRule> rules;
  int num_rules = -1;
};

std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '\'' && s.back() == '\'') return s.substr(1, s.size() - 2);
  return s;
}

std::vector<double> numbers_in(const std::string& s) {
  std::vector<double> out;
  std::string clean = s;
  for (char& c : clean)
    if (c == ',' || c == '[' || c == ']') c = ' ';
  std::istringstream in(clean);
  std::string w;
  while (in >> w) out.push_back(std::strtod(w.c_str(), nullptr));
  return out;
}

TextFis parse_text(const std::string& text) {
  TextFis f;
  std::istringstream in(text);
  std::string line, section;
  TextVar* var = nullptr;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line[0] == '#' || line[0] == '%') continue;
    if (line[0] == '[') {
      section = line;
      if (line.rfind("[Input", 0) == 0) var = &f.inputs.emplace_back();
      else if (line.rfind("[Output", 0) == 0) var = &f.outputs.emplace_back();
      else var = nullptr;
      continue;
    }
    if (section == "[Rules]") {
      TextRule r;
      const auto comma = line.find(',');
      const auto open = line.find('(');
      const auto close = line.find(')');
      const auto colon = line.find(':');
      r.in = numbers_in(line.substr(0, comma));
      r.out = numbers_in(line.substr(comma + 1, open - comma - 1));
      r.weight = std::strtod(line.substr(open + 1, close - open - 1).c_str(), nullptr);
      r.connective = std::atoi(line.substr(colon + 1).c_str());
      f.rules.push_back(r);
      continue;
    }
    const auto eq = line.find('=');
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (section == "[System]" && key == "NumRules") f.num_rules = std::atoi(value.c_str());
    if (var == nullptr) continue;
    if (key == "Name") var->name = unquote(value);
    if (key == "Range") {
      const auto v = numbers_in(value);
      var->lo = v.at(0);
      var->hi = v.at(1);
    }
    if (key.rfind("MF", 0) == 0) {
      TextMf mf;
      const auto c1 = value.find(':');
      mf.name = unquote(value.substr(0, c1));
      const auto c2 = value.find(',', c1);
      mf.type = unquote(value.substr(c1 + 1, c2 - c1 - 1));
      const std::string rest = value.substr(c2 + 1);
      if (mf.type == "function") {
        mf.formula = trim(rest.substr(rest.find('[') + 1, rest.rfind(']') - rest.find('[') - 1));
      } else {
        mf.params = numbers_in(rest);
      }
      var->mfs.push_back(mf);
    }
  }
  return f;
}

/// The documented mapping of .fis types to make_membership names (docs/formats-fis.md).
std::string our_type(const std::string& fis) {
  if (fis == "rampmf") return "ramp";
  if (fis == "rectmf") return "rectangle";
  if (fis == "spikemf") return "spike";
  if (fis == "cosinemf") return "cosine";
  if (fis == "concavemf") return "concave";
  if (fis == "discretemf") return "points";
  if (fis == "binarymf") return "binary";
  return fis;
}

template <class Var>
void check_variable(const Var& v, const TextVar& t) {
  INFO("variable " << t.name);
  CHECK(v.name == fuzzy::fis_name_to_identifier(t.name));
  CHECK(fuzzy::identifier_to_fis_name(v.name) == t.name);
  CHECK(same_bits(v.min, t.lo));
  CHECK(same_bits(v.max, t.hi));
  REQUIRE(v.terms.size() == t.mfs.size());
  for (std::size_t i = 0; i < t.mfs.size(); ++i) {
    const TextMf& mf = t.mfs[i];
    INFO("MF" << i + 1 << " " << mf.name << " " << mf.type);
    CHECK(fuzzy::identifier_to_fis_name(v.terms[i].name) == mf.name);
    if (mf.type == "function") {
      REQUIRE(std::holds_alternative<fuzzy::Function>(v.terms[i].mf));
      CHECK(std::get<fuzzy::Function>(v.terms[i].mf).formula == mf.formula);
      continue;
    }
    const fuzzy::Membership expected = fuzzy::make_membership(our_type(mf.type), mf.params);
    CHECK(fuzzy::type_name(v.terms[i].mf) == fuzzy::type_name(expected));
    const auto got = fuzzy::parameters(v.terms[i].mf);
    const auto want = fuzzy::parameters(expected);
    REQUIRE(got.size() == want.size());
    for (std::size_t k = 0; k < got.size(); ++k) CHECK(same_bits(got[k], want[k]));
  }
}

/// Counts, names, terms and parameters, and the rules' shape (propositions, conclusions, weights,
/// connectives) against the text.
void check_against_text(const fuzzy::EngineSpec& spec, const std::string& text) {
  const TextFis t = parse_text(text);
  REQUIRE(spec.inputs.size() == t.inputs.size());
  REQUIRE(spec.outputs.size() == t.outputs.size());
  for (std::size_t i = 0; i < t.inputs.size(); ++i) check_variable(spec.inputs[i], t.inputs[i]);
  for (std::size_t i = 0; i < t.outputs.size(); ++i) check_variable(spec.outputs[i], t.outputs[i]);
  if (t.num_rules >= 0) CHECK(static_cast<int>(t.rules.size()) == t.num_rules);
  REQUIRE(spec.rules.size() == t.rules.size());
  for (std::size_t r = 0; r < t.rules.size(); ++r) {
    INFO("rule " << r + 1);
    const TextRule& tr = t.rules[r];
    const fuzzy::Rule& rule = spec.rules[r];
    CHECK(same_bits(rule.weight, tr.weight));
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < tr.in.size(); ++i)
      if (tr.in[i] != 0) used.push_back(i);
    std::vector<std::size_t> props;
    for (const test::Step& s : test::postfix(rule.antecedent)) {
      if (s.kind == test::Step::Kind::proposition) {
        props.push_back(s.proposition.variable);
        const double code = tr.in[s.proposition.variable];
        CHECK(!s.proposition.output);
        if (std::fabs(code) < 1) {
          CHECK(s.proposition.term == fuzzy::no_term);  // fuzzylite's 0.99 = any
        } else {
          CHECK(s.proposition.term + 1 == static_cast<std::size_t>(std::fabs(code)));
          const bool negated = !s.proposition.hedges.empty() && s.proposition.hedges.front() == fuzzy::Hedge::not_;
          CHECK(negated == (code < 0));
        }
      } else {
        CHECK(s.connective == (tr.connective == 1 ? fuzzy::Connective::and_ : fuzzy::Connective::or_));
      }
    }
    CHECK(props == used);
    std::vector<std::size_t> outs;
    for (std::size_t j = 0; j < tr.out.size(); ++j)
      if (tr.out[j] != 0) outs.push_back(j);
    REQUIRE(rule.consequent.size() == outs.size());
    for (std::size_t k = 0; k < outs.size(); ++k) {
      CHECK(rule.consequent[k].variable == outs[k]);
      CHECK(rule.consequent[k].term + 1 == static_cast<std::size_t>(std::fabs(tr.out[outs[k]])));
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Field-by-field equality of two specs (positions and sources left out), doubles bit for bit.

void check_terms(const std::vector<fuzzy::Term>& a, const std::vector<fuzzy::Term>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("term " << a[i].name);
    CHECK(a[i].name == b[i].name);
    CHECK(a[i].mf.index() == b[i].mf.index());
    if (std::holds_alternative<fuzzy::Function>(a[i].mf) && std::holds_alternative<fuzzy::Function>(b[i].mf))
      CHECK(std::get<fuzzy::Function>(a[i].mf).formula == std::get<fuzzy::Function>(b[i].mf).formula);
    const auto pa = fuzzy::parameters(a[i].mf);
    const auto pb = fuzzy::parameters(b[i].mf);
    REQUIRE(pa.size() == pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k) CHECK(same_bits(pa[k], pb[k]));
  }
}

bool same_hedges(const std::vector<fuzzy::Hedge>& a, const std::vector<fuzzy::Hedge>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i]) || !same_bits(a[i].exponent(), b[i].exponent())) return false;
  }
  return true;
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
  CHECK(a.blocks.size() == b.blocks.size());
  REQUIRE(a.inputs.size() == b.inputs.size());
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    const auto& x = a.inputs[i];
    const auto& y = b.inputs[i];
    CHECK(x.name == y.name);
    CHECK(same_bits(x.min, y.min));
    CHECK(same_bits(x.max, y.max));
    CHECK(x.out_of_range == y.out_of_range);
    check_terms(x.terms, y.terms);
  }
  REQUIRE(a.outputs.size() == b.outputs.size());
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    const auto& x = a.outputs[i];
    const auto& y = b.outputs[i];
    CHECK(x.name == y.name);
    CHECK(same_bits(x.min, y.min));
    CHECK(same_bits(x.max, y.max));
    CHECK(x.defuzzifier == y.defuzzifier);
    REQUIRE(x.default_value.has_value() == y.default_value.has_value());
    if (x.default_value) CHECK(same_bits(*x.default_value, *y.default_value));
    CHECK(x.aggregation == y.aggregation);
    CHECK(x.resolution == y.resolution);
    CHECK(x.lock_previous == y.lock_previous);
    CHECK(x.lock_range == y.lock_range);
    check_terms(x.terms, y.terms);
  }
  REQUIRE(a.rules.size() == b.rules.size());
  for (std::size_t r = 0; r < a.rules.size(); ++r) {
    INFO("rule " << r + 1 << ": " << a.rules[r].text);
    const auto& x = a.rules[r];
    const auto& y = b.rules[r];
    CHECK(x.text == y.text);
    CHECK(same_bits(x.weight, y.weight));
    CHECK(x.block == y.block);
    REQUIRE(test::postfix(x.antecedent).size() == test::postfix(y.antecedent).size());
    for (std::size_t s = 0; s < test::postfix(x.antecedent).size(); ++s) {
      const auto p = test::postfix(x.antecedent)[s];
      const auto q = test::postfix(y.antecedent)[s];
      CHECK(p.kind == q.kind);
      CHECK(p.connective == q.connective);
      CHECK(p.proposition.variable == q.proposition.variable);
      CHECK(p.proposition.term == q.proposition.term);
      CHECK(p.proposition.output == q.proposition.output);
      CHECK(same_hedges(p.proposition.hedges, q.proposition.hedges));
    }
    REQUIRE(x.consequent.size() == y.consequent.size());
    for (std::size_t c = 0; c < x.consequent.size(); ++c) {
      CHECK(x.consequent[c].variable == y.consequent[c].variable);
      CHECK(x.consequent[c].term == y.consequent[c].term);
      CHECK(same_hedges(x.consequent[c].hedges, y.consequent[c].hedges));
    }
  }
}

/// A scratch directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = fs::temp_directory_path() / ("fuzzytrack_fis_" + std::to_string(stamp));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

// ------------------------------------------------------------------------------------------------

TEST_CASE("fis names map to identifiers and back", "[fis]") {
  CHECK(fuzzy::fis_name_to_identifier("Food-Quality") == "Food__Quality");
  CHECK(fuzzy::identifier_to_fis_name("Food__Quality") == "Food-Quality");
  CHECK(fuzzy::fis_name_to_identifier("About-Neg-Five") == "About__Neg__Five");
  CHECK(fuzzy::fis_name_to_identifier("service") == "service");
  CHECK(fuzzy::fis_name_to_identifier("NEAR_1") == "NEAR_1");
  CHECK(fuzzy::fis_name_to_identifier("1st") == "_1st");
  CHECK(fuzzy::identifier_to_fis_name("_1st") == "1st");
  CHECK(fuzzy::fis_name_to_identifier("not") == "not_");
  CHECK(fuzzy::fis_name_to_identifier("Very") == "Very_");
  CHECK(fuzzy::identifier_to_fis_name("not_") == "not");
  CHECK_THROWS_WITH(fuzzy::fis_name_to_identifier("a.b"), Catch::Contains("character '.'"));
  CHECK_THROWS(fuzzy::fis_name_to_identifier(""));
  // Every identifier comes back unchanged through the .fis name (the writer's side of the round trip).
  for (const std::string id : {"e", "de", "my_var", "a__b", "___", "_1", "__1", "not_", "Not_", "x_", "_",
                               "if__", "a_-b"}) {
    if (id == "a_-b") continue;  // not an identifier
    INFO(id);
    CHECK(fuzzy::fis_name_to_identifier(fuzzy::identifier_to_fis_name(id)) == id);
  }
}

TEST_CASE("fis: the toolkit's six demos parse as their text says", "[fis][peers]") {
  if (!fs::is_directory(toolkit_dir)) {
    WARN("skipped: " << toolkit_dir << " not found (apt-get install octave-fuzzy-logic-toolkit)");
    return;
  }
  for (const std::string& demo : demos) {
    const std::string path = toolkit_dir + "/" + demo + ".fis";
    INFO(path);
    // Octave's reading (--compat octave); the default one is MATLAB's (test_fis_readings.cpp).
    const fuzzy::EngineSpec spec = fuzzy::read_fis_file(path, fuzzy::ReadOptions{"octave", ""});
    check_against_text(spec, slurp(path));
    CHECK(spec.sugeno == fuzzy::SugenoSemantics::locations);
    CHECK(spec.conclusion_hedges == fuzzy::ConclusionHedges::reshape);
    CHECK(spec.out_of_range == fuzzy::OutOfRange::error);
    for (const auto& o : spec.outputs) {
      REQUIRE(o.default_value.has_value());
      CHECK(std::isnan(*o.default_value));
    }
    // The engine builds it (Sugeno linear terms are left to the engine's own tests while its
    // support for them is being written).
    const bool linear = std::any_of(spec.outputs.begin(), spec.outputs.end(), [](const auto& o) {
      return std::any_of(o.terms.begin(), o.terms.end(),
                         [](const auto& t) { return std::holds_alternative<fuzzy::Linear>(t.mf); });
    });
    if (!linear) CHECK_NOTHROW(fuzzy::Engine(spec));
  }

  // The facts written in the files, by hand.
  const auto ip = fuzzy::read_fis_file(toolkit_dir + "/investment_portfolio.fis");
  CHECK(ip.name == "Investment-Portfolio");
  CHECK(ip.conjunction == fuzzy::TNorm::einstein);
  CHECK(ip.disjunction == fuzzy::SNorm::einstein);
  CHECK(ip.implication == fuzzy::TNorm::einstein);
  CHECK(ip.aggregation == fuzzy::SNorm::einstein);
  CHECK(ip.outputs[0].defuzzifier == fuzzy::Defuzzifier::centroid);
  CHECK(ip.inputs[1].name == "Risk__Tolerance");
  // MF1='About-Fifteen':'gaussmf',[10 15]: sigma 10, mean 15.
  const auto& g = std::get<fuzzy::Gaussian>(ip.outputs[0].terms[0].mf);
  CHECK(g.sigma == 10.0);
  CHECK(g.mean == 15.0);
  // Rule 3: "-2.3 -1.3, 2 (0.5) : 1" = Age is not μ³(Old) and Risk is not μ³(Low) -> About-Fifty, 0.5.
  const fuzzy::Rule& r3 = ip.rules[2];
  REQUIRE(test::postfix(r3.antecedent).size() == 3);
  CHECK(test::postfix(r3.antecedent)[0].proposition.variable == 0);
  CHECK(test::postfix(r3.antecedent)[0].proposition.term == 1);
  CHECK(same_hedges(test::postfix(r3.antecedent)[0].proposition.hedges, {fuzzy::Hedge::not_, fuzzy::Hedge::power(3.0)}));
  CHECK(test::postfix(r3.antecedent)[1].proposition.term == 0);
  CHECK(same_hedges(test::postfix(r3.antecedent)[1].proposition.hedges, {fuzzy::Hedge::not_, fuzzy::Hedge::power(3.0)}));
  CHECK(test::postfix(r3.antecedent)[2].connective == fuzzy::Connective::and_);
  CHECK(r3.weight == 0.5);
  CHECK(test::postfix(ip.rules[0].antecedent)[2].connective == fuzzy::Connective::or_);

  const auto st = fuzzy::read_fis_file(toolkit_dir + "/sugeno_tip_calculator.fis");
  CHECK(st.implication == fuzzy::TNorm::product);
  CHECK(st.aggregation == fuzzy::SNorm::unbounded_sum);
  CHECK(st.outputs[2].defuzzifier == fuzzy::Defuzzifier::weighted_average);
  CHECK(std::get<fuzzy::Singleton>(st.outputs[1].terms[2].mf).value == 20.0);
  // Rule 1: "1.30 1.30, 1.30 1.20 1.00": μ³ conditions; conclusions μ³(Low), very(Low), Low.
  const fuzzy::Rule& s1 = st.rules[0];
  CHECK(same_hedges(test::postfix(s1.antecedent)[0].proposition.hedges, {fuzzy::Hedge::power(3.0)}));
  CHECK(same_hedges(s1.consequent[0].hedges, {fuzzy::Hedge::power(3.0)}));
  CHECK(same_hedges(s1.consequent[1].hedges, {fuzzy::Hedge::very}));
  CHECK(s1.consequent[2].hedges.empty());
  // Rule 10: "2.40 2.40, 3.00 3.20 3.30": μ⁴ conditions.
  CHECK(same_hedges(test::postfix(st.rules[9].antecedent)[0].proposition.hedges, {fuzzy::Hedge::power(4.0)}));
  CHECK(same_hedges(st.rules[9].consequent[2].hedges, {fuzzy::Hedge::power(3.0)}));

  const auto ca = fuzzy::read_fis_file(toolkit_dir + "/cubic_approximator.fis");
  // MF1 = 'Tangent-at-Neg-Five':'linear', [75 250]: 75 x + 250.
  const auto& lin = std::get<fuzzy::Linear>(ca.outputs[0].terms[0].mf);
  CHECK(lin.coefficients == std::vector<double>{75.0, 250.0});
}

TEST_CASE("fis: fuzzylite's example files parse as their text says, or fail clearly", "[fis][peers]") {
  if (!fs::is_directory(fuzzylite_dir)) {
    WARN("skipped: " << fuzzylite_dir << " not found (apt-get install fuzzylite)");
    return;
  }
  const auto files = fuzzylite_fis_files();
  CHECK(files.size() == 29);
  // What these files hold that a .fis cannot (fuzzylite wrote them anyway): conditions on output
  // variables, exported as rules whose input indices are all 0 ("if Power is LOW then InversePower
  // is HIGH" became "0.000 , 0.000 3.000"), and a file whose NumMFs disagrees with its MF lines.
  struct Expected {
    const char* file;
    int line;
    const char* message;
  };
  const std::vector<Expected> failing{
      {"/mamdani/Laundry.fis", 50, "the rule has no condition"},
      {"/mamdani/SimpleDimmerChained.fis", 44, "the rule has no condition"},
      {"/mamdani/SimpleDimmerInverse.fis", 44, "the rule has no condition"},
      {"/original/mamdani/AllTerms.fis", 61, "MF20 but NumMFs = 16"},
  };
  std::size_t read = 0;
  for (const std::string& path : files) {
    INFO(path);
    const auto bad = std::find_if(failing.begin(), failing.end(),
                                  [&](const Expected& e) { return path == fuzzylite_dir + e.file; });
    if (bad != failing.end()) {
      try {
        fuzzy::read_fis_file(path);
        FAIL("expected an error");
      } catch (const fuzzy::Error& e) {
        CHECK_THAT(e.message(), Catch::Contains(bad->message));
        REQUIRE(e.location());
        CHECK(e.location()->file == path);
        CHECK(e.location()->line == bad->line);
        CHECK(e.location()->column == 1);
      }
      continue;
    }
    const fuzzy::EngineSpec spec = fuzzy::read_fis_file(path);
    check_against_text(spec, slurp(path));
    ++read;
  }
  CHECK(read == 25);

  // fuzzylite-specific content, by hand.
  const auto all = fuzzy::read_fis_file(fuzzylite_dir + "/mamdani/AllTerms.fis");
  CHECK(std::holds_alternative<fuzzy::Ramp>(all.inputs[0].terms[2].mf));
  CHECK(std::holds_alternative<fuzzy::Concave>(all.inputs[0].terms[5].mf));
  CHECK(std::holds_alternative<fuzzy::Rectangle>(all.inputs[0].terms[6].mf));
  CHECK(std::holds_alternative<fuzzy::PiecewiseLinear>(all.inputs[0].terms[7].mf));
  CHECK(std::holds_alternative<fuzzy::Cosine>(all.inputs[0].terms[9].mf));
  CHECK(std::holds_alternative<fuzzy::Spike>(all.inputs[0].terms[11].mf));
  const auto approx = fuzzy::read_fis_file(fuzzylite_dir + "/original/takagi-sugeno/approximation.fis");
  CHECK(approx.name == "approximation of sin(x)/x");
  CHECK(approx.outputs[0].lock_previous);
  CHECK(!approx.outputs[2].lock_previous);
  CHECK(std::get<fuzzy::Function>(approx.outputs[1].terms[0].mf).formula == "sin ( inputX ) /inputX");
  // "0.990 , 0.000 1.000 1.000": inputX is any.
  const auto& last = approx.rules.back();
  REQUIRE(test::postfix(last.antecedent).size() == 1);
  CHECK(test::postfix(last.antecedent)[0].proposition.term == fuzzy::no_term);
  CHECK(same_hedges(test::postfix(last.antecedent)[0].proposition.hedges, {fuzzy::Hedge::any}));
  CHECK(last.consequent.size() == 2);
  const auto tipper = fuzzy::read_fis_file(fuzzylite_dir + "/hybrid/tipper.fis");
  CHECK(tipper.outputs[0].defuzzifier == fuzzy::Defuzzifier::centroid);
  CHECK(tipper.outputs[1].defuzzifier == fuzzy::Defuzzifier::weighted_average);
  CHECK(tipper.disjunction == fuzzy::SNorm::probabilistic_sum);
  const auto dimmer = fuzzy::read_fis_file(fuzzylite_dir + "/original/mamdani/SimpleDimmer.fis");
  CHECK(dimmer.name == "simple-dimmer");  // AndMethod='' and OrMethod='' with one input: unused
}

TEST_CASE("fis: read -> write -> read gives the same spec", "[fis][peers]") {
  std::vector<std::string> files;
  if (fs::is_directory(toolkit_dir)) {
    for (const std::string& d : demos) files.push_back(toolkit_dir + "/" + d + ".fis");
  } else {
    WARN("skipped: the toolkit's demos, " << toolkit_dir << " not found");
  }
  if (fs::is_directory(fuzzylite_dir)) {
    for (const std::string& f : fuzzylite_fis_files()) files.push_back(f);
  } else {
    WARN("skipped: fuzzylite's examples, " << fuzzylite_dir << " not found");
  }
  for (const std::string name : {"kp", "ki", "kd", "flc"}) files.push_back(data_dir + "/engines/" + name + ".fis");
  std::size_t round_trips = 0;
  for (const std::string& path : files) {
    INFO(path);
    fuzzy::EngineSpec a;
    try {
      a = fuzzy::read_fis_file(path);
    } catch (const fuzzy::Error& e) {
      // The four files of the test above.
      const bool known = path.find("/Laundry.fis") != std::string::npos ||
                         path.find("/SimpleDimmerChained.fis") != std::string::npos ||
                         path.find("/SimpleDimmerInverse.fis") != std::string::npos ||
                         path.find("/original/mamdani/AllTerms.fis") != std::string::npos;
      CHECK(known);
      continue;
    }
    const bool has_function = path.find("approximation") != std::string::npos;
    if (has_function) {
      CHECK_THROWS_WITH(fuzzy::write_fis(a), Catch::Contains("Function terms") && Catch::Contains("fx"));
      continue;
    }
    const std::string text = fuzzy::write_fis(a);
    INFO(text);
    const fuzzy::EngineSpec b = fuzzy::read_fis(text, "rewritten.fis");
    check_same_spec(a, b);
    CHECK(fuzzy::write_fis(b) == text);
    ++round_trips;
  }
  if (fs::is_directory(toolkit_dir) && fs::is_directory(fuzzylite_dir)) CHECK(round_trips == 6 + 23 + 4);
}

TEST_CASE("fis: written names and numbers are the originals, to the last bit", "[fis][peers]") {
  if (!fs::is_directory(toolkit_dir)) {
    WARN("skipped: " << toolkit_dir << " not found");
    return;
  }
  const std::string text = fuzzy::write_fis(fuzzy::read_fis_file(toolkit_dir + "/mamdani_tip_calculator.fis"));
  CHECK_THAT(text, Catch::Contains("Name='Mamdani-Tip-Calculator'"));
  CHECK_THAT(text, Catch::Contains("Name='Food-Quality'"));
  CHECK_THAT(text, Catch::Contains("MF1='Plus-About-Ten-Percent':'gaussmf',[0.02 1.1]"));
  CHECK_THAT(text, Catch::Contains("2 2, 3 3 (1) : 1"));
  const std::string sugeno = fuzzy::write_fis(fuzzy::read_fis_file(toolkit_dir + "/sugeno_tip_calculator.fis"));
  CHECK_THAT(sugeno, Catch::Contains("1.3 1.3, 1.3 1.2 1 (1) : 1"));
  CHECK_THAT(sugeno, Catch::Contains("2.4 2.4, 3 3.2 3.3 (1) : 1"));

  // Numbers that 3 decimals would change.
  fuzzy::EngineSpec spec;
  spec.name = "thirds";
  spec.inputs.push_back({"x", -1.0 / 3.0, 1.0, {{"A", fuzzy::Triangle{-1.0 / 3.0, 0.1 + 0.2, 2.0 / 3.0}}}});
  spec.outputs.push_back({"y", 0.0, 1e-7, {{"B", fuzzy::Gaussian{1e-8, 3e-9}}}});
  fuzzy::Rule r;
  r.antecedent = fuzzy::Condition::is(0, 0, {fuzzy::Hedge::power(2.5)});
  r.consequent = {{0, 0, {fuzzy::Hedge::not_, fuzzy::Hedge::somewhat}}};
  r.weight = 1.0 / 7.0;
  spec.rules.push_back(r);
  const std::string w = fuzzy::write_fis(spec);
  CHECK_THAT(w, Catch::Contains("[-0.3333333333333333 0.30000000000000004 0.6666666666666666]"));
  CHECK_THAT(w, Catch::Contains("1.25, -1.05 (0.14285714285714285) : 1"));
  const fuzzy::EngineSpec back = fuzzy::read_fis(w, "thirds.fis");
  const auto& t = std::get<fuzzy::Triangle>(back.inputs[0].terms[0].mf);
  CHECK(same_bits(t.a, -1.0 / 3.0));
  CHECK(same_bits(t.b, 0.1 + 0.2));
  CHECK(same_bits(t.c, 2.0 / 3.0));
  CHECK(same_bits(back.inputs[0].min, -1.0 / 3.0));
  CHECK(same_bits(back.outputs[0].max, 1e-7));
  CHECK(same_bits(back.rules[0].weight, 1.0 / 7.0));
  CHECK(same_hedges(test::postfix(back.rules[0].antecedent)[0].proposition.hedges, {fuzzy::Hedge::power(2.5)}));
  CHECK(same_hedges(back.rules[0].consequent[0].hedges, {fuzzy::Hedge::not_, fuzzy::Hedge::somewhat}));
}

TEST_CASE("fis: Octave evaluates a rewritten demo exactly as the original", "[fis][peers]") {
  if (!fs::is_directory(toolkit_dir) || std::system("command -v octave-cli > /dev/null 2>&1") != 0) {
    WARN("skipped: Octave (octave-cli) or the fuzzy-logic-toolkit is not installed");
    return;
  }
  TempDir tmp;
  std::ostringstream script;
  script << "pkg load fuzzy-logic-toolkit\n";
  for (const std::string& demo : demos) {
    const std::string rewritten = (tmp.path / (demo + ".fis")).string();
    std::ofstream(rewritten) << fuzzy::write_fis(fuzzy::read_fis_file(toolkit_dir + "/" + demo + ".fis"));
    script << "a = readfis('" << toolkit_dir << "/" << demo << ".fis'); b = readfis('" << rewritten << "');\n"
           << "n = numel(a.input); x = zeros(5, n);\n"
           << "for j = 1:n, r = a.input(j).range; x(:, j) = r(1) + (r(2) - r(1)) * [0; 0.13; 0.5; 0.77; 1]; end\n"
           << "ya = evalfis(x, a); yb = evalfis(x, b);\n"
           << "printf('" << demo << " %d %d\\n', isequal(ya, yb), numel(ya));\n";
  }
  const fs::path m = tmp.path / "compare.m";
  std::ofstream(m) << script.str();
  const fs::path out = tmp.path / "out.txt";
  const std::string cmd = "octave-cli --quiet " + m.string() + " > " + out.string() + " 2>/dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string result = slurp(out.string());
  INFO(result);
  for (const std::string& demo : demos) CHECK_THAT(result, Catch::Contains(demo + " 1 "));
}

TEST_CASE("fis: the paper's engines as .fis equal their description files", "[fis]") {
  for (const std::string name : {"kp", "ki", "kd", "flc"}) {
    INFO(name);
    const fuzzy::EngineSpec fis = fuzzy::read_fis_file(data_dir + "/engines/" + name + ".fis");
    const fuzzy::EngineSpec ini = fuzzy::read_engine_spec(source_dir + "/rules/paper/" + name + ".ini");
    REQUIRE(fis.inputs.size() == ini.inputs.size());
    for (std::size_t i = 0; i < fis.inputs.size(); ++i) {
      CHECK(fis.inputs[i].name == ini.inputs[i].name);
      check_terms(fis.inputs[i].terms, ini.inputs[i].terms);
    }
    REQUIRE(fis.outputs.size() == ini.outputs.size());
    for (std::size_t i = 0; i < fis.outputs.size(); ++i) check_terms(fis.outputs[i].terms, ini.outputs[i].terms);
    // The same rule table: each (antecedent terms -> consequent term) of one is in the other.
    auto key = [](const fuzzy::Rule& r) {
      std::string k;
      for (const auto& s : test::postfix(r.antecedent))
        if (s.kind == test::Step::Kind::proposition)
          k += std::to_string(s.proposition.variable) + ":" + std::to_string(s.proposition.term) + " ";
      for (const auto& c : r.consequent) k += "-> " + std::to_string(c.term);
      return k;
    };
    std::vector<std::string> a, b;
    for (const auto& r : fis.rules) a.push_back(key(r));
    for (const auto& r : ini.rules) b.push_back(key(r));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    CHECK(a == b);
  }
}

namespace {

struct Bad {
  const char* what;
  std::string text;
  int line;
  int column;
  const char* message;
};

const std::string good_system =
    "[System]\nName='t'\nType='mamdani'\nVersion=2.0\nNumInputs=1\nNumOutputs=1\nNumRules=1\n"
    "AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n";  // 12 lines
const std::string good_input = "\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[-1 0 1]\nMF2='hi':'trimf',[0 1 2]\n";  // lines 13-19
const std::string good_output = "\n[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\nMF1='m':'trimf',[0 0.5 1]\n";  // lines 20-25
const std::string good_rules = "\n[Rules]\n1, 1 (1) : 1\n";  // lines 26-28

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE(p != std::string::npos);
  return text.replace(p, from.size(), to);
}

}  // namespace

TEST_CASE("fis: malformed files give the line and column", "[fis]") {
  const std::string good = good_system + good_input + good_output + good_rules;
  REQUIRE_NOTHROW(fuzzy::read_fis(good, "good.fis"));
  const std::vector<Bad> cases{
      {"truncated in a MF line", good_system + "\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='lo':'trimf',[-1 0",
       18, 23, "missing ']'"},
      {"truncated before the outputs", good_system + good_input, 6, 12, "missing section [Output1]"},
      {"unknown membership type", with(good, "'hi':'trimf'", "'hi':'trimff'"), 19, 11,
       "unknown membership function type 'trimff' (custom MATLAB functions cannot be read) (did you mean 'trimf'?)"},
      {"wrong parameter count", with(good, "[0 1 2]", "[0 1]"), 19, 18, "MF2 'hi' of input 'x': "},
      {"term index past the terms", with(good, "1, 1 (1)", "3, 1 (1)"), 28, 1,
       "refers to membership function 3 but input 'x' has 2"},
      {"bad number", with(good, "Range=[0 1]\nNumMFs=2", "Range=[0 1x]\nNumMFs=2"), 16, 10,
       "expected a number for range, found '1x'"},
      {"NaN parameter", with(good, "[-1 0 1]", "[-1 NaN 1]"), 18, 22, "NaN is not allowed as parameters"},
      {"duplicate MF names", with(good, "'hi':'trimf'", "'lo':'trimf'"), 19, 6, "duplicate membership function name 'lo'"},
      {"empty range", with(good, "Range=[0 1]\nNumMFs=2", "Range=[1 1]\nNumMFs=2"), 16, 7, "empty range [1 1]"},
      {"missing [System]", good_input + good_output + good_rules, 2, 1, "missing section [System]"},
      {"binary garbage", with(good, "Name='t'", std::string("Name='t\x01'")), 2, 8, "unexpected byte 0x01"},
      {"unknown key with suggestion", with(good, "AndMethod", "AndMetod"), 8, 1, "(did you mean 'AndMethod'?)"},
      {"unknown operator", with(good, "'min'\nOrMethod", "'minimum'\nOrMethod"), 8, 11,
       "AndMethod 'minimum' is not a known t-norm (custom MATLAB functions cannot be read) (known: min, prod,"},
      {"an s-norm as AndMethod", with(good, "'min'\nOrMethod", "'max'\nOrMethod"), 8, 11,
       "AndMethod 'max' is an s-norm"},
      {"rule without weight", with(good, "1, 1 (1) : 1", "1, 1 : 1"), 28, 6, "expected '(' and the rule's weight"},
      {"bad connective", with(good, "1, 1 (1) : 1", "1, 1 (1) : 3"), 28, 12, "connective must be 1 (and) or 2 (or)"},
      {"weight outside [0, 1]", with(good, "1, 1 (1) : 1", "1, 1 (1.5) : 1"), 28, 7, "weight 1.5 is outside [0, 1]"},
      {"too many input indices", with(good, "1, 1 (1) : 1", "1 2, 1 (1) : 1"), 28, 3, "too many input indices"},
      {"duplicate variable names", with(good, "Name='y'", "Name='x'"), 22, 6, "duplicate variable name 'x'"},
      {"unknown section", with(good, "[Rules]", "[Rule]"), 27, 2, "unknown section [Rule] (did you mean 'Rules'?)"},
      {"text before [System]", "Name='t'\n" + good, 1, 1, "text before the first section"},
      {"unclosed quote", with(good, "Name='t'", "Name='t"), 2, 8, "missing closing quote"},
      {"missing MF", with(good, "NumMFs=2", "NumMFs=3"), 17, 8, "missing MF3 in [Input1]"},
      {"linear arity", with(with(good, "'m':'trimf',[0 0.5 1]", "'m':'linear',[1 2 3]"), "'centroid'", "'wtaver'"),
       25, 18, "needs NumInputs + 1 = 2 coefficients, found 3"},
      {"sugeno conclusion on 'any'", with(good, "1, 1 (1) : 1", "1, 0.99 (1) : 1"), 28, 4, "has no term"},
  };
  for (const Bad& b : cases) {
    INFO(b.what);
    try {
      fuzzy::read_fis(b.text, "bad.fis");
      FAIL("no error for: " << b.what);
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      CHECK_THAT(e.message(), Catch::Contains(b.message));
      REQUIRE(e.location());
      CHECK(e.location()->file == "bad.fis");
      CHECK(e.location()->line == b.line);
      CHECK(e.location()->column == b.column);
    }
  }
  CHECK_THROWS_WITH(fuzzy::read_fis_file("/nonexistent/x.fis"), Catch::Contains("no such file"));
  // Without a Name, the engine is named after the file.
  CHECK(fuzzy::read_fis(with(good, "Name='t'\n", ""), "dir/tipper.fis").name == "tipper");
}

TEST_CASE("fis: the writer refuses what a .fis cannot express", "[fis]") {
  auto base = [] {
    fuzzy::EngineSpec s;
    s.name = "w";
    s.inputs.push_back({"a", 0.0, 1.0, {{"L", fuzzy::Triangle{-1, 0, 1}}, {"H", fuzzy::Triangle{0, 1, 2}}}});
    s.inputs.push_back({"b", 0.0, 1.0, {{"L", fuzzy::Triangle{-1, 0, 1}}, {"H", fuzzy::Triangle{0, 1, 2}}}});
    s.outputs.push_back({"y", 0.0, 1.0, {{"L", fuzzy::Triangle{-1, 0, 1}}, {"H", fuzzy::Triangle{0, 1, 2}}}});
    s.outputs.push_back({"z", 0.0, 1.0, {{"L", fuzzy::Triangle{-1, 0, 1}}, {"H", fuzzy::Triangle{0, 1, 2}}}});
    fuzzy::Rule r;
    r.antecedent = fuzzy::Condition::is(0, 0) && fuzzy::Condition::is(1, 1);
    r.consequent = {{0, 1}};
    s.rules.push_back(r);
    return s;
  };
  REQUIRE_NOTHROW(fuzzy::write_fis(base()));
  auto refused = [](const fuzzy::EngineSpec& s, const std::string& what) {
    INFO(what);
    try {
      fuzzy::write_fis(s);
      FAIL("written: " << what);
    } catch (const fuzzy::Error& e) {
      CHECK_THAT(e.message(), Catch::StartsWith("cannot write a .fis: ") && Catch::Contains(what));
      CHECK(!e.location());
    }
  };
  {
    auto s = base();
    s.blocks = {{"one"}, {"two"}};
    refused(s, "several rule blocks");
  }
  {
    // A single block's own operators are the ones every rule uses: written as the [System] ones.
    auto s = base();
    s.blocks = {{"one", fuzzy::TNorm::product}};
    CHECK(fuzzy::read_fis(fuzzy::write_fis(s), "one.fis").conjunction == fuzzy::TNorm::product);
  }
  {
    auto s = base();
    test::proposition(s.rules[0].antecedent, 1) = {0, 1, {}, true};
    refused(s, "a condition on an output variable");
  }
  {
    auto s = base();
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::extremely};
    refused(s, "hedge 'extremely'");
  }
  {
    auto s = base();
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::seldom};
    refused(s, "hedge 'seldom'");
  }
  {
    auto s = base();
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::power(0.25)};
    refused(s, "power(0.25)");
  }
  {
    auto s = base();
    test::proposition(s.rules[0].antecedent, 0).hedges = {fuzzy::Hedge::very, fuzzy::Hedge::not_};
    refused(s, "at most one hedge");
  }
  {
    auto s = base();
    s.conclusion_hedges = fuzzy::ConclusionHedges::degree;
    REQUIRE_NOTHROW(fuzzy::write_fis(s));  // no hedged conclusion: nothing differs
    s.rules[0].consequent[0].hedges = {fuzzy::Hedge::very};
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fis(fuzzy::write_fis(s), "kept.fis");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    auto s = base();
    s.outputs[1].terms[0].mf = fuzzy::Function{"a + b"};
    refused(s, "Function terms");
  }
  {
    auto s = base();
    s.outputs[1].aggregation = fuzzy::SNorm::unbounded_sum;
    refused(s, "output 'z'");
    s.outputs[1].aggregation = fuzzy::SNorm::maximum;  // the engine's: fine
    CHECK_NOTHROW(fuzzy::write_fis(s));
  }
  {
    auto s = base();
    s.outputs[1].defuzzifier = fuzzy::Defuzzifier::bisector;
    refused(s, "different defuzzifiers");
  }
  {
    auto s = base();
    s.rules[0].antecedent = fuzzy::Condition::is(0, 0) && (fuzzy::Condition::is(1, 1) || fuzzy::Condition::is(1, 0));
    refused(s, "nested conditions");
  }
  {
    auto s = base();
    s.rules[0].antecedent = fuzzy::Condition::is(0, 0) || fuzzy::Condition::is(0, 1);
    refused(s, "two conditions on input 'a'");
  }
  {
    auto s = base();
    test::proposition(s.rules[0].antecedent, 0) = {0, fuzzy::no_term, {fuzzy::Hedge::any}};
    CHECK_THAT(fuzzy::write_fis(s), Catch::Contains("0.99 2, 2 0 (1) : 1"));  // 'and': fine
    s.rules[0].antecedent = fuzzy::Condition::or_(s.rules[0].antecedent.operands()[0], s.rules[0].antecedent.operands()[1]);
    refused(s, "'is any' in an 'or' rule");
  }
  {
    auto s = base();
    s.rules[0].consequent.push_back({0, 0});
    refused(s, "two conclusions on output 'y'");
  }
  {
    auto s = base();
    s.inputs[0].out_of_range = fuzzy::OutOfRange::error;
    {  // kept by the fuzzytrack comment line (semantics_pragma.hpp), not refused
      const fuzzy::EngineSpec back = fuzzy::read_fis(fuzzy::write_fis(s), "kept.fis");
      CHECK(back.sugeno == s.sugeno);
      CHECK(back.conclusion_hedges == s.conclusion_hedges);
      for (std::size_t i = 0; i < s.inputs.size(); ++i)
        CHECK(back.inputs[i].out_of_range.value_or(back.out_of_range) ==
              s.inputs[i].out_of_range.value_or(s.out_of_range));
    }
  }
  {
    auto s = base();
    s.name = "it's";
    refused(s, "a quote");
  }
  {
    auto s = base();
    s.outputs[1].terms[0].mf = fuzzy::Linear{{1.0, 2.0}};
    refused(s, "a linear term with 2 coefficients for 2 inputs");
  }
}

TEST_CASE("fis: the rules read from the Sugeno demos give Octave's outputs by the toolkit's algorithm",
          "[fis][peers]") {
  // Independent of the engine: the toolkit's Sugeno steps (eval_firing_strength.m,
  // eval_rules_sugeno.m, aggregate_output_sugeno.m, defuzz.m wtaver) written out here over the
  // spec's rules and terms, against Octave's own evalfis in tests/data/octave_demos/. Checks the
  // decoding of indices, NOT, hedges on conditions and conclusions, weights and connectives.
  if (!fs::is_directory(toolkit_dir)) {
    WARN("skipped: " << toolkit_dir << " not found");
    return;
  }
  for (const std::string name : {"heart_disease_risk", "sugeno_tip_calculator"}) {
    INFO(name);
    const fuzzy::EngineSpec spec = fuzzy::read_fis_file(toolkit_dir + "/" + name + ".fis");
    std::ifstream in(data_dir + "/octave_demos/" + name + ".csv");
    std::string line;
    std::getline(in, line);
    std::size_t rows = 0;
    while (std::getline(in, line)) {
      std::vector<double> v;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
      REQUIRE(v.size() == spec.inputs.size() + spec.outputs.size());
      for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
        std::vector<std::pair<double, double>> located;  // (location, height) per fired conclusion
        for (const fuzzy::Rule& r : spec.rules) {
          std::vector<double> stack;
          for (const test::Step& s : test::postfix(r.antecedent)) {
            if (s.kind == test::Step::Kind::proposition) {
              const auto& p = s.proposition;
              double mu = fuzzy::membership(spec.inputs[p.variable].terms[p.term].mf, v[p.variable]);
              for (auto h = p.hedges.rbegin(); h != p.hedges.rend(); ++h) mu = fuzzy::apply(*h, mu);
              stack.push_back(mu);
            } else {
              const double b = stack.back();
              stack.pop_back();
              const double a = stack.back();
              stack.back() = s.connective == fuzzy::Connective::and_ ? fuzzy::apply(spec.conjunction, a, b)
                                                                      : fuzzy::apply(spec.disjunction, a, b);
            }
          }
          const double w = r.weight * stack.back();
          if (w == 0.0) continue;
          for (const fuzzy::Conclusion& c : r.consequent) {
            if (c.variable != o) continue;
            // The toolkit: height = w^(1/e), then 1 - height for NOT.
            double height = w;
            bool negated = false;
            for (const fuzzy::Hedge& h : c.hedges) {
              if (h.kind() == fuzzy::Hedge::not_) {
                negated = true;
              } else {
                const double e = h.kind() == fuzzy::Hedge::very ? 2.0 : h.kind() == fuzzy::Hedge::somewhat ? 0.5 : h.exponent();
                height = std::pow(height, 1.0 / e);
              }
            }
            if (negated) height = 1.0 - height;
            located.emplace_back(std::get<fuzzy::Singleton>(spec.outputs[o].terms[c.term].mf).value, height);
          }
        }
        std::stable_sort(located.begin(), located.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t i = 0; i + 1 < located.size(); ++i) {
          if (located[i].first == located[i + 1].first) {
            located[i + 1].second = fuzzy::apply(spec.aggregation, located[i].second, located[i + 1].second);
            located[i].second = 0.0;
          }
        }
        double num = 0.0, den = 0.0;
        for (const auto& [z, h] : located) {
          num += h * z;
          den += h;
        }
        INFO("row " << rows + 2 << ": " << line);
        CHECK(std::fabs(num / den - v[spec.inputs.size() + o]) <= 1e-12 * std::max(1.0, std::fabs(num / den)));
      }
      ++rows;
    }
    CHECK(rows == 221);
  }
}

TEST_CASE("fis: fuzzylite reads each rewritten example as the same engine as the original", "[fis][peers]") {
  if (!fs::is_directory(fuzzylite_dir) || std::system("command -v fuzzylite > /dev/null 2>&1") != 0) {
    WARN("skipped: fuzzylite (its command line and examples) is not installed");
    return;
  }
  TempDir tmp;
  auto imported = [&](const std::string& fis, const std::string& out) {
    const std::string cmd = "fuzzylite -i '" + fis + "' -if fis -of fll -decimals 17 -o '" + out + "' > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    return slurp(out);
  };
  std::size_t compared = 0;
  for (const std::string& path : fuzzylite_fis_files()) {
    INFO(path);
    fuzzy::EngineSpec spec;
    std::string text;
    try {
      spec = fuzzy::read_fis_file(path);
      text = fuzzy::write_fis(spec);
    } catch (const fuzzy::Error&) {
      continue;  // the four unreadable files and the two with Function terms (tests above)
    }
    const std::string rewritten = (tmp.path / "rewritten.fis").string();
    std::ofstream(rewritten) << text;
    std::string a = imported(path, (tmp.path / "a.fll").string());
    const std::string b = imported(rewritten, (tmp.path / "b.fll").string());
    // AndMethod='' / OrMethod='' (fuzzylite's "none", unused: these engines have one input) are
    // read as the defaults and written as 'min' / 'max' (docs/formats-fis.md).
    auto replace = [&](const std::string& from, const std::string& to) {
      if (const auto p = a.find(from); p != std::string::npos) a.replace(p, from.size(), to);
    };
    const std::string original = slurp(path);
    if (original.find("AndMethod=''") != std::string::npos) replace("conjunction: none", "conjunction: Minimum");
    if (original.find("OrMethod=''") != std::string::npos) replace("disjunction: none", "disjunction: Maximum");
    CHECK(!a.empty());
    CHECK(a == b);
    ++compared;
  }
  CHECK(compared == 23);
}
