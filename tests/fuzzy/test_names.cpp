// Tests of variables' display names (fuzzy/variable.hpp: label, display_name, is_called): a .fis
// name with '-' is an identifier inside the engine and the file's spelling everywhere users see
// it (docs/formats-fis.md, docs/cli.md); and of the check warnings about rules that are missing.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fis.hpp"

namespace {

const std::string source_dir = FUZZYTRACK_SOURCE_DIR;

bool has_kind(const std::vector<fuzzy::Diagnostic>& d, fuzzy::Diagnostic::Kind k) {
  return std::any_of(d.begin(), d.end(), [&](const fuzzy::Diagnostic& x) { return x.kind == k; });
}

}  // namespace

TEST_CASE("a .fis name with '-' is the identifier inside and the file's name outside", "[fuzzy][names]") {
  const fuzzy::EngineSpec spec = fuzzy::read_fis_file(source_dir + "/tests/apps/data/dash_names.fis");
  const fuzzy::InputVariable& in = spec.inputs.at(0);
  CHECK(in.name == "Food__Quality");
  CHECK(in.label == "Food-Quality");
  CHECK(in.display_name() == "Food-Quality");
  CHECK(in.is_called("Food-Quality"));
  CHECK(in.is_called("Food__Quality"));
  CHECK_FALSE(in.is_called("Food_Quality"));
  CHECK(spec.outputs.at(0).display_name() == "Tip-Amount");
  // Written back as the file spelt it, and read back to the same names.
  const std::string text = fuzzy::write_fis(spec);
  CHECK(text.find("Name='Food-Quality'") != std::string::npos);
  CHECK(text.find("Name='Tip-Amount'") != std::string::npos);
  const fuzzy::EngineSpec back = fuzzy::read_fis(text, spec.sources.at(0));
  CHECK(back.inputs.at(0).name == in.name);
  CHECK(back.inputs.at(0).label == in.label);
  CHECK(back.outputs.at(0).label == "Tip-Amount");
  // The closed forms of the file's comment: the centroids of trimf [0 0.25 0.5] and [0.5 0.75 1].
  const fuzzy::Engine engine(spec);
  CHECK(engine.evaluate({{"Food__Quality", 0.0}}).at("Tip__Amount") == Approx(0.25).epsilon(1e-12));
  CHECK(engine.evaluate({{"Food__Quality", 10.0}}).at("Tip__Amount") == Approx(0.75).epsilon(1e-12));
}

TEST_CASE("a .fis term name with '-' is shown and written as the file spells it", "[fuzzy][names]") {
  const std::string text = std::string("[System]\nName='t'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\n") +
                           "NumRules=1\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\n" +
                           "DefuzzMethod='centroid'\n\n[Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\n" +
                           "MF1='About-Half':'trimf',[0 0.5 1]\n\n[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\n" +
                           "MF1='Not-Much':'trimf',[0 0.25 0.5]\n\n[Rules]\n1, 1 (1) : 1\n";
  const fuzzy::EngineSpec spec = fuzzy::read_fis(text, "t.fis");
  const fuzzy::Term& t = spec.inputs.at(0).terms.at(0);
  CHECK(t.name == "About__Half");
  CHECK(t.display_name() == "About-Half");
  CHECK(spec.rules.at(0).text == "if x is About-Half then y is Not-Much");
  CHECK(fuzzy::write_fis(spec).find("MF1='About-Half':'trimf'") != std::string::npos);
  const std::string shown = fuzzy::explain(fuzzy::Engine(spec), std::vector<double>{0.5});
  CHECK(shown.find("* About-Half  1") != std::string::npos);
  CHECK(shown.find("About__Half") == std::string::npos);
}

TEST_CASE("a name without a label is its own display name", "[fuzzy][names]") {
  const fuzzy::EngineSpec spec = fuzzy::read_engine_spec(source_dir + "/rules/paper/kp.ini");
  CHECK(spec.inputs.at(0).label.empty());
  CHECK(spec.inputs.at(0).display_name() == "e");
  CHECK(spec.inputs.at(0).is_called("e"));
  CHECK_FALSE(spec.inputs.at(0).is_called(""));
}

TEST_CASE("explain and check name variables as the .fis does", "[fuzzy][names]") {
  const fuzzy::Engine engine(fuzzy::read_fis_file(source_dir + "/tests/apps/data/dash_names.fis"));
  const std::string text = fuzzy::explain(engine, std::vector<double>{10.0});
  CHECK(text.find("input Food-Quality = 10\n") != std::string::npos);
  CHECK(text.find("if Food-Quality is good then Tip-Amount is high") != std::string::npos);
  CHECK(text.find("Food__Quality") == std::string::npos);
  CHECK(fuzzy::summary(engine.spec()).find("input  Food-Quality on [0, 10]") != std::string::npos);
  const fuzzy::Surface s = fuzzy::sample_surface(engine, 2);
  CHECK(s.columns == std::vector<std::string>{"Food-Quality", "Tip-Amount"});
}

TEST_CASE("check: an engine without rules, an output no rule concludes", "[fuzzy][names][check]") {
  const auto none = fuzzy::check_engine(fuzzy::read_engine_spec(source_dir + "/tests/apps/data/no_rules.ini"));
  REQUIRE(none.size() == 1);  // not also one unused-term warning per term
  CHECK(none[0].kind == fuzzy::Diagnostic::Kind::no_rules);
  CHECK(fuzzy::format(none[0]).find("has no rules: every output is always its default [-Wno-rules]") !=
        std::string::npos);
  const auto one = fuzzy::check_engine(fuzzy::read_engine_spec(source_dir + "/tests/apps/data/unconcluded_output.ini"));
  CHECK(has_kind(one, fuzzy::Diagnostic::Kind::unconcluded_output));
  CHECK_FALSE(has_kind(one, fuzzy::Diagnostic::Kind::unused_output_term));
  CHECK(fuzzy::name(fuzzy::Diagnostic::Kind::unconcluded_output) == "unconcluded-output");
}
