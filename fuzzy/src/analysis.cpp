/// \file analysis.cpp
/// Static checks of an engine (fuzzy check) and its text and plot views (explain, surface).
#include "fuzzy/analysis.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/hedge.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/rule_parser.hpp"
#include "engine/plan.hpp"

namespace fuzzy {
namespace {

/// %g with `digits` significant digits: for people, where format_number is for machines.
std::string short_number(double v, int digits = 6) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string position(const SourceLocation& w) {
  if (w.line <= 0) return w.file;
  std::string s = w.file + ":" + std::to_string(w.line);
  if (w.column > 0) s += ":" + std::to_string(w.column);
  return s;
}

std::string terms_count(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " term" : " terms");
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

template <class Var>
std::size_t name_width(const Var& v) {
  std::size_t w = 0;
  for (const Term& t : v.terms) w = std::max(w, t.display_name().size());
  return w;
}

/// "  * Z   0.4       ########": a degree, marked and drawn when nonzero.
std::string degree_line(const std::string& term, std::size_t width, double mu) {
  std::string s = std::string("  ") + (mu > 0.0 ? '*' : ' ') + " " + pad(term, width) + "  ";
  if (mu > 0.0) {
    s += pad(short_number(mu), 10);
    s += std::string(static_cast<std::size_t>(std::lround(std::min(mu, 1.0) * 20)), '#');
  } else {
    s += short_number(mu);
  }
  return s + "\n";
}

/// μ of a proposition at x, hedges applied right to left ("not very A" = not(very(A))).
double hedged(const Proposition& p, const InputVariable& v, double x) noexcept {
  double mu = p.term == no_term ? 1.0 : membership(v.terms[p.term].mf, x);
  for (auto it = p.hedges.rbegin(); it != p.hedges.rend(); ++it) mu = apply(*it, mu);
  return mu;
}

std::string hedge_words(const std::vector<Hedge>& hedges) {
  std::string s;
  for (Hedge h : hedges) {
    if (h == Hedge::any) continue;
    s += std::string(name(h)) + " ";
  }
  return s;
}

std::string proposition_text(const Proposition& p, const EngineSpec& spec) {
  const InputVariable& v = spec.inputs[p.variable];
  return v.display_name() + " is " + hedge_words(p.hedges) + (p.term == no_term ? "any" : v.terms[p.term].display_name());
}

std::string conclusion_text(const Conclusion& c, const EngineSpec& spec) {
  const OutputVariable& v = spec.outputs[c.variable];
  return v.display_name() + " is " + hedge_words(c.hedges) + v.terms[c.term].display_name();
}

/// The rule as its file wrote it, else in the rule language with the variables' display names.
std::string rule_text(const Rule& r, const EngineSpec& spec) {
  return r.text.empty() ? to_string(r, displayed(spec.inputs), displayed(spec.outputs)) : r.text;
}

bool well_formed(const Rule& r, const EngineSpec& spec) {
  bool ok = true;
  r.antecedent.for_each([&](const Proposition& p) {
    if (p.variable >= spec.inputs.size() ||
        (p.term != no_term && p.term >= spec.inputs[p.variable].terms.size()))
      ok = false;
  });
  if (!ok) return false;
  return std::all_of(r.consequent.begin(), r.consequent.end(), [&](const Conclusion& c) {
    return c.variable < spec.outputs.size() && c.term < spec.outputs[c.variable].terms.size();
  });
}

// ------------------------------------------------------------------------------------------------
// Can a rule fire? The antecedent's nonzero set as a union of boxes (one mask per constrained input
// over its sample points). Sound for every t-norm and s-norm: T(a, 0) = 0 and S(a, b) ≥ max(a, b).

using Mask = std::vector<char>;
using Box = std::vector<std::pair<std::size_t, Mask>>;  // (input, nonzero mask), sorted by input
using Boxes = std::vector<Box>;
constexpr std::size_t max_boxes = 4096;

bool any_set(const Mask& m) {
  return std::any_of(m.begin(), m.end(), [](char c) { return c != 0; });
}

std::optional<Boxes> conjunction(const Boxes& a, const Boxes& b) {
  Boxes out;
  for (const Box& x : a) {
    for (const Box& y : b) {
      Box z = x;
      bool empty = false;
      for (const auto& [var, mask] : y) {
        auto it = std::find_if(z.begin(), z.end(), [var = var](const auto& e) { return e.first == var; });
        if (it == z.end()) {
          z.emplace_back(var, mask);
          continue;
        }
        for (std::size_t i = 0; i < mask.size(); ++i)
          it->second[i] = static_cast<char>(it->second[i] && mask[i]);
        if (!any_set(it->second)) {
          empty = true;
          break;
        }
      }
      if (empty) continue;
      out.push_back(std::move(z));
      if (out.size() > max_boxes) return std::nullopt;
    }
  }
  return out;
}

class FireCheck {
 public:
  explicit FireCheck(const EngineSpec& spec) : spec_(spec) {
    for (const InputVariable& v : spec.inputs) grids_.push_back(sample_points(v.terms, v.min, v.max));
  }

