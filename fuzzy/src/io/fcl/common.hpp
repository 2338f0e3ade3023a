#pragma once
// Private to the fcl reader and writer: the format's names and the helpers both use.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/file.hpp"
#include "../semantics_pragma.hpp"
#include "../../text.hpp"
#include "../lex.hpp"
#include "../names.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/variable.hpp"
#include "../../rule_lowering.hpp"

namespace fuzzy::fcl_format {

using detail::iequal;
using detail::lowercase;

// ------------------------------------------------------------------------------------------------
// Names of the format

/// fuzzylite's membership classes, with our type name and the parameter count (-1: any).
struct TermClass {
  std::string_view fcl;   ///< as fuzzylite writes it
  std::string_view ours;  ///< make_membership's long name
  int count;              ///< parameters before fuzzylite's optional height
  std::string_view params;
};

constexpr TermClass term_classes[] = {
    {"Triangle", "triangle", 3, "a b c"},
    {"Trapezoid", "trapezoid", 4, "a b c d"},
    {"Rectangle", "rectangle", 2, "start end"},
    {"Gaussian", "gaussian", 2, "mean sigma"},
    {"GaussianProduct", "gaussian2", 4, "meanA sigmaA meanB sigmaB"},
    {"Bell", "bell", 3, "center width slope"},
    {"Sigmoid", "sigmoid", 2, "inflection slope"},
    {"SigmoidDifference", "dsigmoid", 4, "left rising falling right"},
    {"SigmoidProduct", "psigmoid", 4, "left rising falling right"},
    {"SShape", "sshape", 2, "start end"},
    {"ZShape", "zshape", 2, "start end"},
    {"PiShape", "pishape", 4, "bottomLeft topLeft topRight bottomRight"},
    {"Ramp", "ramp", 2, "start end"},
    {"Cosine", "cosine", 2, "center width"},
    {"Concave", "concave", 2, "inflection end"},
    {"Spike", "spike", 2, "center width"},
    {"Binary", "binary", 2, "start direction"},
    {"Discrete", "points", -1, "x1 y1 x2 y2 ..."},
    {"Constant", "singleton", 1, "value"},
    {"Linear", "linear", -1, "c1 ... cn c0"},
    {"Function", "function", -1, "formula"},
};

inline const TermClass* find_term_class(std::string_view word) noexcept {
  for (const TermClass& c : term_classes)
    if (iequal(c.fcl, word)) return &c;
  return nullptr;
}

inline const TermClass* term_class_of(std::string_view ours) noexcept {
  for (const TermClass& c : term_classes)
    if (c.ours == ours) return &c;
  return nullptr;
}

/// An operator's FCL code (what the writer uses).
template <class E, std::size_t N>
std::string_view code_of(const names::Row<E> (&table)[N], E value) noexcept {
  return names::name_of(table, &names::Row<E>::fcl, value);
}

/// The names FCL files may use: the FCL codes, then fuzzylite's class names.
template <class E, std::size_t N>
std::vector<std::string> names_of(const names::Row<E> (&table)[N]) {
  std::vector<std::string> out = names::list(table, &names::Row<E>::fcl);
  for (std::string& n : names::list(table, &names::Row<E>::fll))
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(std::move(n));
  return out;
}

inline bool is_integral(Defuzzifier d) noexcept {
  return d != Defuzzifier::weighted_average && d != Defuzzifier::weighted_sum;
}

/// fuzzylite's default resolution of its integral defuzzifiers (what its .fll export states).
constexpr int fuzzylite_resolution = 100;

}  // namespace fuzzy::fcl_format
