#pragma once
/// \file io/file.hpp
/// Reading and writing whole files with one set of messages for every program of the project: the
/// engine readers, the CSV input of `fuzzy eval`, the robot's scenario, ensemble, tuning and
/// waypoint files, and the output folders of `track`, `ensemble` and `tune`.
///
///     const std::string text = fuzzy::read_text_file("rules/paper/kp.ini", "engine description");
///     // throws fuzzy::Error "cannot read engine description 'rules/paper/kp.ini': no such file"
///
/// The reason is one of "no such file", "it is a directory", "permission denied", or the system's
/// own words for anything else.
#include <filesystem>
#include <string>
#include <string_view>

namespace fuzzy {

/// The bytes of `path`. @throws fuzzy::Error "cannot read WHAT 'path': REASON".
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

/// Writes `text` to `path`, replacing it. @throws fuzzy::Error "cannot write WHAT 'path': REASON"
/// (without WHAT when it is empty).
void write_text_file(const std::filesystem::path& path, std::string_view text, std::string_view what = {});

/// Makes `dir` and its parents if they are missing, for a program's output. @throws fuzzy::Error
/// "cannot write WHAT 'dir': it is a file" (or another REASON) when it is not, or cannot become, a
/// folder.
void make_output_directory(const std::filesystem::path& dir, std::string_view what = "output folder");

/// Why `path` cannot be opened for reading, after an attempt failed: "no such file", "it is a
/// directory", "permission denied" or the system's message for `error` (an errno value).
std::string open_failure_reason(const std::filesystem::path& path, int error);

}  // namespace fuzzy
