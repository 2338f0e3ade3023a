#include "report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "robot/plots.hpp"

namespace report {

std::string eta_text(std::chrono::steady_clock::duration elapsed, double fraction) {
  if (!(fraction > 0.0)) return {};
  const double seconds = std::chrono::duration<double>(elapsed).count() * (1.0 - fraction) / fraction;
  const long s = std::lround(std::max(0.0, seconds));
  char buf[48];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "ETA %ld s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "ETA %ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "ETA %ld h %02ld min", s / 3600, s / 60 % 60);
  return buf;
}

ProgressBar::ProgressBar(bool enabled, std::string label)
    : enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::operator()(std::size_t done, std::size_t total, const std::string& extra) {
  if (!enabled_ || total == 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double fraction = static_cast<double>(done) / static_cast<double>(total);
  const std::string eta = done < total ? "  " + eta_text(now - start_, fraction) : std::string();
  if (tty_) {
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 30, filled = static_cast<int>(width * done / total);
    std::fprintf(stderr, "\r\033[K%s [%s%s] %3.0f%% %zu/%zu%s%s", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), 100.0 * fraction,
                 done, total, extra.c_str(), eta.c_str());
    if (done == total) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  } else {
    const std::size_t tenth = std::max<std::size_t>(1, total / 10);
    if (done % tenth == 0 || done == total)
      std::fprintf(stderr, "%s: %zu/%zu%s%s\n", label_.c_str(), done, total, extra.c_str(), eta.c_str());
  }
}

void RunProgress::step(const std::string& what) {
  if (done_ == 0) start_ = std::chrono::steady_clock::now();
  ++done_;
  what_ = what;
  within(0.0);
}

void RunProgress::within(double fraction) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100) && fraction > 0.0 && fraction < 1.0) return;
  last_ = now;
  // the whole: the runs done before this one, and `fraction` of this one
  const double overall = (static_cast<double>(done_ - 1) + fraction) / static_cast<double>(total_);
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %s %3.0f%%  %s", done_, total_, what_.c_str(), 100.0 * fraction,
               eta_text(now - start_, overall).c_str());
  std::fflush(stderr);
}

void RunProgress::finish() {
  if (enabled_ && done_ > 0) std::fprintf(stderr, "\r\033[K");
}

const robot::MetricSummary& find(const Summary& s, std::string_view name) {
  for (const auto& [n, v] : s)
    if (n == name) return v;
  throw std::out_of_range("no metric " + std::string(name));
}

namespace {

const std::map<std::string_view, const char*> metric_units{
    {"IAE_p", "m s"},    {"ISE_p", "m² s"},   {"RMS_p", "m"},          {"MAX_p", "m"},
    {"RMS_p_lap2", "m"}, {"MAX_p_lap2", "m"}, {"IAE_phi", "rad s"},    {"ISE_phi", "rad² s"},
    {"RMS_phi", "rad"},  {"MAX_phi", "rad"},  {"RMS_phi_lap2", "rad"}, {"MAX_phi_lap2", "rad"},
    {"IAE_ex", "m s"},   {"IAE_ey", "m s"},   {"Ts_p", "s"},           {"Ts_phi", "s"},
    {"TV_v", "m/s"},     {"TV_w", "rad/s"},   {"E_u", "SI² s"},        {"E_fb", "SI² s"}};

/// The metrics of the ensemble tables (all 20 go to the JSON and CSV).
const std::vector<std::string> shown_metrics{"IAE_p",        "RMS_p_lap2", "MAX_p", "MAX_p_lap2", "IAE_phi",
                                             "RMS_phi_lap2", "Ts_p",       "TV_w",  "E_fb"};

}  // namespace

void print_runs_table(std::ostream& os, const std::string& title,
                      const std::vector<const robot::Run*>& runs) {
  os << title << '\n';
  os << pad("metric", 14, false) << pad("unit", 8, false);
  for (const auto* r : runs) os << pad(r->controller, 11, true);
  os << '\n' << std::string(22 + 11 * runs.size(), '-') << '\n';
  for (std::size_t i = 0; i < robot::metric_count; ++i) {
    const auto name = robot::named_metrics(runs.front()->metrics)[i].first;
    os << pad(std::string(name), 14, false) << pad(metric_units.at(name), 8, false);
    for (const auto* r : runs) os << pad(show(robot::named_metrics(r->metrics)[i].second), 11, true);
    os << '\n';
  }
  os << '\n';
}

void print_summary_table(std::ostream& os, const std::vector<std::string>& metrics,
                         const std::vector<std::string>& controllers, const std::vector<Summary>& summaries,
                         std::size_t width, bool worst) {
  os << pad("metric", 14, false);
  for (const auto& c : controllers) os << pad(c, width, true);
  os << '\n' << std::string(14 + width * controllers.size(), '-') << '\n';
  for (const auto& m : metrics) {
    os << pad(m, 14, false);
    for (const auto& s : summaries) {
      const auto& v = find(s, m);
      os << pad(show(v.mean) + " ± " + show(v.stddev, "%.2g") + (worst ? " (" + show(v.max) + ")" : ""),
                width, true);
    }
    os << '\n';
  }
}

void print_table(std::ostream& os, const std::vector<std::string>& controllers,
                 const std::vector<Summary>& summaries) {
  print_summary_table(os, shown_metrics, controllers, summaries, 30, true);
}

nlohmann::ordered_json summary_json(const Summary& s, bool worst) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, v] : s) {
    auto& m = j[std::string(name)];
    m = {{"mean", json_number(v.mean)},
         {"std", json_number(v.stddev)},
         {"min", json_number(v.min)},
         {"max", json_number(v.max)}};
    if (worst) m["worst"] = json_number(v.max);
  }
  return j;
}

nlohmann::ordered_json spec_json(const robot::EnsembleSpec& spec, std::size_t members) {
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

std::string runs_csv(const robot::EnsembleResult& r) {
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

bool report_diverged(std::string_view program, const robot::EnsembleResult& r) {
  const std::size_t n = r.diverged();
  if (n == 0) return false;
  std::cerr << program << ": error: " << n << " of " << r.runs.size() << " runs diverged (";
  const char* sep = "";
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    const auto runs = r.of(c);
    const auto k = std::count_if(runs.begin(), runs.end(), robot::is_diverged);
    if (k > 0) std::cerr << sep << r.controllers[c] << ": " << k;
    if (k > 0) sep = ", ";
  }
  std::cerr << "); no statistics are written\n";
  return true;
}

std::string box_plots(const robot::EnsembleResult& r, const fs::path& dir, const std::string& name,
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
  std::vector<robot::BoxSeries> series;
  for (const auto& c : r.controllers) {  // "c*" = the tuned c
    const bool tuned = !c.empty() && c.back() == '*';
    series.push_back({tuned ? c.substr(0, c.size() - 1) : c, tuned, fs::path("boxplot") / (c + ".dat")});
  }
  std::vector<robot::BoxPanel> panels;
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    double peak = 0.0;
    for (const auto& m : r.runs) {
      const double v = robot::metric_values(m)[static_cast<std::size_t>(columns[k] - 1)];
      if (std::isfinite(v)) peak = std::max(peak, std::abs(v));
    }
    panels.push_back({metrics[k], metric_units.at(metrics[k]), columns[k], peak});
  }
  const robot::PlotScript script = robot::box_plot_script(name, title, series, panels, {*png, has_svg});
  const fs::path gp = dir / (name + ".gp");
  write_text(gp, script.text);
  std::string log;
  if (!run_gnuplot(gp, log)) return "gnuplot failed on " + gp.string() + ":\n" + log;
  return {};
}

}  // namespace report
