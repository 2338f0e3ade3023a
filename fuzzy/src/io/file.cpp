#include "fuzzy/io/file.hpp"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "fuzzy/error.hpp"

namespace fuzzy {

namespace fs = std::filesystem;

namespace {

std::string system_words(int error) {
  std::string words = std::generic_category().message(error);
  if (!words.empty() && words[0] >= 'A' && words[0] <= 'Z' && !(words.size() > 1 && words[1] >= 'A' && words[1] <= 'Z'))
    words[0] = static_cast<char>(words[0] - 'A' + 'a');
  return words;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

std::string named(std::string_view what, const fs::path& path) {
  return what.empty() ? quoted(path) : std::string(what) + " " + quoted(path);
}

}  // namespace

std::string open_failure_reason(const fs::path& path, int error) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found || error == ENOENT || error == ENOTDIR) return "no such file";
  if (status.type() == fs::file_type::directory || error == EISDIR) return "it is a directory";
  if (error == EACCES || error == EPERM) return "permission denied";
  if (error == 0) return "it cannot be opened";
  return system_words(error);
}

std::string read_text_file(const fs::path& path, std::string_view what) {
  auto fail = [&](const std::string& why) {
    return Error("cannot read " + named(what, path) + ": " + why);
  };
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw fail("it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(open_failure_reason(path, errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw fail(system_words(errno != 0 ? errno : EIO));
  return content.str();
}

void write_text_file(const fs::path& path, std::string_view text, std::string_view what) {
  auto fail = [&](const std::string& why) {
    return Error("cannot write " + named(what, path) + ": " + why);
  };
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw fail("it is a directory");
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw fail(fs::exists(parent, ec) ? "'" + parent.string() + "' is a file" : "no folder '" + parent.string() + "'");
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw fail(errno == EACCES || errno == EPERM ? "permission denied" : system_words(errno != 0 ? errno : EIO));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw fail(system_words(errno != 0 ? errno : EIO));
}

void make_output_directory(const fs::path& dir, std::string_view what) {
  auto fail = [&](const std::string& why) {
    return Error("cannot write " + named(what, dir) + ": " + why);
  };
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  // Another process may create the folder between two of these checks (the ranks of one
  // ensemble_mpi run all make it): only a path that exists and is still no folder is a file.
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw fail("it is a file");
  // The first ancestor that exists must be a folder.
  for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) throw fail("'" + p.string() + "' is a file");
      break;
    }
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (!ec) return;
  std::error_code again;
  if (fs::is_directory(dir, again)) return;  // made by another process meanwhile
  throw fail(ec == std::errc::permission_denied ? "permission denied" : system_words(ec.value()));
}

}  // namespace fuzzy
