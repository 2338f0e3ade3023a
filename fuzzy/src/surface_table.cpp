#include "fuzzy/surface_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/variable.hpp"
#include "rule_lowering.hpp"

namespace fuzzy {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double degree_slack = 1e-14;  // added around enclosed membership degrees
constexpr double ulp64 = 64.0 * std::numeric_limits<double>::epsilon();

struct Interval {
  double lo, hi;
};

// ---------------------------------------------------------------------------------------------
// Input terms: the range of μ over [a, b], from the ends and the critical points inside (between
// consecutive critical points every supported shape is monotone; at a vertex of a piecewise-linear
// shape both sides are looked at, for jumps).
struct InputTerm {
  Membership mf;
  std::vector<double> critical;  // ascending
};

std::vector<double> critical_points(const Membership& mf, const std::string& what) {
  if (is_piecewise_linear(mf)) return vertices(mf);
  std::vector<double> c;
  if (const auto* g = std::get_if<Gaussian>(&mf)) c = {g->mean};
  else if (const auto* g2 = std::get_if<Gaussian2>(&mf)) {
    c = {g2->mean1, g2->mean2};
    if (g2->mean1 > g2->mean2) {  // between the means both halves act: their product peaks here
      const double w1 = 1.0 / (g2->sigma1 * g2->sigma1), w2 = 1.0 / (g2->sigma2 * g2->sigma2);
      c.push_back((g2->mean1 * w1 + g2->mean2 * w2) / (w1 + w2));
    }
  }
  else if (const auto* b = std::get_if<Bell>(&mf)) c = {b->center};
  else if (std::holds_alternative<Sigmoid>(mf)) c = {};
  else if (const auto* s = std::get_if<SShape>(&mf)) c = {s->start, s->end};
  else if (const auto* z = std::get_if<ZShape>(&mf)) c = {z->start, z->end};
  else if (const auto* p = std::get_if<PiShape>(&mf)) {
    if (p->top_left > p->top_right) {  // the S and Z parts overlap: the product's peak has no closed form
      throw Error(what + " is a pishape whose rising part ends after its falling part begins (" +
                  format_number(p->top_left) + " > " + format_number(p->top_right) +
                  "): its extremes on an interval are not known in closed form, so no bound can be certified");
    }
    c = {p->bottom_left, p->top_left, p->top_right, p->bottom_right};
  }
  else if (const auto* co = std::get_if<Cosine>(&mf)) c = {co->center - 0.5 * co->width, co->center, co->center + 0.5 * co->width};
  else if (const auto* cc = std::get_if<Concave>(&mf)) c = {cc->end};
  else if (const auto* sp = std::get_if<Spike>(&mf)) c = {sp->center};
  else {
    throw Error(what + " is a " + std::string(type_name(mf)) +
                ": its extremes on an interval are not known in closed form, so no bound can be certified");
  }
  std::sort(c.begin(), c.end());
  return c;
}

Interval degree_range(const InputTerm& t, double a, double b) noexcept {
  const double ma = membership(t.mf, a), mb = membership(t.mf, b);
  double lo = std::min(ma, mb), hi = std::max(ma, mb);
  if (b > a) {
    for (double v : t.critical) {
      if (v <= a) continue;
      if (v >= b) break;
      for (double x : {std::nextafter(v, -inf), v, std::nextafter(v, inf)}) {
        const double m = membership(t.mf, x);
        lo = std::min(lo, m);
        hi = std::max(hi, m);
      }
    }
    lo -= degree_slack;
    hi += degree_slack;
  }
  return {std::clamp(lo, 0.0, 1.0), std::clamp(hi, 0.0, 1.0)};
}

Interval apply(Hedge h, Interval d) noexcept {
  const double a = fuzzy::apply(h, d.lo), b = fuzzy::apply(h, d.hi);  // every hedge is monotone
  return {std::min(a, b), std::max(a, b)};
}

// ---------------------------------------------------------------------------------------------
struct ModelRule {
  std::vector<Step> antecedent;
  double weight;
  TNorm conjunction;
  SNorm disjunction;
  std::size_t term;  // the output term it concludes
};

// One elementary interval [p, q] of the output range, where every output term is linear.
struct Elementary {
  double p, q;
  std::vector<double> at_p, at_q;  // per output term: its line's value at p and at q
};

// A piecewise-linear set: pieces (y0, y1, m0, m1) with prefix sums of area and moment.
struct Set {
  std::vector<std::array<double, 4>> pieces;
  std::vector<double> area, moment;  // prefix: before piece i; size pieces + 1

