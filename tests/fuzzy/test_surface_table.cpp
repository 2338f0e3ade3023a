// fuzzy/surface_table.hpp: the certificate is an upper bound of the true maximum error (checked
// on dense point sets against the exact engine), output_bounds encloses every value of a box, and
// the compiled table reproduces the engine at its nodes.
#include "fuzzy/surface_table.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"

using namespace fuzzy;

namespace {
const std::string root = FUZZYTRACK_SOURCE_DIR;

double exact(const Engine& e, double x, double y) {
  Workspace ws = e.make_workspace();
  const double in[2] = {x, y};
  double out[1];
  e.evaluate(in, out, ws);
  return out[0];
}
// Gaussian, bell, ramp, trapezoid and cosine inputs; product conjunction, probabilistic-sum
// disjunction and product implication; not/very/somewhat/extremely; weights.
const char* mixed_fll = R"(Engine: mixed
InputVariable: x
  enabled: true
  range: -1.0 1.0
  lock-range: true
  term: low Gaussian -1.0 0.4
  term: mid Bell 0.0 0.5 2.0
  term: high Ramp 0.0 1.0
InputVariable: y
  enabled: true
  range: 0.0 2.0
  lock-range: true
  term: a Trapezoid 0.0 0.3 0.6 1.2
  term: b Triangle 0.8 1.4 2.0
  term: c Cosine 1.5 1.0
OutputVariable: z
  enabled: true
  range: 0.0 10.0
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: false
  term: s Triangle 0.0 2.0 5.0
  term: m Trapezoid 2.0 4.0 6.0 8.0
  term: l Ramp 6.0 10.0
RuleBlock: r
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: AlgebraicProduct
  activation: General
  rule: if x is low and y is not a then z is s with 0.8
  rule: if x is very mid or y is b then z is m
  rule: if x is somewhat high and y is c then z is l
  rule: if x is extremely high then z is m with 0.5
)";
}  // namespace

TEST_CASE("surface table: the certificate bounds the error everywhere, and is tight", "[fuzzy][surface]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  const auto placement = GENERATE(SurfaceTable::Placement::graded, SurfaceTable::Placement::uniform);
  const SurfaceTable t = SurfaceTable::compile(kp, {.grid_x = 17, .grid_y = 17, .placement = placement});
  REQUIRE(t.certified_error() > 0.0);
  // The attained error is real: the engine and the table differ by that much at the worst point.
  const auto [wx, wy] = t.worst_point();
  CHECK(std::fabs(exact(kp, wx, wy) - t(wx, wy)) == Approx(t.attained_error()).epsilon(1e-12));
  CHECK(t.attained_error() <= t.certified_error());
  CHECK(t.certified_error() <= 1.01 * t.attained_error() + 1e-12);  // the default tolerance
  // No point found by dense sampling beats the certificate.
  Workspace ws = kp.make_workspace();
  double in[2], out[1], worst = 0.0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 100000; ++k) {
    in[0] = u(rng);
    in[1] = u(rng);
    kp.evaluate(in, out, ws);
    worst = std::max(worst, std::fabs(out[0] - t(in[0], in[1])));
  }
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      in[0] = -1.0 + i / 200.0;
      in[1] = -1.0 + j / 200.0;
      kp.evaluate(in, out, ws);
      worst = std::max(worst, std::fabs(out[0] - t(in[0], in[1])));
    }
  }
  CHECK(worst <= t.certified_error());
  CHECK(worst >= 0.9 * t.certified_error());  // sampling gets close to the certified maximum
}

