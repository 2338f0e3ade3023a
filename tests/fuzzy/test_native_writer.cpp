// Tests of the writers of fuzzy/io/description.hpp and of the keys added for the interoperability
// data model: every shipped engine read -> written -> read gives the same spec (field by field,
// doubles to the bit, rules by structure) and the same outputs on a grid (to the bit), through INI
// with inline rules, INI with rule files, JSON and XML; the new keys in all three formats; rule
// blocks; the writers' refusals; dispatch by extension; one malformed file per new diagnostic.
#include <catch2/catch.hpp>
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "postfix.hpp"

namespace {

namespace fs = std::filesystem;

const std::string source_dir = FUZZYTRACK_SOURCE_DIR;
const std::string data_dir = FUZZYTRACK_DATA_DIR;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// A scratch directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = fs::temp_directory_path() / ("fuzzytrack_native_writer_" + std::to_string(stamp));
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
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ------------------------------------------------------------------------------------------------
// Field-by-field comparison of two specs; the differences as text (empty: identical).

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

struct Diff {
  std::vector<std::string> lines;

  void add(const std::string& where, const std::string& a, const std::string& b) {
    lines.push_back(where + ": " + a + " vs " + b);
  }
  void number(const std::string& where, double a, double b) {
    if (!same_bits(a, b)) add(where, fuzzy::format_number(a), fuzzy::format_number(b));
  }
  template <class T>
  void value(const std::string& where, const T& a, const T& b) {
    if (!(a == b)) add(where, "differs", "");
  }
  template <class T>
  void optional(const std::string& where, const std::optional<T>& a, const std::optional<T>& b) {
    if (a.has_value() != b.has_value()) add(where, a ? "set" : "unset", b ? "set" : "unset");
    else if (a && !(*a == *b)) add(where, "differs", "");
  }
  void hedges(const std::string& where, const std::vector<fuzzy::Hedge>& a, const std::vector<fuzzy::Hedge>& b) {
    if (a.size() != b.size()) return add(where + " count", std::to_string(a.size()), std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].kind() != b[i].kind()) add(where + "[" + std::to_string(i) + "]", "kind", "");
      number(where + "[" + std::to_string(i) + "].exponent", a[i].exponent(), b[i].exponent());
    }
  }
  void terms(const std::string& where, const std::vector<fuzzy::Term>& a, const std::vector<fuzzy::Term>& b) {
    if (a.size() != b.size()) return add(where + " terms", std::to_string(a.size()), std::to_string(b.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string w = where + ".terms[" + std::to_string(i) + "]";
      if (a[i].name != b[i].name) add(w + ".name", a[i].name, b[i].name);
      if (a[i].mf.index() != b[i].mf.index()) {
        add(w + ".type", std::string(fuzzy::type_name(a[i].mf)), std::string(fuzzy::type_name(b[i].mf)));
        continue;
      }
      const std::vector<double> pa = fuzzy::parameters(a[i].mf);
      const std::vector<double> pb = fuzzy::parameters(b[i].mf);
      if (pa.size() != pb.size()) add(w + " parameters", std::to_string(pa.size()), std::to_string(pb.size()));
      for (std::size_t k = 0; k < std::min(pa.size(), pb.size()); ++k)
        number(w + ".p" + std::to_string(k + 1), pa[k], pb[k]);
      if (const auto* f = std::get_if<fuzzy::Function>(&a[i].mf)) {
        const auto& g = std::get<fuzzy::Function>(b[i].mf);
        if (f->formula != g.formula) add(w + ".formula", f->formula, g.formula);
      }
    }
  }
};

