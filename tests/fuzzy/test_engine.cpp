// Engine behaviour against closed forms and mathematical facts (symmetry, additivity, limits),
// allocation-free evaluation (a counting operator new) and thread safety.
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <new>
#include <random>
#include <thread>
#include <vector>

#include "fuzzy/fuzzy.hpp"
#include "postfix.hpp"

// GCC 12 flags free() in a replaced operator delete as mismatched (a false positive).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counting global allocation functions for this test binary.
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
// The nothrow forms too: Catch2 allocates with them, and an unreplaced one (ASan's, under the
// sanitizer) would pair its allocation with the free() below (alloc-dealloc-mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace fuzzy;
using Catch::Matchers::WithinAbs;

namespace {

const std::string root = FUZZYTRACK_SOURCE_DIR;

// One input x on [0, 1] with terms "lo" (ramp down) and "hi" (ramp up); one output y.
EngineSpec one_input(std::vector<Term> out_terms, double out_lo, double out_hi, const std::string& rules) {
  EngineSpec s;
  s.inputs.push_back({"x", 0.0, 1.0, {{"lo", Ramp{1.0, 0.0}}, {"hi", Ramp{0.0, 1.0}}, {"all", Rectangle{0.0, 1.0}}}});
  s.outputs.push_back({"y", out_lo, out_hi, std::move(out_terms)});
  s.rules = parse_rules(rules, "<test>", s.inputs, s.outputs);
  return s;
}

double eval1(const Engine& e, double x) {
  Workspace ws = e.make_workspace();
  double in[1] = {x}, out[1] = {0};
  e.evaluate(in, out, ws);
  return out[0];
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }

}  // namespace

TEST_CASE("paper engines: closed forms of the tracking spec", "[fuzzy][engine]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  const Engine ki = load_engine(root + "/rules/paper/ki.ini");
  const Engine kd = load_engine(root + "/rules/paper/kd.ini");
  auto at = [](const Engine& e, double a, double b) {
    Workspace ws = e.make_workspace();
    double in[2] = {a, b}, out[1];
    REQUIRE(e.evaluate(in, out, ws) == Status::ok);
    return out[0];
  };
  CHECK_THAT(at(kp, 0, 0), WithinAbs(2.0 / 3.0, 1e-15));
  CHECK_THAT(at(kp, -1, -1), WithinAbs(1.0 / 9.0, 1e-15));
  CHECK_THAT(at(ki, -1, -1), WithinAbs(1.0 / 6.0, 1e-15));
  CHECK_THAT(at(ki, 0, 0), WithinAbs(0.5, 1e-15));
  CHECK_THAT(at(kd, 0, 0), WithinAbs(0.5, 1e-15));
  // The truncated end terms bound the output: F in [1/9, 8/9] for K_P (docs/tracking.md).
  CHECK_THAT(at(kp, 1, 1), WithinAbs(8.0 / 9.0, 1e-15));
}

TEST_CASE("FLC surface is odd: F(-e, -de) = -F(e, de)", "[fuzzy][engine][symmetry]") {
  const Engine flc = load_engine(root + "/rules/paper/flc.ini");
  Workspace ws = flc.make_workspace();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    double a = u(rng), b = u(rng);
    double in1[2] = {a, b}, in2[2] = {-a, -b}, o1[1], o2[1];
    flc.evaluate(in1, o1, ws);
    flc.evaluate(in2, o2, ws);
    REQUIRE_THAT(o1[0], WithinAbs(-o2[0], 1e-14));
  }
}

