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

// Spellings beyond the names of io/names.hpp (parsed by names::parse); also the suggestion lists.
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

TNorm parse_tnorm(std::string_view n) { return names::parse("t-norm", n, tnorm_names, names::tnorms); }
SNorm parse_snorm(std::string_view n) { return names::parse("s-norm", n, snorm_names, names::snorms); }

std::string_view name(TNorm t) noexcept { return names::name_of(names::tnorms, &names::Row<TNorm>::ours, t); }
std::string_view name(SNorm s) noexcept { return names::name_of(names::snorms, &names::Row<SNorm>::ours, s); }

}  // namespace fuzzy
