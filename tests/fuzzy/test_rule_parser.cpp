// Tests of fuzzy/rule_parser.hpp: the rule language, table blocks, to_string and one malformed file
// per diagnostic (tests/data/bad_rules/).
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/rule_parser.hpp"
#include "../malformed_manifest.hpp"
#include "postfix.hpp"

namespace {

using fuzzy::Connective;
using fuzzy::Hedge;
using fuzzy::InputVariable;
using fuzzy::OutputVariable;
using fuzzy::Rule;
using fuzzy::Condition;
using test::Step;

/// The paper's vocabulary: inputs e, de (NB NS Z PS PB), output kp (ZE PS PM PL). Membership
/// functions do not matter to the parser.
std::vector<InputVariable> inputs() {
  std::vector<InputVariable> v;
  for (const char* name : {"e", "de"}) {
    InputVariable in;
    in.name = name;
    in.min = -1.0;
    for (const char* term : {"NB", "NS", "Z", "PS", "PB"}) in.terms.push_back({term, fuzzy::Triangle{0, 0.5, 1}});
    v.push_back(in);
  }
  return v;
}

std::vector<OutputVariable> outputs() {
  OutputVariable kp;
  kp.name = "kp";
  for (const char* term : {"ZE", "PS", "PM", "PL"}) kp.terms.push_back({term, fuzzy::Triangle{0, 0.5, 1}});
  return {kp};
}

std::vector<Rule> parse(const std::string& text) { return fuzzy::parse_rules(text, "<test>", inputs(), outputs()); }

Rule parse_one(const std::string& text) {
  std::vector<Rule> rules = parse(text);
  REQUIRE(rules.size() == 1);
  return rules.front();
}

std::string hedges_text(const std::vector<Hedge>& hedges) {
  std::string out;
  for (Hedge h : hedges) {
    switch (h.kind()) {
      case Hedge::pow_: out += "power(" + std::to_string(h.exponent()) + ")."; break;
      case Hedge::not_: out += "not."; break;
      case Hedge::very: out += "very."; break;
      case Hedge::somewhat: out += "somewhat."; break;
      case Hedge::extremely: out += "extremely."; break;
      case Hedge::seldom: out += "seldom."; break;
      case Hedge::any: out += "any."; break;
    }
  }
  return out;
}

/// The postfix antecedent in a compact form, e.g. "e.NB de.not.PS AND".
std::string postfix(const Rule& r) {
  const auto in = inputs();
  std::string out;
  for (const test::Step& s : test::postfix(r.antecedent)) {
    if (!out.empty()) out += ' ';
    if (s.kind == Step::Kind::connective) {
      out += s.connective == Connective::and_ ? "AND" : "OR";
      continue;
    }
    const fuzzy::Proposition& p = s.proposition;
    out += in.at(p.variable).name + "." + hedges_text(p.hedges);
    if (p.term == fuzzy::no_term)
      out.pop_back();  // "e.any"
    else
      out += in.at(p.variable).terms.at(p.term).name;
  }
  return out;
}

/// The consequent in a compact form, e.g. "kp.very.PM".
std::string conclusions(const Rule& r) {
  const auto out_vars = outputs();
  std::string out;
  for (const fuzzy::Conclusion& c : r.consequent) {
    if (!out.empty()) out += ' ';
    out += out_vars.at(c.variable).name + "." + hedges_text(c.hedges) + out_vars.at(c.variable).terms.at(c.term).name;
  }
  return out;
}

bool same_rule(const Rule& a, const Rule& b) {
  return postfix(a) == postfix(b) && conclusions(a) == conclusions(b) && a.weight == b.weight;
}

const char* const kp_table =
    "# K_P, paper Table 1\n"
    "table e \\ de -> kp\n"
    "        NB  NS  Z   PS  PB\n"
    "  NB    ZE  PS  PS  PS  ZE\n"
    "  NS    PS  PS  PM  PS  PS\n"
    "  Z     PM  PS  PM  PM  PM\n"
    "  PS    PM  PM  PM  PS  PL\n"
    "  PB    PL  PM  PM  PS  PL\n"
    "end\n";

// Output term indices of kp_table, [row e][column de].
const int kp_cells[5][5] = {{0, 1, 1, 1, 0}, {1, 1, 2, 1, 1}, {2, 1, 2, 2, 2}, {2, 2, 2, 1, 3}, {3, 2, 2, 1, 3}};

}  // namespace

TEST_CASE("a simple rule", "[fuzzy][parser]") {
  const Rule r = parse_one("if e is NB and de is not Z then kp is PM with 0.8");
  CHECK(postfix(r) == "e.NB de.not.Z AND");
  CHECK(conclusions(r) == "kp.PM");
  CHECK(r.weight == 0.8);
  CHECK(r.text == "if e is NB and de is not Z then kp is PM with 0.8");
  CHECK(r.where.file == "<test>");
  CHECK(r.where.line == 1);
  CHECK(r.where.column == 1);
  CHECK(r.where.line_text == r.text);
}

