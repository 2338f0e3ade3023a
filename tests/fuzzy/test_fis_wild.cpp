// .fis files as people write them (docs/formats-fis.md, "Names", "Encoding", "MATLAB's leniency"):
// names with spaces, dots, '*', '/', parentheses and non-ASCII letters, in UTF-8 and in the Windows
// code pages 1250, 1252 and 1254; lower-case section headers; NumRules disagreeing with the rules;
// degenerate triangles and trapezoids; the keys of R2018b and later; CRLF line ends. The files are
// tests/data/fis_wild/*.fis (generate/fis_wild.py); the values are Octave's readfis + evalfis
// (fis_wild/octave.csv, generate/octave_fis_wild.m) or MATLAB's documented formulas, written here.
// Round trips through every writer keep the names and the results bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"
#include "spec_names.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/encoding.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/file.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/rule_parser.hpp"

namespace {

const std::string wild_dir = std::string(FUZZYTRACK_SOURCE_DIR) + "/tests/data/fis_wild/";

std::string bytes_of(const std::string& file) { return fuzzy::read_text_file(wild_dir + file, "test file"); }

/// The 121 points of octave.csv's grid, in its order.
std::vector<std::vector<double>> grid() {
  std::vector<std::vector<double>> out;
  for (int a = 0; a <= 10; ++a)
    for (int b = 0; b <= 10; ++b) out.push_back({static_cast<double>(a), b / 10.0});
  return out;
}

/// Octave's values for `file` (121 rows), or empty when the toolkit refused the file.
std::vector<double> octave_values(const std::string& file) {
  std::ifstream in(wild_dir + "octave.csv");
  std::string line;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, x1, x2, y;
    std::getline(ss, name, ',');
    std::getline(ss, x1, ',');
    if (name != file || x1 == "error") continue;
    std::getline(ss, x2, ',');
    std::getline(ss, y, ',');
    out.push_back(std::strtod(y.c_str(), nullptr));
  }
  return out;
}

std::vector<double> values(const fuzzy::EngineSpec& spec) {
  const fuzzy::Engine engine(spec);
  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<double> out;
  for (const auto& p : grid()) {
    double y = 0.0;
    REQUIRE(engine.evaluate(p, std::span<double>(&y, 1), ws) == fuzzy::Status::ok);
    out.push_back(y);
  }
  return out;
}

void check_close(const std::vector<double>& got, const std::vector<double>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("point " << i << ": " << grid()[i][0] << ", " << grid()[i][1]);
    CHECK(std::fabs(got[i] - want[i]) <= 1e-12 * std::max(1.0, std::fabs(want[i])));
  }
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

using test::has_note;
using test::shown_names;

std::string crlf(const std::string& lf) {
  std::string out;
  for (char c : lf) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

const char* const name_files[] = {"names_ascii.fis", "names_utf8.fis", "names_cp1250.fis", "names_cp1252.fis",
                                  "names_cp1254.fis"};
const char* const lenient_files[] = {"lowercase_sections.fis", "numrules_mismatch.fis", "r2018b_keys.fis"};

// MATLAB's trimf and trapmf as its documentation and code define them, corners included: 0 outside
// (a, c), the rising and falling lines where their run is not zero, 1 at x == b (trimf) or on [b, c].
double matlab_trimf(double x, double a, double b, double c) {
  if (x == b) return 1.0;
  if (x <= a || x >= c) return 0.0;
  return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}
double matlab_trapmf(double x, double a, double b, double c, double d) {
  const double y1 = x >= b ? 1.0 : x < a ? 0.0 : (x - a) / (b - a);
  const double y2 = x <= c ? 1.0 : x > d ? 0.0 : (d - x) / (d - c);
  return std::min(y1, y2);
}

}  // namespace

