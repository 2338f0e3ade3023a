// The F-PID channel of examples/embedded (fpid.c, with K_P, K_I, K_D generated from
// rules/paper/{kp,ki,kd}.ini) against the C++ controller it reproduces: robot::PidChannel with
// robot::FuzzyGainScheduler, the same settings and the same seeded error sequence. In double (built
// with cc and with clang) the command and the three factors agree within 1e-12 at every step; in
// q15 the command stays within the schedulers' certified bounds times the PID's sensitivity
// (docs/codegen.md, "Embedded targets"; examples/embedded/README.md, "Fixed point").
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "embedded.hpp"
#include "fuzzy/io/description.hpp"
#include "robot/gain_scheduler.hpp"
#include "robot/pid_channel.hpp"

namespace {

using namespace codegen_test;

struct Channel {
  const char* label;
  robot::PidChannelConfig config;
  double step, tau;
  bool angular;
};

// The paper's three channels (rules/scenarios/paper.ini) and a motor-speed loop at 1 kHz
// (examples/embedded/demo.c).
const Channel channels[] = {
    {"x", {.gp = 6.0, .gi = 8.0, .gd = 0.1, .e_max = 0.10, .de_max = 0.20, .i_max = 0.10}, 0.01, 0.05, false},
    {"y", {.gp = 67.5, .gi = 62.5, .gd = 1.0, .e_max = 0.10, .de_max = 0.20, .i_max = 0.10}, 0.01, 0.05, false},
    {"phi", {.gp = 7.875, .gi = 0.4, .gd = 0.1, .e_max = 1.0, .de_max = 2.0, .i_max = 0.5}, 0.01, 0.05, true},
    {"motor", {.gp = 4, .gi = 8, .gd = 0.02, .e_max = 1, .de_max = 20, .i_max = 0.5}, 0.001, 0.005, false},
};

// A seeded error sequence of `n` steps: a random walk of steps up to e_max/4 with a jump of up to
// 3 e_max every 50 steps, so that E, DE and the integral reach their clamps and come back.
std::vector<double> error_sequence(const Channel& c, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> walk(-0.25, 0.25), jump(-3.0, 3.0);
  std::vector<double> e(n);
  double v = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    v = k % 50 == 49 ? jump(rng) * c.config.e_max : std::clamp(v + walk(rng) * c.config.e_max, -2.0 * c.config.e_max, 2.0 * c.config.e_max);
    e[k] = c.angular ? std::remainder(v, 2.0 * std::numbers::pi) : v;
  }
  return e;
}

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// The three paper engines.
const std::vector<fuzzy::Engine>& paper_engines() {
  static const std::vector<fuzzy::Engine> engines = [] {
    std::vector<fuzzy::Engine> e;
    for (const char* name : {"kp", "ki", "kd"})
      e.push_back(fuzzy::load_engine(source_path(std::string("rules/paper/") + name + ".ini").string()));
    return e;
  }();
  return engines;
}

// K_P, K_I, K_D generated in `scalar` into `dir`, compiled with examples/embedded/`channel` and the
// test's `driver` into dir/driver (REQUIREs a clean compile). Returns the generated headers.
std::vector<std::string> build_channel(const std::string& cc, const fs::path& dir, fuzzy::CScalar scalar,
                                       const std::string& channel, const std::string& driver) {
  std::string sources;
  std::vector<std::string> headers;
  const char* names[] = {"kp", "ki", "kd"};
  for (std::size_t i = 0; i < 3; ++i) {
    const fuzzy::GeneratedC g = fuzzy::generate_c(paper_engines()[i], options(names[i], scalar));
    write_generated(dir, names[i], g);
    headers.push_back(g.header);
    sources += " " + quote((dir / (std::string(names[i]) + ".c")).string());
  }
  const std::string cmd = quote(cc) + " " + strict_flags + " -O2 -I" + quote(dir.string()) + " -I" +
                          quote(source_path("examples/embedded").string()) + " " +
                          quote(source_path("examples/embedded/" + channel).string()) + " " +
                          quote(source_path("tests/codegen/embedded/" + driver).string()) + sources + " -o " +
                          quote((dir / "driver").string()) + " -lm";
  const Result built = run(cmd, dir);
  INFO(cmd << "\n" << built.output);
  REQUIRE(built.status == 0);
  REQUIRE(built.output.empty());
  return headers;
}