TEST_CASE("'and' binds tighter than 'or'", "[fuzzy][parser]") {
  CHECK(postfix(parse_one("if e is NB or e is NS and de is Z then kp is PM")) == "e.NB e.NS de.Z AND OR");
  CHECK(postfix(parse_one("if e is NB and e is NS or de is Z then kp is PM")) == "e.NB e.NS AND de.Z OR");
  CHECK(postfix(parse_one("if e is NB or e is NS or de is Z then kp is PM")) == "e.NB e.NS OR de.Z OR");
  CHECK(postfix(parse_one("if e is NB and e is NS and de is Z then kp is PM")) == "e.NB e.NS AND de.Z AND");
  CHECK(postfix(parse_one("if e is NB and e is NS or de is Z and de is PS then kp is PM")) ==
        "e.NB e.NS AND de.Z de.PS AND OR");
}

TEST_CASE("parentheses group", "[fuzzy][parser]") {
  CHECK(postfix(parse_one("if e is NB and (de is not PS or de is very Z) then kp is PM")) ==
        "e.NB de.not.PS de.very.Z OR AND");
  CHECK(postfix(parse_one("if (e is NB or e is NS) and de is Z then kp is PM")) == "e.NB e.NS OR de.Z AND");
  CHECK(postfix(parse_one("if e is NB and (e is NS and de is Z) then kp is PM")) == "e.NB e.NS de.Z AND AND");
  CHECK(postfix(parse_one("if ((e is NB)) then kp is PM")) == "e.NB");
  CHECK(postfix(parse_one("if (e is NB or (e is NS and (de is Z or de is PS))) then kp is PM")) ==
        "e.NB e.NS de.Z de.PS OR AND OR");
}

TEST_CASE("hedges are kept in the order written", "[fuzzy][parser]") {
  CHECK(postfix(parse_one("if e is not very PS then kp is PM")) == "e.not.very.PS");
  CHECK(postfix(parse_one("if e is very not PS then kp is PM")) == "e.very.not.PS");
  CHECK(postfix(parse_one("if e is somewhat extremely seldom NB then kp is PM")) == "e.somewhat.extremely.seldom.NB");
  CHECK(conclusions(parse_one("if e is NB then kp is very PM and kp is not somewhat ZE")) ==
        "kp.very.PM kp.not.somewhat.ZE");

  const Rule any = parse_one("if e is any and de is not any then kp is PM");
  CHECK(postfix(any) == "e.any de.not.any AND");
  CHECK(test::postfix(any.antecedent)[0].proposition.term == fuzzy::no_term);
  CHECK(test::postfix(any.antecedent)[0].proposition.hedges == std::vector<Hedge>{Hedge::any});
  CHECK(test::postfix(any.antecedent)[1].proposition.hedges == std::vector<Hedge>{Hedge::not_, Hedge::any});
}

TEST_CASE("keywords are case-insensitive, names case-sensitive", "[fuzzy][parser]") {
  const Rule r = parse_one("IF e IS Not PS AND de Is Z Or e is NB THEN kp is VERY PM WITH 0.5");
  CHECK(postfix(r) == "e.not.PS de.Z AND e.NB OR");
  CHECK(conclusions(r) == "kp.very.PM");
  CHECK(r.weight == 0.5);
  CHECK_THROWS_WITH(parse("if E is NB then kp is PM"), Catch::Contains("unknown input variable 'E'"));
  CHECK_THROWS_WITH(parse("if e is nb then kp is PM"), Catch::Contains("unknown term 'nb' of input 'e' (did you mean 'NB'?)"));
}

TEST_CASE("weights", "[fuzzy][parser]") {
  CHECK(parse_one("if e is NB then kp is PM").weight == 1.0);
  CHECK(parse_one("if e is NB then kp is PM with 0").weight == 0.0);
  CHECK(parse_one("if e is NB then kp is PM with 1").weight == 1.0);
  CHECK(parse_one("if e is NB then kp is PM with .25").weight == 0.25);
  CHECK(parse_one("if e is NB then kp is PM with +0.5").weight == 0.5);
  CHECK(parse_one("if e is NB then kp is PM with 5e-1").weight == 0.5);
  CHECK(parse_one("if e is NB then kp is PM with 2.5E-2").weight == 0.025);
  CHECK(parse_one("if e is NB then kp is PM with 0.30000000000000004").weight == 0.1 + 0.2);
  CHECK_THROWS_WITH(parse("if e is NB then kp is PM with 1.0000001"), Catch::Contains("outside [0, 1]"));
  CHECK_THROWS_WITH(parse("if e is NB then kp is PM with 1e999"), Catch::Contains("outside [0, 1]"));
  CHECK_THROWS_WITH(parse("if e is NB then kp is PM with ++1"), Catch::Contains("unexpected character '+'"));
  CHECK_THROWS_WITH(parse("if e is NB then kp is PM with 0.5.5"), Catch::Contains("must be a number"));
  CHECK_THROWS_WITH(parse("if e is NB then kp is PM with nan"), Catch::Contains("must be a number"));
  CHECK_THROWS_WITH(parse("if e is NB then kp is PM with"), Catch::Contains("must be a number"));
}

