// Conversions keep results (docs/interoperability.md, "Conversions"): every engine file of the
// tests (tests/data/engines, accepted, roundtrip and fll_names, rules/, and the peers'
// installed examples when present), written to every format B and read back, then written to its
// own format A again and read back, gives bit-identical exact-mode outputs on 64 seeded points per
// file and the same names as written (display_name(): the CSV columns of `fuzzy eval`), or B's
// writer refuses with an error that says what B cannot express.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "codecs.hpp"
#include "fuzzy/fuzzy.hpp"
#include "spec_names.hpp"

#ifdef FUZZYTRACK_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

using test::Codec;
using test::codecs;

/// The engine files under `dir` (recursively) with an extension a codec reads.
void collect(const fs::path& dir, std::vector<fs::path>& out) {
  if (!fs::is_directory(dir)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    for (const Codec& c : codecs())
      if ("." + c.name == ext) out.push_back(e.path());
  }
}

/// Outputs at 64 points drawn from a generator seeded with the file's name (inputs over their
/// ranges and 10% beyond), bit patterns compared; NaN equals NaN.
std::vector<double> outputs_at_seeded_points(const EngineSpec& spec, const std::string& seed) {
  const Engine engine(spec);
  Workspace ws = engine.make_workspace();
  std::seed_seq seq(seed.begin(), seed.end());
  std::mt19937_64 gen(seq);
  std::uniform_real_distribution<double> unit(-0.1, 1.1);
  std::vector<double> in(spec.inputs.size()), out(engine.output_count()), all;
  for (int p = 0; p < 64; ++p) {
    for (std::size_t i = 0; i < in.size(); ++i)
      in[i] = spec.inputs[i].min + (spec.inputs[i].max - spec.inputs[i].min) * unit(gen);
    engine.evaluate(in, out, ws);
    all.insert(all.end(), out.begin(), out.end());
  }
  return all;
}

using test::identifiers;
using test::shown_names;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::isnan(a[i]) && std::isnan(b[i])) && std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  return true;
}

}  // namespace

TEST_CASE("every conversion of every engine file keeps the exact results bit for bit, or refuses",
          "[roundtrip]") {
  const fs::path source = FUZZYTRACK_SOURCE_DIR, data = FUZZYTRACK_DATA_DIR;
  std::vector<fs::path> files;
  for (const char* d : {"engines", "accepted", "roundtrip", "fll_names"}) collect(data / d, files);
  collect(source / "rules", files);
  const std::size_t ours = files.size();
  collect("/usr/share/doc/fuzzylite/examples", files);
  collect("/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6", files);
  std::sort(files.begin() + static_cast<std::ptrdiff_t>(ours), files.end());
  int engines = 0, conversions = 0, refusals = 0;
  for (const fs::path& path : files) {
    if (path.string().find("/original/") != std::string::npos) continue;  // fuzzylite's pre-6.0 copies
    EngineSpec original;
    try {
      original = read_any_engine(path.string());
    } catch (const Error&) {
      continue;  // not an engine (a tuning or scenario description): nothing to convert
    }
    ++engines;
    const std::vector<double> expected = outputs_at_seeded_points(original, path.filename().string());
    const Codec* own = nullptr;
    for (const Codec& c : codecs())
      if ("." + c.name == path.extension().string()) own = &c;
    REQUIRE(own != nullptr);
    // A file its own writer cannot write (a fuzzylite .fis with a Function term) is not written
    // back either: that refusal is the writer's, not the conversion's.
    bool own_refuses = false;
    try {
      own->write(original);
    } catch (const Error&) {
      own_refuses = true;
    }
    for (const Codec& b : codecs()) {
      INFO(path.string() << " -> " << b.name << " -> " << own->name);
      std::string text;
      try {
        text = b.write(original);
      } catch (const Error& e) {
        // A refusal names the construct and the format.
        CHECK(std::string(e.what()).size() > 20);
        ++refusals;
        continue;
      }
      const EngineSpec via = b.read(text);
      CHECK(same_bits(outputs_at_seeded_points(via, path.filename().string()), expected));
      CHECK(shown_names(via) == shown_names(original));
      std::string again;
      try {
        again = own->write(via);
      } catch (const Error& e) {
        if (!own_refuses) FAIL_CHECK("the file's own format refuses what it read from " << b.name << ": " << e.what());
        ++refusals;
        continue;
      }
      const EngineSpec back = own->read(again);
      CHECK(same_bits(outputs_at_seeded_points(back, path.filename().string()), expected));
      CHECK(shown_names(back) == shown_names(original));
      ++conversions;
    }
  }
  WARN(engines << " engines, " << conversions << " round trips, " << refusals << " refusals");
  CHECK(engines >= 10);
}