  void clear() {
    pieces.clear();
    area.assign(1, 0.0);
    moment.assign(1, 0.0);
  }
  void add(double y0, double y1, double m0, double m1) {
    const double h = y1 - y0;
    pieces.push_back({y0, y1, m0, m1});
    area.push_back(area.back() + 0.5 * h * (m0 + m1));
    moment.push_back(moment.back() + h * (m0 * (2.0 * y0 + y1) + m1 * (y0 + 2.0 * y1)) / 6.0);
  }
  double total_area() const { return area.back(); }
  // Area and moment of the part below c.
  std::pair<double, double> below(double c) const {
    const auto it = std::upper_bound(pieces.begin(), pieces.end(), c,
                                     [](double v, const std::array<double, 4>& pc) { return v < pc[0]; });
    if (it == pieces.begin()) return {0.0, 0.0};
    const std::size_t i = static_cast<std::size_t>(it - pieces.begin()) - 1;
    const auto& [y0, y1, m0, m1] = pieces[i];
    const double e = std::min(c, y1);
    const double mc = y1 > y0 ? m0 + (m1 - m0) * (e - y0) / (y1 - y0) : m0;
    const double h = e - y0;
    return {area[i] + 0.5 * h * (m0 + mc), moment[i] + h * (m0 * (2.0 * y0 + e) + mc * (y0 + 2.0 * e)) / 6.0};
  }
};

class Model {
 public:
  Model(const Engine& engine, std::size_t output) {
    const EngineSpec& s = engine.spec();
    auto refuse = [&](const std::string& why) {
      throw Error("cannot compile a surface table of engine '" + s.name + "': " + why);
    };
    if (s.inputs.size() != 2) refuse("it has " + std::to_string(s.inputs.size()) + " inputs (a surface table needs 2)");
    if (output >= s.outputs.size()) refuse("it has no output number " + std::to_string(output));
    const OutputVariable& out = s.outputs[output];
    const std::string oname = "output '" + out.name + "'";
    if (out.defuzzifier != Defuzzifier::centroid) refuse(oname + " uses " + std::string(name(out.defuzzifier)) + " (only centroid is supported)");
    if (s.integration != Integration::exact) refuse("its integration is " + std::string(name(s.integration)) + " (only exact is supported)");
    if (out.lock_previous) refuse(oname + " has lock_previous (the table has no state)");
    if (out.aggregation.value_or(s.aggregation) != SNorm::maximum) refuse(oname + " aggregates with " + std::string(name(out.aggregation.value_or(s.aggregation))) + " (only maximum is supported)");
    for (const Term& t : out.terms) {
      if (!is_piecewise_linear(t.mf)) refuse("term '" + t.name + "' of " + oname + " is a " + std::string(type_name(t.mf)) + " (output terms must be piecewise linear)");
    }
    lock_range_ = out.lock_range;
    fallback_ = out.fallback();
    ymin_ = out.min;
    ymax_ = out.max;
    for (std::size_t i = 0; i < 2; ++i) {
      for (const Term& t : s.inputs[i].terms) {
        inputs_[i].push_back({t.mf, critical_points(t.mf, "term '" + t.name + "' of input '" + s.inputs[i].name + "'")});
      }
    }
    bool have_implication = false;
    for (const Rule& r : s.rules) {
      const RuleBlock* b = r.block < s.blocks.size() ? &s.blocks[r.block] : nullptr;
      bool on_output = false;
      r.antecedent.for_each([&](const Proposition& p) { on_output = on_output || p.output; });
      if (on_output) refuse("a rule has a condition on an output (\"" + r.text + "\")");
      for (const Conclusion& c : r.consequent) {
        if (c.variable != output) continue;
        if (!c.hedges.empty()) refuse("a rule has a hedge on its conclusion (\"" + r.text + "\")");
        const TNorm imp = b && b->implication ? *b->implication : s.implication;
        if (imp != TNorm::minimum && imp != TNorm::product) refuse("its implication is " + std::string(name(imp)) + " (only minimum and product are supported)");
        if (have_implication && imp != implication_) refuse("its rule blocks use different implications");
        implication_ = imp;
        have_implication = true;
        rules_.push_back({lower(r.antecedent), r.weight, b && b->conjunction ? *b->conjunction : s.conjunction,
                          b && b->disjunction ? *b->disjunction : s.disjunction, c.term});
      }
    }
    // Elementary intervals of the output range and each term's line on them.
    std::vector<double> cuts{ymin_, ymax_};
    for (const Term& t : out.terms) {
      for (double v : vertices(t.mf)) {
        if (v > ymin_ && v < ymax_) cuts.push_back(v);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      Elementary e{cuts[i], cuts[i + 1], {}, {}};
      const double third = (e.q - e.p) / 3.0;
      for (const Term& t : out.terms) {
        // Two interior points fix the line (a jump at an end does not matter).
        const double v1 = membership(t.mf, e.p + third), v2 = membership(t.mf, e.q - third);
        const double slope = (v2 - v1) / (e.q - e.p - 2.0 * third);
        e.at_p.push_back(v1 - slope * third);
        e.at_q.push_back(v2 + slope * third);
      }
      pieces_.push_back(std::move(e));
    }
    terms_ = out.terms.size();
  }

  // Firing levels per output term over the box, low and high.
  void levels(double x0, double x1, double y0, double y1, std::vector<double>& lo, std::vector<double>& hi) const {
    std::array<std::vector<Interval>, 2> deg;
    const std::array<std::pair<double, double>, 2> box{{{x0, x1}, {y0, y1}}};
    for (std::size_t i = 0; i < 2; ++i) {
      for (const InputTerm& t : inputs_[i]) deg[i].push_back(degree_range(t, box[i].first, box[i].second));
    }
    lo.assign(terms_, 0.0);
    hi.assign(terms_, 0.0);
    std::vector<Interval> stack;
    for (const ModelRule& r : rules_) {
      stack.clear();
      for (const Step& st : r.antecedent) {
        if (st.kind == Step::Kind::proposition) {
          const Proposition& p = st.proposition;
          Interval d = p.term == no_term ? Interval{1.0, 1.0} : deg[p.variable][p.term];
          for (auto h = p.hedges.rbegin(); h != p.hedges.rend(); ++h) d = apply(*h, d);
          stack.push_back(d);
        } else {
          const Interval b = stack.back();
          stack.pop_back();
          Interval& a = stack.back();
          if (st.connective == Connective::and_) a = {fuzzy::apply(r.conjunction, a.lo, b.lo), fuzzy::apply(r.conjunction, a.hi, b.hi)};
          else a = {fuzzy::apply(r.disjunction, a.lo, b.lo), fuzzy::apply(r.disjunction, a.hi, b.hi)};
        }
      }
      const Interval w = stack.back();
      lo[r.term] = std::max(lo[r.term], r.weight * w.lo);
      hi[r.term] = std::max(hi[r.term], r.weight * w.hi);
    }
  }

  // The aggregated set for the given term levels, exactly (piecewise linear).
  void aggregate(const std::vector<double>& level, Set& set) const {
    set.clear();
    std::vector<double> cand;
    std::vector<std::size_t> act;
    for (const Elementary& e : pieces_) {
      act.clear();
      for (std::size_t k = 0; k < terms_; ++k) {
        if (level[k] > 0.0 && (e.at_p[k] > 0.0 || e.at_q[k] > 0.0)) act.push_back(k);
      }
      if (act.empty()) {
        set.add(e.p, e.q, 0.0, 0.0);
        continue;
      }
      const double h = e.q - e.p;
      auto line = [&](std::size_t k, double y) { return e.at_p[k] + (e.at_q[k] - e.at_p[k]) * ((y - e.p) / h); };
      auto mu = [&](double y) {
        double m = 0.0;
        for (std::size_t k : act) {
          const double l = std::clamp(line(k, y), 0.0, 1.0);
          m = std::max(m, implication_ == TNorm::minimum ? std::min(level[k], l) : level[k] * l);
        }
        return m;
      };
      cand.assign({e.p, e.q});
      auto crossing = [&](double a0, double a1, double b0, double b1) {  // lines a, b over [p, q]
        const double d0 = a0 - b0, d1 = a1 - b1;
        if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) cand.push_back(e.p + h * (d0 / (d0 - d1)));
      };
      for (std::size_t i = 0; i < act.size(); ++i) {
        const std::size_t k = act[i];
        const double sk = implication_ == TNorm::product ? level[k] : 1.0;
        for (std::size_t j = 0; j < act.size(); ++j) {
          const std::size_t m = act[j];
          if (implication_ == TNorm::minimum) crossing(e.at_p[k], e.at_q[k], level[m], level[m]);
          if (j > i) {
            const double sm = implication_ == TNorm::product ? level[m] : 1.0;
            crossing(sk * e.at_p[k], sk * e.at_q[k], sm * e.at_p[m], sm * e.at_q[m]);
          }
        }
      }
      std::sort(cand.begin(), cand.end());
      double ya = cand.front(), ma = mu(ya);
      for (std::size_t i = 1; i < cand.size(); ++i) {
        if (cand[i] <= ya) continue;
        const double mb = mu(cand[i]);
        set.add(ya, cand[i], ma, mb);
        ya = cand[i];
        ma = mb;
      }
    }
  }

