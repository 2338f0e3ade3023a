// Tests of fuzzy/io/description.hpp: the shipped engine files, the JSON and XML equivalents, the
// number syntax, rule files and inline rules, and one malformed file per diagnostic
// (tests/data/bad_description/) with its expected line and column.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "../malformed_manifest.hpp"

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
    path = fs::temp_directory_path() / ("fuzzytrack_description_" + std::to_string(stamp));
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

const char* vocabulary = R"(
[input x]
range = 0 10
term low = triangle 0 0 10
term high = triangle 0 10 10

[output y]
range = 0 1
term small = triangle 0 0 1
term big = triangle 0 1 1
)";

/// Everything that defines the engine, as text, to compare specs read from different formats.
std::string describe(const fuzzy::EngineSpec& s) {
  std::string d = s.name + "|" + std::string(fuzzy::name(s.conjunction)) + "|" +
                  std::string(fuzzy::name(s.disjunction)) + "|" + std::string(fuzzy::name(s.implication)) +
                  "|" + std::string(fuzzy::name(s.aggregation)) + "|" +
                  std::string(fuzzy::name(s.out_of_range)) + "|" + std::string(fuzzy::name(s.integration)) +
                  "|" + std::to_string(s.resolution) + "\n";
  auto terms = [&](const auto& v) {
    for (const fuzzy::Term& t : v.terms) {
      d += "  " + t.name + " " + std::string(fuzzy::type_name(t.mf));
      for (double p : fuzzy::parameters(t.mf)) d += " " + std::to_string(p);
      d += "\n";
    }
  };
  for (const auto& v : s.inputs) {
    d += "input " + v.name + " " + std::to_string(v.min) + " " + std::to_string(v.max) + "\n";
    terms(v);
  }
  for (const auto& v : s.outputs) {
    d += "output " + v.name + " " + std::to_string(v.min) + " " + std::to_string(v.max) + " " +
         std::string(fuzzy::name(v.defuzzifier)) + " " +
         (v.default_value ? std::to_string(*v.default_value) : std::string("unset")) + "\n";
    terms(v);
  }
  for (const auto& r : s.rules) d += fuzzy::to_string(r, s.inputs, s.outputs) + "\n";
  return d;
}

}  // namespace