TEST_CASE("comments and blank lines", "[fuzzy][parser]") {
  const std::vector<Rule> rules = parse(
      "# a comment\n"
      "// another one\n"
      "\n"
      "   \t\n"
      "if e is NB then kp is PM   # trailing comment\n"
      "if e is Z then kp is ZE// trailing comment\r\n"
      "# if e is PB then kp is PL\n");
  REQUIRE(rules.size() == 2);
  CHECK(rules[0].text == "if e is NB then kp is PM");
  CHECK(rules[0].where.line == 5);
  CHECK(rules[1].text == "if e is Z then kp is ZE");
  CHECK(rules[1].where.line == 6);
  CHECK(rules[1].where.line_text == "if e is Z then kp is ZE// trailing comment");
}

TEST_CASE("an empty file or one with only comments gives no rules", "[fuzzy][parser]") {
  CHECK(parse("").empty());
  CHECK(parse("\n\n").empty());
  CHECK(parse("# nothing\n// here\n").empty());
  CHECK(parse("\xEF\xBB\xBF# a UTF-8 byte order mark is skipped\n").empty());
}

TEST_CASE("a rule continues on the next line when the line ends inside it", "[fuzzy][parser]") {
  const std::vector<Rule> rules = parse(
      "if e is NB and\n"
      "   de is Z      # a comment in between\n"
      "   then kp is PM and\n"
      "        kp is\n"
      "        very ZE with\n"
      "        0.5\n"
      "if (e is PS or\n"
      "\n"
      "    de is PB) then kp is PL\n");
  REQUIRE(rules.size() == 2);
  CHECK(postfix(rules[0]) == "e.NB de.Z AND");
  CHECK(conclusions(rules[0]) == "kp.PM kp.very.ZE");
  CHECK(rules[0].weight == 0.5);
  CHECK(rules[0].where.line == 1);
  CHECK(rules[0].text == "if e is NB and de is Z then kp is PM and kp is very ZE with 0.5");
  CHECK(postfix(rules[1]) == "e.PS de.PB OR");
  CHECK(rules[1].where.line == 7);
  CHECK(rules[1].text == "if (e is PS or de is PB) then kp is PL");
}

TEST_CASE("rule positions point at the 'if'", "[fuzzy][parser]") {
  const std::vector<Rule> rules = parse("  if e is NB then kp is PM\n\n\tif e is Z then kp is ZE\n");
  REQUIRE(rules.size() == 2);
  CHECK(rules[0].where.line == 1);
  CHECK(rules[0].where.column == 3);
  CHECK(rules[1].where.line == 3);
  CHECK(rules[1].where.column == 2);
  CHECK(rules[1].where.line_text == "\tif e is Z then kp is ZE");
}

TEST_CASE("a table block gives one rule per cell, row by row", "[fuzzy][parser][table]") {
  const std::vector<Rule> rules = parse(kp_table);
  REQUIRE(rules.size() == 25);
  for (std::size_t r = 0; r < 5; ++r) {
    for (std::size_t c = 0; c < 5; ++c) {
      const Rule& rule = rules[5 * r + c];
      INFO("row " << r << " column " << c);
      REQUIRE(test::postfix(rule.antecedent).size() == 3);
      CHECK(test::postfix(rule.antecedent)[0].kind == Step::Kind::proposition);
      CHECK(test::postfix(rule.antecedent)[0].proposition.variable == 0);  // e
      CHECK(test::postfix(rule.antecedent)[0].proposition.term == r);
      CHECK(test::postfix(rule.antecedent)[0].proposition.hedges.empty());
      CHECK(test::postfix(rule.antecedent)[1].proposition.variable == 1);  // de
      CHECK(test::postfix(rule.antecedent)[1].proposition.term == c);
      CHECK(test::postfix(rule.antecedent)[2].kind == Step::Kind::connective);
      CHECK(test::postfix(rule.antecedent)[2].connective == Connective::and_);
      REQUIRE(rule.consequent.size() == 1);
      CHECK(rule.consequent[0].variable == 0);
      CHECK(rule.consequent[0].term == static_cast<std::size_t>(kp_cells[r][c]));
      CHECK(rule.weight == 1.0);
      CHECK(rule.where.line == static_cast<int>(r) + 4);
      CHECK(rule.where.column == static_cast<int>(9 + 4 * c));
    }
  }
  CHECK(rules[7].text == "if e is NS and de is Z then kp is PM");
  CHECK(rules[7].where.line_text == "  NS    PS  PS  PM  PS  PS");
  CHECK(rules[24].text == "if e is PB and de is PB then kp is PL");
}