std::vector<std::string> compare(const fuzzy::EngineSpec& a, const fuzzy::EngineSpec& b) {
  Diff d;
  if (a.name != b.name) d.add("name", a.name, b.name);
  d.value("conjunction", a.conjunction, b.conjunction);
  d.value("disjunction", a.disjunction, b.disjunction);
  d.value("implication", a.implication, b.implication);
  d.value("aggregation", a.aggregation, b.aggregation);
  d.value("out_of_range", a.out_of_range, b.out_of_range);
  d.value("integration", a.integration, b.integration);
  d.value("resolution", a.resolution, b.resolution);
  d.value("sugeno", a.sugeno, b.sugeno);
  d.value("conclusion_hedges", a.conclusion_hedges, b.conclusion_hedges);
  if (a.blocks.size() != b.blocks.size()) {
    d.add("blocks", std::to_string(a.blocks.size()), std::to_string(b.blocks.size()));
  } else {
    for (std::size_t i = 0; i < a.blocks.size(); ++i) {
      const std::string w = "blocks[" + std::to_string(i) + "]";
      if (a.blocks[i].name != b.blocks[i].name) d.add(w + ".name", a.blocks[i].name, b.blocks[i].name);
      d.optional(w + ".conjunction", a.blocks[i].conjunction, b.blocks[i].conjunction);
      d.optional(w + ".disjunction", a.blocks[i].disjunction, b.blocks[i].disjunction);
      d.optional(w + ".implication", a.blocks[i].implication, b.blocks[i].implication);
    }
  }
  if (a.inputs.size() != b.inputs.size()) {
    d.add("inputs", std::to_string(a.inputs.size()), std::to_string(b.inputs.size()));
  } else {
    for (std::size_t i = 0; i < a.inputs.size(); ++i) {
      const std::string w = "inputs[" + std::to_string(i) + "]";
      const fuzzy::InputVariable& x = a.inputs[i];
      const fuzzy::InputVariable& y = b.inputs[i];
      if (x.name != y.name) d.add(w + ".name", x.name, y.name);
      d.number(w + ".min", x.min, y.min);
      d.number(w + ".max", x.max, y.max);
      d.optional(w + ".out_of_range", x.out_of_range, y.out_of_range);
      d.terms(w, x.terms, y.terms);
    }
  }
  if (a.outputs.size() != b.outputs.size()) {
    d.add("outputs", std::to_string(a.outputs.size()), std::to_string(b.outputs.size()));
  } else {
    for (std::size_t i = 0; i < a.outputs.size(); ++i) {
      const std::string w = "outputs[" + std::to_string(i) + "]";
      const fuzzy::OutputVariable& x = a.outputs[i];
      const fuzzy::OutputVariable& y = b.outputs[i];
      if (x.name != y.name) d.add(w + ".name", x.name, y.name);
      d.number(w + ".min", x.min, y.min);
      d.number(w + ".max", x.max, y.max);
      d.value(w + ".defuzzifier", x.defuzzifier, y.defuzzifier);
      if (x.default_value.has_value() != y.default_value.has_value())
        d.add(w + ".default", x.default_value ? "set" : "unset", y.default_value ? "set" : "unset");
      else if (x.default_value)
        d.number(w + ".default", *x.default_value, *y.default_value);
      d.optional(w + ".aggregation", x.aggregation, y.aggregation);
      d.value(w + ".resolution", x.resolution, y.resolution);
      d.value(w + ".lock_previous", x.lock_previous, y.lock_previous);
      d.value(w + ".lock_range", x.lock_range, y.lock_range);
      d.terms(w, x.terms, y.terms);
    }
  }
  if (a.rules.size() != b.rules.size()) {
    d.add("rules", std::to_string(a.rules.size()), std::to_string(b.rules.size()));
    return d.lines;
  }
  for (std::size_t i = 0; i < a.rules.size(); ++i) {
    const std::string w = "rules[" + std::to_string(i) + "]";
    const fuzzy::Rule& r = a.rules[i];
    const fuzzy::Rule& s = b.rules[i];
    d.number(w + ".weight", r.weight, s.weight);
    d.value(w + ".block", r.block, s.block);
    if (test::postfix(r.antecedent).size() != test::postfix(s.antecedent).size()) {
      d.add(w + ".antecedent", std::to_string(test::postfix(r.antecedent).size()), std::to_string(test::postfix(s.antecedent).size()));
    } else {
      for (std::size_t k = 0; k < test::postfix(r.antecedent).size(); ++k) {
        const std::string v = w + ".antecedent[" + std::to_string(k) + "]";
        const test::Step p = test::postfix(r.antecedent)[k];
        const test::Step q = test::postfix(s.antecedent)[k];
        d.value(v + ".kind", p.kind, q.kind);
        if (p.kind == test::Step::Kind::connective) {
          d.value(v + ".connective", p.connective, q.connective);
          continue;
        }
        d.value(v + ".variable", p.proposition.variable, q.proposition.variable);
        d.value(v + ".term", p.proposition.term, q.proposition.term);
        d.value(v + ".output", p.proposition.output, q.proposition.output);
        d.hedges(v + ".hedges", p.proposition.hedges, q.proposition.hedges);
      }
    }
    if (r.consequent.size() != s.consequent.size()) {
      d.add(w + ".consequent", std::to_string(r.consequent.size()), std::to_string(s.consequent.size()));
    } else {
      for (std::size_t k = 0; k < r.consequent.size(); ++k) {
        const std::string v = w + ".consequent[" + std::to_string(k) + "]";
        d.value(v + ".variable", r.consequent[k].variable, s.consequent[k].variable);
        d.value(v + ".term", r.consequent[k].term, s.consequent[k].term);
        d.hedges(v + ".hedges", r.consequent[k].hedges, s.consequent[k].hedges);
      }
    }
  }
  return d.lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

#define CHECK_SAME_SPEC(a, b)                              \
  do {                                                     \
    const std::vector<std::string> diff_ = compare(a, b); \
    INFO(joined(diff_));                                   \
    CHECK(diff_.empty());                                  \
  } while (false)

/// Every input at `per_input` points spread over a little more than its range (both ends and
/// points outside it included, to exercise the out-of-range policy).
std::vector<std::vector<double>> grid(const fuzzy::EngineSpec& spec) {
  const std::size_t n = spec.inputs.size();
  const std::size_t per_input = n <= 2 ? 23 : n == 3 ? 7 : 3;
  std::vector<std::vector<double>> rows{{}};
  for (const fuzzy::InputVariable& v : spec.inputs) {
    std::vector<std::vector<double>> next;
    const double span = v.max - v.min;
    for (const auto& row : rows) {
      for (std::size_t k = 0; k < per_input; ++k) {
        std::vector<double> r = row;
        r.push_back(v.min - 0.05 * span + 1.1 * span * static_cast<double>(k) / static_cast<double>(per_input - 1));
        next.push_back(std::move(r));
      }
    }
    rows = std::move(next);
  }
  return rows;
}

/// Both engines give the same status and the same bits on the grid of `a`.
void check_same_outputs(const fuzzy::Engine& a, const fuzzy::Engine& b) {
  REQUIRE(a.input_count() == b.input_count());
  REQUIRE(a.output_count() == b.output_count());
  fuzzy::Workspace wa = a.make_workspace();
  fuzzy::Workspace wb = b.make_workspace();
  std::vector<double> oa(a.output_count());
  std::vector<double> ob(b.output_count());
  std::size_t differences = 0;
  std::string first;
  for (const std::vector<double>& in : grid(a.spec())) {
    const fuzzy::Status sa = a.evaluate(in, oa, wa);
    const fuzzy::Status sb = b.evaluate(in, ob, wb);
    bool same = sa == sb;
    for (std::size_t o = 0; o < oa.size(); ++o) same = same && same_bits(oa[o], ob[o]);
    if (!same && differences++ == 0) {
      for (double x : in) first += fuzzy::format_number(x) + " ";
      first += "-> " + fuzzy::format_number(oa[0]) + " vs " + fuzzy::format_number(ob[0]);
    }
  }
  INFO("first difference at " << first);
  CHECK(differences == 0);
}

/// The shipped engine descriptions: rules/paper, rules/examples, tests/data and tests/apps/data.
std::vector<std::string> shipped_engines() {
  std::vector<std::string> out{data_dir + "/description/kp.json", data_dir + "/description/kp.xml"};
  for (const std::string& dir : {source_dir + "/rules/paper", source_dir + "/rules/examples", data_dir,
                                 data_dir + "/engines", source_dir + "/tests/apps/data"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || !(ext == ".ini" || ext == ".json" || ext == ".xml")) continue;
      if (ext == ".ini") {  // tests/apps/data also holds ensemble and tuning files: engines only
        std::ifstream in(entry.path());
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find("[engine]") == std::string::npos) continue;
      }
      out.push_back(entry.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The spec read back from each writer: INI inline, INI with rule files, JSON, XML.
struct RoundTrips {
  fuzzy::EngineSpec ini, native, json, xml;
};

RoundTrips round_trips(const fuzzy::EngineSpec& spec, const TempDir& dir) {
  RoundTrips r;
  fs::create_directories(dir.path / "native");
  r.ini = fuzzy::read_ini(fuzzy::write_ini(spec), (dir.path / "inline.ini").string());
  const std::vector<std::string> files = fuzzy::write_native(spec, (dir.path / "native" / "engine.ini").string());
  r.native = fuzzy::read_engine_spec(files.at(0));
  r.json = fuzzy::read_json(fuzzy::write_json(spec), (dir.path / "engine.json").string());
  r.xml = fuzzy::read_xml(fuzzy::write_xml(spec), (dir.path / "engine.xml").string());
  return r;
}

}  // namespace

TEST_CASE("every shipped engine: read, write, read gives the same spec and the same outputs",
          "[fuzzy][description][writer]") {
  const std::vector<std::string> engines = shipped_engines();
  REQUIRE(engines.size() >= 8);  // 4 paper engines, tipper, kp_gauss, kp.json, kp.xml, warnings.ini
  for (const std::string& path : engines) {
    DYNAMIC_SECTION(path) {
      TempDir dir;
      const fuzzy::EngineSpec spec = fuzzy::read_engine_spec(path);
      const fuzzy::Engine engine(spec);
      const RoundTrips r = round_trips(spec, dir);
      const std::vector<std::pair<std::string, const fuzzy::EngineSpec*>> backs{
          {"ini", &r.ini}, {"native", &r.native}, {"json", &r.json}, {"xml", &r.xml}};
      for (const auto& [label, back] : backs) {
        INFO(label);
        CHECK_SAME_SPEC(spec, *back);
        check_same_outputs(engine, fuzzy::Engine(*back));
      }
    }
  }
}

TEST_CASE("the keys of the interoperability data model are read from INI, JSON and XML",
          "[fuzzy][description][writer]") {
  const fuzzy::EngineSpec s = fuzzy::read_engine_spec(data_dir + "/description/all_keys.ini");
  CHECK(s.name == "all_keys");
  CHECK(s.conjunction == fuzzy::TNorm::product);
  CHECK(s.disjunction == fuzzy::SNorm::probabilistic_sum);
  CHECK(s.implication == fuzzy::TNorm::product);
  CHECK(s.aggregation == fuzzy::SNorm::bounded_sum);
  CHECK(s.out_of_range == fuzzy::OutOfRange::extrapolate);
  CHECK(s.integration == fuzzy::Integration::fuzzylite);
  CHECK(s.resolution == 200);
  CHECK(s.sugeno == fuzzy::SugenoSemantics::locations);
  CHECK(s.conclusion_hedges == fuzzy::ConclusionHedges::degree);

  REQUIRE(s.inputs.size() == 2);
  CHECK(s.inputs[0].out_of_range == fuzzy::OutOfRange::error);
  CHECK_FALSE(s.inputs[1].out_of_range.has_value());  // unset: the engine's

  REQUIRE(s.outputs.size() == 2);
  const fuzzy::OutputVariable& y = s.outputs[0];
  REQUIRE(y.default_value);
  CHECK(std::isnan(*y.default_value));
  CHECK(y.aggregation == fuzzy::SNorm::maximum);
  CHECK(y.resolution == 500);
  CHECK(y.lock_previous);
  CHECK(y.lock_range);
  const fuzzy::OutputVariable& z = s.outputs[1];
  CHECK_FALSE(z.aggregation.has_value());
  CHECK(z.resolution == 0);
  CHECK_FALSE(z.lock_previous);
  CHECK_FALSE(z.lock_range);
  REQUIRE(z.default_value);
  CHECK(*z.default_value == -0.125);
  REQUIRE(z.terms.size() == 4);
  const auto* lin = std::get_if<fuzzy::Linear>(&z.terms[0].mf);
  REQUIRE(lin != nullptr);
  CHECK(lin->coefficients == std::vector<double>{2.0, -0.5, 1.0 / 3.0});
  const auto* one = std::get_if<fuzzy::Singleton>(&z.terms[1].mf);  // constant: alias of singleton
  REQUIRE(one != nullptr);
  CHECK(one->value == 1.0);
  CHECK(std::get<fuzzy::Singleton>(z.terms[2].mf).value == 2.0);
  const auto* f = std::get_if<fuzzy::Function>(&z.terms[3].mf);
  REQUIRE(f != nullptr);
  CHECK(f->formula == "x + 2 * w");  // the comment after white space is not part of it

  REQUIRE(s.blocks.size() == 2);
  CHECK(s.blocks[0].name == "coarse");
  CHECK(s.blocks[0].conjunction == fuzzy::TNorm::minimum);
  CHECK(s.blocks[0].disjunction == fuzzy::SNorm::maximum);
  CHECK(s.blocks[0].implication == fuzzy::TNorm::minimum);
  CHECK(s.blocks[0].where.line == 46);
  CHECK(s.blocks[1].name.empty());
  CHECK_FALSE(s.blocks[1].conjunction.has_value());
  CHECK_FALSE(s.blocks[1].disjunction.has_value());
  CHECK_FALSE(s.blocks[1].implication.has_value());

  // block 0: its rule file, then its inline rule; block 1: its inline rule
  REQUIRE(s.rules.size() == 4);
  CHECK(fuzzy::to_string(s.rules[0], s.inputs, s.outputs) == "if x is low then y is small and z is lin");
  CHECK(fuzzy::to_string(s.rules[1], s.inputs, s.outputs) == "if x is very high then z is one");
  CHECK(fuzzy::to_string(s.rules[2], s.inputs, s.outputs) ==
        "if x is high and w is big then y is big and z is two with 0.25");
  CHECK(fuzzy::to_string(s.rules[3], s.inputs, s.outputs) == "if x is low or w is small then z is f");
  CHECK(s.rules[0].block == 0);
  CHECK(s.rules[1].block == 0);
  CHECK(s.rules[2].block == 0);
  CHECK(s.rules[3].block == 1);
  CHECK(ends_with(s.rules[0].where.file, "all_keys_coarse.rules"));
  CHECK(s.rules[0].where.line == 2);
  CHECK(s.rules[3].where.line == 54);
  CHECK(s.rules[3].where.column == 8);

  SECTION("JSON") { CHECK_SAME_SPEC(s, fuzzy::read_engine_spec(data_dir + "/description/all_keys.json")); }
  SECTION("XML") { CHECK_SAME_SPEC(s, fuzzy::read_engine_spec(data_dir + "/description/all_keys.xml")); }
  SECTION("written and read back") {
    TempDir dir;
    const RoundTrips r = round_trips(s, dir);
    CHECK_SAME_SPEC(s, r.ini);
    CHECK_SAME_SPEC(s, r.native);
    CHECK_SAME_SPEC(s, r.json);
    CHECK_SAME_SPEC(s, r.xml);
    // the written description: one rule file per block, named after the block or its index
    const std::vector<std::string> files = fuzzy::write_native(s, (dir.path / "out.ini").string());
    REQUIRE(files.size() == 3);
    CHECK(ends_with(files[1], "out_coarse.rules"));
    CHECK(ends_with(files[2], "out_2.rules"));
    CHECK_THAT(slurp(files[0]), Catch::Contains("[block coarse]\nconjunction = minimum\n"));
    CHECK_THAT(slurp(files[0]), Catch::Contains("\n[block]\nrules = out_2.rules\n"));
    CHECK_THAT(slurp(files[2]), Catch::Contains("\nif x is low or w is small then z is f\n"));
  }
}

TEST_CASE("an engine without [block] sections has no blocks; rules of block 0", "[fuzzy][description][writer]") {
  const fuzzy::EngineSpec kp = fuzzy::read_engine_spec(source_dir + "/rules/paper/kp.ini");
  CHECK(kp.blocks.empty());
  REQUIRE(kp.rules.size() == 25);
  for (const fuzzy::Rule& r : kp.rules) CHECK(r.block == 0);
  // and the writers keep it so: no [block] section, the rules in [engine]
  const std::string ini = fuzzy::write_ini(kp);
  CHECK(ini.find("[block") == std::string::npos);
  CHECK_THAT(ini, Catch::Contains("[engine]\nname = kp\n"));
  CHECK_THAT(ini, Catch::Contains("\nrule = if e is NB and de is NB then kp is ZE\n"));
  CHECK(fuzzy::rule_file_names(kp, "out/kp.rules") == std::vector<std::string>{"out/kp.rules"});
}

TEST_CASE("blocks: unnamed and repeated names, in every format", "[fuzzy][description][writer]") {
  const std::string vocabulary = R"(
[input x]
range = 0 1
term low = triangle 0 0 1
term high = triangle 0 1 1

[output y]
range = 0 1
term small = triangle 0 0 1
term big = triangle 0 1 1
)";
  const fuzzy::EngineSpec s = fuzzy::read_ini(std::string("[engine]\nname = b\n") + vocabulary +
                                                  "[block]\nrule = if x is low then y is small\n"
                                                  "[block twice]\nimplication = product\n"
                                                  "[block twice]\n"
                                                  "[block]\nrule = if x is high then y is big\n",
                                              "blocks.ini");
  REQUIRE(s.blocks.size() == 4);
  CHECK(s.blocks[0].name.empty());
  CHECK(s.blocks[1].name == "twice");
  CHECK(s.blocks[1].implication == fuzzy::TNorm::product);
  CHECK(s.blocks[2].name == "twice");
  REQUIRE(s.rules.size() == 2);
  CHECK(s.rules[0].block == 0);
  CHECK(s.rules[1].block == 3);
  CHECK(fuzzy::rule_file_names(s, "dir/e.rules") ==
        std::vector<std::string>{"dir/e_1.rules", "dir/e_2.rules", "dir/e_3.rules", "dir/e_4.rules"});
  TempDir dir;
  const RoundTrips r = round_trips(s, dir);
  CHECK_SAME_SPEC(s, r.ini);
  CHECK_SAME_SPEC(s, r.native);
  CHECK_SAME_SPEC(s, r.json);  // two "block" members in one JSON object
  CHECK_SAME_SPEC(s, r.xml);

  // rules from several blocks come out grouped by block, in block order
  fuzzy::EngineSpec mixed = s;
  std::swap(mixed.rules[0], mixed.rules[1]);
  const fuzzy::EngineSpec back = fuzzy::read_ini(fuzzy::write_ini(mixed), "mixed.ini");
  CHECK_SAME_SPEC(s, back);
}

TEST_CASE("numbers are written so that they read back to the same double", "[fuzzy][description][writer]") {
  fuzzy::EngineSpec s;
  s.name = "numbers";
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double inf = std::numeric_limits<double>::infinity();
  fuzzy::InputVariable x{"x", -0.0, 0.1 + 0.2, {}, {}, {}};
  x.terms.push_back({"a", fuzzy::Trapezoid{-inf, -inf, -1e-300, tiny}, {}});
  x.terms.push_back({"b", fuzzy::Triangle{0.1 + 0.2, 1.0 / 3.0, std::nextafter(1.0 / 3.0, 1.0)}, {}});
  x.terms.push_back({"c", fuzzy::Gaussian{-std::numeric_limits<double>::max(), 1e308}, {}});
  x.terms.push_back({"d", fuzzy::PiecewiseLinear{{{0.1, 0.0}, {0.2, 1.0 / 7.0}, {0.7, 1.0}}}, {}});
  x.terms.push_back({"e", fuzzy::Binary{0.5, -inf}, {}});
  s.inputs.push_back(x);
  fuzzy::OutputVariable y;
  y.name = "y";
  y.min = 1.0 / 3.0;
  y.max = 2.0 / 3.0 + 1e-16;
  y.default_value = 0.1 + 0.2;
  y.terms.push_back({"p", fuzzy::Bell{0.5, -2.0 / 3.0, 1e-5}, {}});
  y.terms.push_back({"q", fuzzy::SigmoidDifference{0.4, 12.5, 7.0 / 3.0, 0.6}, {}});
  s.outputs.push_back(y);
  fuzzy::Rule r;
  r.antecedent = fuzzy::Condition::is(0, 1);
  r.consequent = {{0, 1, {}}};
  r.weight = 0.1 + 0.2;
  s.rules.push_back(r);
  r.weight = tiny;
  s.rules.push_back(r);
  TempDir dir;
  const RoundTrips back = round_trips(s, dir);
  CHECK_SAME_SPEC(s, back.ini);
  CHECK_SAME_SPEC(s, back.native);
  CHECK_SAME_SPEC(s, back.json);
  CHECK_SAME_SPEC(s, back.xml);
  CHECK(std::signbit(back.ini.inputs[0].min));  // -0 stays -0
}

TEST_CASE("every hedge, 'any' and parenthesised antecedents survive the round trip", "[fuzzy][description][writer]") {
  const fuzzy::EngineSpec s = fuzzy::read_ini(R"([engine]
rule = if x is not very low or (w is somewhat big and x is extremely high) then y is seldom small
rule = if x is any and (w is small or w is not big) then y is very big and z is not one with 0.75
rule = if x is low and (w is small and x is high) then z is two
[input x]
range = 0 1
term low = triangle 0 0 1
term high = triangle 0 1 1
[input w]
range = 0 1
term small = triangle 0 0 1
term big = triangle 0 1 1
[output y]
range = 0 1
term small = triangle 0 0 1
term big = triangle 0 1 1
[output z]
range = 0 1
term one = triangle 0 0 1
term two = triangle 0 1 1
)",
                                              "hedges.ini");
  REQUIRE(s.rules.size() == 3);
  TempDir dir;
  const RoundTrips r = round_trips(s, dir);
  CHECK_SAME_SPEC(s, r.ini);
  CHECK_SAME_SPEC(s, r.native);
  CHECK_SAME_SPEC(s, r.json);
  CHECK_SAME_SPEC(s, r.xml);
}

