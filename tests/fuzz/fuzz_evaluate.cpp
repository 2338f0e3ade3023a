/// Fuzz harness: Engine::evaluate on random engines and inputs. The bytes choose the variables,
/// terms (any membership type, any parameters), operators, defuzzifiers, defaults and rules; an
/// engine the constructor rejects (fuzzy::Error) is skipped. Invariants of every evaluation
/// (docs/reliability.md): the status is nan_input exactly when an input is NaN, out_of_range exactly
/// when out_of_range = error and an input is outside its range; then every output is NaN.
/// Otherwise each output is inside its range or equals the output's default (NaN only when the
/// default is NaN), except the weighted outputs, which are not bounded by the range and are NaN only
/// where the default is or a linear term's value is not finite.
/// The C code generator (fuzzy::generate_c, double) writes every accepted engine or refuses it with an Error.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "fuzzy/codegen.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/membership.hpp"
#include "harness.hpp"

namespace {

/// Reads the fuzz input as a stream of choices; past its end every choice is 0.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : byte() % n; }
  /// Mostly small multiples of 1/4 in [-4, 4]; sometimes a special value or 8 raw bytes.
  double real() {
    const std::uint8_t b = byte();
    static const double specials[] = {0.0,
                                      -0.0,
                                      1.0,
                                      -1.0,
                                      std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      1e-300,
                                      1e300,
                                      0.1};
    if (b < 200) return (static_cast<double>(b) - 100.0) / 25.0;
    if (b < 240) return specials[b % std::size(specials)];
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double d = 0.0;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

std::vector<fuzzy::Term> random_terms(Bytes& in, double lo, double hi) {
  const auto types = fuzzy::membership_type_names();
  std::vector<fuzzy::Term> terms;
  const std::size_t n = 1 + in.pick(4);
  for (std::size_t t = 0; t < n; ++t) {
    const std::string& type = types[in.pick(types.size())];
    std::vector<double> params(in.pick(7));
    for (double& p : params) {
      const double r = in.real();
      p = in.pick(2) == 0 ? lo + (hi - lo) * (r + 4.0) / 8.0 : r;  // mostly inside the range
    }
    try {
      terms.push_back({"t" + std::to_string(t), fuzzy::make_membership(type, params), {}});
    } catch (const fuzzy::Error&) {  // parameters the type rejects: no such term
    }
  }
  return terms;
}

template <class Variable>
Variable random_variable(Bytes& in, const std::string& name) {
  Variable v;
  v.name = name;
  v.min = in.pick(8) == 0 ? in.real() : static_cast<double>(in.pick(9)) - 4.0;
  v.max = in.pick(8) == 0 ? in.real() : v.min + 0.25 * static_cast<double>(1 + in.pick(16));
  v.terms = random_terms(in, v.min, v.max);
  return v;
}

std::vector<fuzzy::Hedge> random_hedges(Bytes& in, bool allow_any) {
  std::vector<fuzzy::Hedge> h(in.pick(4) == 0 ? 1 + in.pick(2) : 0);
  for (fuzzy::Hedge& x : h) {
    // the keyword hedges (any only where allowed), or a power hedge μ^e
    const std::size_t k = in.pick(allow_any ? 7 : 6);
    if (k == 6 || (!allow_any && k == 5)) x = fuzzy::Hedge::power(0.25 * static_cast<double>(1 + in.pick(12)));
    else x = fuzzy::Hedge(static_cast<fuzzy::Hedge::Kind>(k));
  }
  return h;
}

/// Whether a linear term of `v` is not finite at the inputs (as the engine sees them: clamped
/// under out_of_range = clamp).
bool linear_overflows(const fuzzy::EngineSpec& spec, const fuzzy::OutputVariable& v, std::span<const double> x) {
  for (const fuzzy::Term& t : v.terms) {
    const auto* lin = std::get_if<fuzzy::Linear>(&t.mf);
    if (lin == nullptr) continue;
    double acc = lin->coefficients.size() > x.size() ? lin->coefficients[x.size()] : 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const fuzzy::InputVariable& in = spec.inputs[i];
      const double xi = spec.out_of_range == fuzzy::OutOfRange::clamp ? std::clamp(x[i], in.min, in.max) : x[i];
      acc += lin->coefficients[i] * xi;
    }
    if (!std::isfinite(acc)) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  fuzzy::EngineSpec spec;
  const std::size_t n_in = 1 + in.pick(3);
  const std::size_t n_out = 1 + in.pick(2);
  for (std::size_t i = 0; i < n_in; ++i)
    spec.inputs.push_back(random_variable<fuzzy::InputVariable>(in, "x" + std::to_string(i)));
  for (std::size_t o = 0; o < n_out; ++o) {
    auto v = random_variable<fuzzy::OutputVariable>(in, "y" + std::to_string(o));
    v.defuzzifier = static_cast<fuzzy::Defuzzifier>(in.pick(7));
    if (in.pick(2) == 0) v.default_value = in.pick(4) == 0 ? std::numeric_limits<double>::quiet_NaN() : in.real();
    spec.outputs.push_back(std::move(v));
  }
  spec.conjunction = static_cast<fuzzy::TNorm>(in.pick(7));
  spec.implication = static_cast<fuzzy::TNorm>(in.pick(7));
  spec.disjunction = static_cast<fuzzy::SNorm>(in.pick(9));
  spec.aggregation = static_cast<fuzzy::SNorm>(in.pick(9));
  spec.out_of_range = static_cast<fuzzy::OutOfRange>(in.pick(3));
  spec.integration = static_cast<fuzzy::Integration>(in.pick(3));
  spec.resolution = in.pick(4) == 0 ? static_cast<int>(in.pick(40)) : 0;
  const std::size_t n_rules = 1 + in.pick(8);
  for (std::size_t r = 0; r < n_rules; ++r) {
    fuzzy::Rule rule;
    const std::size_t props = 1 + in.pick(3);
    for (std::size_t p = 0; p < props; ++p) {
      fuzzy::Proposition prop;
      prop.variable = in.pick(n_in);
      prop.hedges = random_hedges(in, true);
      const std::size_t terms = spec.inputs[prop.variable].terms.size();
      prop.term = !prop.hedges.empty() && prop.hedges.back() == fuzzy::Hedge::any ? fuzzy::no_term : in.pick(terms);
      if (p == 0) {
        rule.antecedent = prop;
      } else {
        const fuzzy::Connective c = in.pick(2) ? fuzzy::Connective::and_ : fuzzy::Connective::or_;
        rule.antecedent = fuzzy::Condition::join(c, std::move(rule.antecedent), prop);
      }
    }
    const std::size_t conclusions = 1 + in.pick(2);
    for (std::size_t c = 0; c < conclusions; ++c) {
      fuzzy::Conclusion con;
      con.variable = in.pick(n_out);
      con.term = in.pick(spec.outputs[con.variable].terms.size());
      con.hedges = random_hedges(in, false);
      rule.consequent.push_back(con);
    }
    rule.weight = in.pick(4) == 0 ? static_cast<double>(in.byte()) / 255.0 : 1.0;
    spec.rules.push_back(std::move(rule));
  }

  std::optional<fuzzy::Engine> engine;
  try {
    engine.emplace(spec);
  } catch (const fuzzy::Error& e) {
    fuzz::check_error(e);
    return 0;
  }
  // The C code generator reads the same plan (docs/codegen.md): it writes the files or refuses
  // with an Error, never crashes. (Double only: float and fixed point run the bound analysis.)
  try {
    fuzzy::CodegenOptions gen;
    gen.name = "f";
    const fuzzy::GeneratedC c = fuzzy::generate_c(*engine, gen);
    FUZZ_CHECK(!c.header.empty() && !c.source.empty());
  } catch (const fuzzy::Error& e) {
    fuzz::check_error(e);
  }
  fuzzy::Workspace ws = engine->make_workspace();
  std::vector<double> x(n_in);
  std::vector<double> y(n_out);
  for (int point = 0; point < 4 && (point == 0 || !in.empty()); ++point) {
    bool nan = false;
    bool outside = false;
    for (std::size_t i = 0; i < n_in; ++i) {
      const fuzzy::InputVariable& v = spec.inputs[i];
      const double r = in.real();
      x[i] = in.pick(4) == 0 ? r : v.min + (v.max - v.min) * (r + 4.0) / 8.0;
      nan = nan || std::isnan(x[i]);
      outside = outside || x[i] < v.min || x[i] > v.max;
    }
    const fuzzy::Status status = engine->evaluate(x, y, ws);
    if (nan) {
      FUZZ_CHECK(status == fuzzy::Status::nan_input);
    } else if (outside && spec.out_of_range == fuzzy::OutOfRange::error) {
      FUZZ_CHECK(status == fuzzy::Status::out_of_range);
    } else {
      FUZZ_CHECK(status == fuzzy::Status::ok);
    }
    for (std::size_t o = 0; o < n_out; ++o) {
      const fuzzy::OutputVariable& v = spec.outputs[o];
      if (status != fuzzy::Status::ok) {
        FUZZ_CHECK(std::isnan(y[o]));
        continue;
      }
      const double fallback = v.default_value.value_or(0.5 * (v.min + v.max));
      const bool is_default = y[o] == fallback || (std::isnan(y[o]) && std::isnan(fallback));
      if (v.defuzzifier == fuzzy::Defuzzifier::weighted_sum ||
          v.defuzzifier == fuzzy::Defuzzifier::weighted_average) {
        // Takagi-Sugeno values are not bounded by the output's range (a linear term c·x, a
        // constant outside it: fuzzylite and MATLAB return them as they are); only never NaN,
        // unless the default is, or a linear term's value is not finite (huge coefficients or an
        // infinite input under extrapolate: ±inf, and inf − inf in the average is NaN, as IEEE gives).
        FUZZ_CHECK(is_default || !std::isnan(y[o]) || linear_overflows(spec, v, x));
      } else {
        FUZZ_CHECK(is_default || (y[o] >= v.min && y[o] <= v.max));
      }
    }
  }
  return 0;
}