TEST_CASE("centroid closed forms for each exact operator combination", "[fuzzy][engine][centroid]") {
  // Two triangles with known areas and centroids: A = (0, 1, 2) [area 1, centroid 1] and
  // B = (1, 3, 4) [area 1.5, centroid 8/3]. x = 0.3: lo = 0.7, hi = 0.3.
  std::vector<Term> terms{{"A", Triangle{0, 1, 2}}, {"B", Triangle{1, 3, 4}}};
  const std::string rules = "if x is lo then y is A\nif x is hi then y is B\n";
  const double d1 = 0.7, d2 = 0.3;

  SECTION("product implication, unbounded sum: moments add") {
    EngineSpec s = one_input(terms, 0, 4, rules);
    s.implication = TNorm::product;
    s.aggregation = SNorm::unbounded_sum;
    const double expect = (d1 * 1.0 * 1.0 + d2 * 1.5 * 8.0 / 3.0) / (d1 * 1.0 + d2 * 1.5);
    CHECK_THAT(eval1(Engine(s), 0.3), WithinAbs(expect, 1e-14));
  }
  SECTION("min implication, unbounded sum: clipped triangles add") {
    EngineSpec s = one_input(terms, 0, 4, rules);
    s.aggregation = SNorm::unbounded_sum;
    // Clipped triangle (a, b, c) at height d: a trapezoid; area and moment by decomposition.
    auto clipped = [](double a, double b, double c, double d, double& area, double& moment) {
      const double l = a + d * (b - a), r = c - d * (c - b);
      // left ramp, plateau, right ramp
      const double a1 = 0.5 * (l - a) * d, m1 = a1 * (a + 2.0 * (l - a) / 3.0);
      const double a2 = (r - l) * d, m2 = a2 * 0.5 * (l + r);
      const double a3 = 0.5 * (c - r) * d, m3 = a3 * (r + (c - r) / 3.0);
      area = a1 + a2 + a3;
      moment = m1 + m2 + m3;
    };
    double A1, M1, A2, M2;
    clipped(0, 1, 2, d1, A1, M1);
    clipped(1, 3, 4, d2, A2, M2);
    CHECK_THAT(eval1(Engine(s), 0.3), WithinAbs((M1 + M2) / (A1 + A2), 1e-14));
    // bounded sum equals the unbounded sum while the sum stays below 1 (here max 0.7 + 0.3 = 1)
    s.aggregation = SNorm::bounded_sum;
    CHECK_THAT(eval1(Engine(s), 0.3), WithinAbs((M1 + M2) / (A1 + A2), 1e-14));
  }
  SECTION("max and probabilistic sum agree with a fine midpoint rule (1/N^2 limit)") {
    for (SNorm agg : {SNorm::maximum, SNorm::probabilistic_sum, SNorm::bounded_sum}) {
      for (TNorm imp : {TNorm::minimum, TNorm::product}) {
        EngineSpec s = one_input(terms, 0, 4, rules + "if x is all then y is B with 0.6\n");
        s.implication = imp;
        s.aggregation = agg;
        const double exact = eval1(Engine(s), 0.3);
        const double sampled = eval1(Engine(s).with_integration(Integration::fuzzylite, 200000), 0.3);
        // midpoint-rule error ~ (range/N)^2 times the kink count: well below 1e-8 here
        CHECK_THAT(exact, WithinAbs(sampled, 1e-8));
      }
    }
  }
}

TEST_CASE("bisector and maxima closed forms", "[fuzzy][engine][bisector]") {
  SECTION("bisector of a right triangle (0, 1, 1) is 1/sqrt(2)") {
    EngineSpec s = one_input({{"T", Triangle{0, 1, 1}}}, 0, 1, "if x is all then y is T\n");
    s.outputs[0].defuzzifier = Defuzzifier::bisector;
    CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(1.0 / std::sqrt(2.0), 1e-14));
  }
  SECTION("maxima of a clipped symmetric triangle") {
    EngineSpec s = one_input({{"T", Triangle{0, 0.5, 1}}}, 0, 1, "if x is hi then y is T\n");
    s.outputs[0].defuzzifier = Defuzzifier::smallest_of_maximum;
    CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(0.25, 1e-14));
    s.outputs[0].defuzzifier = Defuzzifier::largest_of_maximum;
    CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(0.75, 1e-14));
    s.outputs[0].defuzzifier = Defuzzifier::mean_of_maximum;
    CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(0.5, 1e-14));
    s.outputs[0].defuzzifier = Defuzzifier::bisector;
    CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(0.5, 1e-14));
  }
}