TEST_CASE("power hedges and conditions on outputs survive the round trip", "[fuzzy][description][writer]") {
  const std::string text = R"([engine]
name = power
[input x]
range = 0 1
term low = triangle 0 0 1
term high = triangle 0 1 1
[output y]
range = 0 1
term small = triangle 0 0 1
term big = triangle 0 1 1
[output z]
range = 0 1
term one = triangle 0 0 1
[block]
rule = if x is power(2.5) low then y is power(0.3) small
rule = if x is not power(0.1) high then y is big
[block later]
rule = if y is big then z is one
)";
  // The rule parser reads power(e) hedges and conditions on outputs (docs/rule-language.md,
  // "Rules" and "Hedges"): an error here is a bug, reported with its message.
  fuzzy::EngineSpec s;
  try {
    s = fuzzy::read_ini(text, "power.ini");
  } catch (const fuzzy::Error& e) {
    FAIL("power.ini does not read: " << e.what());
  }
  REQUIRE(s.rules.size() == 3);
  REQUIRE(test::postfix(s.rules[0].antecedent).size() == 1);
  CHECK(test::postfix(s.rules[0].antecedent)[0].proposition.hedges == std::vector<fuzzy::Hedge>{fuzzy::Hedge::power(2.5)});
  CHECK(s.rules[0].consequent[0].hedges == std::vector<fuzzy::Hedge>{fuzzy::Hedge::power(0.3)});
  CHECK(test::postfix(s.rules[2].antecedent)[0].proposition.output);
  CHECK(s.rules[2].block == 1);
  TempDir dir;
  const RoundTrips r = round_trips(s, dir);
  CHECK_SAME_SPEC(s, r.ini);
  CHECK_SAME_SPEC(s, r.native);
  CHECK_SAME_SPEC(s, r.json);
  CHECK_SAME_SPEC(s, r.xml);
}