TEST_CASE("a table header naming the variables the other way round is the transposed table",
          "[fuzzy][parser][table]") {
  std::string transposed = kp_table;
  transposed.replace(transposed.find("e \\ de"), 6, "de \\ e");
  const std::vector<Rule> normal = parse(kp_table);
  const std::vector<Rule> swapped = parse(transposed);
  REQUIRE(swapped.size() == 25);
  for (std::size_t r = 0; r < 5; ++r) {
    for (std::size_t c = 0; c < 5; ++c) {
      const Rule& rule = swapped[5 * r + c];
      CHECK(test::postfix(rule.antecedent)[0].proposition.variable == 1);  // de is the row variable now
      CHECK(test::postfix(rule.antecedent)[0].proposition.term == r);
      CHECK(test::postfix(rule.antecedent)[1].proposition.variable == 0);
      CHECK(test::postfix(rule.antecedent)[1].proposition.term == c);
      // Same cell, read with the variables exchanged: "if de is r and e is c" = cell (r, c).
      CHECK(rule.consequent[0].term == normal[5 * r + c].consequent[0].term);
    }
  }
  CHECK(swapped[1].text == "if de is NB and e is NS then kp is PS");

  // Writing the transposed table with the header "de \ e" gives the same rules as the original.
  const std::vector<Rule> back = parse(
      "table de \\ e -> kp\n"
      "      NB NS Z  PS PB\n"
      "  NB  ZE PS PM PM PL\n"
      "  NS  PS PS PS PM PM\n"
      "  Z   PS PM PM PM PM\n"
      "  PS  PS PS PM PS PS\n"
      "  PB  ZE PS PM PL PL\n"
      "end\n");
  REQUIRE(back.size() == 25);
  for (std::size_t r = 0; r < 5; ++r) {
    for (std::size_t c = 0; c < 5; ++c) {
      const Rule& a = normal[5 * r + c];  // if e is r and de is c
      const Rule& b = back[5 * c + r];    // if de is c and e is r
      CHECK(test::postfix(a.antecedent)[0].proposition.term == test::postfix(b.antecedent)[1].proposition.term);
      CHECK(test::postfix(a.antecedent)[1].proposition.term == test::postfix(b.antecedent)[0].proposition.term);
      CHECK(a.consequent[0].term == b.consequent[0].term);
    }
  }
}

TEST_CASE("table blocks: '-' cells, partial tables, weights, comments, column order", "[fuzzy][parser][table]") {
  const std::vector<Rule> rules = parse(
      "if e is NB then kp is PM\n"
      "TABLE e \\ de -> kp WITH 0.5   # weight for every cell\n"
      "\n"
      "       PB  Z        # columns in any order, not all of them\n"
      "  # a comment line inside the table\n"
      "  Z    PL  -\n"
      "  NB   -   ZE\n"
      "End\n"
      "if e is Z then kp is ZE\n");
  REQUIRE(rules.size() == 4);
  CHECK(rules[0].text == "if e is NB then kp is PM");
  CHECK(rules[1].text == "if e is Z and de is PB then kp is PL with 0.5");
  CHECK(rules[1].weight == 0.5);
  CHECK(rules[1].where.line == 6);
  CHECK(rules[1].where.column == 8);
  CHECK(rules[2].text == "if e is NB and de is Z then kp is ZE with 0.5");
  CHECK(rules[2].where.column == 12);
  CHECK(rules[3].text == "if e is Z then kp is ZE");

  // A table with a header and no rows gives no rules.
  CHECK(parse("table e \\ de -> kp\n NB NS\nend").empty());
}

TEST_CASE("the shipped K_P rule file parses to the paper's table", "[fuzzy][parser][table]") {
  const std::vector<Rule> rules =
      fuzzy::read_rules(FUZZYTRACK_SOURCE_DIR "/rules/paper/kp.rules", inputs(), outputs());
  REQUIRE(rules.size() == 25);
  for (std::size_t i = 0; i < 25; ++i) CHECK(rules[i].consequent[0].term == static_cast<std::size_t>(kp_cells[i / 5][i % 5]));
  CHECK(rules[0].where.file == FUZZYTRACK_SOURCE_DIR "/rules/paper/kp.rules");
}