  /// Nonzero set of one proposition (empty: 0 over the whole range).
  Boxes proposition(const Proposition& p) const {
    const std::vector<double>& xs = grids_[p.variable];
    Mask m(xs.size(), 0);
    for (std::size_t i = 0; i < xs.size(); ++i)
      m[i] = hedged(p, spec_.inputs[p.variable], xs[i]) > 0.0 ? 1 : 0;
    if (!any_set(m)) return {};
    return {Box{{p.variable, std::move(m)}}};
  }

  /// True when the antecedent is 0 for every input (nullopt-free: unknown counts as "can fire").
  bool never_fires(const Rule& r) const {
    const std::optional<Boxes> b = nonzero(r.antecedent);
    return b && b->empty();
  }

  /// The condition's nonzero set, or nullopt when it is too complex to tell.
  std::optional<Boxes> nonzero(const Condition& c) const {
    if (c.is_proposition()) return proposition(c.proposition());
    std::optional<Boxes> a = nonzero(c.operands()[0]);
    for (std::size_t i = 1; a && i < c.operands().size(); ++i) {
      std::optional<Boxes> b = nonzero(c.operands()[i]);
      if (!b) return std::nullopt;
      if (c.connective() == Connective::and_) {
        a = conjunction(*a, *b);
      } else {
        for (Box& x : *b) a->push_back(std::move(x));
        if (a->size() > max_boxes) return std::nullopt;
      }
    }
    return a;
  }