  // The centroid of a set with levels known exactly (for the self-check); fallback when empty.
  double centroid(const Set& s) const {
    const double a = s.total_area();
    double c = a > 0.0 ? s.moment.back() / a : fallback_;
    if (lock_range_) c = std::clamp(c, ymin_, ymax_);
    return c;
  }

  // Bounds on the centroid over every level vector between lo and hi (pointwise sets low ≤ high).
  std::pair<double, double> bounds(const Set& low, const Set& high) const {
    const double width = ymax_ - ymin_;
    const double alo = low.total_area(), mlo = low.moment.back();
    const double ahi = high.total_area(), mhi = high.moment.back();
    // G_low(c) = ∫_{y>c} (y−c) low + ∫_{y<c} (y−c) high ≤ ∫ (y−c) μ for every μ in between.
    auto g_low = [&](double c) {
      const auto [al, ml] = low.below(c);
      const auto [ah, mh] = high.below(c);
      return (mlo - ml) - c * (alo - al) + (mh - c * ah);
    };
    auto g_high = [&](double c) {
      const auto [al, ml] = low.below(c);
      const auto [ah, mh] = high.below(c);
      return (mhi - mh) - c * (ahi - ah) + (ml - c * al);
    };
    // Both are decreasing in c. The centroid is > c where g_low(c) > 0 and < c where g_high(c) < 0.
    auto root = [&](auto&& g) {
      double a = ymin_, b = ymax_;
      for (int it = 0; it < 200 && b - a > 4.0 * std::numeric_limits<double>::epsilon() * width; ++it) {
        const double m = 0.5 * (a + b);
        (g(m) > 0.0 ? a : b) = m;
      }
      return std::pair{a, b};
    };
    double lo = root(g_low).first - ulp64 * width;
    double hi = root(g_high).second + ulp64 * width;
    if (alo <= 0.0) {  // some point of the box may fire no rule: the fallback value is possible
      if (std::isnan(fallback_)) return {std::nan(""), std::nan("")};
      lo = std::min(lo, fallback_);
      hi = std::max(hi, fallback_);
      if (ahi <= 0.0) lo = hi = fallback_;
    }
    if (lock_range_) {
      lo = std::clamp(lo, ymin_, ymax_);
      hi = std::clamp(hi, ymin_, ymax_);
    }
    return {lo, hi};
  }