TEST_CASE("kp.ini gives the paper's K_P engine", "[fuzzy][description]") {
  const std::string path = source_dir + "/rules/paper/kp.ini";
  const fuzzy::EngineSpec s = fuzzy::read_engine_spec(path);
  CHECK(s.name == "kp");
  CHECK(s.conjunction == fuzzy::TNorm::minimum);
  CHECK(s.disjunction == fuzzy::SNorm::maximum);
  CHECK(s.implication == fuzzy::TNorm::minimum);
  CHECK(s.aggregation == fuzzy::SNorm::maximum);
  CHECK(s.out_of_range == fuzzy::OutOfRange::clamp);
  CHECK(s.integration == fuzzy::Integration::exact);
  CHECK(s.resolution == 0);

  REQUIRE(s.inputs.size() == 2);
  const std::vector<std::string> names{"NB", "NS", "Z", "PS", "PB"};
  for (std::size_t i = 0; i < 2; ++i) {
    const fuzzy::InputVariable& v = s.inputs[i];
    CHECK(v.name == (i == 0 ? "e" : "de"));
    CHECK(v.min == -1.0);
    CHECK(v.max == 1.0);
    REQUIRE(v.terms.size() == 5);
    for (std::size_t k = 0; k < 5; ++k) {
      CHECK(v.terms[k].name == names[k]);
      const auto* t = std::get_if<fuzzy::Triangle>(&v.terms[k].mf);
      REQUIRE(t != nullptr);
      const double peak = -1.0 + 0.5 * static_cast<double>(k);  // uniform partition, half-width 0.5
      CHECK(t->a == peak - 0.5);
      CHECK(t->b == peak);
      CHECK(t->c == peak + 0.5);
    }
  }
  // positions of the terms: "term NB = ..." on line 14, the name at column 6
  CHECK(s.inputs[0].terms[0].where.file == path);
  CHECK(s.inputs[0].terms[0].where.line == 14);
  CHECK(s.inputs[0].terms[0].where.column == 6);
  CHECK(s.inputs[1].where.line == 20);

  REQUIRE(s.outputs.size() == 1);
  const fuzzy::OutputVariable& kp = s.outputs[0];
  CHECK(kp.name == "kp");
  CHECK(kp.min == 0.0);
  CHECK(kp.max == 1.0);
  CHECK(kp.defuzzifier == fuzzy::Defuzzifier::centroid);
  REQUIRE(kp.default_value);
  CHECK(*kp.default_value == 2.0 / 3.0);  // "2/3" is one double division
  REQUIRE(kp.terms.size() == 4);
  const std::vector<std::string> out_names{"ZE", "PS", "PM", "PL"};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(kp.terms[k].name == out_names[k]);
    const auto* t = std::get_if<fuzzy::Triangle>(&kp.terms[k].mf);
    REQUIRE(t != nullptr);
    CHECK(t->a == static_cast<double>(static_cast<int>(k) - 1) / 3.0);
    CHECK(t->b == static_cast<double>(k) / 3.0);
    CHECK(t->c == static_cast<double>(k + 1) / 3.0);
  }

  // the table: 25 rules, row by row, positions in kp.rules
  REQUIRE(s.rules.size() == 25);
  CHECK(ends_with(s.rules[0].where.file, "rules/paper/kp.rules"));
  CHECK(s.rules[0].where.line == 4);
  CHECK(s.rules[0].where.column == 9);
  CHECK(fuzzy::to_string(s.rules[0], s.inputs, s.outputs) == "if e is NB and de is NB then kp is ZE");
  CHECK(fuzzy::to_string(s.rules[24], s.inputs, s.outputs) == "if e is PB and de is PB then kp is PL");
  REQUIRE(s.sources.size() == 2);
  CHECK(s.sources[0] == path);
  CHECK(ends_with(s.sources[1], "rules/paper/kp.rules"));
}

TEST_CASE("the shipped engines load and build", "[fuzzy][description]") {
  for (const char* name : {"paper/kp", "paper/ki", "paper/kd", "paper/flc", "examples/tipper"}) {
    INFO(name);
    const fuzzy::Engine engine = fuzzy::load_engine(source_dir + "/rules/" + name + ".ini");
    CHECK(engine.input_count() == 2);
    CHECK(engine.output_count() == 1);
  }
  const fuzzy::Engine kp = fuzzy::load_engine(source_dir + "/rules/paper/kp.ini");
  CHECK(kp.evaluate({{"e", 0.0}, {"de", 0.0}}).at("kp") == Approx(2.0 / 3.0).epsilon(1e-12));
}

TEST_CASE("JSON and XML descriptions give the same spec as INI", "[fuzzy][description]") {
  const fuzzy::EngineSpec ini = fuzzy::read_engine_spec(source_dir + "/rules/paper/kp.ini");
  const fuzzy::EngineSpec json = fuzzy::read_engine_spec(data_dir + "/description/kp.json");
  const fuzzy::EngineSpec xml = fuzzy::read_engine_spec(data_dir + "/description/kp.xml");
  CHECK(describe(json) == describe(ini));
  CHECK(describe(xml) == describe(ini));
  // rule files are found relative to the description's directory
  REQUIRE(json.sources.size() == 2);
  CHECK(fs::equivalent(json.sources[1], source_dir + "/rules/paper/kp.rules"));
  CHECK(fs::equivalent(xml.sources[1], source_dir + "/rules/paper/kp.rules"));
}