TEST_CASE("fis wild: names MATLAB accepts are read and kept as written", "[fis][wild]") {
  const fuzzy::EngineSpec s = fuzzy::read_fis(bytes_of("names_ascii.fis"), "names_ascii.fis");
  CHECK(shown_names(s) == std::vector<std::string>{"far left", "Neg.Big", "a*b (hot)", "obstacle.pos", "x/y",
                                                   "not", "Light Level", "dim", "mid level", "very"});
  // The identifiers the rule language also accepts: other characters become '_', keywords get a '_'.
  CHECK(s.inputs[0].name == "far_left");
  CHECK(s.inputs[0].terms[0].name == "Neg_Big");
  CHECK(s.inputs[0].terms[1].name == "a_b_hot_");
  CHECK(s.inputs[1].name == "obstacle_pos");
  CHECK(s.inputs[1].terms[1].name == "not_");
  CHECK(s.outputs[0].terms[2].name == "very_");
  CHECK(fuzzy::fis_name_alias("Food-Quality") == "Food__Quality");
  CHECK(fuzzy::fis_name_alias("Sıcaklık") == "S_cakl_k");
  CHECK(fuzzy::fis_name_alias("1 st") == "_1_st");
  CHECK_THROWS(fuzzy::fis_name_alias(""));
  // Rule texts name them as the file does.
  CHECK(s.rules[0].text == "if far left is Neg.Big and obstacle.pos is x/y then Light Level is dim");
  // A true duplicate is still one.
  std::string dup = bytes_of("names_ascii.fis");
  dup.replace(dup.find("'a*b (hot)'"), 11, "'Neg.Big'");
  CHECK_THROWS_WITH(fuzzy::read_fis(dup, "dup.fis"), Catch::Contains("duplicate membership function name 'Neg.Big'"));
  // Two names with the same alias stay apart.
  std::string alias = bytes_of("names_ascii.fis");
  alias.replace(alias.find("'a*b (hot)'"), 11, "'Neg Big'");
  const fuzzy::EngineSpec a = fuzzy::read_fis(alias, "alias.fis");
  CHECK(a.inputs[0].terms[0].name == "Neg_Big");
  CHECK(a.inputs[0].terms[1].name == "Neg_Big_2");
}

TEST_CASE("fis wild: encodings are detected and names decoded to UTF-8", "[fis][wild]") {
  const fuzzy::EngineSpec u = fuzzy::read_fis(bytes_of("names_utf8.fis"), "u.fis");
  CHECK(shown_names(u)[0] == "Sıcaklık");
  CHECK(shown_names(u)[3] == "Obsługa");
  CHECK(u.notes.empty());
  const fuzzy::EngineSpec bom = fuzzy::read_fis("\xEF\xBB\xBF" + bytes_of("names_utf8.fis"), "bom.fis");
  CHECK(shown_names(bom) == shown_names(u));

  const fuzzy::EngineSpec pl = fuzzy::read_fis(bytes_of("names_cp1250.fis"), "pl.fis");
  CHECK(shown_names(pl) == std::vector<std::string>{"Obsługa", "słaba", "dobra", "Jakość", "zła", "świetna",
                                                    "Napiwek", "mały", "średni", "duży"});
  CHECK(has_note(pl, "read as windows-1250"));
  const fuzzy::EngineSpec fr = fuzzy::read_fis(bytes_of("names_cp1252.fis"), "fr.fis");
  CHECK(shown_names(fr) == std::vector<std::string>{"Qualité", "médiocre", "élevée", "Größe", "klein", "groß",
                                                    "Résultat", "faible", "moyen", "très élevé"});
  CHECK(has_note(fr, "read as windows-1252"));
  const fuzzy::EngineSpec tr = fuzzy::read_fis(bytes_of("names_cp1254.fis"), "tr.fis");
  CHECK(shown_names(tr) == std::vector<std::string>{"Sıcaklık", "Düşük", "Yüksek", "Işık", "az", "çok", "Hız",
                                                    "yavaş", "orta", "hızlı"});
  CHECK(has_note(tr, "read as windows-1254"));

  // --encoding overrides the detection: the Polish file read as Western gives ³ for ł.
  fuzzy::ReadOptions western;
  western.encoding = "cp1252";
  const fuzzy::EngineSpec forced = fuzzy::read_fis(bytes_of("names_cp1250.fis"), "pl.fis", western);
  CHECK(forced.inputs[0].display_name() == "Obs³uga");
  CHECK_FALSE(has_note(forced, "read as"));
  fuzzy::ReadOptions utf8;
  utf8.encoding = "UTF-8";
  CHECK_THROWS_WITH(fuzzy::read_fis(bytes_of("names_cp1250.fis"), "pl.fis", utf8),
                    Catch::Contains("not valid UTF-8"));
  fuzzy::ReadOptions bad;
  bad.encoding = "latin9";
  CHECK_THROWS_WITH(fuzzy::read_fis(bytes_of("names_utf8.fis"), "u.fis", bad),
                    Catch::Contains("unknown encoding 'latin9' (known: utf-8, windows-1252, windows-1250, windows-1254, windows-1251)"));
}