TEST_CASE("to_string writes a rule back in the language", "[fuzzy][parser][to_string]") {
  const auto in = inputs();
  const auto out = outputs();
  const char* const texts[] = {
      "if e is NB then kp is PM",
      "if e is NB and de is not Z then kp is PM with 0.8",
      "if e is NB or e is NS and de is Z then kp is PM",
      "if (e is NB or e is NS) and de is Z then kp is PM",
      "if e is NB and (e is NS and de is Z) then kp is PM",
      "if e is NB or (e is NS or de is Z) then kp is PM",
      "if (e is NB or e is NS) and (de is Z or de is PS) then kp is very PM and kp is not somewhat ZE",
      "if e is any and de is not any then kp is PL with 0.30000000000000004",
      "if e is extremely seldom PB then kp is PL with 1e-05",
      "if e is NB and (de is NB or de is NS and (e is Z or de is PB)) then kp is ZE with 0",
  };
  for (const char* text : texts) {
    INFO(text);
    const Rule r = parse_one(text);
    CHECK(fuzzy::to_string(r, in, out) == text);
    CHECK(same_rule(parse_one(fuzzy::to_string(r, in, out)), r));
  }
  // Redundant parentheses and keyword case are normalised.
  CHECK(fuzzy::to_string(parse_one("IF ((e is NB) AND (de is Z)) THEN kp IS PM WITH 1.0"), in, out) ==
        "if e is NB and de is Z then kp is PM");
  // Every rule of a table round-trips.
  for (const Rule& r : parse(kp_table)) {
    CHECK(fuzzy::to_string(r, in, out) == r.text);
    CHECK(same_rule(parse_one(fuzzy::to_string(r, in, out)), r));
  }
}

TEST_CASE("to_string of rules built in code", "[fuzzy][parser][to_string]") {
  const auto in = inputs();
  const auto out = outputs();
  Rule r;
  // a or (b and c), c and (a or b), (a and b) or (a and b)
  r.antecedent = Condition::is(0, 0) || (Condition::is(1, 1) && Condition::is(1, 2));
  r.consequent = {{0, 3}};
  CHECK(fuzzy::to_string(r, in, out) == "if e is NB or de is NS and de is Z then kp is PL");
  r.antecedent = Condition::is(1, 2) && (Condition::is(0, 0) || Condition::is(1, 1));
  CHECK(fuzzy::to_string(r, in, out) == "if de is Z and (e is NB or de is NS) then kp is PL");
  CHECK(same_rule(parse_one(fuzzy::to_string(r, in, out)), r));
  r.weight = 0.1;
  r.antecedent = Condition::is(0, fuzzy::no_term, {Hedge::any});
  CHECK(fuzzy::to_string(r, in, out) == "if e is any then kp is PL with 0.1");

  // What cannot be written is an error, not a crash. (A malformed antecedent cannot be built.)
  r.antecedent = Condition::is(7, 0);
  CHECK_THROWS_AS(fuzzy::to_string(r, in, out), fuzzy::Error);
  r.antecedent = Condition::is(0, 9);
  CHECK_THROWS_AS(fuzzy::to_string(r, in, out), fuzzy::Error);
  r.antecedent = Condition::is(0, 0);
  r.consequent = {{0, 9}};
  CHECK_THROWS_AS(fuzzy::to_string(r, in, out), fuzzy::Error);
  r.consequent = {};
  CHECK_THROWS_AS(fuzzy::to_string(r, in, out), fuzzy::Error);
}

TEST_CASE("read_rules reports a file it cannot read", "[fuzzy][parser]") {
  const std::string missing = FUZZYTRACK_DATA_DIR "/bad_rules/does_not_exist.rules";
  CHECK_THROWS_WITH(fuzzy::read_rules(missing, inputs(), outputs()),
                    Catch::Contains("cannot read rule file '" + missing + "': no such file"));
  CHECK_THROWS_WITH(fuzzy::read_rules(FUZZYTRACK_DATA_DIR, inputs(), outputs()),
                    Catch::Contains("cannot read rule file") && Catch::Contains("': it is a directory"));
}

