#include "fuzzy/defuzzifier.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/error.hpp"
#include "io/names.hpp"
#include "text.hpp"

namespace fuzzy {
namespace {
using detail::lowercase;
}  // namespace

Defuzzifier parse_defuzzifier(std::string_view n) {
  static const std::array<std::pair<std::string_view, Defuzzifier>, 14> table{{
      {"centroid", Defuzzifier::centroid},
      {"bisector", Defuzzifier::bisector},
      {"mean_of_maximum", Defuzzifier::mean_of_maximum},
      {"mom", Defuzzifier::mean_of_maximum},
      {"smallest_of_maximum", Defuzzifier::smallest_of_maximum},
      {"som", Defuzzifier::smallest_of_maximum},
      {"largest_of_maximum", Defuzzifier::largest_of_maximum},
      {"lom", Defuzzifier::largest_of_maximum},
      {"weighted_average", Defuzzifier::weighted_average},
      {"wtaver", Defuzzifier::weighted_average},
      {"weightedaverage", Defuzzifier::weighted_average},
      {"weighted_sum", Defuzzifier::weighted_sum},
      {"wtsum", Defuzzifier::weighted_sum},
      {"weightedsum", Defuzzifier::weighted_sum},
  }};
  return names::parse("defuzzifier", n, table, names::defuzzifiers);
}

std::string_view name(Defuzzifier d) noexcept {
  return names::name_of(names::defuzzifiers, &names::Row<Defuzzifier>::ours, d);
}

Integration parse_integration(std::string_view n) {
  const std::string low = lowercase(n);
  if (low == "exact") return Integration::exact;
  if (low == "fuzzylite") return Integration::fuzzylite;
  if (low == "octave") return Integration::octave;
  if (low == "jfuzzylogic") return Integration::jfuzzylogic;
  const std::vector<std::string> known{"exact", "fuzzylite", "octave", "jfuzzylogic"};
  throw Error("unknown integration mode '" + std::string(n) + "'" + suggest(n, known));
}

std::string_view name(Integration i) noexcept {
  switch (i) {
    case Integration::exact: return "exact";
    case Integration::fuzzylite: return "fuzzylite";
    case Integration::octave: return "octave";
    case Integration::jfuzzylogic: return "jfuzzylogic";
  }
  return "exact";
}

}  // namespace fuzzy
