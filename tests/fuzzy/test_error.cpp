// Tests of fuzzy/error.hpp: compiler-style diagnostics and name suggestions.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "fuzzy/error.hpp"

using fuzzy::Error;
using fuzzy::SourceLocation;

TEST_CASE("format_diagnostic prints position, line and caret like gcc", "[fuzzy][error]") {
  const SourceLocation where{"kp.rules", 3, 9, "if e is PX then kp is PM"};
  CHECK(fuzzy::format_diagnostic("error", "unknown term 'PX'", where) ==
        "kp.rules:3:9: error: unknown term 'PX'\n"
        "    if e is PX then kp is PM\n"
        "            ^");
  CHECK(fuzzy::format_diagnostic("warning", "w", {"f", 1, 1, "x"}) == "f:1:1: warning: w\n    x\n    ^");
}

TEST_CASE("format_diagnostic omits the parts that are unknown", "[fuzzy][error]") {
  CHECK(fuzzy::format_diagnostic("error", "m", {"f.ini", 0, 0, ""}) == "f.ini: error: m");
  CHECK(fuzzy::format_diagnostic("error", "m", {"f.ini", 4, 0, ""}) == "f.ini:4: error: m");
  CHECK(fuzzy::format_diagnostic("error", "m", {"f.ini", 4, 0, "abc"}) == "f.ini:4: error: m\n    abc");
  CHECK(fuzzy::format_diagnostic("error", "m", {"", 0, 0, ""}) == "error: m");
  CHECK(fuzzy::format_diagnostic("error", "m", {"", 2, 5, ""}) == "2:5: error: m");
}

TEST_CASE("the caret keeps tabs and counts a UTF-8 character once", "[fuzzy][error]") {
  CHECK(fuzzy::format_diagnostic("error", "m", {"f", 1, 3, "\tx y"}) == "f:1:3: error: m\n    \tx y\n    \t ^");
  // "é" is two bytes: byte column 4 is the 'y' after "é " and sits at display column 3.
  CHECK(fuzzy::format_diagnostic("error", "m", {"f", 1, 4, "\xC3\xA9 y"}) ==
        "f:1:4: error: m\n    \xC3\xA9 y\n      ^");
  // Just past the end of the line (e.g. "missing term" at the end of the line); far beyond is capped.
  CHECK(fuzzy::format_diagnostic("error", "m", {"f", 1, 3, "ab"}) == "f:1:3: error: m\n    ab\n      ^");
  CHECK(fuzzy::format_diagnostic("error", "m", {"f", 1, 1000000, "ab"}) == "f:1:1000000: error: m\n    ab\n       ^");
  // A trailing carriage return or further lines are not printed.
  CHECK(fuzzy::format_diagnostic("error", "m", {"f", 1, 1, "ab\r"}) == "f:1:1: error: m\n    ab\n    ^");
  CHECK(fuzzy::format_diagnostic("error", "m", {"f", 1, 1, "ab\ncd"}) == "f:1:1: error: m\n    ab\n    ^");
}

TEST_CASE("Error carries the message and the location", "[fuzzy][error]") {
  const Error plain("range is empty");
  CHECK(std::string(plain.what()) == "error: range is empty");
  CHECK(plain.message() == "range is empty");
  CHECK_FALSE(plain.location().has_value());

  const SourceLocation where{"a.rules", 2, 4, "if x is NB then kp is PM"};
  const Error located("unknown input variable 'x'", where);
  CHECK(located.message() == "unknown input variable 'x'");
  REQUIRE(located.location().has_value());
  CHECK(located.location()->line == 2);
  CHECK(std::string(located.what()) == fuzzy::format_diagnostic("error", located.message(), where));

  // at() attaches a position once; an existing position is kept.
  const Error attached = plain.at(where);
  REQUIRE(attached.location().has_value());
  CHECK(attached.location()->file == "a.rules");
  CHECK(std::string(attached.what()).rfind("a.rules:2:4: error: range is empty", 0) == 0);
  const Error kept = attached.at(SourceLocation{"b.rules", 9, 9, ""});
  CHECK(kept.location()->file == "a.rules");
  CHECK(std::string(kept.what()) == std::string(attached.what()));

  // It is a std::runtime_error.
  CHECK_THROWS_AS(throw Error("x"), std::runtime_error);
}

TEST_CASE("nearest_name finds plausible typos, case-insensitively", "[fuzzy][error]") {
  const std::vector<std::string> terms{"NB", "NS", "Z", "PS", "PB"};
  CHECK(fuzzy::nearest_name("PX", terms) == "PS");   // one substitution; ties go to the first
  CHECK(fuzzy::nearest_name("SP", terms) == "PS");   // adjacent transposition costs 1
  CHECK(fuzzy::nearest_name("pb", terms) == "PB");   // case only
  CHECK(fuzzy::nearest_name("ZZ", terms) == "Z");
  CHECK(fuzzy::nearest_name("Medium", terms).empty());
  CHECK(fuzzy::nearest_name("", terms).empty());
  CHECK(fuzzy::nearest_name("PS", std::vector<std::string>{}).empty());

  const std::vector<std::string> modes{"centroid", "bisector", "mom", "som", "lom"};
  CHECK(fuzzy::nearest_name("centriod", modes) == "centroid");   // transposition
  CHECK(fuzzy::nearest_name("bisectr", modes) == "bisector");    // deletion
  CHECK(fuzzy::nearest_name("CENTROIDS", modes) == "centroid");  // insertion, case
  CHECK(fuzzy::nearest_name("cntrd", modes).empty());            // 3 edits > 5/3
  CHECK(fuzzy::nearest_name("mon", modes) == "mom");
  // Case-insensitive equality always counts as near, however long the name.
  CHECK(fuzzy::nearest_name("BISECTOR", modes) == "bisector");
  // The closest wins over the first.
  CHECK(fuzzy::nearest_name("ssom", modes) == "som");
}

TEST_CASE("suggest phrases the suggestion or lists the known names", "[fuzzy][error]") {
  const std::vector<std::string> terms{"ZE", "PS", "PM", "PL"};
  CHECK(fuzzy::suggest("PX", terms) == " (did you mean 'PS'?)");
  CHECK(fuzzy::suggest("Medium", terms) == " (known: ZE, PS, PM, PL)");
  CHECK(fuzzy::suggest("x", std::vector<std::string>{}).empty());
}
