// Bad scenario files: each error names the file, the line and the key, with a suggestion where
// a name is mistyped. The shipped scenario is edited in memory and parsed with the same path,
// so its relative rule-file paths still resolve.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <tuple>

#include "fuzzy/error.hpp"
#include "robot/error.hpp"
#include "robot/scenario.hpp"
#include "../malformed_manifest.hpp"
#include "temp_dir.hpp"

namespace {

const std::filesystem::path shipped = robot_test::source_path("rules/scenarios/paper.ini");

// The shipped text with the first occurrence of `from` replaced by `to`, and the 1-based line of it.
std::pair<std::string, int> edited(const std::string& from, const std::string& to) {
  std::string text = robot_test::read_text(shipped);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  text.replace(at, from.size(), to);
  return {text, line};
}

void expect_error(const std::string& from, const std::string& to, const std::string& message) {
  const auto [text, line] = edited(from, to);
  try {
    (void)robot::parse_scenario(text, shipped);
    FAIL("no error for " << to);
  } catch (const fuzzy::Error& e) {
    INFO(e.what());
    REQUIRE(e.location().has_value());
    CHECK(e.location()->line == line);
    CHECK(e.location()->file.find("paper.ini") != std::string::npos);
    CHECK_THAT(std::string(e.what()), Catch::Contains(message));
  }
}

}  // namespace

TEST_CASE("the shipped scenario parses", "[robot][scenario]") {
  CHECK_NOTHROW(robot::load_scenario(shipped));
}

TEST_CASE("bad scenario files name the file, line and key", "[robot][scenario]") {
  SECTION("a malformed number") { expect_error("gp = 6.0", "gp = six", "gp"); }
  SECTION("an unknown key, with a suggestion") { expect_error("gp = 6.0", "gpp = 6.0", "did you mean 'gp'"); }
  SECTION("a missing rule file") { expect_error("kp = ../paper/kp.ini", "kp = ../paper/nope.ini", "nope.ini"); }
}

TEST_CASE("a missing scenario file is an error naming it", "[robot][scenario]") {
  CHECK_THROWS_WITH(robot::load_scenario("/nonexistent/dir/s.ini"), Catch::Contains("/nonexistent/dir/s.ini"));
}