 private:
  const EngineSpec& spec_;
  std::vector<std::vector<double>> grids_;
};

// ------------------------------------------------------------------------------------------------
// Rule identity: antecedents compared up to the order of and/or operands.

struct Expr {
  bool leaf = true;
  std::string text;
  Connective connective = Connective::and_;
  std::vector<Expr> kids;
};

std::string hedge_key(const std::vector<Hedge>& hedges) {
  std::string s;
  for (Hedge h : hedges) s += std::string(name(h)) + ",";
  return s;
}

std::string render(const Expr& e) {
  if (e.leaf) return e.text;
  std::vector<std::string> parts;
  for (const Expr& k : e.kids) parts.push_back(render(k));
  std::sort(parts.begin(), parts.end());
  std::string s = e.connective == Connective::and_ ? "(and" : "(or";
  for (const std::string& p : parts) s += " " + p;
  return s + ")";
}

Expr expression(const Condition& c) {
  Expr n;
  if (c.is_proposition()) {
    const Proposition& p = c.proposition();
    n.text = std::to_string(p.variable) + ":" + (p.term == no_term ? std::string("*") : std::to_string(p.term)) +
             ":" + hedge_key(p.hedges);
    return n;
  }
  n.leaf = false;
  n.connective = c.connective();
  for (const Condition& operand : c.operands()) {
    Expr x = expression(operand);
    if (!x.leaf && x.connective == n.connective) {
      for (Expr& k : x.kids) n.kids.push_back(std::move(k));
    } else {
      n.kids.push_back(std::move(x));
    }
  }
  return n;
}

std::string antecedent_key(const Rule& r) { return render(expression(r.antecedent)); }

std::string consequent_key(const Rule& r) {
  std::vector<std::string> parts;
  for (const Conclusion& c : r.consequent)
    parts.push_back(std::to_string(c.variable) + ":" + std::to_string(c.term) + ":" + hedge_key(c.hedges));
  std::sort(parts.begin(), parts.end());
  std::string s;
  for (const std::string& p : parts) s += p + ";";
  return s;
}

std::string at_text(const SourceLocation& w) {
  return w.line > 0 ? " at " + position(w) : std::string{};
}

// ------------------------------------------------------------------------------------------------

std::string interval_text(double a, double b) {
  return a == b ? short_number(a, 10) : "[" + short_number(a, 10) + ", " + short_number(b, 10) + "]";
}

void check_coverage(const EngineSpec& spec, std::vector<Diagnostic>& out) {
  for (const InputVariable& v : spec.inputs) {
    for (const auto& [a, b] : uncovered_regions(v)) {
      const std::string where =
          a == b ? "at " + v.display_name() + " = " + short_number(a, 10) : "on " + interval_text(a, b);
      out.push_back({Diagnostic::Kind::uncovered_input,
                     "input '" + v.display_name() + "' is not covered " + where + ": every term is 0 there", v.where});
    }
  }
}

void check_unused_input_terms(const EngineSpec& spec, std::vector<Diagnostic>& out) {
  std::vector<std::vector<bool>> used;
  for (const InputVariable& v : spec.inputs) used.emplace_back(v.terms.size(), false);
  for (const Rule& r : spec.rules) {
    r.antecedent.for_each([&](const Proposition& p) {
      if (p.variable < used.size() && p.term < used[p.variable].size()) used[p.variable][p.term] = true;
    });
  }
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    for (std::size_t t = 0; t < spec.inputs[i].terms.size(); ++t) {
      if (used[i][t]) continue;
      const Term& term = spec.inputs[i].terms[t];
      out.push_back({Diagnostic::Kind::unused_input_term,
                     "term '" + term.display_name() + "' of input '" + spec.inputs[i].display_name() + "' is used by no rule",
                     term.where});
    }
  }
}

void check_unused_output_terms(const EngineSpec& spec, std::vector<Diagnostic>& out) {
  std::vector<std::vector<bool>> used;
  for (const OutputVariable& v : spec.outputs) used.emplace_back(v.terms.size(), false);
  for (const Rule& r : spec.rules)
    for (const Conclusion& c : r.consequent)
      if (c.variable < used.size() && c.term < used[c.variable].size()) used[c.variable][c.term] = true;
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const OutputVariable& v = spec.outputs[o];
    if (std::none_of(used[o].begin(), used[o].end(), [](bool u) { return u; })) {
      const std::string what = "output '" + v.display_name() + "' is concluded by no rule: it is always its default";
      out.push_back({Diagnostic::Kind::unconcluded_output, what + " (" + short_number(v.fallback()) + ")", v.where});
      continue;
    }
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      if (used[o][t]) continue;
      const Term& term = spec.outputs[o].terms[t];
      out.push_back(
          {Diagnostic::Kind::unused_output_term,
           "term '" + term.display_name() + "' of output '" + spec.outputs[o].display_name() + "' is concluded by no rule",
           term.where});
    }
  }
}

