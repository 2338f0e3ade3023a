/// \file io/any.cpp
/// Engine files of any format, chosen by extension: read_any_engine, write_any_engine, load_engine.
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "../text.hpp"
#include "fuzzy/io/file.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"

namespace fuzzy {
namespace {

using detail::lowercase;

/// "cannot read 'x.txt': unsupported extension '.txt' (known: .ini, .json, .xml)".
std::string unsupported_extension(const std::string& path, const std::string& verb) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string known;
  for (const std::string& e : engine_file_extensions()) known += (known.empty() ? "" : ", ") + e;
  return "cannot " + verb + " engine '" + path + "': " +
         (ext.empty() ? std::string("no extension") : "unsupported extension '" + ext + "'") +
         " (known: " + known + ")";
}

}  // namespace

std::vector<std::string> engine_file_extensions() {
  return {".ini", ".json", ".xml", ".fis", ".fll", ".fcl"};
}

EngineSpec read_any_engine(const std::string& path, const ReadOptions& options) {
  std::error_code ec;  // the same messages for every format, before looking at the extension
  if (std::filesystem::is_directory(path, ec))
    throw Error("cannot read engine description '" + path + "': it is a directory");
  const std::string ext = lowercase(std::filesystem::path(path).extension().string());
  if (ext == ".ini" || ext == ".json" || ext == ".xml") return read_engine_spec(path, options);
  if (ext == ".fis") return read_fis_file(path, options);
  if (ext == ".fll") return read_fll_file(path, options);
  if (ext == ".fcl") return read_fcl_file(path, options);
  throw Error(unsupported_extension(path, "read"));
}

std::vector<std::string> write_any_engine(const EngineSpec& spec, const std::string& path) {
  const std::string ext = lowercase(std::filesystem::path(path).extension().string());
  if (ext == ".ini") return write_native(spec, path);
  if (ext == ".fis" || ext == ".fll" || ext == ".fcl") {
    // Rendered first: a feature the format cannot express throws before anything is written.
    const std::string text = ext == ".fis" ? write_fis(spec) : ext == ".fll" ? write_fll(spec) : write_fcl(spec);
    write_text_file(path, text);
    return {path};
  }
  if (ext != ".json" && ext != ".xml") throw Error(unsupported_extension(path, "write"));
  const std::string text = ext == ".json" ? write_json(spec) : write_xml(spec);
  write_text_file(path, text);
  return {path};
}

Engine load_engine(const std::string& path) {
  EngineSpec spec = read_any_engine(path);
  try {
    return Engine(std::move(spec));
  } catch (const Error& e) {
    throw e.at(SourceLocation{path, 0, 0, {}});  // errors without a position at least name the file
  }
}

}  // namespace fuzzy
