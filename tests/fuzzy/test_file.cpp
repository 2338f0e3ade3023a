// fuzzy/io/file.hpp: whole files read and written, output folders made, each failure with its
// reason in words (the one file-opening path of every program).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fuzzy/error.hpp>
#include <fuzzy/io/file.hpp>
#include <string>

namespace fs = std::filesystem;

namespace {

// A fresh folder under the system's temporary directory, removed at the end of the test.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name) : dir(fs::temp_directory_path() / ("fuzzytrack_test_file_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir, ec);
  }
};

}  // namespace

TEST_CASE("read_text_file gives the bytes, or the reason it cannot", "[fuzzy][file]") {
  Scratch s("read");
  const fs::path file = s.dir / "a.txt";
  const std::string bytes("x = 1\n\0\xff\r\n", 9);
  fuzzy::write_text_file(file, bytes);
  CHECK(fuzzy::read_text_file(file, "test file") == bytes);
  CHECK_THROWS_WITH(fuzzy::read_text_file(s.dir / "none.txt", "test file"),
                    Catch::Contains("cannot read test file '" + (s.dir / "none.txt").string() + "': no such file"));
  CHECK_THROWS_WITH(fuzzy::read_text_file(s.dir / "none" / "a.txt", "test file"), Catch::EndsWith(": no such file"));
  CHECK_THROWS_WITH(fuzzy::read_text_file(s.dir, "test file"), Catch::EndsWith("': it is a directory"));
  CHECK_THROWS_WITH(fuzzy::read_text_file(file / "below", "test file"), Catch::EndsWith(": no such file"));
}

TEST_CASE("read_text_file says permission denied", "[fuzzy][file]") {
  if (::geteuid() == 0) {
    WARN("skipped: running as root, which reads a file whatever its permissions");
    return;
  }
  Scratch s("perm");
  const fs::path file = s.dir / "secret.txt";
  fuzzy::write_text_file(file, "x");
  fs::permissions(file, fs::perms::none);
  CHECK_THROWS_WITH(fuzzy::read_text_file(file, "test file"), Catch::EndsWith("': permission denied"));
}

TEST_CASE("make_output_directory makes a folder, and refuses a file", "[fuzzy][file]") {
  Scratch s("out");
  const fs::path deep = s.dir / "a" / "b";
  fuzzy::make_output_directory(deep);
  CHECK(fs::is_directory(deep));
  fuzzy::make_output_directory(deep);  // already there: fine
  const fs::path file = s.dir / "f";
  fuzzy::write_text_file(file, "x");
  CHECK_THROWS_WITH(fuzzy::make_output_directory(file, "output folder"),
                    Catch::Contains("cannot write output folder '" + file.string() + "': it is a file"));
  CHECK_THROWS_WITH(fuzzy::make_output_directory(file / "sub"), Catch::EndsWith("'" + file.string() + "' is a file"));
  CHECK_THROWS_WITH(fuzzy::write_text_file(s.dir, "x"), Catch::EndsWith("': it is a directory"));
  CHECK_THROWS_WITH(fuzzy::write_text_file(s.dir / "none" / "x.txt", "x"), Catch::Contains("no folder"));
}
