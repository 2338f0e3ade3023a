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

double exact(const Engine& e, double x, double y, std::size_t output = 0) {
  Workspace ws = e.make_workspace();
  const double in[2] = {x, y};
  std::vector<double> out(e.output_count());
  e.evaluate(in, out, ws);
  return out[output];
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
  for (std::size_t n : {9u, 17u, 33u}) {
    const SurfaceTable u = SurfaceTable::compile(kp, {.grid_x = n, .grid_y = n, .placement = SurfaceTable::Placement::uniform});
    const SurfaceTable g = SurfaceTable::compile(kp, {.grid_x = n, .grid_y = n, .placement = SurfaceTable::Placement::graded});
    CHECK(g.certified_error() < u.certified_error());
  }
  // automatic keeps the better one: graded on K_P, uniform on K_I at 33 nodes (graded's greedy
  // choice of nodes is not always better).
  const Engine ki = load_engine(root + "/rules/paper/ki.ini");
  for (const Engine* e : {&kp, &ki}) {
    const SurfaceTable u = SurfaceTable::compile(*e, {.placement = SurfaceTable::Placement::uniform});
    const SurfaceTable g = SurfaceTable::compile(*e, {.placement = SurfaceTable::Placement::graded});
    const SurfaceTable a = SurfaceTable::compile(*e);
    CHECK(a.certified_error() == std::min(u.certified_error(), g.certified_error()));
    CHECK(a.placement() == (e == &kp ? SurfaceTable::Placement::graded : SurfaceTable::Placement::uniform));
  }
}

TEST_CASE("surface table: finer grids certify smaller errors", "[fuzzy][surface]") {
  const Engine flc = load_engine(root + "/rules/paper/flc.ini");
  double last = 1e300;
  for (std::size_t n : {5u, 9u, 17u, 33u}) {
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
    for (int b = 0; b < 300; ++b) {
      double x0 = ux(rng), x1 = ux(rng), y0 = uy(rng), y1 = uy(rng);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      if (b % 3 == 0) {  // small boxes too
        x1 = std::min(in[0].max, x0 + 0.01 * unit(rng));
        y1 = std::min(in[1].max, y0 + 0.01 * unit(rng));
      }
      const auto [lo, hi] = output_bounds(*e, 0, x0, x1, y0, y1);
      REQUIRE(lo <= hi);
      for (int k = 0; k < 200; ++k) {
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
  const SurfaceTable t = SurfaceTable::compile(mixed, {.grid_x = 21, .grid_y = 21});
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uy(0.0, 2.0);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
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