TEST_CASE("numbers: decimals, fractions, nan and inf", "[fuzzy][description]") {
  TempDir dir;
  const std::string path = dir.write("numbers.ini", std::string(R"([engine]
rule = if x is low then y is small
rule = if x is high then y is big   ; inline comment

[input x]
range = -4/3 +1e1
term low = trapezoid -inf -inf -1/3 1/3
term high = ramp -1/3 1/3
term mid = triangle -0.5 0 .5

[output y]
range = 0 1
default = nan
term small = triangle 0 0 1
term big = triangle 0 1 1
)"));
  const fuzzy::EngineSpec s = fuzzy::read_engine_spec(path);
  CHECK(s.name == "numbers");  // the file's stem when [engine] has no name
  const fuzzy::InputVariable& x = s.inputs.at(0);
  CHECK(x.min == -4.0 / 3.0);
  CHECK(x.max == 10.0);
  const auto* low = std::get_if<fuzzy::Trapezoid>(&x.terms.at(0).mf);
  REQUIRE(low != nullptr);
  CHECK(low->a == -std::numeric_limits<double>::infinity());
  CHECK(low->c == -1.0 / 3.0);
  CHECK(low->d == 1.0 / 3.0);
  const auto* mid = std::get_if<fuzzy::Triangle>(&x.terms.at(2).mf);
  REQUIRE(mid != nullptr);
  CHECK(mid->c == 0.5);
  REQUIRE(s.outputs.at(0).default_value);
  CHECK(std::isnan(*s.outputs[0].default_value));

  // inline rules in order, positioned in the .ini
  REQUIRE(s.rules.size() == 2);
  CHECK(fuzzy::to_string(s.rules[1], s.inputs, s.outputs) == "if x is high then y is big");
  CHECK(s.rules[0].where.file == path);
  CHECK(s.rules[0].where.line == 2);
  CHECK(s.rules[1].where.line == 3);
  CHECK(s.rules[1].where.column == 8);
}

TEST_CASE("rule files: comma-separated, relative to the description, then inline rules",
          "[fuzzy][description]") {
  TempDir dir;
  dir.write("rules/a.rules", "if x is low then y is small\n");
  dir.write("rules/b.rules", "if x is high then y is big\n");
  const std::string path = dir.write("engines/two.ini", std::string(R"([engine]
name = two
rules = ../rules/a.rules ,../rules/b.rules
rule = if x is low then y is big
)") + vocabulary);
  const fuzzy::EngineSpec s = fuzzy::read_engine_spec(path);
  REQUIRE(s.rules.size() == 3);
  CHECK(fuzzy::to_string(s.rules[0], s.inputs, s.outputs) == "if x is low then y is small");
  CHECK(fuzzy::to_string(s.rules[1], s.inputs, s.outputs) == "if x is high then y is big");
  CHECK(fuzzy::to_string(s.rules[2], s.inputs, s.outputs) == "if x is low then y is big");
  CHECK(fs::equivalent(s.rules[1].where.file, dir.path / "rules/b.rules"));
  REQUIRE(s.sources.size() == 3);
}

TEST_CASE("the syntax of the whole file is checked before its meaning", "[fuzzy][description]") {
  TempDir dir;
  // an unknown key on line 2, a broken section header on line 4: the syntax error wins
  const std::string path = dir.write("order.ini", "[engine]\nconjuction = min\n\n[input x\nrange = 0 1\n");
  try {
    fuzzy::read_engine_spec(path);
    FAIL("no error");
  } catch (const fuzzy::Error& e) {
    REQUIRE(e.location());
    CHECK(e.location()->line == 4);
    CHECK_THAT(e.message(), Catch::Contains("expected ']'"));
  }
}

TEST_CASE("a missing description file names the path", "[fuzzy][description]") {
  const std::string path = data_dir + "/bad_description/does_not_exist.ini";
  try {
    fuzzy::read_engine_spec(path);
    FAIL("no error");
  } catch (const fuzzy::Error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("cannot read"));
    CHECK_THAT(std::string(e.what()), Catch::Contains(path));
  }
  CHECK_THROWS_AS(fuzzy::load_engine(path), fuzzy::Error);
}

namespace {

struct Expected {
  const char* file;      // in tests/data/bad_description/
  const char* reported;  // the file the error points into (a rule file for rule errors)
  int line;
  int column;
  std::vector<const char*> message;  // substrings of the message
};

}  // namespace

TEST_CASE("one malformed description per diagnostic, with its position", "[fuzzy][description][errors]") {
  const std::vector<Expected> cases{
      {"unknown_key.ini",
       "unknown_key.ini",
       4,
       1,
       {"unknown key 'conjuction'", "did you mean 'conjunction'?"}},
      {"unknown_output_key.ini", "unknown_output_key.ini", 13, 1, {"did you mean 'defuzzifier'?"}},
      {"default_in_input.ini", "default_in_input.ini", 8, 1, {"unknown key 'default'", "[output]"}},
      {"unknown_section.ini",
       "unknown_section.ini",
       6,
       2,
       {"unknown section [inptu x]", "did you mean 'input'?"}},
      {"engine_with_name.ini", "engine_with_name.ini", 2, 9, {"[engine] takes no name"}},
      {"bad_variable_name.ini", "bad_variable_name.ini", 6, 8, {"'1x' is not an identifier"}},
      {"term_without_name.ini", "term_without_name.ini", 8, 1, {"expected one term name"}},
      {"bad_number.ini", "bad_number.ini", 9, 24, {"expected a number, found '1x'"}},
      {"bad_fraction.ini", "bad_fraction.ini", 9, 24, {"division by zero in '1/0'"}},
      {"bad_default.ini", "bad_default.ini", 13, 11, {"expected a number, found 'half'"}},
      {"empty_range.ini", "empty_range.ini", 7, 9, {"empty range"}},
      {"inverted_range.ini", "inverted_range.ini", 7, 9, {"inverted range"}},
      {"range_count.ini", "range_count.ini", 7, 9, {"expected two numbers"}},
      {"infinite_range.ini", "infinite_range.ini", 7, 9, {"must be finite"}},
      {"missing_range.ini", "missing_range.ini", 6, 8, {"input 'x' has no range"}},
      {"duplicate_term.ini", "duplicate_term.ini", 9, 6, {"duplicate term 'low'", "line 8"}},
      {"duplicate_key.ini", "duplicate_key.ini", 8, 1, {"duplicate key 'range'", "line 7"}},
      {"duplicate_variable.ini", "duplicate_variable.ini", 11, 9, {"variable 'x' is already defined"}},
      {"unknown_membership.ini", "unknown_membership.ini", 8, 12, {"'triangel'", "did you mean 'triangle'?"}},
      {"parameter_count.ini", "parameter_count.ini", 8, 12, {"term 'low'", "triangle", "3 parameters"}},
      {"parameter_order.ini", "parameter_order.ini", 8, 12, {"term 'low'", "triangle", "a <= b <= c"}},
      {"unknown_norm.ini", "unknown_norm.ini", 4, 15, {"'minimun'", "did you mean 'minimum'?"}},
      {"unknown_snorm.ini", "unknown_snorm.ini", 4, 15, {"'maximun'", "did you mean 'maximum'?"}},
      {"unknown_out_of_range.ini", "unknown_out_of_range.ini", 4, 16, {"'clip'"}},
      {"unknown_integration.ini", "unknown_integration.ini", 4, 15, {"'exakt'", "did you mean 'exact'?"}},
      {"bad_resolution.ini", "bad_resolution.ini", 4, 14, {"non-negative integer"}},
      {"unknown_defuzzifier.ini",
       "unknown_defuzzifier.ini",
       13,
       15,
       {"'centriod'", "did you mean 'centroid'?"}},
      {"missing_rules_file.ini", "missing_rules_file.ini", 4, 19, {"cannot read rule file", "missing.rules"}},
      {"rule_error.ini", "rule_error.rules", 3, 9, {"unknown term 'lwo'", "did you mean 'low'?"}},
      {"inline_rule_error.ini",
       "inline_rule_error.ini",
       5,
       30,
       {"unknown term 'smal'", "did you mean 'small'?"}},
      {"missing_bracket.ini", "missing_bracket.ini", 11, 10, {"expected ']'"}},
      {"no_equals.ini", "no_equals.ini", 7, 1, {"expected 'key = value'"}},
      {"key_outside_section.ini", "key_outside_section.ini", 1, 1, {"before any section"}},
      // JSON and XML: the file and the key path, and the line where Boost reports one
      {"syntax.json", "syntax.json", 6, 0, {}},
      {"syntax.xml", "syntax.xml", 8, 0, {}},
      {"unknown_key.json", "unknown_key.json", 0, 0, {"engine.conjuction", "did you mean 'conjunction'?"}},
      {"unknown_key.xml", "unknown_key.xml", 0, 0, {"output y.defuzzifer", "did you mean 'defuzzifier'?"}},
      {"bad_number.json", "bad_number.json", 0, 0, {"input x.term low", "found 'one'"}},
      {"inline_rule_error.json", "inline_rule_error.json", 0, 0, {"engine.rule #2", "unknown term 'bigg'"}},
  };
  for (const Expected& c : cases) {
    DYNAMIC_SECTION(c.file) {
      const std::string path = data_dir + "/bad_description/" + c.file;
      try {
        fuzzy::read_engine_spec(path);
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
          // printed like a compiler: file:line:col: error: message, the line, a caret
          const std::string prefix = e.location()->file + ":" + std::to_string(c.line) +
                                     (c.column > 0 ? ":" + std::to_string(c.column) : std::string()) +
                                     ": error: ";
          CHECK_THAT(std::string(e.what()), Catch::StartsWith(prefix));
        }
      }
    }
  }
}

