// fuzzy_bench: this engine against fuzzylite 6.0, side by side in one process, on one fixed seeded
// set of random points (docs/performance.md).
//
//   build/bench/fuzzy_bench --benchmark_repetitions=5
//
// Cases (each Google Benchmark iteration is one evaluation of the next point, cycling through the
// same points from the first one in every repetition; the three schedulers and the simulation
// count one control step / one run per iteration):
//   K_P/...          the paper's K_P engine (rules/paper/kp.ini)
//   KP+KI+KD/...     the three gain schedulers of one control step (rules/paper/{kp,ki,kd}.ini)
//   FLC/...          the conventional fuzzy PD controller (rules/paper/flc.ini)
//   343rules/...     3 inputs x 7 terms, a generated 343-rule table (built in code)
//   gaussian/...     K_P with gaussian output terms (our centroid is integrated adaptively)
//   K_P/specialised  a hand-written evaluator of the K_P table only (the floor)
//   K_P/generated    the C that `fuzzy codegen rules/paper/kp.ini` writes (docs/codegen.md), compiled
//                    as C99 into this binary (kp.h, kp.c, generated at build time)
//   K_P/table33, K_P/table65, K_P/table33-uniform  the compiled control surface of K_P
//                    (fuzzy::SurfaceTable, bilinear on 33x33 and 65x65 graded nodes, 33x33 uniform
//                    ones), with its certified maximum error
//   K_P/ours-batch*  Engine::evaluate_batch on the points: 4096 rows with the caller's workspace
//                    (CPU time), 65536 rows with 1 thread and with all cores (wall-clock time)
//   fpid_60s/ours    one 60 s run at 100 Hz of the F-PID tracking controller (needs robot::robot)
// Engines: ours (fuzzy::Engine, exact centroid), fuzzylite@100 (its default Centroid resolution),
// fuzzylite@2000 (the resolution at which it reaches ~1e-6 on K_P). The fuzzylite engines are
// written as FLL text from the same EngineSpec (same triangles, printed with 17 digits; --dump-fll
// prints them) and read with fl::FllImporter.
//
// After the table: every case is timed again in short interleaved rounds (each round times every
// case once, ~20 ms each, in a shuffled order; thread CPU time), because on a shared machine the
// load changes between Google Benchmark's long repetitions. Then a table of both medians, one line
// per ratio "speedup K_P vs fuzzylite@100: 57.3x" (the other engine's median over ours, from the
// interleaved rounds of this run), the same ratios from the Google Benchmark medians, and the
// accuracy on the points.
//
// Extra options (removed before Google Benchmark sees the arguments):
//   --dump-fll        print the FLL text given to fuzzylite and exit
//   --show-all-rows   print every repetition and aggregate, not only the median rows
//   --rounds=N        interleaved rounds after the table (default 21; 0: ratios from the Google
//                     Benchmark medians)
//   --block-ms=T      target CPU time per case per round (default 20)
// Defaults added before the user's arguments (so the user's win): --benchmark_repetitions=5,
// --benchmark_enable_random_interleaving=true. Times are CPU times (the benchmark thread's).
#include <benchmark/benchmark.h>
#ifdef FUZZY_BENCH_HAVE_GENERATED
#include "kp.h"
#endif
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "fuzzy/fuzzy.hpp"

#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif
#ifdef FUZZY_BENCH_HAVE_ROBOT
#include <robot/experiment.hpp>
#include <robot/scenario.hpp>
#include <robot/simulator.hpp>
#endif

// ---------------------------------------------------------------------------------------------
// Counting global allocation functions: every operator new in this binary (ours, fuzzylite's,
// the standard library's) goes through here.

