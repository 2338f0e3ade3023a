#pragma once
/// \file io/encoding.hpp
/// The character encoding of an engine file, detected or named (`--encoding`), and the file's
/// text decoded to UTF-8. docs/formats-fis.md, "Encoding".
///
///     const fuzzy::Decoded d = fuzzy::decode_text(bytes, "");  // detected
///     // d.encoding == "windows-1250" for a Polish file saved by an old MATLAB on Windows
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

struct Decoded {
  std::string text;      ///< UTF-8, without a byte order mark
  std::string encoding;  ///< "utf-8", "windows-1250", "windows-1252", "windows-1254" or "windows-1251"
  bool detected = true;  ///< false when the caller named the encoding
};

/// The encodings decode_text knows, by their canonical names.
std::vector<std::string> known_encodings();

/// `bytes` decoded to UTF-8. `encoding` "" detects: valid UTF-8 (with or without a byte order mark)
/// is UTF-8; otherwise the Windows code page among 1250, 1252, 1254 and 1251 whose reading of the
/// bytes scores best as letters of its languages (ties: 1252, then 1250, 1254, 1251). A named encoding
/// ("utf-8", "windows-1250", "cp1250", "1250", ... in any case) is used as it is. A UTF-8 byte
/// order mark at the start is dropped whatever the encoding.
/// @throws fuzzy::Error "unknown encoding 'X' (known: ...)"; "the text is not valid UTF-8 ..."
/// when UTF-8 is named and the bytes are not; "byte 0xNN has no character in windows-125x".
Decoded decode_text(std::string_view bytes, const std::string& encoding);

/// The canonical name of `name` ("cp1250" -> "windows-1250"), or "" when it is not known.
std::string canonical_encoding(std::string_view name);

}  // namespace fuzzy
