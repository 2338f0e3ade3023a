#pragma once
// Output helpers shared by the `ensemble` and `tune` programs (flags and I/O only): a progress
// bar, the ensemble table (mean ± std, worst), ensemble.json, runs.csv, and the box-plot figure
// through gnuplot (as `track` does: the script is written next to the images).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "robot/ensemble.hpp"
#include "robot/metrics.hpp"

namespace report {

namespace fs = std::filesystem;

inline std::string show(double v, const char* fmt = "%.4g") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

inline std::string exact(double v) {
  return show(v, "%.17g");
}

inline std::string pad(const std::string& s, std::size_t width, bool right) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  if (chars >= width) return s;
  const std::string fill(width - chars, ' ');
  return right ? fill + s : s + fill;
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

inline nlohmann::ordered_json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

/// A progress bar on stderr: redrawn at most 10 times a second on a terminal, else a line every 10 %.
class ProgressBar {
 public:
  ProgressBar(bool enabled, std::string label)
      : enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0), label_(std::move(label)) {}
  void operator()(std::size_t done, std::size_t total, const std::string& extra = "") {
    if (!enabled_ || total == 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (tty_) {
      const auto now = std::chrono::steady_clock::now();
      if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
      last_ = now;
      const int width = 30, filled = static_cast<int>(width * done / total);
      std::fprintf(stderr, "\r\033[K%s [%s%s] %3.0f%% %zu/%zu%s", label_.c_str(),
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                   100.0 * static_cast<double>(done) / static_cast<double>(total), done, total,
                   extra.c_str());
      if (done == total) std::fprintf(stderr, "\r\033[K");
      std::fflush(stderr);
    } else {
      const std::size_t tenth = std::max<std::size_t>(1, total / 10);
      if (done % tenth == 0 || done == total)
        std::fprintf(stderr, "%s: %zu/%zu%s\n", label_.c_str(), done, total, extra.c_str());
    }
  }

 private:
  bool enabled_, tty_;
  std::string label_;
  std::chrono::steady_clock::time_point last_{};
  std::mutex mutex_;
};

/// The metrics shown in the tables (all 20 go to the JSON and CSV).
inline const std::vector<std::string> shown_metrics{
    "IAE_p", "RMS_p_lap2", "MAX_p", "MAX_p_lap2", "IAE_phi", "RMS_phi_lap2", "Ts_p", "TV_w", "E_fb"};

using Summary = std::vector<std::pair<std::string_view, robot::MetricSummary>>;

inline const robot::MetricSummary& find(const Summary& s, std::string_view name) {
  for (const auto& [n, v] : s)
    if (n == name) return v;
  throw std::out_of_range("no metric " + std::string(name));
}

/// Rows = metrics, columns = controllers: "mean ± std  (worst)". Worst = the maximum (every metric
/// is better lower).
inline void print_table(std::ostream& os, const std::vector<std::string>& controllers,
                        const std::vector<Summary>& summaries) {
  os << pad("metric", 14, false);
  for (const auto& c : controllers) os << pad(c, 30, true);
  os << '\n' << std::string(14 + 30 * controllers.size(), '-') << '\n';
  for (const auto& m : shown_metrics) {
    os << pad(m, 14, false);
    for (const auto& s : summaries) {
      const auto& v = find(s, m);
      os << pad(show(v.mean) + " ± " + show(v.stddev, "%.2g") + " (" + show(v.max) + ")", 30, true);
    }
    os << '\n';
  }
}

inline nlohmann::ordered_json summary_json(const Summary& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, v] : s)
    j[std::string(name)] = {{"mean", json_number(v.mean)},
                            {"std", json_number(v.stddev)},
                            {"min", json_number(v.min)},
                            {"max", json_number(v.max)},
                            {"worst", json_number(v.max)}};
  return j;
}

inline nlohmann::ordered_json spec_json(const robot::EnsembleSpec& spec, std::size_t members) {
  nlohmann::ordered_json j;
  j["case"] = spec.case_name;
  j["first_seed"] = spec.first_seed;
  j["seeds"] = spec.seeds;
  nlohmann::ordered_json offs = nlohmann::ordered_json::array();
  for (const auto& o : spec.offsets) offs.push_back({o[0], o[1], o[2]});
  j["offsets"] = offs;
  j["bias_v"] = spec.bias_v;
  j["bias_w"] = spec.bias_w;
  j["noise_scale"] = spec.noise_scale;
  j["step"] = spec.steps;
  j["runs_per_controller"] = members;
  return j;
}