// GCC 12 flags free() in a replaced operator delete as mismatched (a false positive).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<std::uint64_t> g_allocations{0};
std::uint64_t allocations() noexcept { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

using Point = std::array<double, 3>;

// ---------------------------------------------------------------------------------------------
// The points: uniform in [-1, 1]^3 from a fixed seed, generated once. Two-input engines use the
// first two coordinates. The conversion to double is written out (not std::uniform_real_distribution)
// so the points are the same with every standard library.
constexpr std::size_t kPointCount = 4096;
constexpr std::uint64_t kSeed = 20160512;

std::vector<Point> make_points() {
  std::mt19937_64 gen(kSeed);
  auto u = [&] { return -1.0 + 2.0 * (static_cast<double>(gen() >> 11) * 0x1.0p-53); };
  std::vector<Point> p(kPointCount);
  for (Point& x : p) x = {u(), u(), u()};
  return p;
}

const std::vector<Point>& points() {
  static const std::vector<Point> p = make_points();
  return p;
}

std::string root() {
  if (const char* r = std::getenv("FUZZYTRACK_SOURCE_DIR")) return r;
  return FUZZYTRACK_SOURCE_DIR;
}

// ---------------------------------------------------------------------------------------------
// Engines built in code.

// K_P with gaussian output terms of the same half-width at half maximum as its triangles (1/6).
fuzzy::EngineSpec gaussian_spec(fuzzy::EngineSpec kp) {
  const double sigma = (1.0 / 6.0) / std::sqrt(2.0 * std::log(2.0));
  kp.name = "kp_gaussian";
  for (fuzzy::Term& t : kp.outputs.at(0).terms) {
    const auto& tri = std::get<fuzzy::Triangle>(t.mf);
    t.mf = fuzzy::Gaussian{tri.b, sigma};
  }
  return kp;
}

// 3 inputs x 7 triangle terms (a uniform partition of [-1, 1], shoulders reaching past the range as
// in the paper's engines), output u with the same 7 terms, and the generated table
// u = term round((i + j + k) / 3): a 3-D diagonal table like the MacVicar-Whelan FLC's.
fuzzy::EngineSpec rules343_spec() {
  static const char* const names[7] = {"NB", "NM", "NS", "Z", "PS", "PM", "PB"};
  auto terms = [] {
    std::vector<fuzzy::Term> t;
    for (int k = 0; k < 7; ++k) {
      const double p = -1.0 + k / 3.0;
      t.push_back({names[k], fuzzy::Triangle{p - 1.0 / 3.0, p, p + 1.0 / 3.0}});
    }
    return t;
  };
  fuzzy::EngineSpec s;
  s.name = "rules343";
  for (const char* v : {"x1", "x2", "x3"}) s.inputs.push_back({v, -1.0, 1.0, terms()});
  s.outputs.push_back({"u", -1.0, 1.0, terms()});
  s.outputs[0].default_value = 0.0;
  using fuzzy::Condition;
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t j = 0; j < 7; ++j) {
      for (std::size_t k = 0; k < 7; ++k) {
        fuzzy::Rule r;
        r.antecedent = Condition::is(0, i) && Condition::is(1, j) && Condition::is(2, k);
        r.consequent = {{0, (i + j + k + 1) / 3}};
        s.rules.push_back(std::move(r));
      }
    }
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// The floor: an evaluator specialised by hand to the K_P table. Inputs are uniform triangle
// partitions of [-1, 1] (peaks every 0.5), so exactly two adjacent terms are nonzero, found by
// arithmetic, and only the 2x2 block of rules they index can fire. The output terms are a uniform
// partition with peaks c_k = k/3: on each cell [c_k, c_k+1] only terms k (falling) and k+1 (rising)
// are nonzero, and with s = (z - c_k)/h the aggregated set is g(s) = max(min(A, 1-s), min(B, s)).
// Since max(f, g) = f + g - min(f, g) and min(min(A, 1-s), min(B, s)) = min(A, B, s, 1-s), its
// area and first moment on the cell are closed form:
//   ∫g = F0(A) + F0(B) - H(m),  ∫s·g = F1(A) + F0(B) - F1(B) - H(m)/2,  m = min(A, B),
//   F0(a) = a - a²/2, F1(a) = (1 - (1-a)³)/6, H(m) = m - m² (m < 1/2), 1/4 otherwise.
namespace specialised {

// kp.rules: rows e, columns de; 0 = ZE, 1 = PS, 2 = PM, 3 = PL.
constexpr int kTable[5][5] = {
    {0, 1, 1, 1, 0}, {1, 1, 2, 1, 1}, {2, 1, 2, 2, 2}, {2, 2, 2, 1, 3}, {3, 2, 2, 1, 3}};

inline void locate(double x, int& i, double& f) noexcept {
  x = x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x);  // the engine clamps out-of-range inputs
  const double t = (x + 1.0) * 2.0;
  int k = static_cast<int>(t);
  if (k > 3) k = 3;
  i = k;
  f = t - k;
}
inline double F0(double a) noexcept { return a - 0.5 * a * a; }
inline double F1(double a) noexcept {
  const double u = 1.0 - a;
  return (1.0 - u * u * u) * (1.0 / 6.0);
}
inline double H(double m) noexcept { return m >= 0.5 ? 0.25 : m - m * m; }

inline double kp(double e, double de) noexcept {
  int i, j;
  double fe, fd;
  locate(e, i, fe);
  locate(de, j, fd);
  const double me[2] = {1.0 - fe, fe}, md[2] = {1.0 - fd, fd};
  double a[4] = {0.0, 0.0, 0.0, 0.0};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      const double d = std::min(me[r], md[c]);
      double& t = a[kTable[i + r][j + c]];
      t = std::max(t, d);
    }
  }
  double num = 0.0, den = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double A = a[k], B = a[k + 1];
    const double hm = H(std::min(A, B));
    const double i0 = F0(A) + F0(B) - hm;
    const double i1 = F1(A) + F0(B) - F1(B) - 0.5 * hm;
    num += k * i0 + i1;
    den += i0;
  }
  return (1.0 / 3.0) * num / den;
}

}  // namespace specialised

// ---------------------------------------------------------------------------------------------
// Our engine: one engine and its workspace.
struct Ours {
  fuzzy::Engine engine;
  fuzzy::Workspace ws;
  explicit Ours(fuzzy::EngineSpec spec) : engine(std::move(spec)), ws(engine.make_workspace()) {}
  double operator()(const Point& p) noexcept {
    double out[1];
    engine.evaluate(std::span<const double>(p.data(), engine.input_count()), out, ws);
    return out[0];
  }
};