  std::pair<double, double> box_bounds(double x0, double x1, double y0, double y1) {
    levels(x0, x1, y0, y1, lo_, hi_);
    aggregate(lo_, low_);
    aggregate(hi_, high_);
    return bounds(low_, high_);
  }

  double point_value(double x, double y) {
    levels(x, x, y, y, lo_, hi_);
    aggregate(lo_, low_);
    return centroid(low_);
  }

  double width() const { return ymax_ - ymin_; }

  // The critical points of input `i`'s terms inside (lo, hi).
  std::vector<double> critical(std::size_t i, double lo, double hi) const {
    std::vector<double> c;
    for (const InputTerm& t : inputs_[i]) {
      for (double v : t.critical) {
        if (v > lo && v < hi) c.push_back(v);
      }
    }
    return c;
  }

 private:
  std::array<std::vector<InputTerm>, 2> inputs_;
  std::vector<ModelRule> rules_;
  std::vector<Elementary> pieces_;
  std::size_t terms_ = 0;
  TNorm implication_ = TNorm::minimum;
  double ymin_ = 0, ymax_ = 1, fallback_ = 0.5;
  bool lock_range_ = false;
  std::vector<double> lo_, hi_;
  Set low_, high_;
};

struct Box {
  double bound;
  double x0, x1, y0, y1;
  int depth;
  bool operator<(const Box& o) const noexcept { return bound < o.bound; }
};

// Sorted, without points closer than `gap` to each other (the ends are kept).
std::vector<double> thin(std::vector<double> v, double lo, double hi, double gap) {
  std::sort(v.begin(), v.end());
  std::vector<double> out{lo};
  for (double x : v) {
    if (x - out.back() > gap && hi - x > gap) out.push_back(x);
  }
  out.push_back(hi);
  return out;
}

std::vector<double> uniform_nodes(double lo, double hi, std::size_t n) {
  std::vector<double> v(n);
  const double h = (hi - lo) / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) v[i] = i + 1 == n ? hi : lo + static_cast<double>(i) * h;
  return v;
}