void check_rules(const EngineSpec& spec, std::vector<Diagnostic>& out) {
  const FireCheck fire(spec);
  std::map<std::string, std::vector<std::size_t>> by_antecedent;
  for (std::size_t i = 0; i < spec.rules.size(); ++i) {
    const Rule& r = spec.rules[i];
    if (!well_formed(r, spec)) continue;
    if (r.weight == 0.0) {
      out.push_back({Diagnostic::Kind::rule_never_fires, "rule can never fire: its weight is 0", r.where});
    } else if (fire.never_fires(r)) {
      std::string why =
          "no input makes its antecedent nonzero (propositions on the same input with disjoint supports)";
      bool found = false;
      r.antecedent.for_each([&](const Proposition& p) {
        if (found || !fire.proposition(p).empty()) return;
        found = true;
        const InputVariable& v = spec.inputs[p.variable];
        why = "'" + proposition_text(p, spec) + "' is 0 over the whole range [" + short_number(v.min) +
              ", " + short_number(v.max) + "] of " + v.display_name();
      });
      out.push_back({Diagnostic::Kind::rule_never_fires, "rule can never fire: " + why, r.where});
    }

    auto& earlier = by_antecedent[antecedent_key(r)];
    const std::string consequent = consequent_key(r);
    bool reported = false;
    for (std::size_t j : earlier) {
      const Rule& q = spec.rules[j];
      if (consequent_key(q) == consequent) {
        out.push_back({Diagnostic::Kind::duplicate_rule,
                       "duplicate rule: same antecedent and consequent as the rule" + at_text(q.where) +
                           " ('" + rule_text(q, spec) + "')",
                       r.where});
        break;  // leaves the loop over the earlier rules: one report per rule
      }
      for (const Conclusion& c : r.consequent) {
        for (const Conclusion& d : q.consequent) {
          if (c.variable != d.variable || (c.term == d.term && c.hedges == d.hedges)) continue;
          out.push_back({Diagnostic::Kind::contradicting_rules,
                         "rule contradicts the rule" + at_text(q.where) + ": same antecedent, '" +
                             conclusion_text(c, spec) + "' here but '" + conclusion_text(d, spec) + "' there",
                         r.where});
          reported = true;
          break;
        }
        if (reported) break;
      }
      if (reported) break;
    }
    earlier.push_back(i);
  }
}

/// A two-input engine whose rules are all "a is X and b is Y": the cells of its table with no rule.
void check_table(const EngineSpec& spec, std::vector<Diagnostic>& out) {
  if (spec.inputs.size() != 2 || spec.rules.empty()) return;
  for (const Rule& r : spec.rules) {
    const Condition& a = r.antecedent;
    if (a.is_proposition() || a.connective() != Connective::and_ || a.operands().size() != 2 ||
        !a.operands()[0].is_proposition() || !a.operands()[1].is_proposition())
      return;
    const Proposition& p = a.operands()[0].proposition();
    const Proposition& q = a.operands()[1].proposition();
    if (p.variable == q.variable || !p.hedges.empty() || !q.hedges.empty() || p.term == no_term ||
        q.term == no_term)
      return;
  }
  const InputVariable& row = spec.inputs[0];
  const InputVariable& col = spec.inputs[1];
  const SourceLocation where{spec.rules.front().where.file, 0, 0, {}};
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    std::vector<std::vector<bool>> covered(row.terms.size(), std::vector<bool>(col.terms.size(), false));
    bool concluded = false;
    for (const Rule& r : spec.rules) {
      const bool concludes = std::any_of(r.consequent.begin(), r.consequent.end(),
                                         [&](const Conclusion& c) { return c.variable == o; });
      if (!concludes) continue;
      concluded = true;
      const Proposition& p = r.antecedent.operands()[0].proposition();
      const Proposition& q = r.antecedent.operands()[1].proposition();
      const std::size_t i = p.variable == 0 ? p.term : q.term;
      const std::size_t j = p.variable == 0 ? q.term : p.term;
      if (i < covered.size() && j < covered[i].size()) covered[i][j] = true;
    }
    if (!concluded) continue;
    for (std::size_t i = 0; i < row.terms.size(); ++i) {
      for (std::size_t j = 0; j < col.terms.size(); ++j) {
        if (covered[i][j]) continue;
        std::string msg = "missing combination: no rule for '" + row.display_name() + " is " + row.terms[i].display_name() +
                          " and " + col.display_name() + " is " + col.terms[j].display_name() + "'";
        if (spec.outputs.size() > 1) msg += " concluding output '" + spec.outputs[o].display_name() + "'";
        out.push_back({Diagnostic::Kind::missing_combination, msg, where});
      }
    }
  }
}

}  // namespace