// The batch call on the points (first two coordinates), `copies` times over, as contiguous rows.
// threads == 1: the caller's-workspace overload (noexcept, allocation-free); otherwise the threaded
// overload (threads == 0: all cores).
struct Batch {
  const fuzzy::Engine* engine;
  unsigned threads;
  fuzzy::Workspace ws;
  std::vector<double> in, out;
  Batch(const fuzzy::Engine& e, std::size_t copies, unsigned t) : engine(&e), threads(t), ws(e.make_workspace()) {
    for (std::size_t c = 0; c < copies; ++c) {
      for (const Point& p : points()) in.insert(in.end(), p.begin(), p.begin() + static_cast<std::ptrdiff_t>(e.input_count()));
    }
    out.resize(in.size() / e.input_count() * e.output_count());
  }
  std::size_t rows() const { return out.size() / engine->output_count(); }
  double run() {
    if (threads == 1) {
      engine->evaluate_batch(in, out, ws);
    } else {
      engine->evaluate_batch(in, out, threads);
    }
    return out[out.size() / 2];
  }
};

// ---------------------------------------------------------------------------------------------
// fuzzylite: the same spec as FLL text.
std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string fll_term(const fuzzy::Term& t) {
  if (const auto* tr = std::get_if<fuzzy::Triangle>(&t.mf)) {
    return "  term: " + t.name + " Triangle " + fmt(tr->a) + " " + fmt(tr->b) + " " + fmt(tr->c) + "\n";
  }
  if (const auto* g = std::get_if<fuzzy::Gaussian>(&t.mf)) {
    return "  term: " + t.name + " Gaussian " + fmt(g->mean) + " " + fmt(g->sigma) + "\n";
  }
  throw std::runtime_error("fll_term: only triangles and gaussians are written");
}

std::string to_fll(const fuzzy::EngineSpec& s, int resolution) {
  if (s.conjunction != fuzzy::TNorm::minimum || s.disjunction != fuzzy::SNorm::maximum ||
      s.implication != fuzzy::TNorm::minimum || s.aggregation != fuzzy::SNorm::maximum) {
    throw std::runtime_error("to_fll: only min/max/min/max engines are written");
  }
  std::string o = "Engine: " + s.name + "\n";
  for (const auto& v : s.inputs) {
    o += "InputVariable: " + v.name + "\n  enabled: true\n  range: " + fmt(v.min) + " " + fmt(v.max) +
         "\n  lock-range: false\n";
    for (const auto& t : v.terms) o += fll_term(t);
  }
  for (const auto& v : s.outputs) {
    o += "OutputVariable: " + v.name + "\n  enabled: true\n  range: " + fmt(v.min) + " " + fmt(v.max) +
         "\n  lock-range: false\n  aggregation: Maximum\n  defuzzifier: Centroid " +
         std::to_string(resolution) + "\n  default: " + fmt(v.fallback()) + "\n  lock-previous: false\n";
    for (const auto& t : v.terms) o += fll_term(t);
  }
  o += "RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n"
       "  implication: Minimum\n  activation: General\n";
  for (const auto& r : s.rules) o += "  rule: " + fuzzy::to_string(r, s.inputs, s.outputs) + "\n";
  return o;
}

#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
struct Fl {
  std::unique_ptr<fl::Engine> engine;
  std::vector<fl::InputVariable*> in;
  fl::OutputVariable* out = nullptr;
  Fl(const fuzzy::EngineSpec& s, int resolution) {
    engine.reset(fl::FllImporter().fromString(to_fll(s, resolution)));
    std::string status;
    if (!engine->isReady(&status)) throw std::runtime_error("fuzzylite engine not ready: " + status);
    for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i) in.push_back(engine->getInputVariable(i));
    out = engine->getOutputVariable(0);
  }
  double operator()(const Point& p) {
    for (std::size_t i = 0; i < in.size(); ++i) in[i]->setValue(p[i]);
    engine->process();
    return out->getValue();
  }
};
#endif

// ---------------------------------------------------------------------------------------------
// All engines of the run, built once in main before the benchmarks are registered.
struct Case {
  std::string label;  // as in the ratio lines
  std::string key;    // benchmark name prefix
  fuzzy::EngineSpec spec;
};

// The three schedulers of one control step, evaluated at the same point.
template <class E>
struct Sum3 {
  std::array<E*, 3> e{};
  double operator()(const Point& p) { return (*e[0])(p) + (*e[1])(p) + (*e[2])(p); }
};

struct SpecialisedKP {
  double operator()(const Point& p) const noexcept { return specialised::kp(p[0], p[1]); }
};

#ifdef FUZZY_BENCH_HAVE_GENERATED
// The generated K_P (kp.h declares it extern "C").
struct GeneratedKP {
  double operator()(const Point& p) const noexcept {
    double out[KP_OUTPUTS];
    kp_evaluate(p.data(), out);
    return out[0];
  }
};
#endif

// The compiled control surface (fuzzy/surface_table.hpp).
struct Table {
  fuzzy::SurfaceTable t;
  double operator()(const Point& p) const noexcept { return t(p[0], p[1]); }
};

struct World {
  std::vector<Case> cases;                             // single-engine cases
  std::map<std::string, std::unique_ptr<Ours>> ours;  // by key
  std::array<std::unique_ptr<Ours>, 3> sched;          // kp, ki, kd
  SpecialisedKP specialised;
#ifdef FUZZY_BENCH_HAVE_GENERATED
  GeneratedKP generated;
#endif
  std::vector<std::pair<std::string, std::unique_ptr<Table>>> tables;  // (name suffix, table)
  Sum3<Ours> sched_ours;
#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
  std::map<std::string, std::unique_ptr<Fl>> fl100, fl2000;
  std::array<std::unique_ptr<Fl>, 3> sched100, sched2000;
  Sum3<Fl> sched_fl100, sched_fl2000;
#endif
};
World g;

