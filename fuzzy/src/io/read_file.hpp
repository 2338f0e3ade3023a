#pragma once
// Private to the library: reading a whole engine file, with one set of messages for every format.
#include <string>
#include <string_view>

namespace fuzzy::detail {

/// The bytes of `path`. @throws fuzzy::Error "cannot read WHAT 'path': no such file" (or ": it is
/// a directory", or no suffix for other I/O failures).
std::string read_text_file(const std::string& path, std::string_view what);

}  // namespace fuzzy::detail