// Graded nodes: seeds (ends and critical points), then the midpoint of the strip where the
// bilinear interpolation misses the engine most, one at a time, until both axes have their count
// (strips narrower than 1/512 of the range are not split again; uniform nodes fill the rest if
// every strip is that narrow).
template <class F>
void grade(std::vector<double>& xs, std::vector<double>& ys, std::size_t nx, std::size_t ny, F&& f) {
  const double min_x = (xs.back() - xs.front()) / 512.0, min_y = (ys.back() - ys.front()) / 512.0;
  std::vector<double> v, tmp;
  while (xs.size() < nx || ys.size() < ny) {
    const std::size_t mx = xs.size(), my = ys.size();
    v.resize(mx * my);
    for (std::size_t i = 0; i < mx; ++i) {
      for (std::size_t j = 0; j < my; ++j) v[i * my + j] = f(xs[i], ys[j]);
    }
    // The interpolation's worst miss at the midpoints of strip k of one axis (along_x: the strip
    // [xs[k], xs[k+1]] across every y): the strip's midline at the other axis's nodes and midpoints.
    auto strip = [&](bool along_x, std::size_t k) {
      const std::vector<double>& a = along_x ? xs : ys;
      const std::vector<double>& b = along_x ? ys : xs;
      auto node = [&](std::size_t ia, std::size_t ib) { return along_x ? v[ia * my + ib] : v[ib * my + ia]; };
      auto at = [&](double pa, double pb) { return along_x ? f(pa, pb) : f(pb, pa); };
      const double am = 0.5 * (a[k] + a[k + 1]);
      double e = 0.0;
      for (std::size_t j = 0; j < b.size(); ++j) {
        e = std::max(e, std::fabs(at(am, b[j]) - 0.5 * (node(k, j) + node(k + 1, j))));
        if (j + 1 < b.size()) {
          const double c = 0.25 * (node(k, j) + node(k + 1, j) + node(k, j + 1) + node(k + 1, j + 1));
          e = std::max(e, std::fabs(at(am, 0.5 * (b[j] + b[j + 1])) - c));
        }
      }
      return e;
    };
    double best = -1.0;
    bool best_x = true;
    std::size_t best_k = 0;
    for (const bool along_x : {true, false}) {
      const std::vector<double>& a = along_x ? xs : ys;
      if (a.size() >= (along_x ? nx : ny)) continue;  // this axis has its nodes
      const double narrowest = along_x ? min_x : min_y;
      for (std::size_t k = 0; k + 1 < a.size(); ++k) {
        if (a[k + 1] - a[k] < narrowest) continue;
        const double e = strip(along_x, k);
        if (e > best) {
          best = e;
          best_x = along_x;
          best_k = k;
        }
      }
    }
    if (best < 0.0) {  // every strip is at the narrowest: give up grading
      xs = uniform_nodes(xs.front(), xs.back(), nx);
      ys = uniform_nodes(ys.front(), ys.back(), ny);
      return;
    }
    std::vector<double>& axis = best_x ? xs : ys;
    axis.insert(axis.begin() + static_cast<std::ptrdiff_t>(best_k) + 1, 0.5 * (axis[best_k] + axis[best_k + 1]));
  }
}

}  // namespace

std::pair<double, double> output_bounds(const Engine& engine, std::size_t output, double x0, double x1, double y0,
                                        double y1) {
  Model m(engine, output);
  if (!(x0 <= x1) || !(y0 <= y1)) throw Error("output_bounds: an empty box");
  return m.box_bounds(x0, x1, y0, y1);
}