TEST_CASE("a Sugeno .fis with AggMethod 'sum' keeps Octave's results through .fll and back",
          "[roundtrip]") {
  // sugeno_sum.fis: two rules conclude the same constant, merged with the sum (the toolkit's
  // reading); with max the results change (x = 5 gives 10 instead of 9).
  const fs::path data = FUZZYTRACK_DATA_DIR;
  const EngineSpec fis = read_fis_file((data / "roundtrip" / "sugeno_sum.fis").string());
  const EngineSpec back = read_fis(write_fis(read_fll(write_fll(fis), "sugeno_sum.fll")), "back.fis");
  std::ifstream csv(data / "roundtrip" / "sugeno_sum_octave.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  for (const EngineSpec* spec : {&fis, &back}) {
    const Engine engine(*spec);
    csv.clear();
    csv.seekg(0);
    std::getline(csv, line);
    while (std::getline(csv, line)) {
      std::istringstream row(line);
      double x = 0.0, y = 0.0;
      char comma = 0;
      row >> x >> comma >> y;
      const double got = engine.evaluate({{"x", x}}).at("y");
      INFO("x = " << x);
      CHECK(std::fabs(got - y) <= 1e-12 * std::max(1.0, std::fabs(y)));
      ++rows;
    }
  }
  CHECK(rows == 22);
}