std::string_view name(Diagnostic::Kind kind) noexcept {
  switch (kind) {
    case Diagnostic::Kind::uncovered_input:
      return "uncovered-input";
    case Diagnostic::Kind::rule_never_fires:
      return "rule-never-fires";
    case Diagnostic::Kind::duplicate_rule:
      return "duplicate-rule";
    case Diagnostic::Kind::contradicting_rules:
      return "contradicting-rules";
    case Diagnostic::Kind::unused_input_term:
      return "unused-input-term";
    case Diagnostic::Kind::unused_output_term:
      return "unused-output-term";
    case Diagnostic::Kind::missing_combination:
      return "missing-combination";
    case Diagnostic::Kind::no_rules: return "no-rules";
    case Diagnostic::Kind::unconcluded_output: return "unconcluded-output";
    case Diagnostic::Kind::reading: return "reading";
  }
  return "warning";
}

std::vector<Diagnostic> check_engine(const EngineSpec& spec) {
  std::vector<Diagnostic> out;
  for (const ReadingNote& n : spec.notes) out.push_back({Diagnostic::Kind::reading, n.message, n.where});
  check_coverage(spec, out);
  if (spec.rules.empty()) {  // the one warning, not one per unused term
    const std::string what = "engine '" + spec.name + "' has no rules: every output is always its default";
    out.push_back({Diagnostic::Kind::no_rules, what, {spec.sources.empty() ? "" : spec.sources.front(), 0, 0, {}}});
    return out;
  }
  check_unused_input_terms(spec, out);
  check_rules(spec, out);
  check_table(spec, out);
  check_unused_output_terms(spec, out);
  return out;
}

std::string format(const Diagnostic& d) {
  return format_diagnostic("warning", d.message + " [-W" + std::string(name(d.kind)) + "]", d.where);
}

