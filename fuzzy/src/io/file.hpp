#pragma once
// Private to the library: reading and writing a whole engine file, with one set of messages for
// every format.
#include <string>
#include <string_view>

namespace fuzzy::detail {

/// The bytes of `path`. @throws fuzzy::Error "cannot read WHAT 'path': no such file" (or ": it is
/// a directory", or no suffix for other I/O failures).
std::string read_text_file(const std::string& path, std::string_view what);

/// Writes `text` to `path`. @throws fuzzy::Error "cannot write 'path'" (or ": it is a directory").
void write_text_file(const std::string& path, const std::string& text);

}  // namespace fuzzy::detail