TEST_CASE("adaptive integration of non-linear terms reaches 1e-12", "[fuzzy][engine][adaptive]") {
  SECTION("truncated normal mean (closed form with erf)") {
    const double mu = 0.2, sigma = 0.3;
    EngineSpec s = one_input({{"G", Gaussian{mu, sigma}}}, 0, 1, "if x is all then y is G\n");
    s.implication = TNorm::product;
    const double a = (0 - mu) / sigma, b = (1 - mu) / sigma;
    const double expect = mu + sigma * (normal_pdf(a) - normal_pdf(b)) / (normal_cdf(b) - normal_cdf(a));
    CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(expect, 1e-12 * std::fabs(expect)));
  }
  SECTION("clipped gaussian on a symmetric range: centroid at the mean") {
    EngineSpec s = one_input({{"G", Gaussian{0.5, 0.1}}, {"H", Bell{0.5, 0.2, 2}}}, 0, 1,
                             "if x is hi then y is G\nif x is lo then y is H\n");
    CHECK_THAT(eval1(Engine(s), 0.37), WithinAbs(0.5, 1e-12));
  }
}

TEST_CASE("defined behaviour: out of range, NaN, infinity, no rule fired", "[fuzzy][engine][behaviour]") {
  const std::string rules = "if x is hi then y is A\n";
  std::vector<Term> terms{{"A", Triangle{0, 1, 2}}};
  SECTION("clamp: outside the range evaluates at the nearest end; infinity too") {
    EngineSpec s = one_input(terms, 0, 2, "if x is lo then y is A with 0.5\nif x is hi then y is A\n");
    s.outputs[0].terms.push_back({"B", Triangle{1, 2, 2}});
    s.rules = parse_rules("if x is lo then y is A\nif x is hi then y is B\n", "<t>", s.inputs, s.outputs);
    const Engine e(s);
    CHECK(eval1(e, 1.7) == eval1(e, 1.0));
    CHECK(eval1(e, INFINITY) == eval1(e, 1.0));
    CHECK(eval1(e, -3.0) == eval1(e, 0.0));
  }
  SECTION("extrapolate: the terms are evaluated where the input is") {
    EngineSpec s = one_input(terms, 0, 2, rules);
    s.inputs[0].terms[1].mf = Triangle{0, 1, 3};  // hi keeps falling beyond 1
    s.rules = parse_rules(rules, "<t>", s.inputs, s.outputs);
    s.out_of_range = OutOfRange::extrapolate;
    s.outputs[0].default_value = -1.0;
    const Engine e(s);
    CHECK_THAT(eval1(e, 1.5), WithinAbs(1.0, 1e-14));  // fires at 0.75: symmetric -> 1
    CHECK(eval1(e, 3.5) == -1.0);                       // nothing fires out there: the default
  }
  SECTION("error: status and NaN outputs, the by-name call throws") {
    EngineSpec s = one_input(terms, 0, 2, rules);
    s.out_of_range = OutOfRange::error;
    const Engine e(s);
    Workspace ws = e.make_workspace();
    double in[1] = {1.5}, out[1] = {0};
    CHECK(e.evaluate(in, out, ws) == Status::out_of_range);
    CHECK(std::isnan(out[0]));
    CHECK_THROWS_AS(e.evaluate({{"x", 1.5}}), Error);
  }
  SECTION("NaN input: status nan_input and NaN outputs") {
    const Engine e(one_input(terms, 0, 2, rules));
    Workspace ws = e.make_workspace();
    double in[1] = {std::nan("")}, out[1] = {0};
    CHECK(e.evaluate(in, out, ws) == Status::nan_input);
    CHECK(std::isnan(out[0]));
  }
  SECTION("no rule fired: the output's default; midpoint when unset; NaN only when set") {
    EngineSpec s = one_input(terms, 0, 2, rules);
    CHECK(eval1(Engine(s), 0.0) == 1.0);  // midpoint of [0, 2]
    s.outputs[0].default_value = 0.25;
    CHECK(eval1(Engine(s), 0.0) == 0.25);
    s.outputs[0].default_value = std::nan("");
    CHECK(std::isnan(eval1(Engine(s), 0.0)));
  }
}

