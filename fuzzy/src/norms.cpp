#include "fuzzy/norms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/error.hpp"
#include "io/names.hpp"
#include "text.hpp"

namespace fuzzy {
namespace {

// A name in the table of aliases below or in io/names.hpp (ours, fuzzylite's class name, the .fis
// name; case-insensitive), so an operator with a row there needs no alias here.
template <class E, std::size_t N, std::size_t M>
E parse_name(std::string_view what, std::string_view name,
             const std::array<std::pair<std::string_view, E>, N>& table, const names::Row<E> (&rows)[M]) {
  const std::string low = detail::lowercase(name);
  for (const auto& [n, e] : table) {
    if (n == low) return e;
  }
  for (const names::Row<E>& r : rows) {
    if (low == r.ours || detail::iequal(name, r.fll) || (!r.fis.empty() && low == r.fis)) return r.value;
  }
  std::vector<std::string> known;
  known.reserve(N);
  for (const auto& [n, e] : table) known.emplace_back(n);
  for (const names::Row<E>& r : rows) {
    if (std::find(known.begin(), known.end(), r.ours) == known.end()) known.emplace_back(r.ours);
  }
  throw Error("unknown " + std::string(what) + " '" + std::string(name) + "'" + suggest(name, known));
}

constexpr std::array<std::pair<std::string_view, TNorm>, 20> tnorm_names{{
    {"minimum", TNorm::minimum},
    {"min", TNorm::minimum},
    {"product", TNorm::product},
    {"prod", TNorm::product},
    {"algebraic_product", TNorm::product},
    {"algebraicproduct", TNorm::product},
    {"bounded_difference", TNorm::bounded_difference},
    {"boundeddifference", TNorm::bounded_difference},
    {"lukasiewicz", TNorm::bounded_difference},
    {"drastic", TNorm::drastic},
    {"drastic_product", TNorm::drastic},
    {"drasticproduct", TNorm::drastic},
    {"einstein", TNorm::einstein},
    {"einstein_product", TNorm::einstein},
    {"einsteinproduct", TNorm::einstein},
    {"hamacher", TNorm::hamacher},
    {"hamacher_product", TNorm::hamacher},
    {"hamacherproduct", TNorm::hamacher},
    {"nilpotent_minimum", TNorm::nilpotent_minimum},
    {"nilpotentminimum", TNorm::nilpotent_minimum},
}};

constexpr std::array<std::pair<std::string_view, SNorm>, 26> snorm_names{{
    {"maximum", SNorm::maximum},
    {"max", SNorm::maximum},
    {"probabilistic_sum", SNorm::probabilistic_sum},
    {"probor", SNorm::probabilistic_sum},
    {"algebraic_sum", SNorm::probabilistic_sum},
    {"algebraicsum", SNorm::probabilistic_sum},
    {"bounded_sum", SNorm::bounded_sum},
    {"boundedsum", SNorm::bounded_sum},
    {"bsum", SNorm::bounded_sum},
    {"drastic", SNorm::drastic},
    {"drastic_sum", SNorm::drastic},
    {"drasticsum", SNorm::drastic},
    {"einstein", SNorm::einstein},
    {"einstein_sum", SNorm::einstein},
    {"einsteinsum", SNorm::einstein},
    {"hamacher", SNorm::hamacher},
    {"hamacher_sum", SNorm::hamacher},
    {"hamachersum", SNorm::hamacher},
    {"nilpotent_maximum", SNorm::nilpotent_maximum},
    {"nilpotentmaximum", SNorm::nilpotent_maximum},
    {"normalized_sum", SNorm::normalized_sum},
    {"normalizedsum", SNorm::normalized_sum},
    {"unbounded_sum", SNorm::unbounded_sum},
    {"unboundedsum", SNorm::unbounded_sum},
    {"sum", SNorm::unbounded_sum},
    {"algebraic_sum_bounded", SNorm::bounded_sum},
}};

}  // namespace

TNorm parse_tnorm(std::string_view n) { return parse_name("t-norm", n, tnorm_names, names::tnorms); }
SNorm parse_snorm(std::string_view n) { return parse_name("s-norm", n, snorm_names, names::snorms); }

std::string_view name(TNorm t) noexcept { return names::name_of(names::tnorms, &names::Row<TNorm>::ours, t); }
std::string_view name(SNorm s) noexcept { return names::name_of(names::snorms, &names::Row<SNorm>::ours, s); }

}  // namespace fuzzy