TEST_CASE("fis wild: decode_text's detection and tables", "[fis][wild][encoding]") {
  // Code points of the three pages' upper halves, from their definitions (Unicode's mapping files).
  CHECK(fuzzy::decode_text("\xB3\xB9\x9C\xBF", "windows-1250").text == "łąśż");
  CHECK(fuzzy::decode_text("\xE9\xDF\x80\x9C", "windows-1252").text == "éß€œ");
  CHECK(fuzzy::decode_text("\xFD\xDD\xFE\xF0", "windows-1254").text == "ıİşğ");
  CHECK(fuzzy::decode_text("\xFD\xDD\xFE\xF0", "windows-1252").text == "ýÝþð");
  CHECK_THROWS_WITH(fuzzy::decode_text("\x81", "windows-1252"), Catch::Contains("byte 0x81 has no character"));
  // Detection: valid UTF-8 stays UTF-8; else the page whose letters fit.
  CHECK(fuzzy::decode_text("Dochód", "").encoding == "utf-8");
  CHECK(fuzzy::decode_text("Doch\xF3" "d", "").encoding == "windows-1252");  // ó is the same byte in all three
  CHECK(fuzzy::decode_text("Obs\xB3uga", "").encoding == "windows-1250");
  CHECK(fuzzy::decode_text("S\xFD" "cakl\xFD" "k", "").encoding == "windows-1254");
  CHECK(fuzzy::decode_text("Gr\xF6\xDF" "e", "").encoding == "windows-1252");
  CHECK(fuzzy::decode_text("\xC0\x80", "").encoding != "utf-8");  // an overlong form is not UTF-8
  CHECK(fuzzy::canonical_encoding("CP1254") == "windows-1254");
  CHECK(fuzzy::canonical_encoding("1250") == "windows-1250");
  CHECK(fuzzy::canonical_encoding("utf8") == "utf-8");
  CHECK(fuzzy::canonical_encoding("latin1").empty());
}

TEST_CASE("fis wild: every name file computes what Octave computes for its plain twin", "[fis][wild][peers]") {
  const std::vector<double> want = octave_values("plain");
  REQUIRE(want.size() == 121);
  check_close(values(fuzzy::read_fis(bytes_of("plain.fis"), "plain.fis")), want);
  for (const char* f : name_files) {
    INFO(f);
    check_close(values(fuzzy::read_fis(bytes_of(f), f)), want);
  }
  // Octave reads the UTF-8, 1250 and 1254 files itself: the same values.
  for (const char* f : {"names_utf8", "names_cp1250", "names_cp1254"}) {
    INFO(f);
    check_close(octave_values(f), want);
  }
}

TEST_CASE("fis wild: MATLAB's leniency: section case, NumRules, R2018b keys", "[fis][wild]") {
  const std::vector<double> want = octave_values("plain");
  for (const char* f : lenient_files) {
    INFO(f);
    const fuzzy::EngineSpec s = fuzzy::read_fis(bytes_of(f), f);
    check_close(values(s), want);
  }
  const fuzzy::EngineSpec n = fuzzy::read_fis(bytes_of("numrules_mismatch.fis"), "n.fis");
  CHECK(n.rules.size() == 4);
  CHECK(has_note(n, "NumRules = 7 but [Rules] has 4 rules: read the rules present, as MATLAB does"));
  REQUIRE_FALSE(n.notes.empty());
  CHECK(n.notes[0].where.line == 7);
  // Octave's readfis reads the first NumRules rules (checked with octave-cli on plain.fis with
  // NumRules=2: 2 rules, evalfis([5 0.5]) = 30.000000000000004); --compat octave follows it.
  std::string two = bytes_of("plain.fis");
  two.replace(two.find("NumRules=4"), 10, "NumRules=2");
  fuzzy::ReadOptions octave;
  octave.compat = "octave";
  const fuzzy::EngineSpec o = fuzzy::read_fis(two, "two.fis", octave);
  CHECK(o.rules.size() == 2);
  CHECK(has_note(o, "read the first 2, as Octave does"));
  CHECK(fuzzy::Engine(o).evaluate({{"x", 5.0}, {"y", 0.5}}).at("z") == Approx(30.000000000000004).epsilon(1e-14));
  CHECK(fuzzy::read_fis(two, "two.fis").rules.size() == 4);
  std::string bad = bytes_of("r2018b_keys.fis");
  bad.replace(bad.find("DisableStructuralChecks=0"), 25, "DisableStructuralChecks=2");
  CHECK_THROWS_WITH(fuzzy::read_fis(bad, "b.fis"), Catch::Contains("DisableStructuralChecks must be 0, 1"));
}

