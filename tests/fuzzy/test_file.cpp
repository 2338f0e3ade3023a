// Tests of fuzzy/io/file.hpp: the reason in words when a file cannot be read.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "fuzzy/error.hpp"
#include "fuzzy/io/file.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_error(const fs::path& path) {
  try {
    (void)fuzzy::read_text_file(path, "CSV file");
  } catch (const fuzzy::Error& e) {
    return e.what();
  }
  return "";
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fuzzytrack_test_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("read_text_file says why: no such file, it is a directory", "[fuzzy][file]") {
  const fs::path missing = scratch("missing.csv");
  CHECK(read_error(missing) == "error: cannot read CSV file '" + missing.string() + "': no such file");
  const fs::path dir = missing.parent_path();
  CHECK(read_error(dir) == "error: cannot read CSV file '" + dir.string() + "': it is a directory");
  fs::remove_all(dir);
}

TEST_CASE("read_text_file says permission denied for a file it may not read", "[fuzzy][file]") {
  if (::geteuid() == 0) {
    WARN("skipped: running as root (root reads a file without read permission)");
    return;
  }
  const fs::path locked = scratch("locked.csv");
  std::ofstream(locked) << "e,de\n";
  fs::permissions(locked, fs::perms::none);
  CHECK(read_error(locked) == "error: cannot read CSV file '" + locked.string() + "': permission denied");
  fs::permissions(locked, fs::perms::owner_all);
  fs::remove_all(locked.parent_path());
}