TEST_CASE("names with spaces, dots, '*', '/', parentheses and non-ASCII letters survive every format",
          "[roundtrip][names]") {
  // names_written.fis (also converted by the test above): every name kept as written, through
  // every writer and back, the conversions that need identifiers (.fll, .fcl) included.
  const fs::path data = FUZZYTRACK_DATA_DIR;
  const EngineSpec fis = read_fis_file((data / "roundtrip" / "names_written.fis").string());
  const std::vector<std::string> expected = {"Light Level", "far left", "Neg.Big", "a*b/(c)", "Sıcaklık",
                                             "Düşük",       "min",      "obstacle.pos (m)", "Obsługa", "1st",
                                             "RANGE",       "low",      "high"};
  REQUIRE(shown_names(fis) == expected);
  for (const Codec& c : codecs()) {
    INFO(c.name);
    const std::string text = c.write(fis);
    const EngineSpec via = c.read(text);
    CHECK(shown_names(via) == expected);
    CHECK(via.notes.empty());
    const EngineSpec back = read_fis(write_fis(via), "back.fis");
    CHECK(shown_names(back) == expected);
    // The identifiers stay those the .fis reader gives (its aliases, accepted in rules and CSVs).
    CHECK(identifiers(via) == identifiers(fis));
  }
  // What the identifiers are in the files that need them: fuzzylite's names (Op::validName keeps
  // letters, digits, '_' and '.') and jFuzzyLogic's ID (a letter, then letters, digits and '_',
  // no keyword: "min" and "RANGE" are its keywords, "_1st" starts with '_').
  const std::string fll_text = write_fll(fis), fcl_text = write_fcl(fis);
  CHECK(fll_text.find("InputVariable: Light_Level\n") != std::string::npos);
  CHECK(fll_text.find("  term: _1st Triangle") != std::string::npos);
  CHECK(fcl_text.find("  TERM min_ := Triangle") != std::string::npos);
  CHECK(fcl_text.find("  TERM x_1st := Triangle") != std::string::npos);
  CHECK(fcl_text.find("  RANGE_: REAL;") != std::string::npos);
  CHECK(fcl_text.find("// fuzzytrack: names ") != std::string::npos);
  // Read back, each element has the identifier the .fis reader gives its name again.
  for (const EngineSpec& back : {read_fll(fll_text, "n.fll"), read_fcl(fcl_text, "n.fcl")}) {
    CHECK(identifiers(back) == identifiers(fis));
    CHECK(back.outputs[0].terms[1].name == "_1st");
    CHECK(back.inputs[1].terms[1].name == "min");
    CHECK(back.outputs[1].name == "RANGE");
    CHECK(back.outputs[1].label.empty());
    // The rules' texts, which use the file's identifiers, are dropped: explain writes the rules
    // with the names as written.
    CHECK(back.rules[0].text.empty());
  }
#ifndef FUZZYTRACK_HAVE_FUZZYLITE
  WARN("skipped: libfuzzylite not found at configure time (apt-get install libfuzzylite-dev)");
#else
  // fuzzylite 6.0 reads the written .fll with the identifiers as its names (the comment skipped).
  const std::unique_ptr<fl::Engine> peer(fl::FllImporter().fromString(write_fll(fis)));
  REQUIRE(peer->numberOfInputVariables() == 2);
  CHECK(peer->getInputVariable(0)->getName() == "Light_Level");
  CHECK(peer->getInputVariable(0)->getTerm(1)->getName() == "Neg_Big");
  CHECK(peer->getInputVariable(1)->getName() == "S_cakl_k");
  CHECK(peer->getOutputVariable(0)->getTerm(1)->getName() == "_1st");
  std::string status;
  CHECK(peer->isReady(&status));
  // and the written FCL, with its jFuzzyLogic identifiers (min_, x_1st, RANGE_).
  const std::unique_ptr<fl::Engine> fcl_peer(fl::FclImporter().fromString(write_fcl(fis)));
  REQUIRE(fcl_peer->numberOfOutputVariables() == 2);
  CHECK(fcl_peer->getInputVariable(1)->getTerm(1)->getName() == "min_");
  CHECK(fcl_peer->getOutputVariable(0)->getTerm(1)->getName() == "x_1st");
  CHECK(fcl_peer->getOutputVariable(1)->getName() == "RANGE_");
  CHECK(fcl_peer->numberOfRuleBlocks() == 1);
  CHECK(fcl_peer->getRuleBlock(0)->numberOfRules() == 4);
#endif
}

TEST_CASE("names that differ only in non-ASCII letters keep distinct identifiers through every format",
          "[roundtrip][names]") {
  // names_nonascii.fis (also converted by the first test): every name's alias is '_' before
  // numbering; each reader numbers the collisions (_, __2, __3) the same way, so a term is never
  // taken for another ("duplicate term '_'") and every format reads the rules back.
  const fs::path data = FUZZYTRACK_DATA_DIR;
  const EngineSpec fis = read_fis_file((data / "roundtrip" / "names_nonascii.fis").string());
  const std::vector<std::string> expected = {"Высота", "Низко",  "Высоко",  "Скорость", "Низко",
                                             "Высоко", "Тяга",   "Малая",   "Средняя",  "Большая"};
  REQUIRE(shown_names(fis) == expected);
  const std::vector<std::string> ids = {"_", "_", "__2", "__2", "_", "__2", "__3", "_", "__2", "__3"};
  CHECK(identifiers(fis) == ids);
  const std::vector<double> results = outputs_at_seeded_points(fis, "names_nonascii");
  for (const Codec& c : codecs()) {
    INFO(c.name);
    const EngineSpec via = c.read(c.write(fis));
    CHECK(shown_names(via) == expected);
    CHECK(identifiers(via) == ids);
    CHECK(via.notes.empty());
    CHECK(same_bits(outputs_at_seeded_points(via, "names_nonascii"), results));
    const EngineSpec back = read_fis(write_fis(via), "back.fis");
    CHECK(shown_names(back) == expected);
    CHECK(same_bits(outputs_at_seeded_points(back, "names_nonascii"), results));
  }
  // Two different names as written are never one element: a term named twice is still refused.
  std::string twice = write_ini(fis);
  const std::size_t at = twice.find("term 'Высоко'");
  REQUIRE(at != std::string::npos);
  twice.replace(at, std::string("term 'Высоко'").size(), "term 'Низко'");
  CHECK_THROWS_WITH(read_ini(twice, "twice.ini"),
                    Catch::Contains("duplicate term 'Низко'"));
}