TEST_CASE("the writers refuse only what a description cannot hold, naming it", "[fuzzy][description][writer]") {
  const fuzzy::EngineSpec kp = fuzzy::read_engine_spec(source_dir + "/rules/paper/kp.ini");
  auto message = [](auto&& write) -> std::string {
    try {
      write();
    } catch (const fuzzy::Error& e) {
      return e.message();
    }
    return "no error";
  };
  SECTION("an empty engine name") {
    fuzzy::EngineSpec s = kp;
    s.name.clear();
    CHECK_THAT(message([&] { fuzzy::write_ini(s); }), Catch::Contains("engine name") && Catch::Contains("empty"));
    CHECK_THAT(message([&] { fuzzy::write_json(s); }), Catch::Contains("empty"));
  }
  SECTION("a name that INI reads as a comment; JSON and XML hold it") {
    fuzzy::EngineSpec s = kp;
    s.name = "kp ; v2 \"quoted\" & <tagged> \\";
    CHECK_THAT(message([&] { fuzzy::write_ini(s); }), Catch::Contains("engine name") && Catch::Contains("comment"));
    CHECK(fuzzy::read_json(fuzzy::write_json(s), "n.json").name == s.name);
    CHECK(fuzzy::read_xml(fuzzy::write_xml(s), "n.xml").name == s.name);
  }
  SECTION("a line break") {
    fuzzy::EngineSpec s = kp;
    s.name = "two\nlines";
    for (auto write : {fuzzy::write_ini, fuzzy::write_json, fuzzy::write_xml})
      CHECK_THAT(message([&] { write(s); }), Catch::Contains("line break"));
  }
  SECTION("a formula with a run of spaces in XML; INI and JSON hold it, and < & \" in JSON and XML") {
    fuzzy::EngineSpec s = fuzzy::read_engine_spec(data_dir + "/description/all_keys.ini");
    std::get<fuzzy::Function>(s.outputs[1].terms[3].mf).formula = "x  +  w";
    CHECK_THAT(message([&] { fuzzy::write_xml(s); }),
               Catch::Contains("formula of term 'f' of output 'z'") && Catch::Contains("run of spaces"));
    CHECK_SAME_SPEC(s, fuzzy::read_ini(fuzzy::write_ini(s), "f.ini"));
    CHECK_SAME_SPEC(s, fuzzy::read_json(fuzzy::write_json(s), "f.json"));
    std::get<fuzzy::Function>(s.outputs[1].terms[3].mf).formula = "x < 2 & w > \"1\"";
    CHECK_SAME_SPEC(s, fuzzy::read_json(fuzzy::write_json(s), "f.json"));
    CHECK_SAME_SPEC(s, fuzzy::read_xml(fuzzy::write_xml(s), "f.xml"));
  }
  SECTION("a block name with ']' in INI; JSON and XML hold it") {
    fuzzy::EngineSpec s = fuzzy::read_engine_spec(data_dir + "/description/all_keys.ini");
    s.blocks[0].name = "a]b";
    CHECK_THAT(message([&] { fuzzy::write_ini(s); }), Catch::Contains("block 1") && Catch::Contains("']'"));
    CHECK_SAME_SPEC(s, fuzzy::read_json(fuzzy::write_json(s), "b.json"));
    CHECK_SAME_SPEC(s, fuzzy::read_xml(fuzzy::write_xml(s), "b.xml"));
  }
  SECTION("a rule of a block the engine does not have") {
    fuzzy::EngineSpec s = kp;
    s.rules[3].block = 1;
    CHECK_THAT(message([&] { fuzzy::write_ini(s); }), Catch::Contains("rule 4") && Catch::Contains("no blocks"));
    CHECK_THAT(message([&] { fuzzy::write_engine_description(s, "kp.rules"); }), Catch::Contains("rule 4"));
    CHECK_THAT(message([&] { fuzzy::write_rules(s, 1); }), Catch::Contains("block 2"));
  }
  SECTION("a rule naming a term that does not exist") {
    fuzzy::EngineSpec s = kp;
    s.rules[0].consequent[0].term = 9;
    CHECK_THAT(message([&] { fuzzy::write_rules(s, 0); }), Catch::Contains("rule 1") && Catch::Contains("term 9"));
  }
  SECTION("nothing is written when the engine cannot be") {
    TempDir dir;
    fuzzy::EngineSpec s = kp;
    s.name.clear();
    CHECK_THROWS_AS(fuzzy::write_native(s, (dir.path / "e.ini").string()), fuzzy::Error);
    CHECK(fs::is_empty(dir.path));
  }
}

