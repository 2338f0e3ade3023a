#pragma once
// Private to robot::robot and robot::tuning (both have robot/internal/ as a private include
// directory): typed access to the scenario, ensemble and tuning files on top of fuzzy::ini, which
// keeps the line and column of every section, key and value. Every error is a robot::ConfigError
// naming file:line:column and the key (docs/tracking.md, "Decisions beyond the spec", Scenario
// errors). Repeated sections and keys are errors; unknown ones are too (check_unknown).
#include <filesystem>
#include <fuzzy/io/ini.hpp>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "robot/error.hpp"
#include "robot/unicycle.hpp"

namespace robot::detail {

/// `s` without surrounding blanks.
std::string trim(std::string_view s);

/// The text of a file. @throws ConfigError "cannot read the <what> file 'F': REASON" (fuzzy::read_text_file).
std::string read_text(const std::filesystem::path& file, std::string_view what);

/// fuzzy::ini::parse, with the scenario files' wording for their syntax errors and repeated
/// sections or keys rejected. @throws ConfigError at the offending line.
fuzzy::ini::Document parse_ini(std::string_view text, const std::filesystem::path& file);

class Reader {
 public:
  Reader(std::string_view text, std::filesystem::path file);

  fuzzy::SourceLocation where(int line, int column) const { return doc_.at(line, column); }

  bool has_section(std::string_view s) const { return doc_.find(s) != nullptr; }
  std::vector<std::string> sections() const;

  /// Marks `key` of `section` as known (even when absent) and returns whether it is set.
  bool has(std::string_view section, std::string_view key);

  /// Throws "[section] key: what" at the key's value (or the key, or the section when absent).
  [[noreturn]] void fail(std::string_view section, std::string_view key, const std::string& what,
                         bool at_value = true) const;

  std::string text(std::string_view section, std::string_view key, std::string fallback);
  /// A finite number (fractions "a/b" allowed); a decimal beyond a double's range fails with "'V' is
  /// out of range for a double (...)".
  double number(std::string_view section, std::string_view key, double fallback);
  double positive(std::string_view section, std::string_view key, double fallback);
  double non_negative(std::string_view section, std::string_view key, double fallback);
  long long integer(std::string_view section, std::string_view key, long long fallback, long long lo,
                    long long hi);
  Velocity pair(std::string_view section, std::string_view key_v, std::string_view key_w,
                const Velocity& fallback);
  /// Names separated by blanks or commas; `fallback` when absent.
  std::vector<std::string> words(std::string_view section, std::string_view key,
                                 std::vector<std::string> fallback);
  /// Numbers separated by blanks or commas (fractions allowed); `fallback` when absent.
  std::vector<double> numbers(std::string_view section, std::string_view key, std::vector<double> fallback);
  /// `word`, one number of the value of `key` (fractions allowed): fails with "EXPECTED, found
  /// 'word'", or "'word' is out of range for a double (...)".
  double list_number(std::string_view section, std::string_view key, const std::string& word,
                     const std::string& expected) const;
  /// The value (comment stripped), or nullopt.
  std::optional<std::string> value(std::string_view section, std::string_view key);
  /// A file relative to this file's directory; must exist. Fails with the name as written and, when
  /// relative, the absolute folder it was resolved against: "no such file '../paper/kp.ini'
  /// (relative to /abs/dir)", or "'W' is a directory (relative to ...)".
  std::filesystem::path existing_file(std::string_view section, std::string_view key,
                                      const std::filesystem::path& fallback);

  /// Unknown sections and keys are errors (a typo would otherwise be silently ignored).
  void check_unknown() const;

  static std::string show(double v);

 private:
  const fuzzy::ini::Entry* entry(std::string_view section, std::string_view key) const;

  std::filesystem::path file_;
  fuzzy::ini::Document doc_;
  std::map<std::string, std::set<std::string, std::less<>>, std::less<>> known_;
};

[[noreturn]] void unknown_choice(Reader& r, std::string_view section, std::string_view key,
                                 const std::string& value, const std::vector<std::string>& choices);

}  // namespace robot::detail