TEST_CASE("surface table: nodes are the exact engine's values, outside inputs clamp", "[fuzzy][surface]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  const SurfaceTable t =
      SurfaceTable::compile(kp, {.grid_x = 9, .grid_y = 5, .placement = SurfaceTable::Placement::uniform});
  REQUIRE(t.values().size() == 45);
  for (std::size_t i = 0; i < 9; ++i) {
    for (std::size_t j = 0; j < 5; ++j) {
      const double x = -1.0 + 0.25 * static_cast<double>(i), y = -1.0 + 0.5 * static_cast<double>(j);
      CHECK(t.values()[i * 5 + j] == exact(kp, x, y));
      CHECK(t(x, y) == exact(kp, x, y));
    }
  }
  CHECK(t(-7.0, 3.0) == t(-1.0, 1.0));
  CHECK(std::isnan(t(std::nan(""), 0.0)));
  // At zero error the paper's K_P factor is 2/3 exactly (a node of this grid).
  CHECK(t(0.0, 0.0) == Approx(2.0 / 3.0).epsilon(1e-15));
  // Graded nodes: the range ends and the terms' vertices first, then midpoints; exact there too.
  const SurfaceTable g =
      SurfaceTable::compile(kp, {.grid_x = 12, .grid_y = 7, .placement = SurfaceTable::Placement::graded});
  REQUIRE(g.nodes_x().size() == 12);
  REQUIRE(g.nodes_y().size() == 7);
  for (const auto* nodes : {&g.nodes_x(), &g.nodes_y()}) {
    CHECK(std::is_sorted(nodes->begin(), nodes->end()));
    for (double v : {-1.0, -0.5, 0.0, 0.5, 1.0}) CHECK(std::find(nodes->begin(), nodes->end(), v) != nodes->end());
  }
  for (std::size_t i = 0; i < 12; ++i) {
    for (std::size_t j = 0; j < 7; ++j) {
      const double x = g.nodes_x()[i], y = g.nodes_y()[j];
      CHECK(g(x, y) == exact(kp, x, y));
    }
  }
}

TEST_CASE("surface table: graded nodes certify a smaller error than uniform ones on K_P", "[fuzzy][surface]") {
  const Engine kp = load_engine(root + "/rules/paper/kp.ini");
  // (Sizes kept small: this runs under the sanitizers too.)
  for (std::size_t n : {9u, 17u}) {
    const SurfaceTable u = SurfaceTable::compile(kp, {.grid_x = n, .grid_y = n, .placement = SurfaceTable::Placement::uniform});
    const SurfaceTable g = SurfaceTable::compile(kp, {.grid_x = n, .grid_y = n, .placement = SurfaceTable::Placement::graded});
    CHECK(g.certified_error() < u.certified_error());
    if (n == 17) {  // automatic keeps the better one: graded here
      const SurfaceTable a = SurfaceTable::compile(kp, {.grid_x = n, .grid_y = n});
      CHECK(a.certified_error() == g.certified_error());
      CHECK(a.placement() == SurfaceTable::Placement::graded);
    }
  }
  // ... and uniform on K_I at 33 nodes (graded's greedy choice of nodes is not always better).
  const Engine ki = load_engine(root + "/rules/paper/ki.ini");
  const SurfaceTable u = SurfaceTable::compile(ki, {.placement = SurfaceTable::Placement::uniform});
  const SurfaceTable g = SurfaceTable::compile(ki, {.placement = SurfaceTable::Placement::graded});
  const SurfaceTable a = SurfaceTable::compile(ki);
  CHECK(u.certified_error() < g.certified_error());
  CHECK(a.certified_error() == u.certified_error());
  CHECK(a.placement() == SurfaceTable::Placement::uniform);
}

TEST_CASE("surface table: finer grids certify smaller errors", "[fuzzy][surface]") {
  const Engine flc = load_engine(root + "/rules/paper/flc.ini");
  double last = 1e300;
  for (std::size_t n : {5u, 9u, 17u}) {
    const SurfaceTable t = SurfaceTable::compile(flc, {.grid_x = n, .grid_y = n});
    CHECK(t.certified_error() < last);
    last = t.certified_error();
  }
}