TEST_CASE("sampled modes: a fired set that no sample sees gives the output's default", "[fuzzy][engine][sampled]") {
  // A triangle of width 2e-4 centred on 0.5002: fuzzylite's midpoints 0.005 + 0.01 i and Octave's
  // linspace(0, 1, 101) both step over it, so the sampled area is 0 although the rule fires fully.
  EngineSpec s = one_input({{"A", Triangle{0.5001, 0.5002, 0.5003}}}, 0, 1, "if x is all then y is A\n");
  s.outputs[0].default_value = 0.25;
  for (const Defuzzifier d : {Defuzzifier::centroid, Defuzzifier::bisector}) {
    s.outputs[0].defuzzifier = d;
    const Engine exact(s);
    CHECK_THAT(eval1(exact, 0.3), WithinAbs(0.5002, 1e-12));  // symmetric set: centroid = bisector = apex
    CHECK(eval1(exact.with_integration(Integration::fuzzylite), 0.3) == 0.25);
  }
  // Octave's centroid too (its bisector walks sample indices and ends at the range's end instead).
  s.outputs[0].defuzzifier = Defuzzifier::centroid;
  CHECK(eval1(Engine(s).with_integration(Integration::octave), 0.3) == 0.25);
}

TEST_CASE("validation errors at build time", "[fuzzy][engine][validation]") {
  EngineSpec s = one_input({{"A", Triangle{0, 1, 2}}}, 0, 2, "if x is hi then y is A\n");
  SECTION("empty range") {
    s.outputs[0].max = 0.0;
    CHECK_THROWS_WITH(Engine(s), Catch::Contains("empty range"));
  }
  SECTION("duplicate term") {
    s.outputs[0].terms.push_back({"A", Triangle{0, 1, 2}});
    CHECK_THROWS_WITH(Engine(s), Catch::Contains("duplicate term 'A'"));
  }
  SECTION("weight outside [0, 1]") {
    s.rules[0].weight = 1.5;
    CHECK_THROWS_WITH(Engine(s), Catch::Contains("weight"));
  }
  SECTION("singleton terms need a weighted defuzzifier") {
    s.outputs[0].terms[0].mf = Singleton{1.0};
    CHECK_THROWS_WITH(Engine(s), Catch::Contains("weighted_average"));
    s.outputs[0].defuzzifier = Defuzzifier::weighted_average;
    CHECK_NOTHROW(Engine(s));
  }
  SECTION("unknown names suggest the nearest") {
    const Engine e(s);
    CHECK_THROWS_WITH(e.input_index("xx"), Catch::Contains("'x'"));
  }
}

TEST_CASE("weighted average and sum of singletons", "[fuzzy][engine][sugeno]") {
  EngineSpec s = one_input({{"a", Singleton{2.0}}, {"b", Singleton{10.0}}}, 0, 10,
                           "if x is lo then y is a\nif x is hi then y is b\n");
  s.outputs[0].defuzzifier = Defuzzifier::weighted_average;
  CHECK_THAT(eval1(Engine(s), 0.25), WithinAbs(0.75 * 2.0 + 0.25 * 10.0, 1e-14));
  s.outputs[0].defuzzifier = Defuzzifier::weighted_sum;
  CHECK_THAT(eval1(Engine(s), 0.5), WithinAbs(0.5 * 2.0 + 0.5 * 10.0, 1e-14));
}