TEST_CASE("one malformed file per diagnostic, with its line and column", "[fuzzy][parser][diagnostics]") {
  struct Case {
    const char* file;
    int line;
    int column;
    const char* message;  // a substring of the message
  };
  const Case cases[] = {
      {"unknown_input.rules", 3, 16, "unknown input variable 'dE' (did you mean 'de'?)"},
      {"output_in_antecedent.rules", 1, 10, "unknown term 'PX' of output 'kp'"},
      {"unknown_output.rules", 1, 17, "unknown output variable 'k' (did you mean 'kp'?)"},
      {"input_in_conclusion.rules", 1, 17, "input variable 'de' used in a conclusion"},
      {"unknown_term.rules", 2, 9, "unknown term 'PX' of input 'e' (did you mean 'PS'?)"},
      {"unknown_output_term.rules", 1, 36, "unknown term 'PX' of output 'kp' (did you mean 'PS'?)"},
      {"unknown_term_far.rules", 1, 23, "unknown term 'Medium' of output 'kp' (known: ZE, PS, PM, PL)"},
      {"missing_is.rules", 1, 6, "missing 'is' after 'e'"},
      {"missing_then.rules", 2, 4, "missing 'then'"},
      {"missing_then_eof.rules", 2, 11, "missing 'then'"},
      {"missing_term.rules", 1, 14, "missing term after 'very'"},
      {"missing_term_eol.rules", 1, 22, "missing term after 'is'"},
      {"missing_conclusion.rules", 1, 16, "expected a conclusion"},
      {"missing_condition.rules", 1, 4, "expected a condition"},
      {"unbalanced_open.rules", 2, 5, "unbalanced parentheses: missing ')'"},
      {"unbalanced_close.rules", 1, 22, "unbalanced parentheses: ')' without a matching '('"},
      {"weight_not_number.rules", 1, 31, "weight must be a number in [0, 1], found 'high'"},
      {"weight_malformed.rules", 1, 31, "weight must be a number in [0, 1], found '0.5x'"},
      {"weight_range.rules", 1, 31, "weight 1.5 is outside [0, 1]"},
      {"weight_negative.rules", 1, 31, "weight -0.25 is outside [0, 1]"},
      {"trailing_garbage.rules", 1, 26, "unexpected 'PS' after the conclusion"},
      {"trailing_after_weight.rules", 1, 35, "unexpected '0.3' after the weight"},
      {"or_in_conclusion.rules", 1, 26, "conclusions are joined with 'and', not 'or'"},
      {"any_in_conclusion.rules", 1, 23, "'any' cannot be used in a conclusion"},
      {"two_rules_one_line.rules", 1, 26, "unexpected 'if' after the conclusion"},
      {"continuation_after_conclusion.rules", 2, 3, "a rule continues on the next line only when"},
      {"unexpected_character.rules", 1, 6, "unexpected character '='"},
      {"non_ascii.rules", 2, 24, "unexpected character '\xD0\x9C' (U+041C)"},
      {"not_a_rule.rules", 2, 1, "a rule starts with 'if'"},
      {"table_cells_missing.rules", 4, 23, "table row 'NS' has 4 cells but the header has 5 columns"},
      {"table_cells_extra.rules", 3, 29, "table row 'NB' has more cells than the header's 5 columns"},
      {"table_row_term.rules", 4, 3, "unknown term 'PX' of input 'e' (did you mean 'PS'?)"},
      {"table_column_term.rules", 2, 17, "unknown term 'ZZ' of input 'de' (did you mean 'Z'?)"},
      {"table_cell_term.rules", 3, 17, "unknown term 'PB' of output 'kp' (did you mean 'PS'?)"},
      {"table_cell_invalid.rules", 3, 17, "expected a term of 'kp' or '-' in a table cell, found '0.5'"},
      {"table_duplicate_row.rules", 5, 3, "duplicate row 'NB' in the table (first at line 3)"},
      {"table_duplicate_column.rules", 2, 21, "duplicate column 'NS' in the table's header row (first at column 13)"},
      {"table_no_end.rules", 1, 1, "table without 'end'"},
      {"table_no_end_before_rule.rules", 4, 1, "missing 'end' of the table started at line 1"},
      {"end_without_table.rules", 2, 1, "'end' without 'table'"},
      {"table_same_variables.rules", 1, 11, "a table's row and column variables are the same ('e')"},
      {"table_output_not_output.rules", 1, 17, "input variable 'e' used as a table's output"},
      {"table_unknown_output.rules", 1, 17, "unknown output variable 'ki' (did you mean 'kp'?)"},
      {"table_unknown_row_variable.rules", 1, 7, "unknown input variable 'E' (did you mean 'e'?)"},
      {"table_missing_backslash.rules", 1, 9, "expected '\\' between the row and column variables"},
      {"table_missing_arrow.rules", 1, 14, "expected '->'"},
      {"table_trailing_garbage.rules", 4, 5, "unexpected 'now' after 'end'"},
      {"table_weight_range.rules", 1, 25, "weight 2 is outside [0, 1]"},
  };
  for (const Case& c : cases) {
    const std::string path = std::string(FUZZYTRACK_DATA_DIR "/bad_rules/") + c.file;
    INFO(path);
    try {
      fuzzy::read_rules(path, inputs(), outputs());
      FAIL("no error");
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      CHECK_THAT(e.message(), Catch::Contains(c.message));
      REQUIRE(e.location().has_value());
      const fuzzy::SourceLocation& where = *e.location();
      CHECK(where.file == path);
      CHECK(where.line == c.line);
      CHECK(where.column == c.column);
      CHECK_FALSE(where.line_text.empty());
      // what(): "path:line:col: error: message", the line indented by 4, the caret under the column.
      const std::string what = e.what();
      const std::string head = path + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": error: ";
      CHECK(what.rfind(head, 0) == 0);
      CHECK_THAT(what, Catch::Contains("\n    " + where.line_text + "\n"));
      const std::string caret_line = what.substr(what.rfind('\n') + 1);
      CHECK(caret_line.back() == '^');
      CHECK(caret_line.find_first_not_of(" \t") == caret_line.size() - 1);
    }
  }
}