TEST_CASE("fis wild: LF, CRLF and a byte order mark give the same results bit for bit", "[fis][wild]") {
  for (const char* f : {"plain.fis", "names_ascii.fis", "names_cp1250.fis", "degenerate_terms.fis", "mf_params.fis"}) {
    INFO(f);
    const std::string lf = bytes_of(f);
    const fuzzy::EngineSpec a = fuzzy::read_fis(lf, f);
    const fuzzy::EngineSpec b = fuzzy::read_fis(crlf(lf), f);
    CHECK(shown_names(a) == shown_names(b));
    CHECK(bitwise_equal(values(a), values(b)));
    CHECK(bitwise_equal(values(a), values(fuzzy::read_fis("\xEF\xBB\xBF" + crlf(lf), f))));
  }
}

TEST_CASE("fis wild: degenerate triangles and trapezoids as MATLAB's trimf and trapmf compute them",
          "[fis][wild]") {
  // Octave's toolkit refuses these parameters (octave.csv has an error row); MATLAB evaluates them.
  CHECK(octave_values("degenerate_terms").empty());
  const fuzzy::EngineSpec s = fuzzy::read_fis(bytes_of("degenerate_terms.fis"), "d.fis");
  const std::vector<double> got = values(s);
  const auto points = grid();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i][0], y = points[i][1];
    const double left = matlab_trimf(x, 0, 0, 5), right = matlab_trimf(x, 5, 10, 10), xp = matlab_trimf(x, 5, 5, 5);
    const double low = matlab_trapmf(y, 0, 0, 0, 0.5), high = matlab_trapmf(y, 0.5, 1, 1, 1),
                 yp = matlab_trapmf(y, 0.5, 0.5, 0.5, 0.5);
    // Sugeno, prod, wtaver: rules "3 3 -> c", "3 0 -> a", "0 3 -> b", then the plain four.
    const double w[] = {xp * yp, xp, yp, left * low, left * high, 0.5 * right * low, std::max(right, high)};
    const double z[] = {90, 10, 50, 10, 50, 50, 90};
    double num = 0, den = 0;
    for (int r = 0; r < 7; ++r) {
      num += w[r] * z[r];
      den += w[r];
    }
    INFO("x = " << x << ", y = " << y);
    CHECK(std::fabs(got[i] - num / den) <= 1e-12 * std::max(1.0, std::fabs(num / den)));
  }
  // The point triangle is 1 at its point only.
  CHECK(fuzzy::membership(s.inputs[0].terms[2].mf, 5.0) == 1.0);
  CHECK(fuzzy::membership(s.inputs[0].terms[2].mf, 5.25) == 0.0);
}

TEST_CASE("fis wild: MATLAB's parameter orders of smf, zmf, gbellmf, pimf, dsigmf, psigmf, gauss2mf",
          "[fis][wild][peers]") {
  const std::vector<double> want = octave_values("mf_params");
  REQUIRE(want.size() == 121);
  check_close(values(fuzzy::read_fis(bytes_of("mf_params.fis"), "m.fis")), want);
  // gbellmf with a non-integer slope (Octave's toolkit wants an integer): 1 / (1 + |(x - c) / a|^(2b)).
  std::string text = bytes_of("mf_params.fis");
  text.replace(text.find("[2 3 5]"), 7, "[2 2.5 5]");
  const fuzzy::EngineSpec s = fuzzy::read_fis(text, "m.fis");
  for (double x : {0.0, 3.0, 4.5, 5.0, 7.25, 10.0})
    CHECK(fuzzy::membership(s.inputs[0].terms[2].mf, x) ==
          Approx(1.0 / (1.0 + std::pow(std::fabs((x - 5.0) / 2.0), 5.0))).epsilon(1e-14));
}