TEST_CASE("output_bounds encloses every value of a box, and shrinks to the value on a point", "[fuzzy][surface]") {
  const Engine mixed(read_fll(mixed_fll, "mixed.fll"));
  const Engine flc = load_engine(root + "/rules/paper/flc.ini");
  std::mt19937_64 rng(3);
  for (const Engine* e : {&mixed, &flc}) {
    const auto& in = e->spec().inputs;
    std::uniform_real_distribution<double> ux(in[0].min, in[0].max), uy(in[1].min, in[1].max);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int outside = 0;
    for (int b = 0; b < 200; ++b) {
      double x0 = ux(rng), x1 = ux(rng), y0 = uy(rng), y1 = uy(rng);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      if (b % 3 == 0) {  // small boxes too
        x1 = std::min(in[0].max, x0 + 0.01 * unit(rng));
        y1 = std::min(in[1].max, y0 + 0.01 * unit(rng));
      }
      const auto [lo, hi] = output_bounds(*e, 0, x0, x1, y0, y1);
      REQUIRE(lo <= hi);
      for (int k = 0; k < 100; ++k) {
        const double x = k == 0 ? x0 : k == 1 ? x1 : x0 + (x1 - x0) * unit(rng);
        const double y = k == 0 ? y0 : k == 1 ? y1 : y0 + (y1 - y0) * unit(rng);
        const double v = exact(*e, x, y);
        if (v < lo || v > hi) ++outside;
      }
      const auto [plo, phi] = output_bounds(*e, 0, x0, x0, y0, y0);
      const double v0 = exact(*e, x0, y0);
      CHECK(plo <= v0);
      CHECK(phi >= v0);
      CHECK(phi - plo <= 1e-11 * (e->spec().outputs[0].max - e->spec().outputs[0].min));
    }
    CHECK(outside == 0);
  }
  // A table of the mixed engine: the certificate holds on samples as well.
  const SurfaceTable t = SurfaceTable::compile(mixed, {.grid_x = 13, .grid_y = 13});
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uy(0.0, 2.0);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double x = ux(rng), y = uy(rng);
    worst = std::max(worst, std::fabs(exact(mixed, x, y) - t(x, y)));
  }
  CHECK(worst <= t.certified_error());
  CHECK(t.attained_error() <= t.certified_error());
}

TEST_CASE("surface table: engines it cannot certify are refused with the reason", "[fuzzy][surface]") {
  EngineSpec kp = read_engine_spec(root + "/rules/paper/kp.ini");
  auto refused = [](const EngineSpec& s, const std::string& what) {
    const Engine e(s);
    try {
      (void)SurfaceTable::compile(e);
    } catch (const Error& err) {
      INFO(err.what());
      CHECK(std::string(err.what()).find(what) != std::string::npos);
      return;
    }
    FAIL("compiled: " << what);
  };
  EngineSpec s = kp;
  s.outputs[0].defuzzifier = Defuzzifier::bisector;
  refused(s, "only centroid");
  s = kp;
  s.outputs[0].terms[1].mf = Gaussian{0.3, 0.1};
  refused(s, "must be piecewise linear");
  s = kp;
  s.integration = Integration::fuzzylite;
  refused(s, "only exact");
  s = kp;
  s.aggregation = SNorm::bounded_sum;
  refused(s, "only maximum");
  s = kp;
  s.inputs[0].terms[0].mf = SigmoidProduct{-1.0, 5.0, -5.0, -0.5};
  refused(s, "psigmoid");
  s = kp;
  s.inputs.push_back(s.inputs[0]);
  s.inputs.back().name = "third";
  refused(s, "3 inputs");
  const Engine e(kp);
  CHECK_THROWS_WITH(SurfaceTable::compile(e, {.grid_x = 1}), Catch::Contains("at least 2 nodes"));
  CHECK_THROWS_WITH(SurfaceTable::compile(e, {.output = 1}), Catch::Contains("no output number 1"));
  const SurfaceTable t = SurfaceTable::compile(e, {.grid_x = 3, .grid_y = 3});
  CHECK_THROWS_WITH(t.to_c_header("9lives"), Catch::Contains("not a C identifier"));
  const std::string h = t.to_c_header("kp_table");
  CHECK(h.find("static inline double kp_table(double x, double y)") != std::string::npos);
  CHECK(h.find("#define KP_TABLE_CERTIFIED_ERROR ") != std::string::npos);
}

