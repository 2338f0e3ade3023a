#pragma once
// Private to the readers of fuzzy/src/io: an engine file's bytes decoded to UTF-8 the one way
// every format shares (docs/formats.md, "Encoding").
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/encoding.hpp"
#include "fuzzy/io/read_options.hpp"
#include "semantics_pragma.hpp"
#include "written_names.hpp"

namespace fuzzy::detail {

/// `bytes` decoded with decode_text (`encoding` "" detects, else names the encoding); when the
/// encoding was detected and is not UTF-8, a ReadingNote saying which it is goes to `notes`.
/// @throws fuzzy::Error decode_text's message, located at `file`.
std::string decode_engine_text(std::string_view bytes, const std::string& file, const std::string& encoding,
                               std::vector<ReadingNote>& notes);

/// What the .fll and .fcl readers share around their own: `bytes` decoded (decode_engine_text),
/// `read(text)` run on the text, then the fuzzytrack comment lines applied (the settings,
/// semantics_pragma.hpp; the names as written, written_names.hpp) and the decoding's note put first.
template <class Read>
EngineSpec read_engine_text(std::string_view bytes, const std::string& file, const ReadOptions& options,
                            Read read) {
  std::vector<ReadingNote> notes;
  const std::string text = decode_engine_text(bytes, file, options.encoding, notes);
  EngineSpec spec = read(text);
  apply_semantics_pragma(text, file, spec);
  apply_written_names(text, file, spec);
  spec.notes.insert(spec.notes.begin(), notes.begin(), notes.end());
  return spec;
}

/// The offset of the first byte of `bytes` that breaks UTF-8, or npos when it is valid UTF-8.
std::size_t invalid_utf8(std::string_view bytes) noexcept;

}  // namespace fuzzy::detail