TEST_CASE("every malformed description of the corpus gives its located error", "[fuzzy][description][malformed]") {
  const std::vector<malformed::Row> rows = malformed::rows("description");
  CHECK(rows.size() >= 60);
  for (const malformed::Row& row : rows) {
    const std::string path = data_dir + "/" + row.input;
    INFO(path);
    try {
      (void)fuzzy::load_engine(path);
      FAIL("no error");
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      CHECK_THAT(e.message(), Catch::Contains(row.message));
      if (!e.location()) {  // an unreadable path: the message names it
        CHECK(row.line == 0);
        CHECK_THAT(e.message(), Catch::Contains(path));
        continue;
      }
      CHECK(ends_with(e.location()->file, "/" + row.reported));
      CHECK(e.location()->line == row.line);
      CHECK(e.location()->column == row.column);
    }
  }
}

TEST_CASE("CRLF line ends and a UTF-8 byte order mark give the same engine as LF", "[fuzzy][description]") {
  // tests/data/accepted/: the shipped K_P engine (INI with its rule file, JSON, XML) with a BOM and CRLF
  const fuzzy::Engine lf = fuzzy::load_engine(FUZZYTRACK_SOURCE_DIR "/rules/paper/kp.ini");
  for (const char* file : {"kp_crlf.ini", "kp_crlf.json", "kp_crlf.xml"}) {
    INFO(file);
    const fuzzy::Engine crlf = fuzzy::load_engine(data_dir + "/accepted/" + file);
    REQUIRE(crlf.spec().rules.size() == lf.spec().rules.size());
    REQUIRE(crlf.spec().inputs.size() == lf.spec().inputs.size());
    for (std::size_t r = 0; r < lf.spec().rules.size(); ++r) {
      CHECK(crlf.spec().rules[r].text == lf.spec().rules[r].text);
      CHECK(crlf.spec().rules[r].where.line == lf.spec().rules[r].where.line);
      CHECK(crlf.spec().rules[r].where.column == lf.spec().rules[r].where.column);
    }
    CHECK(crlf.spec().outputs[0].default_value == lf.spec().outputs[0].default_value);
    fuzzy::Workspace wa = lf.make_workspace();
    fuzzy::Workspace wb = crlf.make_workspace();
    double a = 0.0;
    double b = 0.0;
    for (int i = 0; i <= 20; ++i) {
      for (int j = 0; j <= 20; ++j) {
        const double x[2] = {-1.0 + 0.1 * i, -1.0 + 0.1 * j};
        CHECK(lf.evaluate(x, std::span<double>(&a, 1), wa) == fuzzy::Status::ok);
        CHECK(crlf.evaluate(x, std::span<double>(&b, 1), wb) == fuzzy::Status::ok);
        CHECK(a == b);  // bit for bit
      }
    }
  }
}