TEST_CASE("a diagnostic prints like a compiler's", "[fuzzy][parser][diagnostics]") {
  try {
    parse("# rules\nif e is NB and de is PX then kp is PS\n");
    FAIL("no error");
  } catch (const fuzzy::Error& e) {
    CHECK(std::string(e.what()) ==
          "<test>:2:22: error: unknown term 'PX' of input 'de' (did you mean 'PS'?)\n"
          "    if e is NB and de is PX then kp is PS\n"
          "                         ^");
  }
}

TEST_CASE("deep nesting is an error, not a stack overflow", "[fuzzy][parser][diagnostics]") {
  const std::string deep = "if " + std::string(100000, '(') + "e is NB" + std::string(100000, ')') + " then kp is PM";
  CHECK_THROWS_WITH(parse(deep), Catch::Contains("nested too deeply"));
  const std::string ok = "if " + std::string(50, '(') + "e is NB" + std::string(50, ')') + " then kp is PM";
  CHECK(postfix(parse_one(ok)) == "e.NB");
}

TEST_CASE("random and mutated input throws nothing but fuzzy::Error", "[fuzzy][parser][fuzz]") {
  const std::string seed_text = std::string(kp_table) +
                                "if e is NB and (de is not PS or de is very Z) then kp is PM and kp is ZE with 0.8\n"
                                "if e is any or\n de is Z then kp is PL // c\n";
  const std::string alphabet = "ifthenandorisnotveryanywithtableendNBNSZPSPBZEPMPLkpede()\\->#/.0123456789 \t\n\r\x01\xD0\x9C";
  std::mt19937 rng(12345);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  std::size_t parsed = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string text = seed_text;
    const std::size_t edits = 1 + pick(6);
    for (std::size_t k = 0; k < edits && !text.empty(); ++k) {
      const std::size_t at = pick(text.size());
      switch (pick(4)) {
        case 0: text.erase(at, 1 + pick(8)); break;
        case 1: text.insert(at, 1, alphabet[pick(alphabet.size())]); break;
        case 2: text[at] = static_cast<char>(pick(256)); break;
        default: text.insert(at, text.substr(pick(text.size()), pick(20))); break;
      }
    }
    if (iteration % 3 == 0) {  // pure noise from the alphabet
      text.clear();
      for (std::size_t k = pick(200); k > 0; --k) text += alphabet[pick(alphabet.size())];
    }
    try {
      const std::vector<Rule> rules = parse(text);
      for (const Rule& r : rules) CHECK(same_rule(parse_one(fuzzy::to_string(r, inputs(), outputs())), r));
      ++parsed;
    } catch (const fuzzy::Error& e) {
      REQUIRE(e.location().has_value());
      CHECK(e.location()->line >= 1);
      CHECK(e.location()->column >= 1);
    }
  }
  CHECK(parsed > 0);
}

TEST_CASE("every malformed rule file of the corpus gives its located error", "[fuzzy][parser][malformed]") {
  const std::vector<malformed::Row> rows = malformed::rows("rules");
  CHECK(rows.size() >= 60);
  for (const malformed::Row& row : rows) {
    const std::string path = FUZZYTRACK_DATA_DIR "/" + row.input;
    INFO(path);
    try {
      fuzzy::read_rules(path, inputs(), outputs());
      FAIL("no error");
    } catch (const fuzzy::Error& e) {
      INFO(e.what());
      CHECK_THAT(e.message(), Catch::Contains(row.message));
      REQUIRE(e.location().has_value());
      CHECK(e.location()->file == FUZZYTRACK_DATA_DIR "/" + row.reported);
      CHECK(e.location()->line == row.line);
      CHECK(e.location()->column == row.column);
    }
  }
}