SurfaceTable SurfaceTable::compile(const Engine& engine, const Options& o) {
  if (o.placement == Placement::automatic) {
    Options g = o, u = o;
    g.placement = Placement::graded;
    u.placement = Placement::uniform;
    SurfaceTable a = compile(engine, u);
    SurfaceTable b = compile(engine, g);
    return b.certified_error() < a.certified_error() ? b : a;
  }
  Model model(engine, o.output);
  const EngineSpec& s = engine.spec();
  if (o.grid_x < 2 || o.grid_y < 2) throw Error("a surface table needs at least 2 nodes along each input");
  if (!(o.tolerance >= 0.0)) throw Error("the tolerance of a surface table must be >= 0");
  SurfaceTable t;
  t.names_ = {s.inputs[0].name, s.inputs[1].name, s.outputs[o.output].name};
  t.x0_ = s.inputs[0].min;
  t.x1_ = s.inputs[0].max;
  t.y0_ = s.inputs[1].min;
  t.y1_ = s.inputs[1].max;
  t.nx_ = o.grid_x;
  t.ny_ = o.grid_y;
  t.inv_hx_ = static_cast<double>(t.nx_ - 1) / (t.x1_ - t.x0_);
  t.inv_hy_ = static_cast<double>(t.ny_ - 1) / (t.y1_ - t.y0_);

  Workspace ws = engine.make_workspace();
  std::vector<double> out(engine.output_count());
  auto exact = [&](double x, double y) {
    const std::array<double, 2> in{x, y};
    engine.evaluate(in, out, ws);
    return out[o.output];
  };
  t.uniform_ = o.placement == Placement::uniform;
  if (t.uniform_) {
    t.xs_ = uniform_nodes(t.x0_, t.x1_, t.nx_);
    t.ys_ = uniform_nodes(t.y0_, t.y1_, t.ny_);
  } else {
    // No cell narrower than 1/1024 of the range: keeps the bucket index at most ~2048 entries.
    t.xs_ = thin(model.critical(0, t.x0_, t.x1_), t.x0_, t.x1_, (t.x1_ - t.x0_) / 1024.0);
    t.ys_ = thin(model.critical(1, t.y0_, t.y1_), t.y0_, t.y1_, (t.y1_ - t.y0_) / 1024.0);
    if (t.xs_.size() > t.nx_) t.xs_ = uniform_nodes(t.x0_, t.x1_, t.nx_);
    if (t.ys_.size() > t.ny_) t.ys_ = uniform_nodes(t.y0_, t.y1_, t.ny_);
    grade(t.xs_, t.ys_, t.nx_, t.ny_, exact);
  }
  if (!t.uniform_) {
    // Buckets no wider than the narrowest cell: at most one node inside each.
    auto index = [](const std::vector<double>& nodes, std::vector<unsigned short>& map, double& inv_b) {
      double narrowest = nodes.back() - nodes.front();
      for (std::size_t k = 0; k + 1 < nodes.size(); ++k) narrowest = std::min(narrowest, nodes[k + 1] - nodes[k]);
      const double span = nodes.back() - nodes.front();
      const double count = std::ceil(span / narrowest * (1.0 + 1e-9));
      if (!(count <= 65536.0) || nodes.size() > 65535) {
        throw Error("the graded nodes of a surface table are too uneven for its bucket index (" +
                    format_number(span / narrowest) + " buckets); use fewer nodes or uniform placement");
      }
      map.resize(static_cast<std::size_t>(count));
      inv_b = count / span;
      for (std::size_t b = 0; b < map.size(); ++b) {
        const double start = nodes.front() + static_cast<double>(b) * (span / count);
        const auto it = std::upper_bound(nodes.begin() + 1, nodes.end() - 1, start);
        map[b] = static_cast<unsigned short>(it - nodes.begin() - 1);
      }
    };
    index(t.xs_, t.map_x_, t.inv_bx_);
    index(t.ys_, t.map_y_, t.inv_by_);
  }
  auto node_x = [&](std::size_t i) { return t.xs_[i]; };
  auto node_y = [&](std::size_t j) { return t.ys_[j]; };
  const double width = model.width();
  t.values_.resize(t.nx_ * t.ny_);
  for (std::size_t i = 0; i < t.nx_; ++i) {
    for (std::size_t j = 0; j < t.ny_; ++j) {
      const double x = node_x(i), y = node_y(j), v = exact(x, y);
      if (!std::isfinite(v)) {
        throw Error("cannot compile a surface table of engine '" + s.name + "': its output is " + format_number(v) +
                    " at (" + format_number(x) + ", " + format_number(y) + ")");
      }
      // The bounds below rest on this model of the engine; it must reproduce the engine's values.
      const double m = model.point_value(x, y);
      if (!(std::fabs(m - v) <= 1e-9 * width)) {
        throw Error("cannot compile a surface table of engine '" + s.name + "': the bounding model gives " +
                    format_number(m) + " where the engine gives " + format_number(v) + " at (" + format_number(x) +
                    ", " + format_number(y) + "), so its bounds would not hold");
      }
      t.values_[i * t.ny_ + j] = v;
    }
  }

  // Certify: boxes, the loosest split first, until the loosest bound is within the tolerance of
  // the largest error seen at a point.
  std::priority_queue<Box> queue;
  double settled = 0.0;  // bounds of boxes too small to split
  std::size_t boxes = 0;
  auto push = [&](double x0, double x1, double y0, double y1, int depth) {
    const auto [flo, fhi] = model.box_bounds(x0, x1, y0, y1);
    ++boxes;
    if (std::isnan(flo)) {
      throw Error("cannot compile a surface table of engine '" + s.name + "': no rule may fire somewhere in [" +
                  format_number(x0) + ", " + format_number(x1) + "] x [" + format_number(y0) + ", " +
                  format_number(y1) + "] and the default value is NaN");
    }
    double imin = inf, imax = -inf;
    for (double x : {x0, x1}) {
      for (double y : {y0, y1}) {
        const double v = t(x, y);
        imin = std::min(imin, v);
        imax = std::max(imax, v);
      }
    }
    const double xc = 0.5 * (x0 + x1), yc = 0.5 * (y0 + y1);
    const double err = std::fabs(exact(xc, yc) - t(xc, yc));
    if (err > t.attained_) {
      t.attained_ = err;
      t.worst_ = {xc, yc};
    }
    const double bound = std::max({fhi - imin, imax - flo, 0.0});
    if (depth >= 40) settled = std::max(settled, bound);
    else queue.push({bound, x0, x1, y0, y1, depth});
  };
  for (std::size_t i = 0; i + 1 < t.nx_; ++i) {
    for (std::size_t j = 0; j + 1 < t.ny_; ++j) push(node_x(i), node_x(i + 1), node_y(j), node_y(j + 1), 0);
  }
  while (!queue.empty()) {
    const Box b = queue.top();
    if (b.bound <= std::max(t.attained_ * (1.0 + o.tolerance), ulp64 * width) || boxes + 4 > o.max_boxes) break;
    queue.pop();
    const double xm = 0.5 * (b.x0 + b.x1), ym = 0.5 * (b.y0 + b.y1);
    push(b.x0, xm, b.y0, ym, b.depth + 1);
    push(xm, b.x1, b.y0, ym, b.depth + 1);
    push(b.x0, xm, ym, b.y1, b.depth + 1);
    push(xm, b.x1, ym, b.y1, b.depth + 1);
  }
  t.certified_ = std::max(settled, queue.empty() ? 0.0 : queue.top().bound);
  t.certified_ = std::max(t.certified_, t.attained_);
  t.boxes_ = boxes;
  return t;
}

