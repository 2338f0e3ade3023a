// Stage 2 of the evaluator: fuzzification and firing. Two paths run the same kernels: the
// general path (any plan; it leaves the degrees and activations in the workspace for trace) and the
// grid path (Path::grid; only the block of keys around the inputs, nothing written). Both fuzzify
// through detail::fuzzify (a policy each: Record and Block) and sum output cells through
// partition_cell, so they agree to the bit.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "evaluator.hpp"
#include "integrate.hpp"

namespace fuzzy {
namespace {
using detail::nan;
using detail::partition_cell;

// Same arithmetic as membership(Triangle) for a finite triangle: the quotients, not the reciprocals.
inline double flat_triangle(double x, double a, double b, double c) noexcept {
  return x < a || x > c ? 0.0 : x == b ? 1.0 : x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}

// The conjunction as a functor, so that the rule loops can be specialised on it.
struct ConjMin {
  double operator()(double a, double b) const noexcept { return std::min(a, b); }
};
struct ConjProd {
  double operator()(double a, double b) const noexcept { return a * b; }
};
struct ConjAny {
  TNorm t;
  double operator()(double a, double b) const noexcept { return apply(t, a, b); }
};

// The degree of a simple rule (a plain conjunction). Zero is absorbing for every t-norm: it stops
// at the first proposition that does not hold.
template <class Conj>
double simple_degree(const detail::Plan& m, const detail::LoweredRule& r, const double* deg, Conj conj) noexcept {
  double degree = deg[m.simple_index[r.simple_begin]];
  for (std::size_t k = r.simple_begin + 1; k < r.simple_end && degree > 0.0; ++k) {
    degree = conj(degree, deg[m.simple_index[k]]);
  }
  return degree;
}

// Firing one rule: the conclusions' activations, and either the merged degree of each consequent
// set (Direct) or the list of fired conclusions.
template <bool Direct>
void fire_conclusions(const detail::Plan& m, const detail::LoweredRule& r, double degree,
                             detail::WorkspaceData& ws) noexcept {
  degree *= r.weight;
  if (!(degree > m.fire)) degree = 0.0;
  double* act = ws.activation_.data();
  for (std::size_t c = r.concl_begin; c < r.concl_end; ++c) {
    act[c] = degree;
    if (degree > 0.0) {
      if constexpr (Direct) {
        double& sd = ws.slot_degree_[m.concl_slot[c]];
        sd = std::max(sd, degree);
      } else {
        ws.fired_[ws.fired_count_++] = c;
      }
    }
  }
}
}  // namespace

void Engine::Impl::fire_rule(const LoweredRule& r, double degree, Ws& ws) const noexcept {
  if (degree_hedges || chained) {
    degree *= r.weight;
    if (!(degree > fire)) degree = 0.0;
    fire_general(r, degree, ws);
    return;
  }
  fire_conclusions<false>(*this, r, degree, ws);
}

// Firing with conclusion hedges on the degree, and the activations that conditions on outputs read.
void Engine::Impl::fire_general(const LoweredRule& r, double degree, Ws& ws) const noexcept {
  double carried = degree;
  for (std::size_t c = r.concl_begin; c < r.concl_end; ++c) {
    double d = cumulative ? carried : degree;
    if (degree > 0.0) {
      // No firing threshold after the hedges: fuzzylite adds the hedged degree as it is.
      for (std::size_t h = concl_hedge_end[c]; h > concl_hedge_begin[c]; --h) {
        d = concl_inverse[c] ? apply_inverse(hedges[h - 1], d) : apply(hedges[h - 1], d);
      }
    }
    carried = d;
    ws.activation_[c] = d;
    if (d > 0.0) {
      ws.fired_[ws.fired_count_++] = c;
      if (chained) {
        const std::size_t o = concl_output[c];
        double& od = ws.out_degree_[output_offset[o] + slots[concl_slot[c]].term];
        od = apply(outputs[o].aggregation, od, d);
      }
    }
  }
}

template <bool Direct, class Conj>
void Engine::Impl::walk_table(Ws& ws, Conj conj) const noexcept {
  const std::size_t ni = spec.inputs.size();
  const std::size_t* nz = ws.nonzero_.data();
  std::size_t* odo = ws.odometer_.data();
  const std::size_t* count = odo + ni;
  const double* deg = ws.degrees_.data();
  const std::uint32_t* tb = table.begin.data();
  const std::uint32_t* tr = table.rules.data();
  auto fire_key = [&](std::size_t key) {
    for (std::uint32_t k = tb[key]; k < tb[key + 1]; ++k) {
      const LoweredRule& r = rules[tr[k]];
      fire_conclusions<Direct>(*this, r, simple_degree(*this, r, deg, conj), ws);
    }
  };
  // Direct mode, and a conjunction whose result does not depend on the order of its operands (min
  // always; product of two): every rule of a key is the conjunction of the degrees of the key's
  // terms, all > 0 and not NaN, so the degree is computed once per key (simple_degree never stops
  // early on them), and fire_rule is applied to the flattened conclusions of the key.
  constexpr bool is_min = std::is_same_v<Conj, ConjMin>;
  constexpr bool is_prod = std::is_same_v<Conj, ConjProd>;
  double* act = ws.activation_.data();
  double* sd = ws.slot_degree_.data();
  const std::uint32_t* eb = table.entry_begin.data();
  const RuleTable::Entry* en = table.entries.data();
  const double threshold = fire;
  const RuleTable::Entry* one = table.by_key.data();
  const bool single = table.single;
  auto fire_entries = [&](std::size_t key, double dg) {
    if (single) {
      const RuleTable::Entry e = one[key];
      if (e.concl == RuleTable::none) return;
      double degree = dg * e.weight;
      if (!(degree > threshold)) degree = 0.0;
      act[e.concl] = degree;
      if (degree > 0.0) sd[e.slot] = std::max(sd[e.slot], degree);
      return;
    }
    for (std::uint32_t k = eb[key]; k < eb[key + 1]; ++k) {
      double degree = dg * en[k].weight;
      if (!(degree > threshold)) degree = 0.0;
      act[en[k].concl] = degree;
      if (degree > 0.0) sd[en[k].slot] = std::max(sd[en[k].slot], degree);
    }
  };
  if (ni == 2) {  // the odometer below, unrolled: the last input varies fastest
    const std::size_t* nz0 = nz + input_offset[0];
    const std::size_t* nz1 = nz + input_offset[1];
    const double* d0 = deg + input_offset[0];
    const double* d1 = deg + input_offset[1];
    const std::size_t s0 = table.stride[0], s1 = table.stride[1];
    const std::size_t c0 = count[0], c1 = count[1];
    for (std::size_t i = 0; i < c0; ++i) {
      const std::size_t k0 = nz0[i] * s0;
      const double x0 = d0[nz0[i]];
      for (std::size_t j = 0; j < c1; ++j) {
        const std::size_t key = k0 + nz1[j] * s1;
        if constexpr (Direct && (is_min || is_prod)) {
          fire_entries(key, conj(x0, d1[nz1[j]]));
        } else {
          fire_key(key);
        }
      }
    }
    return;
  }
  for (std::size_t i = 0; i < ni; ++i) odo[i] = 0;
  while (true) {
    std::size_t key = 0;
    for (std::size_t i = 0; i < ni; ++i) key += nz[input_offset[i] + odo[i]] * table.stride[i];
    if constexpr (Direct && is_min) {
      double dg = deg[input_offset[0] + nz[input_offset[0] + odo[0]]];
      for (std::size_t i = 1; i < ni; ++i) dg = std::min(dg, deg[input_offset[i] + nz[input_offset[i] + odo[i]]]);
      fire_entries(key, dg);
    } else {
      fire_key(key);
    }
    std::size_t i = ni;
    while (i > 0) {
      --i;
      if (++odo[i] < count[i]) break;
      odo[i] = 0;
      if (i == 0) return;
    }
  }
}

Status Engine::Impl::fuzzify_and_fire(std::span<const double> in, Ws& ws) const noexcept {
  const std::size_t ni = spec.inputs.size();
  std::size_t* nz = ws.nonzero_.data();
  std::size_t* count = ws.odometer_.data() + ni;
  bool none = false;  // some input has no nonzero term: no table rule fires
  const bool tabled = path != Path::general;
  const bool direct = path == Path::grid || path == Path::table_direct;
  // Writes every term's degree to the workspace and, for the rule table, the nonzero terms.
  struct Record {
    const Impl& m;
    Ws& ws;
    std::size_t* nz;
    std::size_t* count;
    bool tabled;
    bool& none;
    void cell(std::size_t i, double x, detail::PartitionCell c) noexcept {
      // Only the two terms of x's cell can be nonzero (the others are 0, as membership() gives);
      // only the two written last time need clearing.
      ws.x_[i] = x;
      const std::size_t off = m.input_offset[i];
      double* d = ws.degrees_.data() + off;
      const std::size_t was = ws.window_[i];
      d[was] = 0.0;
      d[was + 1] = 0.0;
      ws.window_[i] = c.k;
      d[c.k] = c.lo;
      d[c.k + 1] = c.hi;
      std::size_t k = 0;
      if (c.lo > 0.0) nz[off + k++] = c.k;
      if (c.hi > 0.0) nz[off + k++] = c.k + 1;
      count[i] = k;
      if (k == 0) none = true;
    }
    void terms(std::size_t i, double x) noexcept {
      ws.x_[i] = x;
      const std::size_t off = m.input_offset[i];
      const std::size_t nt = m.spec.inputs[i].terms.size();
      double* d = ws.degrees_.data() + off;
      const FlatTriangle* ft = m.flat.data() + off;
      for (std::size_t t = 0; t < nt; ++t) {
        const FlatTriangle& tri = ft[t];
        if (tri.is) {
          d[t] = flat_triangle(x, tri.a, tri.b, tri.c);
          continue;
        }
        const double mu = membership(m.spec.inputs[i].terms[t].mf, x, m.eps);
        d[t] = std::isnan(mu) ? 0.0 : mu;
      }
      if (tabled) {
        std::size_t c = 0;
        for (std::size_t t = 0; t < nt; ++t) {
          if (d[t] > 0.0) nz[off + c++] = t;
        }
        count[i] = c;
        if (c == 0) none = true;
      }
    }
  } record{*this, ws, nz, count, tabled, none};
  const Status st = detail::fuzzify<0>(input.data(), ni, in, peak.data(), record);
  if (st != Status::ok) return st;
  ws.fired_count_ = 0;
  if (direct) std::fill(ws.slot_degree_.begin(), ws.slot_degree_.end(), 0.0);
  if (chained) std::fill(ws.out_degree_.begin(), ws.out_degree_.end(), 0.0);
  if (tabled) {
    // Only fired conclusions are written: gather() reads the fired list, and trace() starts from
    // a fresh workspace, so the others need no clearing.
    if (none) return Status::ok;
    auto run = [&](auto conj) {
      if (direct) walk_table<true>(ws, conj);
      else walk_table<false>(ws, conj);
    };
    switch (table_conjunction) {
      case TNorm::minimum: run(ConjMin{}); break;
      case TNorm::product: run(ConjProd{}); break;
      default: run(ConjAny{table_conjunction}); break;
    }
    return Status::ok;
  }
  double* stack = ws.stack_.data();
  for (const LoweredRule& r : rules) {
    if (r.simple) {
      fire_rule(r, simple_degree(*this, r, ws.degrees_.data(), ConjAny{r.conjunction}), ws);
      continue;
    }
    std::size_t sp = 0;
    for (std::size_t k = r.begin; k < r.end; ++k) {
      const Instr& ins = program[k];
      if (ins.kind == Step::Kind::proposition) {
        double mu = ins.degree == no_term ? 1.0 : ins.output ? ws.out_degree_[ins.degree] : ws.degrees_[ins.degree];
        for (std::size_t h = ins.hedge_end; h > ins.hedge_begin; --h) mu = apply(hedges[h - 1], mu);
        stack[sp++] = mu;
      } else {
        const double b = stack[--sp];
        const double a = stack[sp - 1];
        stack[sp - 1] = ins.connective == Connective::and_ ? apply(r.conjunction, a, b)
                                                          : apply(r.disjunction, a, b);
      }
    }
    fire_rule(r, stack[0], ws);
  }
  return Status::ok;
}

std::size_t Engine::Impl::gather(std::size_t o, Ws& ws) const noexcept {
  std::size_t n = 0;
  const OutputPlan& oi = outputs[o];
  if (path == Path::grid || path == Path::table_direct) {  // firing merged the degrees per set already
    for (std::size_t s : oi.fast.slots) {
      if (ws.slot_degree_[s] > 0.0) {
        ws.act_slot_[n] = s;
        ws.act_degree_[n] = ws.slot_degree_[s];
        ++n;
      }
    }
    return n;
  }
  for (std::size_t f = 0; f < ws.fired_count_; ++f) {
    const std::size_t c = ws.fired_[f];
    if (concl_output[c] != o) continue;
    const double d = ws.activation_[c];
    const std::size_t s = concl_slot[c];
    if (oi.merge) {
      std::size_t k = 0;
      while (k < n && ws.act_slot_[k] != s) ++k;
      if (k < n) {
        ws.act_degree_[k] = std::max(ws.act_degree_[k], d);
        continue;
      }
    }
    ws.act_slot_[n] = s;
    ws.act_degree_[n] = d;
    ++n;
  }
  return n;
}

template <std::size_t N>
Status Engine::Impl::evaluate_grid(std::span<const double> in, double& value, const Ws& ws) const noexcept {
  constexpr std::size_t cap = N != 0 ? N : Grid::max_inputs;
  const std::size_t n = N != 0 ? N : grid.n;
  double dlo[cap] = {}, dhi[cap] = {};  // per input: the degrees of terms k and k + 1 of its cell
  // Keeps each cell's degrees and the block's first key; nothing is written to the workspace.
  struct Block {
    const detail::InputPlan* inputs;
    double* lo;
    double* hi;
    std::size_t key = 0;
    void cell(std::size_t i, double, detail::PartitionCell c) noexcept {
      lo[i] = c.lo;
      hi[i] = c.hi;
      key += c.k * inputs[i].stride;
    }
    void terms(std::size_t, double) noexcept {}  // not called: every grid input is a partition
  } block{input.data(), dlo, dhi};
  const Status st = detail::fuzzify<N>(input.data(), n, in, peak.data(), block);
  if (st != Status::ok) return st;
  const std::size_t key = block.key;
  // The conjunction (min) of every corner of the block, input 0 the most significant bit. A
  // corner with a zero degree fires nothing: max with 0 leaves its set's degree as it is.
  double cd[std::size_t{1} << cap];
  cd[0] = dlo[0];
  cd[1] = dhi[0];
  std::size_t corners = 2;
  for (std::size_t i = 1; i < n; ++i) {
    for (std::size_t j = corners; j-- > 0;) {
      const double c = cd[j];
      cd[2 * j + 1] = std::min(c, dhi[i]);
      cd[2 * j] = std::min(c, dlo[i]);
    }
    corners *= 2;
  }
  // The sets' degrees (and the scratch one), cleared 4 at a time: no call to memset.
  double sd[Grid::max_slots + 4];
  for (std::size_t s = 0; s <= grid.slots; s += 4) {
    for (std::size_t t = 0; t < 4; ++t) sd[s + t] = 0.0;
  }
  const Grid::Entry* bk = grid.by_key.data() + key;
  if (grid.unit) {
    for (std::size_t c = 0; c < corners; ++c) {
      const std::uint32_t slot = bk[grid.corner[c]].slot;
      sd[slot] = std::max(sd[slot], cd[c]);
    }
  } else {
    for (std::size_t c = 0; c < corners; ++c) {
      const Grid::Entry& e = bk[grid.corner[c]];
      sd[e.slot] = std::max(sd[e.slot], cd[c] * e.weight);
    }
  }
  double area = 0.0, moment = 0.0;
  if (grid.cells) {
    // fast_centroid_sum<true> on partition cells, the same expressions.
    for (const Grid::Cell& cl : grid.cell) {
      const double A = sd[cl.falling], B = sd[cl.rising];
      const auto [area_s, moment_s] = partition_cell(A, B);
      // A = B = 0 (skipped there) gives +0 for both: the sums are unchanged.
      area += cl.w * area_s;
      moment += cl.w * (cl.p * area_s + cl.w * moment_s);
    }
  } else {
    const detail::CentroidVisitor acc = grid.clip ? fast_centroid_sum<true>(outputs[0].fast, sd)
                                          : fast_centroid_sum<false>(outputs[0].fast, sd);
    area = acc.area;
    moment = acc.moment;
  }
  value = area > 0.0 ? std::clamp(moment / area, grid.out_lo, grid.out_hi) : fallback(0, ws);
  return Status::ok;
}

Status Engine::Impl::evaluate_general(std::span<const double> inputs, std::span<double> out,
                                      Ws& ws) const noexcept {
  const Status st = fuzzify_and_fire(inputs, ws);
  if (st != Status::ok) {
    for (std::size_t o = 0; o < spec.outputs.size(); ++o) out[o] = nan;
    return st;
  }
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const OutputVariable& ov = spec.outputs[o];
    double v = defuzzify(o, ws);
    if (ov.lock_range && !std::isnan(v)) v = std::clamp(v, ov.min, ov.max);
    if (std::isfinite(v)) ws.previous_[o] = v;
    ws.values_[o] = v;
    out[o] = v;
  }
  return Status::ok;
}

Status Engine::Impl::run(std::span<const double> inputs, std::span<double> out, Ws& ws) const noexcept {
  if (path != Path::grid) return evaluate_general(inputs, out, ws);
  double v;
  Status st;
  switch (grid.n) {
    case 2: st = evaluate_grid<2>(inputs, v, ws); break;
    case 3: st = evaluate_grid<3>(inputs, v, ws); break;
    default: st = evaluate_grid<0>(inputs, v, ws); break;
  }
  if (st != Status::ok) {
    out[0] = nan;
    return st;
  }
  // As evaluate_general does after defuzzify.
  if (grid.lock_range && !std::isnan(v)) v = std::clamp(v, grid.out_lo, grid.out_hi);
  if (std::isfinite(v)) ws.previous_[0] = v;
  ws.values_[0] = v;
  out[0] = v;
  return Status::ok;
}

}  // namespace fuzzy
