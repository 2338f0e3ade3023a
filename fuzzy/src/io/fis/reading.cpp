#include "reading.hpp"

#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fuzzy::fis_format {

Reading reading_of(std::string_view compat) noexcept {
  if (compat == "octave") return Reading::octave;
  if (compat == "fuzzylite") return Reading::fuzzylite;
  return Reading::matlab;
}

void set_reading(EngineSpec& spec, Reading reading) {
  switch (reading) {
    case Reading::matlab:  // evalfis: every rule averaged; an input out of range only warns
      spec.sugeno = SugenoSemantics::rules;
      spec.conclusion_hedges = ConclusionHedges::reshape;
      spec.out_of_range = OutOfRange::extrapolate;
      break;
    case Reading::octave:  // evalfis of the toolkit: merged by value; out of range stops it
      spec.sugeno = SugenoSemantics::locations;
      spec.conclusion_hedges = ConclusionHedges::reshape;
      spec.out_of_range = OutOfRange::error;
      break;
    case Reading::fuzzylite:  // FisImporter, then fuzzylite's engine
      spec.sugeno = SugenoSemantics::rules;
      spec.conclusion_hedges = ConclusionHedges::degree;
      spec.out_of_range = OutOfRange::extrapolate;
      break;
  }
}

void set_no_rule_value(OutputVariable& v, Reading reading) {
  if (reading == Reading::matlab) {
    v.default_value.reset();  // OutputVariable::fallback(): the midpoint of the range
  } else {
    v.default_value = std::numeric_limits<double>::quiet_NaN();
  }
}

namespace {

/// A constant term's value.
std::optional<double> constant_value(const Term& t) {
  if (const auto* s = std::get_if<Singleton>(&t.mf)) return s->value;
  return std::nullopt;
}

}  // namespace

void note_octave_differences(EngineSpec& spec, Reading reading) {
  if (reading != Reading::matlab || spec.sugeno != SugenoSemantics::rules) return;
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const OutputVariable& v = spec.outputs[o];
    if (v.defuzzifier != Defuzzifier::weighted_average && v.defuzzifier != Defuzzifier::weighted_sum) continue;
    const SNorm agg = v.aggregation.value_or(spec.aggregation);
    if (agg == SNorm::unbounded_sum) continue;  // merging by a sum leaves the average unchanged
    // The first two rules concluding the same term, or constants of equal value.
    struct Seen {
      std::size_t rule, term;
    };
    std::vector<Seen> seen;
    bool noted = false;
    for (std::size_t r = 0; r < spec.rules.size() && !noted; ++r) {
      for (const Conclusion& c : spec.rules[r].consequent) {
        if (c.variable != o || c.term >= v.terms.size()) continue;
        for (const Seen& s : seen) {
          const auto a = constant_value(v.terms[s.term]), b = constant_value(v.terms[c.term]);
          if (s.term != c.term && !(a && b && *a == *b)) continue;
          spec.notes.push_back(ReadingNote{
              "rules " + std::to_string(s.rule + 1) + " and " + std::to_string(r + 1) +
                  " conclude the same value of output '" + v.display_name() +
                  "': MATLAB averages every rule's (degree, value), as read here; Octave's toolkit "
                  "first merges them with AggMethod (--compat octave)",
              spec.rules[r].where});
          noted = true;
          break;
        }
        if (noted) break;
        seen.push_back(Seen{r, c.term});
      }
    }
  }
}

}  // namespace fuzzy::fis_format
