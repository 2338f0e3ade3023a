#pragma once
// Private to the fis reader and writer: the format's names and the helpers both use.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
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

#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/file.hpp"
#include "../semantics_pragma.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"
#include "fuzzy/variable.hpp"
#include "../../rule_lowering.hpp"
#include "../../text.hpp"
#include "../lex.hpp"
#include "../names.hpp"

namespace fuzzy::fis_format {

using detail::iequal;
using detail::lowercase;

using lex::is_digit;
using lex::is_space;
using lex::split_lines;
using lex::to_int;
inline bool is_alnum(char c) noexcept { return is_digit(c) || (lex::is_letter(c) && c != '_'); }


// ------------------------------------------------------------------------------------------------
// Operator and membership names of the format

/// A norm's .fis name, or nullopt.
template <class Norm, std::size_t N, std::size_t A>
std::optional<Norm> fis_norm(const names::Row<Norm> (&table)[N], const std::pair<std::string_view, Norm> (&aliases)[A],
                             std::string_view name) {
  if (const auto n = names::find(table, &names::Row<Norm>::fis, name)) return n;
  for (const auto& [alias, norm] : aliases)
    if (alias == name) return norm;
  return std::nullopt;
}

template <class Norm, std::size_t N, std::size_t A>
std::vector<std::string> fis_names(const names::Row<Norm> (&table)[N],
                                   const std::pair<std::string_view, Norm> (&aliases)[A]) {
  std::vector<std::string> out = names::list(table, &names::Row<Norm>::fis);
  for (const auto& alias : aliases) out.emplace_back(alias.first);
  return out;
}

/// .fis membership types and the make_membership name taking the same parameters in the same
/// order (MATLAB's order for the MATLAB names; fuzzylite's for its own *mf names).
struct MfName { const char* fis; const char* ours; };
const MfName mf_names[] = {
    {"trimf", "trimf"},       {"trapmf", "trapmf"},     {"gaussmf", "gaussmf"},
    {"gauss2mf", "gauss2mf"}, {"gbellmf", "gbellmf"},   {"sigmf", "sigmf"},
    {"dsigmf", "dsigmf"},     {"psigmf", "psigmf"},     {"smf", "smf"},
    {"zmf", "zmf"},           {"pimf", "pimf"},         {"constant", "constant"},
    {"linear", "linear"},     {"rampmf", "ramp"},       {"rectmf", "rectangle"},
    {"spikemf", "spike"},     {"cosinemf", "cosine"},   {"concavemf", "concave"},
    {"discretemf", "points"}, {"binarymf", "binary"},   {"function", "function"},
};

template <class Table>
std::vector<std::string> names_of(const Table& table) {
  std::vector<std::string> out;
  for (const auto& e : table) {
    if (std::find(out.begin(), out.end(), e.fis) == out.end()) out.emplace_back(e.fis);
  }
  return out;
}

}  // namespace fuzzy::fis_format
