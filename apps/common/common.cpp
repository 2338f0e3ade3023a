#include "common.hpp"

#include <sys/wait.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fuzzy/error.hpp>
#include <fuzzy/io/file.hpp>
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
  fuzzy::write_text_file(p, text);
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

std::string exit_status_help(std::string_view failure) {
  return "Exit status: 0 success, 1 " + std::string(failure) +
         ", 2 usage error (an unknown option, a missing argument, a bad option value).";
}

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv,
                                      std::string_view failure, bool print) {
  auto add_footer = [&](CLI::App& a) {
    const std::string footer = a.get_footer();
    a.footer(footer.empty() ? exit_status_help(failure) : footer + "\n" + exit_status_help(failure));
  };
  add_footer(app);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_footer(*sub);
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    return a->get_name() + ": error: " + e.what() + "\nRun with --help for more information.\n";
  });
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    const int rc = print ? app.exit(e) : e.get_exit_code();
    return rc == 0 ? 0 : usage_status;
  }
}

CLI::Validator whole_number_in(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ptr != end || (ec != std::errc{} && ec != std::errc::result_out_of_range))
          return "'" + text + "' is not a whole number";
        if (ec == std::errc::result_out_of_range || v < lo || v > hi) return text + " is not in " + range;
        return {};
      },
      "in " + range);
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
