#include "common.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <fuzzy/error.hpp>
#include <iostream>
#include <stdexcept>

namespace report {

std::string show(double v, const char* fmt) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string exact(double v) {
  return show(v, "%.17g");
}

std::string pad(const std::string& s, std::size_t width, bool right) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  if (chars >= width) return s;
  const std::string fill(width - chars, ' ');
  return right ? fill + s : s + fill;
}

nlohmann::ordered_json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_command(const std::string& cmd, std::string& output) {
  output.clear();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::optional<std::string> gnuplot_png_terminal(bool& has_svg) {
  std::string out;
  if (run_command("gnuplot -e 'set terminal'", out) != 0) return std::nullopt;
  auto has = [&](const char* t) {
    return out.find(std::string("\n") + t + " ") != std::string::npos ||
           out.find(std::string(" ") + t + " ") != std::string::npos;
  };
  has_svg = has("svg");
  if (has("pngcairo")) return std::string("pngcairo");
  if (has("png")) return std::string("png");
  return std::string();
}

bool run_gnuplot(const fs::path& script, std::string& log, const fs::path& gnuplot) {
  const fs::path dir = script.has_parent_path() ? script.parent_path() : fs::path(".");
  return run_command("cd " + shell_quote(dir.string()) + " && " + shell_quote(gnuplot.string()) + " " +
                         shell_quote(script.filename().string()) + " </dev/null",
                     log) == 0;
}

int print_error(std::string_view program, const std::exception& e) {
  const auto* f = dynamic_cast<const fuzzy::Error*>(&e);
  if (f && f->location())
    std::cerr << f->what() << '\n';
  else
    std::cerr << program << ": error: " << (f ? f->message() : std::string(e.what())) << '\n';
  return 1;
}

}  // namespace report