namespace {
// A random two-input Mamdani engine the compiler accepts: every supported input shape (both
// orders of gauss2's means), piecewise-linear output terms, random t-norms, s-norms, hedges,
// weights, and either implication.
EngineSpec random_engine(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  EngineSpec s;
  s.name = "random";
  const std::vector<std::string> shapes{"triangle", "trapezoid", "rectangle", "gaussian", "gaussian2", "bell",
                                        "sigmoid",  "sshape",    "zshape",    "pishape",  "ramp",      "cosine",
                                        "concave",  "spike"};
  for (int i = 0; i < 2; ++i) {
    InputVariable v{i == 0 ? "x" : "y", -1.0, 1.0 + 2.0 * i, {}};
    const double lo = v.min, hi = v.max, w = hi - lo;
    const std::size_t n = 2 + pick(3);
    for (std::size_t k = 0; k < n; ++k) {
      const std::string type = shapes[pick(shapes.size())];
      std::vector<double> p;
      std::vector<double> q{in(lo - 0.2 * w, hi + 0.2 * w), in(lo - 0.2 * w, hi + 0.2 * w), in(lo - 0.2 * w, hi + 0.2 * w),
                            in(lo - 0.2 * w, hi + 0.2 * w)};
      std::sort(q.begin(), q.end());
      const double sd = in(0.05, 0.6) * w;
      if (type == "triangle") p = {q[0], q[1], q[2]};
      else if (type == "trapezoid") p = {q[0], q[1], q[2], q[3]};
      else if (type == "rectangle") p = {q[0], q[2]};
      else if (type == "gaussian") p = {q[1], sd};
      else if (type == "gaussian2") p = u(rng) < 0.5 ? std::vector<double>{q[1], sd, q[2], 0.5 * sd} : std::vector<double>{q[2], sd, q[1], 0.7 * sd};
      else if (type == "bell") p = {q[1], sd, in(0.5, 4.0)};
      else if (type == "sigmoid") p = {q[1], in(-20.0, 20.0) / w};
      else if (type == "sshape" || type == "zshape") p = {q[0], q[2]};
      else if (type == "pishape") p = {q[0], q[1], q[2], q[3]};
      else if (type == "ramp") p = u(rng) < 0.5 ? std::vector<double>{q[0], q[2]} : std::vector<double>{q[2], q[0]};
      else if (type == "cosine") p = {q[1], 2.0 * sd};
      else if (type == "concave") p = u(rng) < 0.5 ? std::vector<double>{q[0], q[2]} : std::vector<double>{q[2], q[0]};
      else p = {q[1], sd};  // spike
      try {
        v.terms.push_back({"t" + std::to_string(k), make_membership(type, p)});
      } catch (const Error&) {
        v.terms.push_back({"t" + std::to_string(k), Triangle{q[0], q[1], q[3]}});
      }
    }
    s.inputs.push_back(v);
  }
  OutputVariable o{"z", 0.0, 10.0, {}};
  o.default_value = 5.0;
  const std::size_t m = 2 + pick(3);
  for (std::size_t k = 0; k < m; ++k) {
    std::vector<double> q{in(-2.0, 12.0), in(-2.0, 12.0), in(-2.0, 12.0), in(-2.0, 12.0)};
    std::sort(q.begin(), q.end());
    q[3] += 0.5;
    if (k % 3 == 0) o.terms.push_back({"o" + std::to_string(k), Triangle{q[0], q[1], q[3]}});
    else if (k % 3 == 1) o.terms.push_back({"o" + std::to_string(k), Trapezoid{q[0], q[1], q[2], q[3]}});
    else o.terms.push_back({"o" + std::to_string(k), Ramp{q[0], q[3]}});
  }
  s.outputs.push_back(o);
  const std::vector<TNorm> tn{TNorm::minimum, TNorm::product, TNorm::bounded_difference, TNorm::drastic,
                              TNorm::einstein, TNorm::hamacher, TNorm::nilpotent_minimum};
  const std::vector<SNorm> sn{SNorm::maximum, SNorm::probabilistic_sum, SNorm::bounded_sum, SNorm::drastic,
                              SNorm::einstein, SNorm::hamacher, SNorm::nilpotent_maximum, SNorm::normalized_sum};
  s.conjunction = tn[pick(tn.size())];
  s.disjunction = sn[pick(sn.size())];
  s.implication = u(rng) < 0.5 ? TNorm::minimum : TNorm::product;
  const std::vector<Hedge> hedges{Hedge::not_, Hedge::very, Hedge::somewhat, Hedge::extremely, Hedge::seldom,
                                  Hedge::power(2.5)};
  const std::size_t rules = 3 + pick(6);
  for (std::size_t r = 0; r < rules; ++r) {
    Rule rule;
    auto prop = [&](std::size_t var) {
      Proposition p{var, pick(s.inputs[var].terms.size()), {}};
      if (u(rng) < 0.4) p.hedges.push_back(hedges[pick(hedges.size())]);
      return fuzzy::Condition(p);
    };
    rule.antecedent = prop(0);
    if (u(rng) < 0.8) {
      fuzzy::Condition second = prop(1);
      const Connective c = u(rng) < 0.6 ? Connective::and_ : Connective::or_;
      rule.antecedent = fuzzy::Condition::join(c, std::move(rule.antecedent), std::move(second));
    }
    rule.consequent.push_back({0, pick(m), {}});
    rule.weight = u(rng) < 0.3 ? in(0.2, 1.0) : 1.0;
    s.rules.push_back(rule);
  }
  return s;
}
}  // namespace