// Runs dir/driver on `text` (written to dir/steps_in.txt) and returns its output.
std::string run_channel(const fs::path& dir, const std::string& text) {
  write_file(dir / "steps_in.txt", text);
  const Result ran = run(quote((dir / "driver").string()) + " " + quote((dir / "steps_in.txt").string()) + " > " +
                             quote((dir / "steps_out.txt").string()),
                         dir);
  INFO(ran.output);
  REQUIRE(ran.status == 0);
  return read_file(dir / "steps_out.txt");
}

TEST_CASE("fpid_double_vs_robot", "[codegen][embedded]") {
  const std::string which = GENERATE(as<std::string>{}, "cc", "clang");
  const auto cc = compiler(which);
  if (!cc) {
    WARN("skipped: " << which << " not found");
    return;
  }
  const fs::path dir = fresh_dir("fpid_double_" + which);
  build_channel(*cc, dir, fuzzy::CScalar::double_, "fpid.c", "fpid_driver.c");
  const auto& engines = paper_engines();

  unsigned seed = 1;
  for (const Channel& c : channels) {
    SECTION(c.label) {
      const std::vector<double> e = error_sequence(c, 20000, seed);
      std::string text;
      for (double v : {c.config.gp, c.config.gi, c.config.gd, c.config.e_max, c.config.de_max, c.config.i_max,
                       c.step, c.tau, c.angular ? 1.0 : 0.0})
        text += hex(v) + " ";
      text += "\n";
      for (double v : e) text += hex(v) + "\n";
      std::istringstream steps(run_channel(dir, text));

      robot::PidChannel channel(c.config, c.step, c.tau, c.angular);
      robot::FuzzyGainScheduler scheduler(engines[0], engines[1], engines[2]);
      double worst = 0.0;
      for (std::size_t k = 0; k < e.size(); ++k) {
        const robot::PidSignals& s = channel.advance(e[k]);
        const robot::GainFactors f = scheduler.factors(s.E, s.DE);
        const double u = channel.output(f);
        std::string w[4];
        REQUIRE(steps >> w[0] >> w[1] >> w[2] >> w[3]);
        double got[4];
        for (int i = 0; i < 4; ++i) got[i] = std::strtod(w[i].c_str(), nullptr);
        const double want[4] = {u, f.kp, f.ki, f.kd};
        for (int i = 0; i < 4; ++i) {
          INFO("channel " << c.label << ", step " << k << ", e = " << e[k] << ", quantity " << i);
          const double d = std::abs(got[i] - want[i]) / std::max(1.0, std::abs(want[i]));
          REQUIRE(d <= 1e-12);
          worst = std::max(worst, d);
        }
      }
      std::string rest;
      REQUIRE_FALSE(steps >> rest);
      WARN(which << ", channel " << c.label << ": " << e.size() << " steps, max relative difference " << worst);
    }
    ++seed;
  }
}

// The value of `#define NAME` in a generated header (a number, as C writes it).
double header_define(const std::string& header, const std::string& name) {
  const auto at = header.find("#define " + name + " ");
  REQUIRE(at != std::string::npos);
  return std::strtod(header.c_str() + at + name.size() + 9, nullptr);
}