TEST_CASE("evaluate allocates nothing after setup", "[fuzzy][engine][alloc]") {
  std::vector<Engine> engines;
  for (const char* f : {"kp", "ki", "kd", "flc"}) engines.push_back(load_engine(root + "/rules/paper/" + f + ".ini"));
  engines.push_back(engines[0].with_integration(Integration::fuzzylite));
  engines.push_back(engines[0].with_integration(Integration::octave));
  {
    EngineSpec s = load_engine(root + "/rules/paper/kp.ini").spec();
    for (auto& t : s.outputs[0].terms) {
      const auto& tri = std::get<Triangle>(t.mf);
      t.mf = Gaussian{tri.b, (tri.c - tri.b) / 2.0};  // non-linear terms: the adaptive path
    }
    s.aggregation = SNorm::einstein;
    engines.emplace_back(s);
    for (Defuzzifier d : {Defuzzifier::bisector, Defuzzifier::mean_of_maximum}) {
      EngineSpec t = engines[0].spec();
      t.outputs[0].defuzzifier = d;
      engines.emplace_back(t);
    }
  }
  std::vector<Workspace> spaces;
  for (const auto& e : engines) spaces.push_back(e.make_workspace());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<double> points(2000);
  for (auto& p : points) p = u(rng);
  const long before = g_allocations.load();
  double sink = 0.0;
  for (std::size_t k = 0; k < engines.size(); ++k) {
    for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
      double out[1];
      engines[k].evaluate(std::span<const double>(&points[i], 2), out, spaces[k]);
      sink += out[0];
    }
  }
  const long after = g_allocations.load();
  CHECK(after - before == 0);
  CHECK(std::isfinite(sink));
}

TEST_CASE("one engine, many threads: identical results", "[fuzzy][engine][threads]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> points(20000);
  for (auto& p : points) p = u(rng);
  auto run = [&](std::vector<double>& out) {
    Workspace ws = kp.make_workspace();
    for (std::size_t i = 0; i < out.size(); ++i) {
      double o[1];
      kp.evaluate(std::span<const double>(&points[2 * i], 2), o, ws);
      out[i] = o[0];
    }
  };
  std::vector<double> serial(points.size() / 2);
  run(serial);
  std::vector<std::vector<double>> results(4, std::vector<double>(serial.size()));
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back(run, std::ref(r));
  for (auto& t : threads) t.join();
  for (const auto& r : results) CHECK(r == serial);
}

TEST_CASE("batch evaluation equals single calls, whatever the thread count", "[fuzzy][engine][batch]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t rows = 10000;
  std::vector<double> in(2 * rows);
  for (auto& p : in) p = u(rng);
  in[6] = std::nan("");                // one bad row in the first block of 1024 rows
  in[2 * (rows - 1)] = std::nan("");   // and one in the last
  std::vector<double> single(rows);
  Workspace ws = kp.make_workspace();
  for (std::size_t r = 0; r < rows; ++r) kp.evaluate(std::span<const double>(&in[2 * r], 2), std::span<double>(&single[r], 1), ws);
  std::vector<double> batch(rows);
  const long before = g_allocations.load();
  CHECK(kp.evaluate_batch(in, batch, ws) == 2);
  CHECK(g_allocations.load() == before);  // the workspace overload allocates nothing
  auto same = [&](const std::vector<double>& v) {
    for (std::size_t r = 0; r < rows; ++r) {
      if (!(v[r] == single[r] || (std::isnan(v[r]) && std::isnan(single[r])))) return false;
    }
    return true;
  };
  CHECK(same(batch));
  for (unsigned threads : {1u, 2u, 4u}) {
    std::vector<double> out(rows);
    CHECK(kp.evaluate_batch(in, out, threads) == 2);
    CHECK(same(out));
  }
}

TEST_CASE("adaptive centroid of clipped gaussians against a closed-form erf computation", "[fuzzy][engine][adaptive]") {
  // tests/data/kp_gauss_exact.csv: generate/gaussian_reference.py integrates the clipped
  // gaussians piece by piece with erf, independently of this engine.
  const Engine e = load_engine(std::string(FUZZYTRACK_DATA_DIR) + "/engines/kp_gauss.ini");
  Workspace ws = e.make_workspace();
  std::ifstream f(std::string(FUZZYTRACK_DATA_DIR) + "/kp_gauss_exact.csv");
  REQUIRE(f);
  std::string line;
  std::getline(f, line);
  double worst = 0.0;
  int rows = 0;
  while (std::getline(f, line)) {
    double a = 0, b = 0, expect = 0;
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &a, &b, &expect) == 3);
    double in[2] = {a, b}, out[1];
    REQUIRE(e.evaluate(in, out, ws) == Status::ok);
    worst = std::max(worst, std::fabs(out[0] - expect));
    ++rows;
  }
  CHECK(rows == 321);
  INFO("max |adaptive - closed form| = " << worst);
  CHECK(worst <= 1e-12);
}