// One benchmark iteration = one call of `f` on the next point; allocations counted over the loop.
template <class F>
void run_points(benchmark::State& state, F& f) {
  const auto& pts = points();
  std::size_t i = 0;
  const std::uint64_t a0 = allocations();
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(pts[i]));
    if (++i == pts.size()) i = 0;
  }
  const std::uint64_t a1 = allocations();
  state.counters["allocs/eval"] =
      static_cast<double>(a1 - a0) / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
}

// The cases as functors: registered with Google Benchmark and kept for the interleaved re-timing.
struct Timed {
  std::string name;
  std::function<double(std::size_t count, std::size_t& cursor)> block;  // `count` iterations
  bool wall = false;  // timed in wall-clock time (multi-threaded cases); else thread CPU time
};
std::vector<Timed> g_timed;
std::set<std::string> g_wall;  // names of the wall-clock cases

template <class F>
void add_case(const std::string& name, F* f) {
  benchmark::RegisterBenchmark(name.c_str(), [f](benchmark::State& s) { run_points(s, *f); })
      ->Unit(benchmark::kNanosecond);
  g_timed.push_back({name, [f](std::size_t count, std::size_t& cursor) {
                       const auto& pts = points();
                       double acc = 0.0;
                       for (std::size_t k = 0; k < count; ++k) {
                         acc += (*f)(pts[cursor]);
                         if (++cursor == pts.size()) cursor = 0;
                       }
                       return acc;
                     }});
}

double wall_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

double thread_cpu_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

// ---------------------------------------------------------------------------------------------
// Reporter: keeps the CPU time of every repetition (to compute the medians and ratios here) and
// prints the console table at the end in registration order (with random interleaving the runs
// arrive shuffled): the median rows when repeated, every row with --show-all-rows.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  MedianReporter(OutputOptions o, bool all_rows) : ConsoleReporter(o), all_rows_(all_rows) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) {
        if (!r.error_occurred) {
          const double t = g_wall.count(r.run_name.function_name) ? r.GetAdjustedRealTime() : r.GetAdjustedCPUTime();
          samples_[r.run_name.function_name].push_back(t * 1e9 / benchmark::GetTimeUnitMultiplier(r.time_unit));
          for (const auto& [k, c] : r.counters) {
            if (k.rfind("allocs/", 0) == 0) {
              double& m = allocs_[r.run_name.function_name];
              m = std::max(m, c.value);
            }
          }
        }
        if (r.repetitions > 1 && !all_rows_) continue;
      } else if (!all_rows_ && r.aggregate_name != "median") {
        continue;
      }
      rows_.push_back(r);
    }
  }

  void Finalize() override {
    std::stable_sort(rows_.begin(), rows_.end(), [](const Run& a, const Run& b) {
      return a.family_index < b.family_index;
    });
    if (!rows_.empty()) ConsoleReporter::ReportRuns(rows_);
    ConsoleReporter::Finalize();
  }

  /// Median CPU ns per iteration of benchmark `name`, or nullopt when it did not run.
  std::optional<double> median(const std::string& name) const {
    auto it = samples_.find(name);
    if (it == samples_.end() || it->second.empty()) return std::nullopt;
    return quantile(it->second, 0.5);
  }
  static double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
  }
  const std::map<std::string, std::vector<double>>& samples() const { return samples_; }
  double allocs(const std::string& name) const {
    auto it = allocs_.find(name);
    return it == allocs_.end() ? std::nan("") : it->second;
  }
  /// Benchmark names in registration order.
  std::vector<std::string> order() const {
    std::vector<std::pair<std::int64_t, std::string>> v;
    for (const Run& r : rows_) v.push_back({r.family_index, r.run_name.function_name});
    std::stable_sort(v.begin(), v.end());
    std::vector<std::string> names;
    for (const auto& [i, nm] : v) {
      if (names.empty() || names.back() != nm) names.push_back(nm);
    }
    return names;
  }

 private:
  bool all_rows_;
  std::vector<Run> rows_;
  std::map<std::string, std::vector<double>> samples_;
  std::map<std::string, double> allocs_;  // the largest allocs/eval (or /run) of any repetition
};

std::string ratio_text(double r) {
  char b[32];
  std::snprintf(b, sizeof b, r < 10.0 ? "%.2fx" : "%.1fx", r);
  return b;
}

#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

