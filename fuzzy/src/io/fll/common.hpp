#pragma once
// Private to the fll reader and writer: the format's names and the helpers both use.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "fuzzy/io/fll.hpp"
#include "fuzzy/io/file.hpp"
#include "../decode.hpp"
#include "../semantics_pragma.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/expression.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/variable.hpp"
#include "../../rule_lowering.hpp"
#include "../lex.hpp"
#include "../names.hpp"

namespace fuzzy::fll_format {



// ------------------------------------------------------------------------------------------------
// fuzzylite's class names

inline std::string_view fll_name(TNorm t) noexcept { return names::name_of(names::tnorms, &names::Row<TNorm>::fll, t); }
inline std::string_view fll_name(SNorm s) noexcept { return names::name_of(names::snorms, &names::Row<SNorm>::fll, s); }
inline std::string_view fll_name(Defuzzifier d) noexcept {
  return names::name_of(names::defuzzifiers, &names::Row<Defuzzifier>::fll, d);
}


/// A fuzzylite term class: its name, our long type name and its parameter count (-1: any).
struct TermClass {  // NOLINT(clang-analyzer-optin.performance.Padding): a constexpr table of 20 rows
  std::string_view fll;
  std::string_view type;  // make_membership name; "" for Function
  int params;
  std::string_view meaning;
  bool height;  // takes an optional trailing height
};

constexpr TermClass term_classes[] = {
    {"Triangle", "triangle", 3, "vertexA vertexB vertexC", true},
    {"Trapezoid", "trapezoid", 4, "vertexA vertexB vertexC vertexD", true},
    {"Rectangle", "rectangle", 2, "start end", true},
    {"Discrete", "points", -1, "x1 y1 x2 y2 ...", true},
    {"Gaussian", "gaussian", 2, "mean standardDeviation", true},
    {"GaussianProduct", "gaussian2", 4, "meanA standardDeviationA meanB standardDeviationB", true},
    {"Bell", "bell", 3, "center width slope", true},
    {"Sigmoid", "sigmoid", 2, "inflection slope", true},
    {"SigmoidDifference", "dsigmoid", 4, "left rising falling right", true},
    {"SigmoidProduct", "psigmoid", 4, "left rising falling right", true},
    {"SShape", "sshape", 2, "start end", true},
    {"ZShape", "zshape", 2, "start end", true},
    {"PiShape", "pishape", 4, "bottomLeft topLeft topRight bottomRight", true},
    {"Ramp", "ramp", 2, "start end", true},
    {"Cosine", "cosine", 2, "center width", true},
    {"Concave", "concave", 2, "inflection end", true},
    {"Spike", "spike", 2, "center width", true},
    {"Binary", "binary", 2, "start direction", true},
    {"Constant", "singleton", 1, "value", false},
    {"Linear", "linear", -1, "c1 ... cn c0", false},
    {"Function", "", -1, "formula", false},
};

inline const TermClass* find_term_class(std::string_view name) noexcept {
  for (const auto& c : term_classes)
    if (c.fll == name) return &c;
  return nullptr;
}

template <class T, std::size_t N>
std::vector<std::string> names_of_table(const T (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& e : table) out.emplace_back(e.fll);
  return out;
}

/// Terms whose value a weighted (Sugeno) output uses directly: Constant, Linear, Function.
inline bool is_sugeno_term(const Membership& mf) noexcept {
  return std::holds_alternative<Singleton>(mf) || std::holds_alternative<Linear>(mf) ||
         std::holds_alternative<Function>(mf);
}

/// Terms Tsukamoto inference inverts (fuzzylite's monotonic terms).
inline bool tsukamoto_term(const Membership& mf) noexcept { return is_monotonic(mf); }

// ------------------------------------------------------------------------------------------------
// Text helpers

using lex::is_space;
using lex::split_words;
using lex::Word;

/// A number as fuzzylite's Op::toScalar reads it: decimal or scientific, and "nan", "inf", "-inf".
/// Sets `out_of_range` when the numeral overflows a double.
inline std::optional<double> to_double(std::string_view s, bool& out_of_range) {
  out_of_range = false;
  double v = 0.0;
  if (s == "nan" || s == "inf" || s == "-inf") return lex::special_number(s, v) ? std::optional<double>(v) : std::nullopt;
  for (char c : s) {  // no "infinity", "NaN" or hex: fuzzylite refuses them
    const bool ok = lex::is_digit(c) || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
    if (!ok) return std::nullopt;
  }
  const lex::Number n = lex::decimal(s, v);
  out_of_range = n == lex::Number::out_of_range;
  return n == lex::Number::ok ? std::optional<double>(v) : std::nullopt;
}

}  // namespace fuzzy::fll_format