namespace {

// Triangles forming a partition: peak k at peaks[k], feet at its neighbours' peaks (lo_foot and
// hi_foot for the end terms; a foot equal to the peak is a vertical side).
std::vector<Term> partition_terms(const std::vector<double>& peaks, double lo_foot, double hi_foot) {
  std::vector<Term> t;
  for (std::size_t k = 0; k < peaks.size(); ++k) {
    const double a = k == 0 ? lo_foot : peaks[k - 1];
    const double c = k + 1 == peaks.size() ? hi_foot : peaks[k + 1];
    t.push_back({"t" + std::to_string(k), Triangle{a, peaks[k], c}});
  }
  return t;
}

// A complete table over the inputs' terms: rule `key` concludes on term table(key) (none if < 0)
// with weight weight(key).
template <class Table, class Weight>
EngineSpec table_engine(std::vector<InputVariable> inputs, OutputVariable output, Table table, Weight weight) {
  EngineSpec s;
  s.inputs = std::move(inputs);
  s.outputs.push_back(std::move(output));
  std::size_t keys = 1;
  for (const auto& v : s.inputs) keys *= v.terms.size();
  for (std::size_t key = 0; key < keys; ++key) {
    const long term = table(key);
    if (term < 0) continue;
    Rule r;
    std::size_t rest = key;
    std::vector<std::size_t> terms(s.inputs.size());
    for (std::size_t i = s.inputs.size(); i-- > 0;) {
      const std::size_t nt = s.inputs[i].terms.size();
      terms[i] = rest % nt;
      rest /= nt;
    }
    // p0 and p1 and p2 ...
    r.antecedent = fuzzy::Condition::is(0, terms[0]);
    for (std::size_t i = 1; i < terms.size(); ++i) r.antecedent = r.antecedent && fuzzy::Condition::is(i, terms[i]);
    r.consequent = {{0, static_cast<std::size_t>(term)}};
    r.weight = weight(key);
    s.rules.push_back(std::move(r));
  }
  return s;
}

// Engine::evaluate against Engine::trace (which always takes the general path), bit for bit, on
// random points inside and outside the ranges, on the peaks and feet, and on NaN and infinities.
void same_as_general_path(const Engine& e, std::uint64_t seed) {
  Workspace ws = e.make_workspace();
  const std::size_t ni = e.input_count();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> in(ni);
  for (int k = 0; k < 4000; ++k) {
    for (std::size_t i = 0; i < ni; ++i) {
      const InputVariable& v = e.spec().inputs[i];
      const double r = u(rng), span = v.max - v.min;
      if (r < 0.7) {
        in[i] = v.min - 0.25 * span + 1.5 * span * u(rng);
      } else if (r < 0.95) {  // a vertex of one of its terms
        const auto& tri = std::get<Triangle>(v.terms[static_cast<std::size_t>(u(rng) * static_cast<double>(v.terms.size()))].mf);
        const double p[3] = {tri.a, tri.b, tri.c};
        in[i] = p[static_cast<std::size_t>(u(rng) * 3.0)];
      } else if (r < 0.97) {
        in[i] = u(rng) < 0.5 ? v.min : v.max;
      } else {
        const double special[3] = {INFINITY, -INFINITY, std::nan("")};
        in[i] = special[static_cast<std::size_t>(u(rng) * 3.0)];
      }
    }
    double out[1] = {0.0};
    const Status st = e.evaluate(in, out, ws);
    const Trace t = e.trace(in);
    INFO("point " << k << ": " << in[0] << (ni > 1 ? ", " + std::to_string(in[1]) : std::string()));
    REQUIRE(st == t.status);
    if (std::isnan(t.outputs[0])) {
      REQUIRE(std::isnan(out[0]));
    } else {
      std::uint64_t a = 0, b = 0;
      std::memcpy(&a, &out[0], sizeof a);
      std::memcpy(&b, &t.outputs[0], sizeof b);
      REQUIRE(a == b);
    }
  }
}

}  // namespace

