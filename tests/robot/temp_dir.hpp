#pragma once
// A scratch directory for one test, removed at scope exit; and paths into the source tree.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace robot_test {

inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(FUZZYTRACK_SOURCE_DIR) / relative;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("robot_tests_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Copies the shipped K_P engine into `dir` with its (Z, Z) cell edited from PM to PL: the factor
/// at zero error becomes the centroid of PL truncated to [2/3, 1], i.e. 8/9.
inline void write_edited_kp(const std::filesystem::path& dir) {
  write_text(dir / "kp.ini", read_text(source_path("rules/paper/kp.ini")));
  std::string table = read_text(source_path("rules/paper/kp.rules"));
  const std::string row = "  Z     PM  PS  PM  PM  PM";
  const auto at = table.find(row);
  if (at == std::string::npos) throw std::runtime_error("rules/paper/kp.rules: the (Z, *) row changed");
  table.replace(at, row.size(), "  Z     PM  PS  PL  PM  PM");
  write_text(dir / "kp.rules", table);
}

}  // namespace robot_test