TEST_CASE("fis wild: round trips through every writer keep names and results", "[fis][wild]") {
  std::vector<std::string> files(std::begin(name_files), std::end(name_files));
  for (const char* f : {"degenerate_terms.fis", "mf_params.fis", "plain.fis"}) files.emplace_back(f);
  for (const std::string& f : files) {
    INFO(f);
    const fuzzy::EngineSpec spec = fuzzy::read_fis(bytes_of(f), f);
    const std::vector<double> want = values(spec);
    const std::pair<const char*, fuzzy::EngineSpec> back[] = {
        {"fis", fuzzy::read_fis(fuzzy::write_fis(spec), "back.fis")},
        {"ini", fuzzy::read_ini(fuzzy::write_ini(spec), "back.ini")},
        {"json", fuzzy::read_json(fuzzy::write_json(spec), "back.json")},
        {"xml", fuzzy::read_xml(fuzzy::write_xml(spec), "back.xml")},
    };
    for (const auto& [format, b] : back) {
      INFO(format);
      CHECK(shown_names(b) == shown_names(spec));
      CHECK(bitwise_equal(values(b), want));
    }
    // The .ini with its rule file: the rules name the variables as written, quoted.
    const std::string rules = fuzzy::write_rules(spec, 0);
    if (f == "names_ascii.fis")
      CHECK(rules.find("if 'far left' is 'Neg.Big' and 'obstacle.pos' is 'x/y' then 'Light Level' is dim") !=
            std::string::npos);
    CHECK(fuzzy::parse_rules(rules, "back.rules", spec.inputs, spec.outputs).size() == spec.rules.size());
  }
}

TEST_CASE("rule language: quoted names", "[rules][wild]") {
  const fuzzy::EngineSpec s = fuzzy::read_fis(bytes_of("names_ascii.fis"), "names_ascii.fis");
  const auto parse = [&](const std::string& text) { return fuzzy::parse_rules(text, "q.rules", s.inputs, s.outputs); };
  const auto r = parse("if 'far left' is 'Neg.Big' and \"obstacle.pos\" is 'not' then 'Light Level' is 'very'");
  REQUIRE(r.size() == 1);
  CHECK(fuzzy::to_source(r[0], s.inputs, s.outputs) ==
        "if 'far left' is 'Neg.Big' and 'obstacle.pos' is 'not' then 'Light Level' is 'very'");
  // The identifiers stay accepted, and mean the same rule.
  const auto same = parse("if far_left is Neg_Big and obstacle_pos is not_ then Light_Level is very_");
  CHECK(fuzzy::to_source(same[0], s.inputs, s.outputs) == fuzzy::to_source(r[0], s.inputs, s.outputs));
  // Hedges stay keywords outside quotes; inside quotes a keyword is a name.
  const auto hedged = parse("if 'far left' is very 'a*b (hot)' then 'Light Level' is 'mid level'");
  CHECK(fuzzy::to_source(hedged[0], s.inputs, s.outputs) ==
        "if 'far left' is very 'a*b (hot)' then 'Light Level' is 'mid level'");
  // Errors.
  CHECK_THROWS_WITH(parse("if 'far left is 'Neg.Big' then 'Light Level' is dim"),
                    Catch::Contains("unknown input variable 'far left is '"));
  CHECK_THROWS_WITH(parse("if 'far left' is 'Neg.Big then y is dim"),
                    Catch::Contains("unterminated quoted name (no closing ' on this line)"));
  CHECK_THROWS_WITH(parse("if '' is a then y is dim"), Catch::Contains("empty quoted name"));
  CHECK_THROWS_WITH(parse("if 'far  left' is 'Neg.Big' then 'Light Level' is dim"),
                    Catch::Contains("unknown input variable 'far  left'"));
  // Table blocks take quoted names in every place.
  const auto table = parse("table 'far left' \\ 'obstacle.pos' -> 'Light Level'\n"
                           "             'x/y'  'not'\n"
                           "  'Neg.Big'  dim    'mid level'\n"
                           "  'a*b (hot)' -     'very'\n"
                           "end\n");
  REQUIRE(table.size() == 3);
  CHECK(fuzzy::to_source(table[1], s.inputs, s.outputs) ==
        "if 'far left' is 'Neg.Big' and 'obstacle.pos' is 'not' then 'Light Level' is 'mid level'");
  CHECK(fuzzy::to_source(table[2], s.inputs, s.outputs) ==
        "if 'far left' is 'a*b (hot)' and 'obstacle.pos' is 'not' then 'Light Level' is 'very'");
  // rule_name: the one quoting of every writer.
  CHECK(fuzzy::rule_name("e") == "e");
  CHECK(fuzzy::rule_name("not") == "'not'");
  CHECK(fuzzy::rule_name("far left") == "'far left'");
  CHECK(fuzzy::rule_name("it's") == "\"it's\"");
  CHECK(fuzzy::rule_name("Food-Quality") == "'Food-Quality'");
  CHECK_THROWS_WITH(fuzzy::rule_name("a'\"b"), Catch::Contains("both quotes"));
  CHECK_THROWS_WITH(fuzzy::rule_name("a\nb"), Catch::Contains("line break"));
  CHECK_THROWS(fuzzy::rule_name(""));
}

