// robot/plots.hpp: the text of the gnuplot scripts (images cannot be compared, so the tests read
// the scripts: their paths, units, line styles, legend order and box-plot labels and colours).
#include <array>
#include <catch2/catch.hpp>
#include <iterator>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "robot/plots.hpp"
#include "temp_dir.hpp"

namespace {

using robot_test::source_path;

// A case of four runs whose errors are small in lap 2 (0.1 mm to 0.3 mm, 0.3 mrad) and large at the
// start (0.3 m, 0.5 rad), like the shipped scenario's.
robot::PlotCase small_error_case() {
  robot::PlotCase c;
  c.name = "nominal";
  c.scenario = "paper";
  c.steady_from = 30.0;
  c.peak_whole = {0.3, 0.2, 0.5};
  c.peak_lap2 = {1e-4, 3e-4, 3e-4};
  for (const char* k : {"kanayama", "samson", "pid", "fpid"})
    c.runs.push_back(
        {k, std::string("../nominal_") + k + ".csv", std::string(k) == "pid" || std::string(k) == "fpid"});
  return c;
}

std::string script_named(const std::vector<robot::PlotScript>& scripts, const std::string& name) {
  for (const auto& s : scripts)
    if (s.name == name) return s.text;
  FAIL("no script " << name);
  return {};
}

// The text of the first figure only (the PNG one): up to the second "reset".
std::string first_figure(const std::string& text) {
  const auto a = text.find("\nreset\n");
  const auto b = text.find("\nreset\n", a + 1);
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// The lines of the first `plot` command after `marker`, one per curve.
std::vector<std::string> curves_after(const std::string& text, const std::string& marker) {
  std::vector<std::string> out;
  std::istringstream in(text.substr(text.find(marker) + 1));
  std::string line;
  bool in_plot = false;
  while (std::getline(in, line)) {
    if (line.rfind("plot ", 0) == 0) in_plot = true;
    if (!in_plot) continue;
    out.push_back(line);
    if (line.empty() || line.back() != '\\') break;
  }
  return out;
}

// The dash type of a curve ("" = solid).
std::string dash_of(const std::string& curve) {
  std::smatch m;
  return std::regex_search(curve, m, std::regex(" dt ([0-9]+)")) ? m[1].str() : "";
}

}  // namespace

TEST_CASE("plot scripts use paths relative to their folder", "[robot][plots]") {
  const auto scripts = robot::plot_scripts(small_error_case(), {"pngcairo", true});
  REQUIRE(scripts.size() >= 6);
  for (const auto& s : scripts) {
    INFO(s.name);
    CHECK_THAT(s.text, Catch::Contains("set output '" + s.name + ".png'"));
    CHECK_THAT(s.text, Catch::Contains("set output '" + s.name + ".svg'"));
    // every file the script names is the CSV as given, relative to the script
    std::smatch m;
    std::string rest = s.text;
    while (std::regex_search(rest, m, std::regex("'([^']*\\.(csv|png|svg))'"))) {
      CHECK((m[1].str().rfind("../nominal_", 0) == 0 || m[1].str().find('/') == std::string::npos));
      rest = m.suffix();
    }
  }
}

TEST_CASE("plot_cases gives the CSVs as seen from the scripts and the error peaks", "[robot][plots]") {
  const robot::Scenario sc = robot::load_scenario(source_path("rules/scenarios/paper.ini"));
  std::vector<robot::Run> runs(2);
  for (std::size_t i = 0; i < 2; ++i) {
    runs[i].case_name = "nominal";
    runs[i].controller = i == 0 ? "pid" : "fpid";
    for (const double t : {0.0, 10.0, 30.0, 40.0}) {
      robot::StepRecord r;
      r.t = t;
      r.e = {t < 30 ? 0.2 : 1e-4 * static_cast<double>(i + 1), t < 30 ? -0.1 : -2e-4, t < 30 ? 0.5 : 4e-5};
      runs[i].log.records.push_back(r);
    }
  }
  const auto cases = robot::plot_cases(sc, runs, "..");
  REQUIRE(cases.size() == 1);
  CHECK(cases[0].runs[0].csv == std::filesystem::path("../nominal_pid.csv"));
  CHECK(cases[0].runs[1].csv == std::filesystem::path("../nominal_fpid.csv"));
  CHECK(cases[0].peak_whole == std::array<double, 3>{0.2, 0.1, 0.5});
  CHECK(cases[0].peak_lap2 == std::array<double, 3>{2e-4, 2e-4, 4e-5});
}

TEST_CASE("display_unit: the unit's thousandth or millionth for small values", "[robot][plots]") {
  CHECK(robot::display_unit(0.3, "m").unit == "m");
  CHECK(robot::display_unit(0.3, "m").factor == 1.0);
  CHECK(robot::display_unit(1e-4, "m").unit == "mm");
  CHECK(robot::display_unit(1e-4, "m").factor == 1e3);
  CHECK(robot::display_unit(0.0999, "rad").unit == "mrad");
  CHECK(robot::display_unit(5e-5, "m").unit == "µm");
  CHECK(robot::display_unit(5e-5, "m").factor == 1e6);
  CHECK(robot::display_unit(1e-4, "m s").unit == "m s");  // only plain lengths and angles
  CHECK(robot::display_unit(std::numeric_limits<double>::quiet_NaN(), "rad").unit == "rad");
}

TEST_CASE("error panels: lap 2 in mm and mrad when the errors are that small", "[robot][plots]") {
  const auto scripts = robot::plot_scripts(small_error_case(), {"pngcairo", false});
  const std::string ex = first_figure(script_named(scripts, "error_x_nominal"));
  const std::string whole = ex.substr(ex.find("set title 'whole run'"),
                                      ex.find("set title 'lap 2") - ex.find("set title 'whole run'"));
  const std::string lap2 = ex.substr(ex.find("set title 'lap 2"));
  CHECK_THAT(whole, Catch::Contains("set ylabel 'e_x [m]'"));
  CHECK_THAT(lap2, Catch::Contains("set ylabel 'e_x [mm]'"));
  CHECK_THAT(lap2, Catch::Contains("using 1:(1000*$10)"));
  const std::string ephi = first_figure(script_named(scripts, "error_phi_nominal"));
  CHECK_THAT(ephi.substr(ephi.find("set title 'lap 2")), Catch::Contains("set ylabel 'e_φ [mrad]'"));
}

TEST_CASE("later curves are dashed, each with its own dash type", "[robot][plots]") {
  const auto scripts = robot::plot_scripts(small_error_case(), {"pngcairo", false});
  for (const char* name :
       {"error_x_nominal", "error_phi_nominal", "commands_nominal", "trajectory_nominal"}) {
    INFO(name);
    const auto curves = curves_after(first_figure(script_named(scripts, name)), "\nplot ");
    REQUIRE(curves.size() >= 4);
    CHECK(dash_of(curves[0]).empty());
    CHECK(dash_of(curves[1]) == "2");
    std::set<std::string> dashes;
    for (std::size_t i = 0; i < 4; ++i) dashes.insert(dash_of(curves[i]));
    CHECK(dashes.size() == 4);  // PID (third) and F-PID (fourth) differ
  }
}

TEST_CASE("gains: the legend in the title's order F_KP, F_KI, F_KD, the later ones dashed",
          "[robot][plots]") {
  const auto scripts = robot::plot_scripts(small_error_case(), {"pngcairo", false});
  const std::string gains = first_figure(script_named(scripts, "gains_nominal"));
  CHECK_THAT(gains, Catch::Contains("F_{KP}, F_{KI}, F_{KD}"));
  const auto curves = curves_after(gains, "\nplot ");
  REQUIRE(curves.size() == 3);
  CHECK_THAT(curves[0], Catch::Contains("title 'F_{KP}'"));
  CHECK_THAT(curves[1], Catch::Contains("title 'F_{KI}'"));
  CHECK_THAT(curves[2], Catch::Contains("title 'F_{KD}'"));
  CHECK(dash_of(curves[0]).empty());
  CHECK(dash_of(curves[1]) == "2");
  CHECK(dash_of(curves[2]) == "3");
}

TEST_CASE("box plots: y axes with units, a colour per box, labels that do not overlap", "[robot][plots]") {
  const std::vector<robot::BoxSeries> series{{"samson", false, "boxplot/samson.dat"},
                                             {"samson", true, "boxplot/samson*.dat"},
                                             {"fpid", false, "boxplot/fpid.dat"},
                                             {"fpid", true, "boxplot/fpid*.dat"}};
  const std::vector<robot::BoxPanel> panels{{"IAE_p", "m s", 1, 0.4}, {"RMS_p_lap2", "m", 5, 0.004}};
  const robot::PlotScript s =
      robot::box_plot_script("validation", "validation", series, panels, {"png", true});
  CHECK(s.name == "validation");
  CHECK_THAT(s.text, Catch::Contains("set output 'validation.png'"));
  CHECK_THAT(s.text, Catch::Contains("set output 'validation.svg'"));
  CHECK_THAT(s.text, Catch::Contains("files = 'boxplot/samson.dat boxplot/samson*.dat boxplot/fpid.dat"));
  CHECK_THAT(s.text, Catch::Contains("set ylabel 'IAE_p [m s]'"));
  CHECK_THAT(s.text, Catch::Contains("set ylabel 'RMS_p_lap2 [mm]'"));
  CHECK_THAT(s.text, Catch::Contains("using (i):(1000*$5)"));
  // hand and tuned boxes of one controller in different colours; the hand one in track's colour
  std::smatch m;
  REQUIRE(std::regex_search(s.text, m, std::regex("colours = '([^']*)'")));
  std::istringstream words(m[1].str());
  std::vector<std::string> colours{std::istream_iterator<std::string>(words), {}};
  REQUIRE(colours.size() == 4);
  CHECK(colours[0] == robot::controller_color("samson"));
  CHECK(colours[2] == robot::controller_color("fpid"));
  CHECK(std::set<std::string>(colours.begin(), colours.end()).size() == 4);
  // short horizontal tick labels, the controller's name once under its pair
  CHECK_THAT(s.text, !Catch::Contains("rotate"));
  CHECK_THAT(s.text, Catch::Contains("set xtics ('hand' 1, 'tuned' 2, 'hand' 3, 'tuned' 4)"));
  CHECK_THAT(s.text, Catch::Contains("set label 'Samson' at first 1.5,"));
  CHECK_THAT(s.text, Catch::Contains("set label 'F-PID' at first 3.5,"));
}
