// Bad scenario files: each error names the file, the line and the key, with a suggestion where
// a name is mistyped. The shipped scenario is edited in memory and parsed with the same path,
// so its relative rule-file paths still resolve.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "fuzzy/error.hpp"
#include "robot/scenario.hpp"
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