TEST_CASE("every malformed scenario of the corpus gives its located error", "[robot][scenario][malformed]") {
  const std::vector<malformed::Row> rows = malformed::rows("scenario");
  CHECK(rows.size() >= 15);
  for (const malformed::Row& row : rows) {
    const std::string path = FUZZYTRACK_DATA_DIR "/" + row.input;
    INFO(path);
    try {
      (void)robot::load_scenario(path);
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

TEST_CASE("a scenario with CRLF line ends and a UTF-8 byte order mark reads as the LF file", "[robot][scenario]") {
  const std::string lf = robot_test::read_text(shipped);
  std::string crlf = "\xEF\xBB\xBF";
  for (const char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const robot::Scenario a = robot::parse_scenario(lf, shipped);
  const robot::Scenario b = robot::parse_scenario(crlf, shipped);
  CHECK(a.name == b.name);
  CHECK(a.controllers == b.controllers);
  REQUIRE(a.cases.size() == b.cases.size());
  for (std::size_t i = 0; i < a.cases.size(); ++i) CHECK(a.cases[i].name == b.cases[i].name);
  CHECK(a.simulation.step == b.simulation.step);
  CHECK(a.simulation.horizon == b.simulation.horizon);
  CHECK(a.simulation.initial == b.simulation.initial);
  CHECK(a.pid.channels[1].gp == b.pid.channels[1].gp);
  CHECK(a.flc.channels[2].de_max == b.flc.channels[2].de_max);
  CHECK(a.fpid_engines == b.fpid_engines);
  CHECK(a.flc_engine == b.flc_engine);
  CHECK(a.kanayama.ky == b.kanayama.ky);
  CHECK(a.samson.g == b.samson.g);
}

TEST_CASE("repeated sections and keys, and INI syntax errors, are located errors", "[robot][scenario]") {
  auto error_of = [](const std::string& text) -> std::tuple<std::string, int, int> {
    try {
      (void)robot::parse_scenario(text, "s.ini");
    } catch (const robot::ConfigError& e) {
      REQUIRE(e.location().has_value());
      return {e.message(), e.location()->line, e.location()->column};
    }
    return {"no error", 0, 0};
  };
  CHECK(error_of("[scenario]\nname = s\n\n[simulation]\nstep = 0.01\n[scenario]\n") ==
        std::tuple<std::string, int, int>{"duplicate section name [scenario] (first on line 1)", 6, 1});
  CHECK(error_of("[scenario]\nname = s\n  name = t\n") ==
        std::tuple<std::string, int, int>{"duplicate key name 'name' in [scenario] (first on line 2)", 3, 3});
  CHECK(error_of("name = s\n[scenario]\n") ==
        std::tuple<std::string, int, int>{"key 'name' outside any section", 1, 1});
  CHECK(error_of("[scenario]\n  cases\n") ==
        std::tuple<std::string, int, int>{"'=' character not found in line", 2, 3});
  CHECK(error_of("[scenario]\n [case x\n") == std::tuple<std::string, int, int>{"unmatched '['", 2, 2});
}

TEST_CASE("a scenario file that is a folder or missing says so", "[robot][scenario]") {
  const auto folder = robot_test::source_path("rules/scenarios");
  CHECK_THROWS_WITH(robot::load_scenario(folder), Catch::Contains("cannot read scenario file '" +
                                                                  folder.string() + "': it is a directory"));
  CHECK_THROWS_WITH(robot::load_scenario("/nonexistent/dir/s.ini"),
                    Catch::Contains("'/nonexistent/dir/s.ini': no such file"));
}

TEST_CASE("a relative path that does not resolve names the folder it was resolved against",
          "[robot][scenario]") {
  // the shipped text copied elsewhere: its "../paper/kp.ini" no longer resolves
  robot_test::TempDir dir;
  const std::string text = robot_test::read_text(shipped);
  const std::string absolute = std::filesystem::absolute(dir.path()).lexically_normal().string();
  CHECK_THROWS_WITH(
      robot::parse_scenario(text, dir / "copy.ini"),
      Catch::Contains("[fpid] kp: no such file '../paper/kp.ini' (relative to " + absolute + ")"));
  // a scenario named by a relative path: the folder is made absolute from the working directory
  const std::string cwd = (std::filesystem::current_path() / "copies").lexically_normal().string();
  CHECK_THROWS_WITH(robot::parse_scenario(text, "copies/copy.ini"),
                    Catch::Contains("no such file '../paper/kp.ini' (relative to " + cwd + ")"));
  // an absolute path is shown as written, with nothing to resolve
  const auto [edited_text, line] = edited("kp = ../paper/kp.ini", "kp = /nonexistent/kp.ini");
  CHECK_THROWS_WITH(robot::parse_scenario(edited_text, shipped),
                    Catch::StartsWith(shipped.string() + ":" + std::to_string(line) +
                                      ":6: error: [fpid] kp: no such file '/nonexistent/kp.ini'\n"));
  // a default path (no key [fpid] kp): said so, with the folder
  const std::string no_kp = edited("kp = ../paper/kp.ini", "").first;
  CHECK_THROWS_WITH(robot::parse_scenario(no_kp, dir / "copy.ini"),
                    Catch::Contains("[fpid] kp: no such file '../paper/kp.ini' (the default, relative to " +
                                    absolute + ")"));
  // a folder where a file is expected
  expect_error("kp = ../paper/kp.ini", "kp = ../paper",
               "[fpid] kp: '../paper' is a directory (relative to " +
                   std::filesystem::absolute(shipped).parent_path().lexically_normal().string() + ")");
}

TEST_CASE("a number beyond a double's range is out of range, not 'not a number'", "[robot][scenario]") {
  expect_error("gp = 6.0", "gp = 1e400",
               "[pid x] gp: '1e400' is out of range for a double (its magnitude is above 1.8e308)");
  expect_error("gp = 6.0", "gp = -1e400",
               "'-1e400' is out of range for a double (its magnitude is above 1.8e308)");
  expect_error("gp = 6.0", "gp = 1e-400",
               "'1e-400' is out of range for a double (its magnitude is below 4.9e-324 and it is not 0)");
  expect_error("gp = 6.0", "gp = 1/1e400", "'1/1e400' is out of range for a double");
  // the largest and smallest doubles still read
  CHECK_NOTHROW(robot::parse_scenario(edited("gp = 6.0", "gp = 1.7e308").first, shipped));
  CHECK_NOTHROW(robot::parse_scenario(edited("gp = 6.0", "gp = 5e-324").first, shipped));
  // not a number stays "expected a number"
  expect_error("gp = 6.0", "gp = 1e4o0", "[pid x] gp: expected a number, found '1e4o0'");
}