double SurfaceTable::operator()(double x, double y) const noexcept {
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  x = std::clamp(x, x0_, x1_);
  y = std::clamp(y, y0_, y1_);
  std::size_t i = 0, j = 0;
  double s = 0, r = 0;
  if (uniform_) {
    const double u = (x - x0_) * inv_hx_;
    const double v = (y - y0_) * inv_hy_;
    i = std::min(static_cast<std::size_t>(u), nx_ - 2);
    j = std::min(static_cast<std::size_t>(v), ny_ - 2);
    s = u - static_cast<double>(i);
    r = v - static_cast<double>(j);
  } else {  // the cell whose left node is the last one ≤ x (the last cell for x at the upper end)
    i = map_x_[std::min(static_cast<std::size_t>((x - x0_) * inv_bx_), map_x_.size() - 1)];
    j = map_y_[std::min(static_cast<std::size_t>((y - y0_) * inv_by_), map_y_.size() - 1)];
    if (i + 2 < nx_ && x >= xs_[i + 1]) ++i;  // the bucket holds a node: past it
    if (j + 2 < ny_ && y >= ys_[j + 1]) ++j;
    s = (x - xs_[i]) / (xs_[i + 1] - xs_[i]);
    r = (y - ys_[j]) / (ys_[j + 1] - ys_[j]);
  }
  const double* row0 = values_.data() + i * ny_ + j;
  const double* row1 = row0 + ny_;
  // (1 − t)·p + t·q rather than p + t·(q − p): exact at both ends of a cell, the last node included.
  const double a = (1.0 - r) * row0[0] + r * row0[1];
  const double b = (1.0 - r) * row1[0] + r * row1[1];
  return (1.0 - s) * a + s * b;
}