TEST_CASE("CRLF line ends and a UTF-8 byte order mark give the same rules as LF", "[fuzzy][parser]") {
  const std::string lf = std::string(kp_table) + "if e is NB and (de is not PS or de is very Z) then kp is PM with 0.8\n";
  std::string crlf;
  for (const char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::vector<Rule> a = parse(lf);
  for (const std::string& text : {crlf, "\xEF\xBB\xBF" + lf, "\xEF\xBB\xBF" + crlf}) {
    const std::vector<Rule> b = parse(text);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      CHECK(same_rule(a[i], b[i]));
      CHECK(a[i].where.line == b[i].where.line);
      CHECK(a[i].where.column == b[i].where.column);
      CHECK(a[i].text == b[i].text);
    }
  }
}

TEST_CASE("rules built as condition trees equal the parsed rules", "[fuzzy][parser][condition]") {
  // e, de: NB NS Z PS PB (0..4); kp: ZE PS PM PL (0..3).
  const Rule r = parse_one("if e is NB and (de is not PS or de is very Z) then kp is PM");
  const Condition built =
      Condition::is(0, 0) && (Condition::is(1, 3, {Hedge::not_}) || Condition::is(1, 2, {Hedge::very}));
  CHECK(r.antecedent == built);
  CHECK(r.antecedent == Condition::and_(Condition::is(0, 0), Condition::or_(Condition::is(1, 3, {Hedge::not_}),
                                                                            Condition::is(1, 2, {Hedge::very}))));
  // Other grouping, other hedge, other term: not equal.
  CHECK_FALSE(r.antecedent == ((Condition::is(0, 0) && Condition::is(1, 3, {Hedge::not_})) ||
                               Condition::is(1, 2, {Hedge::very})));
  CHECK_FALSE(r.antecedent == (Condition::is(0, 0) && (Condition::is(1, 3) || Condition::is(1, 2, {Hedge::very}))));
  CHECK_FALSE(r.antecedent == (Condition::is(0, 1) && (Condition::is(1, 3, {Hedge::not_}) ||
                                                       Condition::is(1, 2, {Hedge::very}))));
  // "and" is left-associative: a and b and c is (a and b) and c.
  CHECK(parse_one("if e is NB and de is Z and e is PS then kp is ZE").antecedent ==
        ((Condition::is(0, 0) && Condition::is(1, 2)) && Condition::is(0, 3)));
  CHECK(r.antecedent.size() == 3);
  CHECK(r.antecedent.uses(fuzzy::Connective::or_));
  CHECK_FALSE(Condition::is(0, 0).uses(fuzzy::Connective::and_));
  // A whole rule compares field by field.
  Rule same = r;
  CHECK(same == r);
  same.consequent[0].term = 3;
  CHECK_FALSE(same == r);
}

TEST_CASE("a rule text placed in a file reports the file's positions", "[fuzzy][parser][placement]") {
  const auto in = inputs();
  const auto out = outputs();
  fuzzy::RulePlacement at;
  at.start = fuzzy::SourceLocation{"engine.ini", 12, 8, "rule = if (e is NB then kp is PM"};
  try {
    (void)fuzzy::parse_rules("if (e is NB then kp is PM", at, in, out);
    FAIL("expected an error");
  } catch (const fuzzy::Error& e) {
    REQUIRE(e.location().has_value());
    CHECK(e.location()->file == "engine.ini");
    CHECK(e.location()->line == 12);
    CHECK(e.location()->column == 8 + 12);  // 'then' is the 13th character of the text
    CHECK(e.location()->line_text == "rule = if (e is NB then kp is PM");
    CHECK(e.message() == "unbalanced parentheses: missing ')' before 'then' to close the '(' at line 12, column 11");
  }
}

TEST_CASE("a chain of 100000 conditions stays a flat node: parsed, written and compared without deep recursion",
          "[fuzzy][parser][condition]") {
  // As a binary tree this chain would be 100000 levels deep (its destructor and printer overflow
  // the stack); joined left to right it is one node of 100000 operands.
  const auto in = inputs();
  const auto out = outputs();
  std::string text = "if e is NB";
  for (int i = 1; i < 100000; ++i) text += " and de is Z";
  text += " then kp is PM\n";
  const std::vector<Rule> rules = fuzzy::parse_rules(text, "chain.rules", in, out);
  REQUIRE(rules.size() == 1);
  const Condition& c = rules[0].antecedent;
  CHECK(c.size() == 100000);
  CHECK(c.operands().size() == 100000);
  CHECK(fuzzy::to_string(rules[0], in, out) == text.substr(0, text.size() - 1));
  Condition built = Condition::is(0, 0);
  for (int i = 1; i < 100000; ++i) built = std::move(built) && Condition::is(1, 2);
  CHECK(c == built);
}
