// Names in .fll files as fuzzylite 6.0 reads them (docs/formats.md, "Names as written"): letters,
// digits, '_' and '.' (fl::Op::validName), so "obstacle.pos" and "2nd.zone" are names there.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"
#include "spec_names.hpp"

#ifdef FUZZYTRACK_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace {

const std::string names_dir = std::string(FUZZYTRACK_DATA_DIR) + "/fll_names/";

}  // namespace

TEST_CASE("a .fll name with dots or a leading digit reads as fuzzylite reads it", "[fll][names]") {
  const std::string text = fuzzy::read_text_file(names_dir + "dotted_names.fll", "test file");
  const fuzzy::EngineSpec spec = fuzzy::read_fll(text, "dotted_names.fll");
  CHECK(test::shown_names(spec) == std::vector<std::string>{"obstacle.pos", "Neg.Big", "2nd.zone", "speed",
                                                            "low", "high", "turn.rate", "left.hard", "ahead",
                                                            "right.soft"});
  // Known in the rule language by fis_name_alias's identifiers, as a .fis name is.
  CHECK(test::identifiers(spec) == std::vector<std::string>{"obstacle_pos", "Neg_Big", "_2nd_zone", "speed",
                                                            "low", "high", "turn_rate", "left_hard", "ahead",
                                                            "right_soft"});
  CHECK(spec.rules.size() == 3);
  CHECK(spec.rules[1].text == "if obstacle.pos is 2nd.zone then turn.rate is right.soft");
  // Written back, the names go through the names line and read back the same.
  const fuzzy::EngineSpec back = fuzzy::read_fll(fuzzy::write_fll(spec), "back.fll");
  CHECK(test::shown_names(back) == test::shown_names(spec));
  // A character fuzzylite drops from a name is an error here, at the name.
  std::string spaced = text;
  spaced.replace(spaced.find("InputVariable: speed"), 20, "InputVariable: my speed");
  CHECK_THROWS_WITH(
      fuzzy::read_fll(spaced, "spaced.fll"),
      Catch::Contains("invalid variable name 'my speed': fuzzylite's names are letters, digits, '_' "
                      "and '.'"));

#ifndef FUZZYTRACK_HAVE_FUZZYLITE
  WARN("skipped: libfuzzylite not found at configure time (apt-get install libfuzzylite-dev)");
#else
  // fuzzylite 6.0 reads the same file and computes the same outputs (Takagi-Sugeno: exact in both).
  const std::unique_ptr<fl::Engine> peer(fl::FllImporter().fromString(text));
  CHECK(peer->getInputVariable(0)->getName() == "obstacle.pos");
  CHECK(peer->getInputVariable(0)->getTerm(1)->getName() == "2nd.zone");
  const fuzzy::Engine engine(spec);
  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<double> out(1);
  int points = 0;
  for (double x = 0.0; x <= 10.0; x += 0.5) {
    for (double v = 0.0; v <= 1.0; v += 0.25) {
      peer->getInputVariable(0)->setValue(x);
      peer->getInputVariable(1)->setValue(v);
      peer->process();
      const double expected = peer->getOutputVariable(0)->getValue();
      engine.evaluate(std::vector<double>{x, v}, out, ws);
      INFO("x = " << x << ", v = " << v);
      if (std::isnan(expected))
        CHECK(std::isnan(out[0]));
      else
        CHECK(std::fabs(out[0] - expected) <= 1e-9 * std::max(1.0, std::fabs(expected)));
      ++points;
    }
  }
  CHECK(points == 105);
#endif
}