template <class F>
std::vector<double> eval_all(F& f) {
  std::vector<double> r;
  r.reserve(points().size());
  for (const Point& p : points()) r.push_back(f(p));
  return r;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  // Our options out, defaults in front of the user's arguments.
  bool dump_fll = false, all_rows = false;
  int rounds = 21;
  double block_ms = 20.0;
  std::vector<char*> args{argv[0]};
  static char rep[] = "--benchmark_repetitions=5";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  args.push_back(rep);
  args.push_back(interleave);
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--dump-fll") == 0) {
      dump_fll = true;
    } else if (std::strcmp(argv[i], "--show-all-rows") == 0) {
      all_rows = true;
    } else if (std::strncmp(argv[i], "--rounds=", 9) == 0) {
      rounds = std::max(0, std::atoi(argv[i] + 9));
    } else if (std::strncmp(argv[i], "--block-ms=", 11) == 0) {
      block_ms = std::max(0.1, std::atof(argv[i] + 11));
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  const std::string paper = root() + "/rules/paper/";
  try {
    const fuzzy::EngineSpec kp = fuzzy::read_engine_spec(paper + "kp.ini");
    g.cases.push_back({"K_P", "K_P", kp});
    g.cases.push_back({"FLC", "FLC", fuzzy::read_engine_spec(paper + "flc.ini")});
    g.cases.push_back({"343-rule", "343rules", rules343_spec()});
    g.cases.push_back({"gaussian K_P", "gaussian", gaussian_spec(kp)});
    const char* sched_files[3] = {"kp.ini", "ki.ini", "kd.ini"};
    std::array<fuzzy::EngineSpec, 3> sched_specs;
    for (int k = 0; k < 3; ++k) sched_specs[k] = fuzzy::read_engine_spec(paper + sched_files[k]);

    if (dump_fll) {
      for (const Case& c : g.cases) std::printf("# %s\n%s\n", c.label.c_str(), to_fll(c.spec, 100).c_str());
      for (const auto& s : sched_specs) std::printf("# scheduler %s\n%s\n", s.name.c_str(), to_fll(s, 100).c_str());
      return 0;
    }

    for (const Case& c : g.cases) g.ours[c.key] = std::make_unique<Ours>(c.spec);
    for (int k = 0; k < 3; ++k) g.sched[k] = std::make_unique<Ours>(sched_specs[k]);
#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
    for (const Case& c : g.cases) {
      g.fl100[c.key] = std::make_unique<Fl>(c.spec, 100);
      g.fl2000[c.key] = std::make_unique<Fl>(c.spec, 2000);
    }
    for (int k = 0; k < 3; ++k) {
      g.sched100[k] = std::make_unique<Fl>(sched_specs[k], 100);
      g.sched2000[k] = std::make_unique<Fl>(sched_specs[k], 2000);
    }
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzzy_bench: setup failed: %s\n", e.what());
    return 1;
  }

  std::printf("fuzzy_bench: %zu points uniform in [-1, 1]^3, seed %llu (2-input engines use the first two"
              " coordinates)\n",
              points().size(), static_cast<unsigned long long>(kSeed));
#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
  std::printf("fuzzylite: %s, Centroid resolution 100 (its default) and 2000\n", fl::fuzzylite::version().c_str());
#else
  std::printf("fuzzylite: NOT FOUND at build time (install libfuzzylite-dev and reconfigure): the fuzzylite"
              " cases, their ratios and the accuracy comparison are left out of this binary\n");
#endif

  // The floor must agree with the engine before it is timed.
  {
    Ours& kp = *g.ours["K_P"];
    double worst = 0.0;
    for (const Point& p : points()) worst = std::max(worst, std::fabs(specialised::kp(p[0], p[1]) - kp(p)));
    std::printf("specialised K_P evaluator vs fuzzy::Engine: max |diff| = %.3g on the points (must be <= 1e-12)\n",
                worst);
    if (!(worst <= 1e-12)) {
      std::fprintf(stderr, "fuzzy_bench: the specialised evaluator disagrees with the engine\n");
      return 1;
    }
  }
#ifdef FUZZY_BENCH_HAVE_GENERATED
  // The generated code computes what the engine computes, to the bit (docs/codegen.md).
  {
    Ours& kp = *g.ours["K_P"];
    std::size_t differ = 0;
    for (const Point& p : points()) differ += g.generated(p) == kp(p) ? 0 : 1;
    std::printf("generated K_P (C99) vs fuzzy::Engine: %zu of %zu points differ (must be 0)\n", differ, points().size());
    if (differ != 0) {
      std::fprintf(stderr, "fuzzy_bench: the generated K_P disagrees with the engine\n");
      return 1;
    }
  }
#endif

  // The compiled K_P surfaces: certified when built; their error on the points as well.
  std::vector<std::string> table_lines;
  using Placement = fuzzy::SurfaceTable::Placement;
  for (const auto& [nodes, placement] : {std::pair{33u, Placement::graded}, std::pair{65u, Placement::graded},
                                         std::pair{33u, Placement::uniform}}) {
    const double t0 = wall_ns();
    auto t = std::make_unique<Table>(Table{fuzzy::SurfaceTable::compile(
        g.ours["K_P"]->engine, {.grid_x = nodes, .grid_y = nodes, .placement = placement})});
    const std::string suffix = std::to_string(nodes) + (placement == Placement::uniform ? "-uniform" : "");
    const double built = (wall_ns() - t0) / 1e9;
    double worst = 0.0;
    for (const Point& p : points()) worst = std::max(worst, std::fabs((*t)(p) - (*g.ours["K_P"])(p)));
    char line[300];
    std::snprintf(line, sizeof line,
                  "K_P table%s (%zux%zu, %zu KiB of doubles): certified max error %.4g (attained %.4g), max error on"
                  " the points %.4g; compiled and certified in %.2f s (%zu boxes)",
                  suffix.c_str(), std::size_t{nodes}, std::size_t{nodes}, nodes * nodes * sizeof(double) / 1024,
                  t->t.certified_error(), t->t.attained_error(), worst, built,
                  t->t.boxes());
    table_lines.push_back(line);
    std::printf("%s\n", line);
    if (!(worst <= t->t.certified_error())) {
      std::fprintf(stderr, "fuzzy_bench: a table's error on the points exceeds its certificate\n");
      return 1;
    }
    g.tables.emplace_back(suffix, std::move(t));
  }

  // Accuracy against fuzzylite on the same points (ours is exact; for the gaussian engine it is
  // adaptive to 1e-12 relative).
  std::vector<std::string> accuracy_lines;
#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
  auto accuracy = [&](const std::string& label, auto& ours, auto& f100, auto& f2000) {
    const auto a = eval_all(ours), b = eval_all(f100), c = eval_all(f2000);
    char line[200];
    std::snprintf(line, sizeof line, "max |ours - fuzzylite@100| %s: %.2e   max |ours - fuzzylite@2000| %s: %.2e",
                  label.c_str(), max_abs_diff(a, b), label.c_str(), max_abs_diff(a, c));
    accuracy_lines.push_back(line);
  };
  for (const Case& c : g.cases) accuracy(c.label, *g.ours[c.key], *g.fl100[c.key], *g.fl2000[c.key]);
  for (int k = 0; k < 3; ++k) {
    const std::string label = "scheduler " + g.sched[k]->engine.spec().name;
    accuracy(label, *g.sched[k], *g.sched100[k], *g.sched2000[k]);
  }
  // An independent reference for our own error: fuzzylite's midpoint rule at resolution 100000
  // (error ~1e-10 here, falling as 1/N^2) on the first kRefPoints points.
  {
    constexpr std::size_t kRefPoints = 512;
    for (const char* key : {"K_P", "gaussian"}) {
      const Case& c = *std::find_if(g.cases.begin(), g.cases.end(), [&](const Case& x) { return x.key == key; });
      Fl ref(c.spec, 100000);
      Ours& o = *g.ours[c.key];
      double worst = 0.0;
      for (std::size_t i = 0; i < kRefPoints; ++i) worst = std::max(worst, std::fabs(o(points()[i]) - ref(points()[i])));
      char line[200];
      std::snprintf(line, sizeof line, "max |ours - fuzzylite@100000| %s (first %zu points): %.2e", c.label.c_str(),
                    kRefPoints, worst);
      accuracy_lines.push_back(line);
    }
  }
  for (const auto& l : accuracy_lines) std::printf("%s\n", l.c_str());
#endif
  std::fflush(stdout);

  // ---- registration ------------------------------------------------------------------------
  // Every case is registered with Google Benchmark and kept in g_timed for the interleaved
  // re-timing after it.
  using benchmark::kMicrosecond;
  using benchmark::kNanosecond;
  for (const Case& c : g.cases) {
    add_case(c.key + "/ours", g.ours[c.key].get());
    if (c.key == "K_P") {
      add_case("K_P/specialised", &g.specialised);
#ifdef FUZZY_BENCH_HAVE_GENERATED
      add_case("K_P/generated", &g.generated);
#endif
      for (auto& [suffix, t] : g.tables) add_case("K_P/table" + suffix, t.get());
    }
#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
    add_case(c.key + "/fuzzylite@100", g.fl100[c.key].get());
    add_case(c.key + "/fuzzylite@2000", g.fl2000[c.key].get());
#endif
    if (c.key == "K_P") {  // the three schedulers of one control step, right after K_P
      g.sched_ours = {{g.sched[0].get(), g.sched[1].get(), g.sched[2].get()}};
      add_case("KP+KI+KD/ours", &g.sched_ours);
#ifdef FUZZY_BENCH_HAVE_FUZZYLITE
      g.sched_fl100 = {{g.sched100[0].get(), g.sched100[1].get(), g.sched100[2].get()}};
      g.sched_fl2000 = {{g.sched2000[0].get(), g.sched2000[1].get(), g.sched2000[2].get()}};
      add_case("KP+KI+KD/fuzzylite@100", &g.sched_fl100);
      add_case("KP+KI+KD/fuzzylite@2000", &g.sched_fl2000);
#endif
    }
  }

  // The batch call (Engine::evaluate_batch) on K_P: the 4096 points as one batch with the caller's
  // workspace (CPU time, compared per row with the single calls), and 16 copies of them (65536 rows)
  // with 1 thread and with all cores (wall-clock time, compared with each other).
  static std::vector<std::unique_ptr<Batch>> batches;
  {
    const fuzzy::Engine& kp = g.ours["K_P"]->engine;
    struct B {
      const char* name;
      std::size_t copies;
      unsigned threads;
    };
    for (const B b : {B{"K_P/ours-batch4096", 1, 1}, B{"K_P/ours-batch65536-1thread", 16, 1},
                      B{"K_P/ours-batch65536-allcores", 16, 0}}) {
      batches.push_back(std::make_unique<Batch>(kp, b.copies, b.threads));
      Batch* bp = batches.back().get();
      const bool wall = b.copies > 1;
      auto* reg = benchmark::RegisterBenchmark(b.name, [bp](benchmark::State& s) {
        const std::uint64_t a0 = allocations();
        for (auto _ : s) benchmark::DoNotOptimize(bp->run());
        const std::uint64_t a1 = allocations();
        s.counters["allocs/call"] = static_cast<double>(a1 - a0) / static_cast<double>(s.iterations());
        s.counters["rows"] = static_cast<double>(bp->rows());
      });
      reg->Unit(kMicrosecond);
      if (wall) {
        reg->UseRealTime();
        g_wall.insert(b.name);
      }
      g_timed.push_back({b.name,
                         [bp](std::size_t count, std::size_t&) {
                           double acc = 0.0;
                           for (std::size_t k = 0; k < count; ++k) acc += bp->run();
                           return acc;
                         },
                         wall});
    }
  }

#ifdef FUZZY_BENCH_HAVE_ROBOT
  // One 60 s run at 100 Hz of the paper's F-PID (rules/scenarios/paper.ini, controller fpid, no
  // disturbance): 6000 steps, 9 inferences per step. The simulator allocates its log once per run.
  struct Sim {
    robot::Scenario scenario;
    std::optional<robot::Experiment> experiment;
    std::unique_ptr<robot::TrackingController> controller;
    robot::DisturbanceSignal disturbance;
    double run() {
      robot::SimulationLog log = robot::simulate(scenario.trajectory, *controller, disturbance, scenario.simulation);
      return log.records.back().q.x();
    }
  };
  static Sim sim;
  bool have_sim = false;
  try {
    sim.scenario = robot::load_scenario(root() + "/rules/scenarios/paper.ini");
    sim.experiment.emplace(sim.scenario);
    sim.controller = sim.experiment->make_controller("fpid");
    sim.disturbance = robot::make_disturbance(robot::NoDisturbance{}, sim.scenario.simulation.step,
                                              robot::step_count(sim.scenario.simulation));
    have_sim = true;
  } catch (const std::exception& e) {
    std::printf("fpid_60s: left out (%s)\n", e.what());
  }
  if (have_sim) {
    const double steps = static_cast<double>(robot::step_count(sim.scenario.simulation));
    std::printf("fpid_60s: one %.0f s run of the F-PID, %.0f steps x 9 inferences (rules/scenarios/paper.ini,"
                " no disturbance)\n",
                sim.scenario.simulation.horizon, steps);
    benchmark::RegisterBenchmark("fpid_60s/ours", [steps](benchmark::State& s) {
      const std::uint64_t a0 = allocations();
      for (auto _ : s) benchmark::DoNotOptimize(sim.run());
      const std::uint64_t a1 = allocations();
      s.counters["allocs/run"] = static_cast<double>(a1 - a0) / static_cast<double>(s.iterations());
      s.counters["ns/inference"] = benchmark::Counter(steps * 9.0, benchmark::Counter::kIsIterationInvariantRate |
                                                                       benchmark::Counter::kInvert);
    })->Unit(kMicrosecond);
    g_timed.push_back({"fpid_60s/ours", [](std::size_t count, std::size_t&) {
                         double acc = 0.0;
                         for (std::size_t k = 0; k < count; ++k) acc += sim.run();
                         return acc;
                       }});
  }
#else
  std::printf("fpid_60s: left out (robot::robot was not available when this binary was configured)\n");
#endif
  std::fflush(stdout);

  MedianReporter reporter(isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_ColorTabular
                                                : benchmark::ConsoleReporter::OO_Tabular,
                          all_rows);
  std::fprintf(stderr, "fuzzy_bench: running the benchmarks (the table is printed at the end)...\n");
  benchmark::RunSpecifiedBenchmarks(&reporter);

  // ---- interleaved re-timing ----------------------------------------------------------------
  // Google Benchmark's repetitions are long (>= 0.5 s each) and land at different moments for
  // different cases; on a shared machine the load changes in between. So every case that ran is
  // timed again in `rounds` short rounds: each round times every case once (a block of ~block_ms,
  // sized from its Google Benchmark median; cases with long blocks continue where the previous
  // block stopped, so they cycle through the points), in a fresh shuffled order, thread CPU time.
  // The speedup lines use the medians over these rounds.
  std::map<std::string, std::vector<double>> rt;  // ns per iteration, one sample per round
  {
    struct Active {
      const Timed* t;
      std::size_t count, cursor;
    };
    std::vector<Active> active;
    for (const Timed& t : g_timed) {
      if (const auto m = reporter.median(t.name)) {
        const double c = std::floor(block_ms * 1e6 / std::max(*m, 1.0));
        active.push_back({&t, static_cast<std::size_t>(std::max(1.0, c)), 0});
      }
    }
    std::mt19937 rng(static_cast<std::uint32_t>(kSeed));
    double sink = 0.0;
    for (int r = 0; r < rounds && !active.empty(); ++r) {
      std::shuffle(active.begin(), active.end(), rng);
      for (Active& a : active) {
        const double t0 = a.t->wall ? wall_ns() : thread_cpu_ns();
        sink += a.t->block(a.count, a.cursor);
        const double t1 = a.t->wall ? wall_ns() : thread_cpu_ns();
        rt[a.t->name].push_back((t1 - t0) / static_cast<double>(a.count));
      }
    }
    benchmark::DoNotOptimize(sink);
  }

  // ---- medians and ratios ------------------------------------------------------------------
  auto median_of = [&](const std::string& name) -> std::optional<double> {
    auto it = rt.find(name);
    if (it == rt.end() || it->second.empty()) return reporter.median(name);  // --rounds=0
    return MedianReporter::quantile(it->second, 0.5);
  };
  auto show = [](double ns) {
    char b[32];
    if (ns >= 1e5) std::snprintf(b, sizeof b, "%9.1f us", ns / 1e3);
    else std::snprintf(b, sizeof b, "%9.1f ns", ns);
    return std::string(b);
  };
  std::printf("\nCPU time per iteration (one evaluation; KP+KI+KD: one control step of 3 evaluations; fpid_60s: one"
              " run)\n  Google Benchmark: median of its repetitions; interleaved: median of %d rounds of ~%g ms"
              " per case (min..max in brackets)\n",
              rounds, block_ms);
  std::printf("  %-24s %13s %13s %28s %10s\n", "benchmark", "Google Bench.", "interleaved", "", "allocs/it");
  for (const std::string& name : reporter.order()) {
    const double gm = *reporter.median(name);
    std::string inter = "-", range;
    if (auto it = rt.find(name); it != rt.end() && !it->second.empty()) {
      const auto& v = it->second;
      inter = show(MedianReporter::quantile(v, 0.5));
      range = "[" + show(*std::min_element(v.begin(), v.end())) + " .." + show(*std::max_element(v.begin(), v.end())) + "]";
    }
    std::printf("  %-24s %13s %13s %28s %10.3g\n", name.c_str(), show(gm).c_str(), inter.c_str(), range.c_str(),
                reporter.allocs(name));
  }
  std::printf("\n");
  std::vector<std::pair<std::string, std::string>> labels{{"K_P", "K_P"}, {"KP+KI+KD", "KP+KI+KD"}};
  for (const Case& c : g.cases) {
    if (c.key != "K_P") labels.push_back({c.label, c.key});
  }
  std::vector<std::string> others{"fuzzylite@100", "fuzzylite@2000", "specialised"};
  std::string gb_line;
  for (const auto& [label, key] : labels) {
    for (const std::string& other : others) {
      const auto ours = median_of(key + "/ours"), them = median_of(key + "/" + other);
      if (ours && them && *ours > 0.0) {
        std::printf("speedup %s vs %s: %s\n", label.c_str(), other.c_str(), ratio_text(*them / *ours).c_str());
      }
      const auto gours = reporter.median(key + "/ours"), gthem = reporter.median(key + "/" + other);
      if (gours && gthem && *gours > 0.0) {
        gb_line += "  " + label + " vs " + other + " " + ratio_text(*gthem / *gours) + "\n";
      }
    }
  }
  if (const auto spec = median_of("K_P/specialised"), gen = median_of("K_P/generated"); spec && gen && *gen > 0.0) {
    std::printf("speedup K_P generated vs specialised: %s\n", ratio_text(*spec / *gen).c_str());
  }
#ifndef FUZZY_BENCH_HAVE_FUZZYLITE
  std::printf("fuzzylite ratios: none (fuzzylite was not found when this binary was configured)\n");
#endif
  for (const auto& [suffix, t] : g.tables) {
    const std::string name = "K_P/table" + suffix;
    const auto ours = median_of("K_P/ours"), tab = median_of(name);
    if (ours && tab && *tab > 0.0) {
      std::printf("compiled K_P table%s: %.1f ns per evaluation, %s faster than the exact engine, certified max"
                  " error %.3g\n",
                  suffix.c_str(), *tab, ratio_text(*ours / *tab).c_str(), t->t.certified_error());
    }
  }
  if (const auto sim_median = median_of("fpid_60s/ours")) {
    std::printf("fpid_60s: one 60 s F-PID run (6000 steps, 54000 inferences) in %.2f ms\n", *sim_median / 1e6);
  }
  {
    const auto single = median_of("K_P/ours"), b1 = median_of("K_P/ours-batch4096");
    if (single && b1) {
      const double per_row = *b1 / 4096.0;
      std::printf("batch K_P (4096 rows, caller's workspace): %.1f ns per row, %s the single calls' speed\n", per_row,
                  ratio_text(*single / per_row).c_str());
    }
    const auto m1 = median_of("K_P/ours-batch65536-1thread"), mall = median_of("K_P/ours-batch65536-allcores");
    if (m1 && mall) {
      std::printf("batch K_P (65536 rows, wall time): 1 thread %.1f ns per row, all cores (%u) %.1f ns per row:"
                  " %s\n",
                  *m1 / 65536.0, std::thread::hardware_concurrency(), *mall / 65536.0, ratio_text(*m1 / *mall).c_str());
    }
  }
  if (!gb_line.empty() && !rt.empty()) {
    std::printf("\nthe same ratios from the Google Benchmark medians of this run:\n%s", gb_line.c_str());
  }
  if (!accuracy_lines.empty()) {
    std::printf("\n");
    for (const auto& l : accuracy_lines) std::printf("%s\n", l.c_str());
  }
  for (const auto& l : table_lines) std::printf("%s\n", l.c_str());
  benchmark::Shutdown();
  return 0;
}