TEST_CASE("partition engines: evaluate's one-pass path equals the general path bit for bit", "[fuzzy][engine][grid]") {
  // Engine::evaluate has a one-pass path for partition inputs, a rule table with one conclusion
  // per key, conjunction min and one closed-form centroid output; trace() takes the general path.
  SECTION("the paper's engines") {
    for (const char* name : {"kp", "ki", "kd", "flc"}) {
      INFO(name);
      same_as_general_path(load_engine(root + "/rules/paper/" + name + ".ini"), 11);
    }
  }
  const std::vector<double> uniform5{-1.0, -0.5, 0.0, 0.5, 1.0};
  const std::vector<double> uneven5{-1.0, -0.7, 0.1, 0.35, 1.0};
  auto input = [&](const std::string& name, const std::vector<double>& peaks, double lo_foot, double hi_foot) {
    return InputVariable{name, -1.0, 1.0, partition_terms(peaks, lo_foot, hi_foot)};
  };
  OutputVariable out{"y", 0.0, 1.0, partition_terms({0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}, -1.0 / 3.0, 4.0 / 3.0)};
  auto table = [](std::size_t key) { return static_cast<long>((key * 7 + key / 5) % 4); };
  auto unit = [](std::size_t) { return 1.0; };
  SECTION("weights, missing rules, uneven partitions, vertical end sides, default outside the range") {
    OutputVariable o = out;
    o.default_value = 2.0;
    const EngineSpec s = table_engine({input("a", uneven5, -1.0, 1.0), input("b", uniform5, -1.5, 1.0)}, o,
                                      [](std::size_t key) { return key % 6 == 0 ? -1L : static_cast<long>(key % 4); },
                                      [](std::size_t key) { return key % 3 == 0 ? 0.5 : key % 7 == 0 ? 0.0 : 1.0; });
    same_as_general_path(Engine(s), 12);
    EngineSpec lr = s;
    lr.outputs[0].lock_range = true;
    same_as_general_path(Engine(lr), 13);
  }
  SECTION("out of range: extrapolate, error, per input") {
    EngineSpec s = table_engine({input("a", uniform5, -1.5, 1.5), input("b", uneven5, -1.2, 1.0)}, out, table, unit);
    s.out_of_range = OutOfRange::extrapolate;
    same_as_general_path(Engine(s), 14);
    s.inputs[1].out_of_range = OutOfRange::error;
    same_as_general_path(Engine(s), 15);
    s.inputs[0].out_of_range = OutOfRange::clamp;
    same_as_general_path(Engine(s), 16);
  }
  SECTION("output sets that are not a partition, product implication") {
    OutputVariable o = out;
    o.terms[1].mf = Triangle{0.1, 0.4, 0.5};
    EngineSpec s = table_engine({input("a", uniform5, -1.5, 1.5), input("b", uniform5, -1.5, 1.5)}, o, table, unit);
    same_as_general_path(Engine(s), 17);
    s.implication = TNorm::product;
    same_as_general_path(Engine(s), 18);
    s.outputs[0] = out;
    same_as_general_path(Engine(s), 19);
  }
  SECTION("one, three and four inputs") {
    same_as_general_path(Engine(table_engine({input("a", uneven5, -1.5, 1.5)}, out, table, unit)), 20);
    const std::vector<double> three{-1.0, 0.2, 1.0};
    same_as_general_path(Engine(table_engine({input("a", uniform5, -1.5, 1.5), input("b", three, -1.0, 1.5),
                                              input("c", uneven5, -1.5, 1.0)}, out, table, unit)), 21);
    same_as_general_path(Engine(table_engine({input("a", three, -1.5, 1.5), input("b", three, -1.0, 1.5),
                                              input("c", uneven5, -1.5, 1.0), input("d", three, -1.0, 1.0)},
                                             out, table, [](std::size_t key) { return key % 5 == 0 ? 0.75 : 1.0; })),
                         22);
  }
}