inline std::string runs_csv(const robot::EnsembleResult& r) {
  std::ostringstream os;
  os << "controller,member,seed,dx,dy,dphi,bias_v,bias_w,noise_scale,step";
  for (const auto& [name, v] : robot::named_metrics(robot::Metrics{})) os << ',' << name;
  os << '\n';
  auto opt = [](const std::optional<double>& v) { return v ? exact(*v) : std::string(); };
  for (std::size_t c = 0; c < r.controllers.size(); ++c)
    for (std::size_t m = 0; m < r.members.size(); ++m) {
      const auto& mm = r.members[m];
      os << r.controllers[c] << ',' << m << ',' << mm.seed << ',' << exact(mm.offset[0]) << ','
         << exact(mm.offset[1]) << ',' << exact(mm.offset[2]) << ',' << opt(mm.bias_v) << ','
         << opt(mm.bias_w) << ',' << opt(mm.noise_scale) << ',' << opt(mm.step);
      for (const double v : robot::metric_values(r.of(c)[m])) os << ',' << exact(v);
      os << '\n';
    }
  return os.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline int run_command(const std::string& cmd, std::string& output) {
  output.clear();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// "pngcairo", else "png", "" for svg only; nullopt when gnuplot cannot be run.
inline std::optional<std::string> gnuplot_png_terminal(bool& has_svg) {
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

/// Box plots (one panel per metric, one box per controller) of the runs in `dir/boxplot/<c>.dat`:
/// writes the data and `dir/<name>.gp`, runs gnuplot. Returns a warning, or "" on success.
inline std::string box_plots(const robot::EnsembleResult& r, const fs::path& dir, const std::string& name,
                             const std::string& title) {
  const std::vector<std::string> metrics{"IAE_p", "RMS_p_lap2", "MAX_p_lap2", "RMS_phi_lap2", "TV_w", "E_fb"};
  fs::create_directories(dir / "boxplot");
  const auto names = robot::named_metrics(robot::Metrics{});
  std::vector<int> columns;
  for (const auto& m : metrics)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].first == m) columns.push_back(static_cast<int>(i) + 1);
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    std::ostringstream os;
    os << "#";
    for (const auto& [n, v] : names) os << ' ' << n;
    os << '\n';
    for (const auto& m : r.of(c)) {
      bool first = true;
      for (const double v : robot::metric_values(m)) {
        os << (first ? "" : " ") << (std::isfinite(v) ? exact(v) : std::string("NaN"));
        first = false;
      }
      os << '\n';
    }
    write_text(dir / "boxplot" / (r.controllers[c] + ".dat"), os.str());
  }
  bool has_svg = false;
  const auto png = gnuplot_png_terminal(has_svg);
  if (!png) return "gnuplot not found (or it failed); the box-plot data is written, no figure";
  std::ostringstream gp;
  std::string files, labels, colours;
  auto colour = [](std::string c) {  // the colours of track's figures (robot/src/plots.cpp); '*' = tuned
    if (!c.empty() && c.back() == '*') c.pop_back();
    if (c == "kanayama") return "#1f77b4";
    if (c == "samson") return "#ff7f0e";
    if (c == "pid") return "#2ca02c";
    if (c == "fpid") return "#d62728";
    if (c == "flc") return "#9467bd";
    return "#7f7f7f";
  };
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    colours += (c ? " " : "") + std::string(colour(r.controllers[c]));
    files += (c ? " " : "") + (fs::absolute(dir) / "boxplot" / (r.controllers[c] + ".dat")).string();
    labels += (c ? ", " : "") + std::string("\"") + r.controllers[c] + "\" " + std::to_string(c + 1);
  }
  auto body = [&](std::ostream& os) {
    os << "set multiplot layout 2,3 title \"" << title << "\"\n"
       << "set style fill solid 0.35 border -1\nset style boxplot outliers pointtype 7\n"
       << "set style data boxplot\nset boxwidth 0.6\nunset key\nset grid ytics\n"
       << "set xtics (" << labels
       << ") scale 0 rotate by -30\nset xrange [0.3:" << static_cast<double>(r.controllers.size()) + 0.7
       << "]\nfiles = \"" << files << "\"\ncolours = \"" << colours << "\"\n";
    for (std::size_t k = 0; k < metrics.size(); ++k)
      os << "set title \"" << metrics[k]
         << "\" noenhanced\nplot for [i=1:words(files)] word(files, i) using (i):" << columns[k]
         << " lc rgb word(colours, i)\n";
    os << "unset multiplot\n";
  };
  const fs::path out = fs::absolute(dir);
  if (!png->empty()) {
    gp << "set terminal " << *png << " size 1500,900 font \",11\"\nset output \""
       << (out / (name + ".png")).string() << "\"\n";
    body(gp);
  }
  if (has_svg) {
    gp << "set terminal svg size 1500,900\nset output \"" << (out / (name + ".svg")).string() << "\"\n";
    body(gp);
  }
  const fs::path script = dir / (name + ".gp");
  write_text(script, gp.str());
  std::string log;
  if (run_command("gnuplot " + shell_quote(script.string()), log) != 0)
    return "gnuplot failed on " + script.string() + ":\n" + log;
  return {};
}

}  // namespace report