TEST_CASE("read_any_engine and write_any_engine go by the extension", "[fuzzy][description][writer]") {
  const fuzzy::EngineSpec kp = fuzzy::read_engine_spec(source_dir + "/rules/paper/kp.ini");
  TempDir dir;
  CHECK(fuzzy::engine_file_extensions() == std::vector<std::string>{".ini", ".json", ".xml", ".fis", ".fll", ".fcl"});

  SECTION(".ini: the description and its rule file; upper case too") {
    const std::string path = (dir.path / "KP.INI").string();
    const std::vector<std::string> files = fuzzy::write_any_engine(kp, path);
    REQUIRE(files.size() == 2);
    CHECK(files[0] == path);
    CHECK(files[1] == (dir.path / "KP.rules").string());
    CHECK_THAT(slurp(path), Catch::Contains("\nrules = KP.rules\n"));
    CHECK_SAME_SPEC(kp, fuzzy::read_any_engine(path));
  }
  SECTION(".json and .xml: one file") {
    for (const char* name : {"kp.json", "kp.xml"}) {
      const std::string path = (dir.path / name).string();
      CHECK(fuzzy::write_any_engine(kp, path) == std::vector<std::string>{path});
      CHECK(slurp(path) == (ends_with(path, ".json") ? fuzzy::write_json(kp) : fuzzy::write_xml(kp)));
      CHECK_SAME_SPEC(kp, fuzzy::read_any_engine(path));
    }
  }
  SECTION("another extension names the path and the known ones") {
    for (const std::string name : {"kp.txt", "kp", "kp.abc"}) {
      const std::string path = (dir.path / name).string();
      for (int write = 0; write < 2; ++write) {
        try {
          if (write) fuzzy::write_any_engine(kp, path);
          else fuzzy::read_any_engine(path);
          FAIL("no error for " << name);
        } catch (const fuzzy::Error& e) {
          CHECK_THAT(e.message(), Catch::Contains(path));
          CHECK_THAT(e.message(), Catch::Contains(name == std::string("kp") ? "no extension" : "unsupported extension"));
          CHECK_THAT(e.message(), Catch::Contains("(known: .ini, .json, .xml, .fis, .fll, .fcl)"));
        }
      }
    }
    CHECK(fs::is_empty(dir.path));
  }
  SECTION("a directory that does not exist") {
    const std::string path = (dir.path / "missing" / "kp.json").string();
    try {
      fuzzy::write_any_engine(kp, path);
      FAIL("no error");
    } catch (const fuzzy::Error& e) {
      CHECK_THAT(e.message(), Catch::Contains("cannot write '" + path + "'"));
    }
  }
}