std::vector<double> sample_points(std::span<const Term> terms, double lo, double hi, int n) {
  std::vector<double> xs;
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return xs;
  n = std::max(n, 1);
  for (int k = 0; k <= n; ++k) xs.push_back(k == n ? hi : lo + (hi - lo) * k / n);
  auto add = [&](double x) {
    if (std::isfinite(x) && x >= lo && x <= hi) xs.push_back(x);
  };
  for (const Term& t : terms) {
    for (double x : vertices(t.mf)) add(x);
    const auto [a, b] = support(t.mf);
    add(a);
    add(b);
    if (const auto* s = std::get_if<Singleton>(&t.mf)) add(s->value);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<double> out;
  out.reserve(2 * xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    out.push_back(xs[i]);
    if (i + 1 < xs.size()) {
      const double mid = 0.5 * (xs[i] + xs[i + 1]);
      if (mid > xs[i] && mid < xs[i + 1]) out.push_back(mid);
    }
  }
  return out;
}

std::vector<std::pair<double, double>> uncovered_regions(const InputVariable& v) {
  std::vector<std::pair<double, double>> out;
  const std::vector<double> xs = sample_points(v.terms, v.min, v.max);
  bool in_gap = false;
  for (double x : xs) {
    const bool covered =
        std::any_of(v.terms.begin(), v.terms.end(), [&](const Term& t) { return membership(t.mf, x) > 0.0; });
    if (!covered) {
      if (!in_gap) out.emplace_back(x, x);
      out.back().second = x;
    }
    in_gap = !covered;
  }
  return out;
}

Surface sample_surface(const Engine& engine, int grid) {
  const EngineSpec& spec = engine.spec();
  const std::size_t n = engine.input_count();
  if (n < 1 || n > 2) {
    throw Error("a control surface needs an engine with one or two inputs; '" + spec.name + "' has " +
                std::to_string(n));
  }
  if (grid < 2) throw Error("the grid needs at least 2 points per input, got " + std::to_string(grid));
  Surface s;
  s.inputs = n;
  s.grid = grid;
  for (const InputVariable& v : spec.inputs) s.columns.push_back(v.display_name());
  for (const OutputVariable& v : spec.outputs) s.columns.push_back(v.display_name());
  auto axis = [&](const InputVariable& v) {
    std::vector<double> xs;
    xs.reserve(static_cast<std::size_t>(grid));
    for (int k = 0; k < grid; ++k)
      xs.push_back(k == grid - 1 ? v.max : v.min + (v.max - v.min) * k / (grid - 1));
    return xs;
  };
  const std::vector<double> first = axis(spec.inputs[0]);
  const std::vector<double> second = n == 2 ? axis(spec.inputs[1]) : std::vector<double>{0.0};
  Workspace ws = engine.make_workspace();
  std::vector<double> in(n);
  std::vector<double> out(engine.output_count());
  for (double x : first) {
    for (double y : second) {
      in[0] = x;
      if (n == 2) in[1] = y;
      engine.evaluate(in, out, ws);
      std::vector<double> row = in;
      row.insert(row.end(), out.begin(), out.end());
      s.rows.push_back(std::move(row));
    }
  }
  return s;
}

std::string summary(const EngineSpec& spec) {
  std::ostringstream out;
  out << "engine '" << spec.name << "'";
  if (!spec.sources.empty()) {
    out << " from ";
    for (std::size_t i = 0; i < spec.sources.size(); ++i) out << (i ? ", " : "") << spec.sources[i];
  }
  if (!spec.dialect.empty()) out << ", read as " << spec.dialect;
  out << "\n";
  auto terms = [&](const auto& v) {
    const std::size_t w = name_width(v);
    for (const Term& t : v.terms) {
      out << "    " << pad(t.display_name(), w) << "  " << type_name(t.mf);
      for (double p : parameters(t.mf)) out << " " << short_number(p);
      out << "\n";
    }
  };
  for (const InputVariable& v : spec.inputs) {
    out << "  input  " << v.display_name() << " on [" << short_number(v.min) << ", " << short_number(v.max) << "], "
        << terms_count(v.terms.size()) << "\n";
    terms(v);
  }
  for (const OutputVariable& v : spec.outputs) {
    out << "  output " << v.display_name() << " on [" << short_number(v.min) << ", " << short_number(v.max) << "], "
        << terms_count(v.terms.size()) << ", defuzzifier " << name(v.defuzzifier) << ", default "
        << (v.default_value ? format_number(*v.default_value) : short_number(v.fallback()) + " (midpoint)")
        << "\n";
    terms(v);
  }
  out << "  operators: conjunction " << name(spec.conjunction) << ", disjunction " << name(spec.disjunction)
      << ", implication " << name(spec.implication) << ", aggregation " << name(spec.aggregation) << "\n";
  out << "  out of range: " << name(spec.out_of_range) << "; integration: " << name(spec.integration);
  if (spec.integration != Integration::exact)
    out << " (resolution " << (spec.resolution > 0 ? std::to_string(spec.resolution) : "default") << ")";
  out << "\n  rules: " << spec.rules.size() << "\n";
  return out.str();
}

std::string plot_aggregated(const Engine& engine, std::span<const double> inputs, std::size_t output,
                            double result, int width, int height) {
  const OutputVariable& v = engine.spec().outputs.at(output);
  width = std::max(width, 10);
  height = std::max(height, 2);
  const double lo = v.min;
  const double hi = v.max;
  constexpr int sub = 8;  // samples per column (its edges included): thin peaks stay visible
  std::vector<double> mu(static_cast<std::size_t>(width), 0.0);
  for (int j = 0; j < width; ++j) {
    double m = 0.0;
    for (int s = 0; s <= sub; ++s) {
      const double z = lo + (hi - lo) * (j + static_cast<double>(s) / sub) / width;
      const double a = engine.aggregated_membership(inputs, output, z);
      if (a > m) m = a;
    }
    mu[static_cast<std::size_t>(j)] = m;
  }
  std::ostringstream out;
  for (int r = 0; r < height; ++r) {
    const double level = (height - r - 0.5) / height;
    std::string line(static_cast<std::size_t>(width), ' ');
    for (int j = 0; j < width; ++j)
      if (mu[static_cast<std::size_t>(j)] >= level) line[static_cast<std::size_t>(j)] = '#';
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << (r == 0 ? "    1 |" : "      |") << line << "\n";
  }
  out << "    0 +" << std::string(static_cast<std::size_t>(width), '-') << "\n";
  const std::string l = short_number(lo);
  const std::string h = short_number(hi);
  const std::size_t gap = static_cast<std::size_t>(width) + 1 > l.size() + h.size()
                              ? static_cast<std::size_t>(width) + 1 - l.size() - h.size()
                              : 1;
  out << "      " << l << std::string(gap, ' ') << h << "\n";
  if (std::isfinite(result) && result >= lo && result <= hi) {
    int col = static_cast<int>(std::floor((result - lo) / (hi - lo) * width));
    col = std::clamp(col, 0, width - 1);
    out << "       " << std::string(static_cast<std::size_t>(col), ' ') << "^ " << v.display_name() << " = "
        << short_number(result) << "\n";
  }
  return out.str();
}

std::string explain(const Engine& engine, std::span<const double> inputs, int width, int height) {
  const EngineSpec& spec = engine.spec();
  if (inputs.size() != engine.input_count()) {
    throw Error("explain needs " + std::to_string(engine.input_count()) + " input values, got " +
                std::to_string(inputs.size()));
  }
  const Trace t = engine.trace(inputs);
  std::ostringstream out;
  out << "engine '" << spec.name << "'";
  if (!spec.sources.empty()) out << " (" << spec.sources.front() << ")";
  out << "\n";

  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const InputVariable& v = spec.inputs[i];
    const double x = inputs[i];
    out << "\ninput " << v.display_name() << " = " << format_number(x);
    if (x < v.min || x > v.max) {
      out << "  (outside [" << short_number(v.min) << ", " << short_number(v.max) << "]";
      if (spec.out_of_range == OutOfRange::clamp)
        out << ": clamped to " << short_number(x < v.min ? v.min : v.max);
      if (spec.out_of_range == OutOfRange::extrapolate) out << ": terms evaluated there";
      out << ")";
    }
    out << "\n";
    if (t.status != Status::ok) continue;
    const std::size_t w = name_width(v);
    for (std::size_t k = 0; k < v.terms.size(); ++k) {
      const double mu = t.input_degrees[i][k];
      out << degree_line(v.terms[k].display_name(), w, mu);
    }
  }

  if (t.status == Status::nan_input) {
    out << "\nan input is NaN: every output is NaN\n";
  } else if (t.status == Status::out_of_range) {
    out << "\nan input is outside its range and out_of_range = error: every output is NaN\n";
  }
  if (t.status != Status::ok) {
    for (std::size_t o = 0; o < spec.outputs.size(); ++o) out << spec.outputs[o].display_name() << " = nan\n";
    return out.str();
  }

  std::size_t fired = 0;
  for (double d : t.rule_degrees) fired += d > 0.0 ? 1 : 0;
  out << "\nrules fired: " << fired << " of " << spec.rules.size() << "\n";
  for (std::size_t r = 0; r < spec.rules.size() && r < t.rule_degrees.size(); ++r) {
    if (!(t.rule_degrees[r] > 0.0)) continue;
    const Rule& rule = spec.rules[r];
    out << "  " << pad(short_number(t.rule_degrees[r]), 10);
    const std::string pos = position(rule.where);
    if (!pos.empty()) out << pos << ": ";
    out << rule_text(rule, spec) << "\n";
  }

  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const OutputVariable& v = spec.outputs[o];
    out << "\noutput " << v.display_name() << ": activation of its terms\n";
    const std::size_t w = name_width(v);
    bool any = false;
    for (std::size_t k = 0; k < v.terms.size(); ++k) {
      const double a = t.term_activation[o][k];
      any = any || a > 0.0;
      out << degree_line(v.terms[k].display_name(), w, a);
    }
    out << detail::describe_plan(detail::plan_of(engine), o) << "\n";
    out << "aggregated set over [" << short_number(v.min) << ", " << short_number(v.max) << "] ("
        << name(v.defuzzifier) << ")\n";
    out << plot_aggregated(engine, inputs, o, t.outputs[o], width, height);
    if (!any) out << "no rule fired for " << v.display_name() << ": the output's default\n";
    out << v.display_name() << " = " << format_number(t.outputs[o]) << "\n";
  }
  return out.str();
}

}  // namespace fuzzy