TEST_CASE("a .fll or .fcl file edited after conversion still loads: stale names are ignored with a note",
          "[roundtrip][names]") {
  const fs::path data = FUZZYTRACK_DATA_DIR;
  const EngineSpec fis = read_fis_file((data / "roundtrip" / "names_written.fis").string());
  for (const std::string format : {"fll", "fcl"}) {
    INFO(format);
    const auto read = [&](const std::string& t) { return format == "fll" ? read_fll(t, "e.fll") : read_fcl(t, "e.fcl"); };
    const std::string text = format == "fll" ? write_fll(fis) : write_fcl(fis);
    const std::string marker = format == "fll" ? "# fuzzytrack: names" : "// fuzzytrack: names";
    const std::size_t line = text.find(marker);
    REQUIRE(line != std::string::npos);
    const std::size_t line_end = text.find('\n', line);

    // CRLF line ends read the same names.
    std::string crlf;
    for (char ch : text) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    CHECK(shown_names(read(crlf)) == shown_names(fis));

    // The comment removed: the identifiers are the names, nothing is noted.
    const EngineSpec bare = read(text.substr(0, line) + text.substr(line_end + 1));
    CHECK(bare.inputs[0].display_name() == "Light_Level");
    CHECK(bare.notes.empty());
    CHECK(bare.rules[0].text.find("Light_Level") != std::string::npos);
    CHECK(same_bits(outputs_at_seeded_points(bare, "edited"), outputs_at_seeded_points(fis, "edited")));

    // A variable renamed by hand (every use of Light_Level): its entries match nothing.
    std::string renamed = text;
    for (std::size_t p = renamed.find("Light_Level", line_end); p != std::string::npos;
         p = renamed.find("Light_Level", p))
      renamed.replace(p, 11, "brightness");
    const EngineSpec r = read(renamed);
    CHECK(r.inputs[0].display_name() == "brightness");
    CHECK(r.inputs[0].terms[1].display_name() == "Neg_Big");
    CHECK(r.inputs[1].display_name() == "Sıcaklık");  // the other names are kept
    REQUIRE(r.notes.size() == 4);  // the variable and its three terms
    CHECK(r.notes[0].message == "the fuzzytrack names line gives the name 'Light Level' to 'Light_Level', but the "
                                "file has no variable 'Light_Level': that entry is ignored");
    CHECK(r.notes[0].where.line == 2);
    CHECK(r.notes[0].where.column > 20);

    // An entry that would give a variable another variable's name, a malformed entry and a quote
    // left open: each ignored with a note, the rest applied.
    std::string clash = text;
    clash.insert(line_end, " RANGE_='Light Level' junk obstacle_pos_m_='open");
    if (format == "fll") clash.replace(clash.find("RANGE_='Light Level'"), 6, "RANGE");
    const EngineSpec c = read(clash);
    CHECK(c.inputs[0].display_name() == "Light Level");
    CHECK(c.outputs[1].display_name() == "RANGE");
    CHECK(c.notes.size() == 3);
    CHECK(test::has_note(c, "another variable is called so"));
    CHECK(test::has_note(c, "'junk' where identifier='name' is expected"));
    CHECK(test::has_note(c, "without its closing quote"));
  }
  // A name a comment line cannot hold is refused by name.
  EngineSpec both = fis;
  both.inputs[0].label = "it's \"on\"";
  CHECK_THROWS_WITH(write_fll(both),
                    Catch::Contains("cannot write .fll: the name of 'Light_Level': "
                                    "the name 'it's \"on\"' has both quotes"));
  CHECK_THROWS_WITH(write_fcl(both),
                    Catch::Contains("cannot write FCL: the name of 'Light_Level': "
                                    "the name 'it's \"on\"' has both quotes"));
}