namespace {

struct Expected {
  const char* file;      // in tests/data/bad_description/
  const char* reported;  // the file the error points into
  int line;
  int column;
  std::vector<const char*> message;  // substrings of the message
};

}  // namespace

TEST_CASE("one malformed description per diagnostic of the new keys, with its position",
          "[fuzzy][description][writer][errors]") {
  const std::vector<Expected> cases{
      {"unknown_sugeno.ini", "unknown_sugeno.ini", 4, 10, {"'location'", "did you mean 'locations'?"}},
      {"unknown_conclusion_hedges.ini", "unknown_conclusion_hedges.ini", 4, 21,
       {"'reshaped'", "did you mean 'reshape'?"}},
      {"unknown_input_out_of_range.ini", "unknown_input_out_of_range.ini", 8, 16, {"'clip'"}},
      {"lock_range_in_input.ini", "lock_range_in_input.ini", 8, 1,
       {"unknown key 'lock_range' in [input x]", "(only [output] sections have it)"}},
      {"bad_lock_previous.ini", "bad_lock_previous.ini", 13, 17, {"lock_previous must be true or false, found 'yes'"}},
      {"bad_output_resolution.ini", "bad_output_resolution.ini", 13, 14,
       {"resolution must be a non-negative integer", "'-5'"}},
      {"unknown_output_aggregation.ini", "unknown_output_aggregation.ini", 13, 15,
       {"'maximun'", "did you mean 'maximum'?"}},
      {"out_of_range_in_output.ini", "out_of_range_in_output.ini", 13, 1,
       {"unknown key 'out_of_range' in [output y]", "[engine] and [input]"}},
      {"linear_count.ini", "linear_count.ini", 13, 12,
       {"term 'lin' of output 'y'", "linear takes 2 coefficients", "got 3"}},
      {"function_without_formula.ini", "function_without_formula.ini", 13, 18,
       {"term 'f'", "expected a formula after 'function'"}},
      {"unknown_function_type.ini", "unknown_function_type.ini", 13, 10, {"'functon'", "did you mean 'function'?"}},
      {"bad_constant.ini", "bad_constant.ini", 13, 10, {"term 'c'", "constant", "got 2"}},
      {"nan_parameter.ini", "nan_parameter.ini", 8, 12, {"term 'mid'", "NaN"}},
      {"nan_range.ini", "nan_range.ini", 7, 9, {"the range must be finite"}},
      {"truncated.ini", "truncated.ini", 13, 14, {"term 'small'", "expected 3 parameters", "got 1"}},
      {"binary_garbage.ini", "binary_garbage.ini", 1, 1, {"expected 'key = value'"}},
      {"rules_in_engine_with_blocks.ini", "rules_in_engine_with_blocks.ini", 4, 1,
       {"'rules' in [engine]", "[block]", "line 16"}},
      {"unknown_block_key.ini", "unknown_block_key.ini", 17, 1,
       {"unknown key 'conjuction' in [block first]", "did you mean 'conjunction'?"}},
      {"aggregation_in_block.ini", "aggregation_in_block.ini", 17, 1,
       {"unknown key 'aggregation'", "[engine] and [output]"}},
      {"block_rule_error.ini", "block_rule_error.ini", 17, 25, {"unknown output variable 'z'"}},
      {"block_unknown_norm.ini", "block_unknown_norm.ini", 17, 15, {"'prodct'", "did you mean 'product'?"}},
      {"block_rules_missing.ini", "block_rules_missing.ini", 17, 19, {"cannot read rule file", "missing.rules"}},
      {"duplicate_block_key.ini", "duplicate_block_key.ini", 18, 1,
       {"duplicate key 'conjunction' in [block first]", "line 17"}},
      {"unknown_block_section.ini", "unknown_block_section.ini", 16, 2,
       {"unknown section [blok first]", "did you mean 'block'?"}},
      // JSON and XML: the file and the key path
      {"unknown_block_key.json", "unknown_block_key.json", 0, 0,
       {"block first.conjuction", "did you mean 'conjunction'?"}},
      {"block_inline_rule_error.json", "block_inline_rule_error.json", 0, 0,
       {"block second.rule #1", "unknown term 'smal'"}},
      {"bad_lock_range.xml", "bad_lock_range.xml", 0, 0, {"output y.lock_range", "must be true or false", "'on'"}},
  };
  for (const Expected& c : cases) {
    DYNAMIC_SECTION(c.file) {
      const std::string path = data_dir + "/bad_description/" + c.file;
      REQUIRE(fs::exists(path));
      try {
        fuzzy::read_any_engine(path);
        FAIL("no error for " << c.file);
      } catch (const fuzzy::Error& e) {
        INFO(e.what());
        REQUIRE(e.location());
        CHECK(ends_with(e.location()->file, std::string("bad_description/") + c.reported));
        CHECK(e.location()->line == c.line);
        CHECK(e.location()->column == c.column);
        for (const char* m : c.message) CHECK_THAT(e.message(), Catch::Contains(m));
        if (c.line > 0) {
          CHECK_FALSE(e.location()->line_text.empty());
          const std::string prefix = e.location()->file + ":" + std::to_string(c.line) + ":" +
                                     std::to_string(c.column) + ": error: ";
          CHECK_THAT(std::string(e.what()), Catch::StartsWith(prefix));
        }
      }
    }
  }
}

TEST_CASE("a description without an [output] section names the file", "[fuzzy][description][writer][errors]") {
  const std::string path = data_dir + "/bad_description/missing_output.ini";
  try {
    fuzzy::load_engine(path);
    FAIL("no error");
  } catch (const fuzzy::Error& e) {
    REQUIRE(e.location());
    CHECK(e.location()->file == path);
    CHECK_THAT(e.message(), Catch::Contains("no output variable"));
  }
}
