#pragma once
/// \file error.hpp
/// The one error type of the library: a message, and where in the user's file it points.
///
/// Setup (parsing, validation, building an engine) throws fuzzy::Error; evaluation never throws.
/// `what()` prints like a compiler diagnostic, so an editor can jump to the position:
///
///     rules/paper/kp.rules:14:31: error: unknown term 'PX' for output 'kp' (did you mean 'PM'?)
///         if e is NB and de is Z then kp is PX
///                                           ^
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fuzzy {

/// A position in a user's file (1-based line and column; 0 = unknown).
struct SourceLocation {
  std::string file;       ///< path as given by the user ("<string>" for in-memory text)
  int line = 0;           ///< 1-based line, 0 if unknown
  int column = 0;         ///< 1-based column, 0 if unknown
  std::string line_text;  ///< the whole offending line, for the caret display (may be empty)

  bool operator==(const SourceLocation&) const = default;
};

/// Thrown by every setup call of the library (parsers, loaders, Engine construction).
class Error : public std::runtime_error {
 public:
  /// An error with no position (e.g. a parameter validated in code).
  explicit Error(std::string message);
  /// An error pointing into a file.
  Error(std::string message, SourceLocation where);

  /// The bare message, without position or caret.
  const std::string& message() const noexcept { return message_; }
  /// The position, if known.
  const std::optional<SourceLocation>& location() const noexcept { return where_; }

  /// The same error with a position attached (keeps an existing position if it has one).
  Error at(const SourceLocation& where) const;

 private:
  std::string message_;
  std::optional<SourceLocation> where_;
};

/// Formats "file:line:col: error: message" plus the line and a caret, as `Error::what()` does.
std::string format_diagnostic(std::string_view severity, std::string_view message,
                              const SourceLocation& where);

/// The known name closest to `name` (Damerau-Levenshtein, case-insensitive), or "" when none is close
/// enough to be a plausible typo.
std::string nearest_name(std::string_view name, std::span<const std::string> known);

/// " (did you mean 'X'?)" when a near name exists, else " (known: A, B, C)"; "" when `known` is empty.
std::string suggest(std::string_view name, std::span<const std::string> known);

}  // namespace fuzzy