TEST_CASE("output_bounds and the certificate hold on random engines (shapes, norms, hedges, weights)",
          "[fuzzy][surface]") {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int engines = 0, boxes = 0, outside = 0;
  for (int e = 0; e < 60; ++e) {
    const Engine engine(random_engine(rng));
    ++engines;
    const auto& in = engine.spec().inputs;
    for (int b = 0; b < 40; ++b) {
      double x0 = in[0].min + (in[0].max - in[0].min) * unit(rng), x1 = in[0].min + (in[0].max - in[0].min) * unit(rng);
      double y0 = in[1].min + (in[1].max - in[1].min) * unit(rng), y1 = in[1].min + (in[1].max - in[1].min) * unit(rng);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      if (b % 2 == 0) {
        x1 = x0 + (x1 - x0) * 0.02;
        y1 = y0 + (y1 - y0) * 0.02;
      }
      const auto [lo, hi] = output_bounds(engine, 0, x0, x1, y0, y1);
      ++boxes;
      for (int k = 0; k < 25; ++k) {
        const double x = x0 + (x1 - x0) * unit(rng), y = y0 + (y1 - y0) * unit(rng);
        const double v = exact(engine, x, y);
        if (!(v >= lo && v <= hi)) {
          ++outside;
          UNSCOPED_INFO("engine " << e << ": value " << v << " at (" << x << ", " << y << ") outside [" << lo << ", "
                                  << hi << "]");
        }
      }
    }
    if (e % 6 == 0) {  // a small table of every sixth engine, checked on random points
      const SurfaceTable t = SurfaceTable::compile(engine, {.grid_x = 9, .grid_y = 9, .max_boxes = 4000});
      double worst = 0.0;
      for (int k = 0; k < 3000; ++k) {
        const double x = in[0].min + (in[0].max - in[0].min) * unit(rng);
        const double y = in[1].min + (in[1].max - in[1].min) * unit(rng);
        worst = std::max(worst, std::fabs(exact(engine, x, y) - t(x, y)));
      }
      CHECK(worst <= t.certified_error());
    }
  }
  CHECK(engines == 60);
  CHECK(boxes == 2400);
  CHECK(outside == 0);
}
