#include "file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "fuzzy/error.hpp"

namespace fuzzy::detail {

std::string read_text_file(const std::string& path, std::string_view what) {
  const std::string head = "cannot read " + std::string(what) + " '" + path + "'";
  auto fail = [&](const std::string& why) { return Error(head + why); };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw fail(": no such file");
  if (std::filesystem::is_directory(path, ec)) throw fail(": it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw fail("");
  return content.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error("cannot write '" + path + "': it is a directory");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write '" + path + "'");
  out << text;
  out.close();
  if (!out) throw Error("cannot write '" + path + "'");
}

}  // namespace fuzzy::detail