TEST_CASE("fpid_q15_vs_robot", "[codegen][embedded]") {
  const auto cc = compiler("cc");
  if (!cc) {
    WARN("skipped: cc not found");
    return;
  }
  const fs::path dir = fresh_dir("fpid_q15");
  const std::vector<std::string> headers =
      build_channel(*cc, dir, fuzzy::CScalar::q15, "fpid_q15.c", "fpidq_driver.c");
  double bound[3];
  const char* upper[] = {"KP", "KI", "KD"};
  for (int g = 0; g < 3; ++g) bound[g] = header_define(headers[g], std::string(upper[g]) + "_ERROR_BOUND");
  // the schedulers' input format, real = q 2^-F, as K_P's header states it ("input 0 e: F = 14, ...")
  const auto f_at = headers[0].find(": F = ");
  REQUIRE(f_at != std::string::npos);
  const int in_frac = std::atoi(headers[0].c_str() + f_at + 6);

  // Settings whose every step before the schedulers is exact in the channel's formats
  // (fpid_q15.h): Ts = 2^-7, tau = 0, e_max = 1/8, de_max = 4, i_max = 1/16, gains multiples of 2^-16,
  // errors multiples of 2^-16. Then |u - u_robot| is bounded by the schedulers' certified bounds
  // times |G s| plus the roundings of the products (2^-17 (|s| + 1) per term, 2^-17 F_KI G_I).
  const Channel c{"q15", {.gp = 6, .gi = 8, .gd = 0.125, .e_max = 0.125, .de_max = 4, .i_max = 0.0625},
                  0.0078125, 0.0, false};
  std::vector<double> e = error_sequence(c, 20000, 7);
  std::string text;
  for (double v : {c.config.gp, c.config.gi, c.config.gd, c.config.e_max, c.config.de_max, c.config.i_max, c.step,
                   c.tau})
    text += hex(v) + " ";
  text += "\n";
  for (double& v : e) {
    const long q = std::lround(std::ldexp(v, 16));
    v = std::ldexp(static_cast<double>(q), -16);
    text += std::to_string(q) + "\n";
  }
  std::istringstream steps(run_channel(dir, text));

  const auto& engines = paper_engines();
  robot::PidChannel channel(c.config, c.step, c.tau, c.angular);
  robot::FuzzyGainScheduler scheduler(engines[0], engines[1], engines[2]);
  const double half_q16 = std::ldexp(1.0, -17);
  double worst_ratio = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const robot::PidSignals& s = channel.advance(e[k]);
    const robot::GainFactors f = scheduler.factors(s.E, s.DE);
    const double u = channel.output(f);
    int status = -1;
    long uq = 0, eq = 0, deq = 0;
    std::string w[3];
    REQUIRE(steps >> status >> uq >> eq >> deq >> w[0] >> w[1] >> w[2]);
    INFO("step " << k << ", e = " << e[k] << ", E = " << s.E << ", DE = " << s.DE);
    REQUIRE(status == 0);
    // the schedulers' inputs are exact: E and DE in their input format
    REQUIRE(std::ldexp(static_cast<double>(eq), -in_frac) == s.E);
    REQUIRE(std::ldexp(static_cast<double>(deq), -in_frac) == s.DE);
    const double got_f[3] = {std::strtod(w[0].c_str(), nullptr), std::strtod(w[1].c_str(), nullptr),
                             std::strtod(w[2].c_str(), nullptr)};
    const double want_f[3] = {f.kp, f.ki, f.kd};
    const double gain[3] = {c.config.gp, c.config.gi, c.config.gd};
    const double signal[3] = {s.e, s.integral, s.derivative};
    double allowed = 1e-12 * (1.0 + std::abs(u)) + half_q16 * got_f[1] * gain[1];
    for (int g = 0; g < 3; ++g) {
      REQUIRE(std::abs(got_f[g] - want_f[g]) <= bound[g]);
      allowed += bound[g] * std::abs(gain[g] * signal[g]) + half_q16 * (std::abs(signal[g]) + 1.0);
    }
    const double diff = std::abs(std::ldexp(static_cast<double>(uq), -16) - u);
    REQUIRE(diff <= allowed);
    worst = std::max(worst, diff);
    worst_ratio = std::max(worst_ratio, diff / allowed);
  }
  std::string rest;
  REQUIRE_FALSE(steps >> rest);
  WARN("q15 channel: " << e.size() << " steps, max |u - u_robot| " << worst << " (" << worst_ratio
                       << " of the bound); schedulers' bounds " << bound[0] << ", " << bound[1] << ", " << bound[2]);
}

}  // namespace