std::string SurfaceTable::to_c_header(const std::string& name) const {
  if (!is_identifier(name)) throw Error("'" + name + "' is not a C identifier");
  std::string guard;
  for (char c : name) guard += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  guard += "_H";
  auto num = [](double v) {
    std::string s = format_number(v);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  };
  std::string h;
  h += "/* " + name + ": output '" + names_[2] + "' of a fuzzy engine, compiled by fuzzytrack's `fuzzy compile`.\n";
  h += " * Bilinear interpolation on a " + std::string(uniform_ ? "uniform" : "graded") + " " + std::to_string(nx_) + " x " +
       std::to_string(ny_) + " grid over " + names_[0] +
       " in [" + num(x0_) + ", " + num(x1_) + "], " + names_[1] + " in [" + num(y0_) + ", " + num(y1_) + "]\n";
  h += " * (inputs outside are clamped to the ranges).\n";
  h += " * Certified: |" + name + "(x, y) - exact engine| <= " + num(certified_) + " everywhere in the box\n";
  h += " * (attained: " + num(attained_) + " at (" + num(worst_.first) + ", " + num(worst_.second) + ")).\n";
  h += " * Computes what fuzzy::SurfaceTable computes, bit for bit, when compiled without floating-point\n";
  h += " * contraction (-ffp-contract=off). C99 and C++. */\n";
  h += "#ifndef " + guard + "\n#define " + guard + "\n\n";
  std::string upper = guard.substr(0, guard.size() - 2);
  h += "#define " + upper + "_CERTIFIED_ERROR " + num(certified_) + "\n\n";
  h += "static const double " + name + "_values[" + std::to_string(nx_ * ny_) + "] = {\n";
  for (std::size_t i = 0; i < nx_; ++i) {
    h += "   ";
    for (std::size_t j = 0; j < ny_; ++j) h += " " + num(values_[i * ny_ + j]) + ",";
    h += "\n";
  }
  h += "};\n\n";
  auto array = [&](const std::string& n, const std::vector<double>& v) {
    h += "static const double " + name + "_" + n + "[" + std::to_string(v.size()) + "] = {";
    for (std::size_t k = 0; k < v.size(); ++k) h += std::string(k % 6 == 0 ? "\n   " : "") + " " + num(v[k]) + ",";
    h += "\n};\n\n";
  };
  auto index = [&](const std::string& n, const std::vector<unsigned short>& v) {
    h += "static const unsigned short " + name + "_" + n + "[" + std::to_string(v.size()) + "] = {";
    for (std::size_t k = 0; k < v.size(); ++k) h += std::string(k % 16 == 0 ? "\n   " : "") + " " + std::to_string(v[k]) + ",";
    h += "\n};\n\n";
  };
  if (!uniform_) {
    array("x", xs_);
    array("y", ys_);
    index("bucket_x", map_x_);
    index("bucket_y", map_y_);
  }
  h += "static inline double " + name + "(double x, double y) {\n";
  h += "  const double x0 = " + num(x0_) + ", x1 = " + num(x1_) + ", y0 = " + num(y0_) + ", y1 = " + num(y1_) + ";\n";
  if (uniform_) h += "  const double inv_hx = " + num(inv_hx_) + ", inv_hy = " + num(inv_hy_) + ";\n";
  else h += "  const double inv_bx = " + num(inv_bx_) + ", inv_by = " + num(inv_by_) + ";\n";
  h += "  double u, v, s, r, a, b;\n";
  h += "  unsigned long i, j;\n";
  h += "  const double *row0, *row1;\n";
  h += "  if (x != x || y != y) return x + y; /* NaN */\n";
  h += "  x = x < x0 ? x0 : x > x1 ? x1 : x;\n";
  h += "  y = y < y0 ? y0 : y > y1 ? y1 : y;\n";
  if (uniform_) {
    h += "  u = (x - x0) * inv_hx;\n";
    h += "  v = (y - y0) * inv_hy;\n";
    h += "  i = (unsigned long)u;\n  if (i > " + std::to_string(nx_ - 2) + "UL) i = " + std::to_string(nx_ - 2) + "UL;\n";
    h += "  j = (unsigned long)v;\n  if (j > " + std::to_string(ny_ - 2) + "UL) j = " + std::to_string(ny_ - 2) + "UL;\n";
    h += "  s = u - (double)i;\n  r = v - (double)j;\n";
  } else {  // the cell holding the bucket's start, or the next one if the bucket holds its node
    for (const auto& [idx, n, arr, m, buckets] :
         {std::tuple{"i", nx_, "x", "u", map_x_.size()}, std::tuple{"j", ny_, "y", "v", map_y_.size()}}) {
      const std::string a = name + "_" + arr;
      h += std::string("  ") + m + " = (" + arr + " - " + arr + "0) * inv_b" + arr + ";\n";
      h += std::string("  ") + idx + " = (unsigned long)" + m + ";\n";
      h += std::string("  if (") + idx + " > " + std::to_string(buckets - 1) + "UL) " + idx + " = " + std::to_string(buckets - 1) + "UL;\n";
      h += std::string("  ") + idx + " = " + name + "_bucket_" + arr + "[" + idx + "];\n";
      h += std::string("  if (") + idx + " + 2 < " + std::to_string(n) + "UL && " + arr + " >= " + a + "[" + idx + " + 1]) ++" + idx + ";\n";
    }
    h += "  s = (x - " + name + "_x[i]) / (" + name + "_x[i + 1] - " + name + "_x[i]);\n";
    h += "  r = (y - " + name + "_y[j]) / (" + name + "_y[j + 1] - " + name + "_y[j]);\n";
  }
  h += "  row0 = " + name + "_values + i * " + std::to_string(ny_) + "UL + j;\n";
  h += "  row1 = row0 + " + std::to_string(ny_) + ";\n";
  h += "  a = (1.0 - r) * row0[0] + r * row0[1];\n";
  h += "  b = (1.0 - r) * row1[0] + r * row1[1];\n";
  h += "  return (1.0 - s) * a + s * b;\n}\n\n#endif\n";
  return h;
}

}  // namespace fuzzy