TEST_CASE("description files: quoted variable and term names", "[description][wild]") {
  // The engine of plain.fis written by hand with names as written; rules use both spellings.
  const std::string ini = std::string("[engine]\nconjunction = product\nimplication = product\n") +
                          "aggregation = unbounded_sum\nsugeno = locations\nout_of_range = error\n\n" +
                          "[input 'far left']\nrange = 0 10\nterm 'Neg.Big' = triangle -10 0 10\n" +
                          "term 'a*b (hot)' = triangle 0 10 20\n\n[input \"it's\"]\nrange = 0 1\n" +
                          "term 'x/y' = gaussian 0 0.3\nterm 'not' = gaussian 1 0.3\n\n" +
                          "[output 'Light Level']\nrange = 0 100\ndefuzzifier = weighted_average\n" +
                          "term dim = singleton 10\nterm 'mid level' = singleton 50\nterm 'very' = singleton 90\n\n" +
                          "[block]\nrule = if 'far left' is 'Neg.Big' and \"it's\" is 'x/y' then 'Light Level' is dim\n" +
                          "rule = if far_left is Neg_Big and it_s is not_ then Light_Level is mid_level\n" +
                          "rule = if 'far left' is 'a*b (hot)' and \"it's\" is 'x/y' then 'Light Level' is 'mid level' with 0.5\n" +
                          "rule = if 'far left' is 'a*b (hot)' or \"it's\" is 'not' then 'Light Level' is 'very'\n";
  const fuzzy::EngineSpec s = fuzzy::read_ini(ini, "q.ini");
  CHECK(shown_names(s) == std::vector<std::string>{"far left", "Neg.Big", "a*b (hot)", "it's", "x/y", "not",
                                                   "Light Level", "dim", "mid level", "very"});
  CHECK(s.inputs[1].name == "it_s");
  check_close(values(s), octave_values("plain"));
  CHECK_THROWS_WITH(fuzzy::read_ini("[input far left]\nrange = 0 1\nterm a = triangle 0 0.5 1\n", "u.ini"),
                    Catch::Contains("needs one variable name"));
  CHECK_THROWS_WITH(fuzzy::read_ini("[input a.b]\nrange = 0 1\nterm a = triangle 0 0.5 1\n", "u.ini"),
                    Catch::Contains("quote any other name"));
  // What INI cannot hold is refused, naming the element.
  fuzzy::EngineSpec bad = s;
  bad.inputs[0].label = "a;b";
  CHECK_THROWS_WITH(fuzzy::write_ini(bad), Catch::Contains("the name of input 'a;b'"));
  CHECK_NOTHROW(fuzzy::read_json(fuzzy::write_json(bad), "b.json"));
}
