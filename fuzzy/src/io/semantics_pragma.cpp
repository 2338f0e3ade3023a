#include "semantics_pragma.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace fuzzy::detail {

std::string semantics_pragma(const EngineSpec& spec) {
  std::string s = "fuzzytrack: sugeno=" + std::string(name(spec.sugeno)) +
                  " conclusion_hedges=" + std::string(name(spec.conclusion_hedges)) +
                  " out_of_range=" + std::string(name(spec.out_of_range));
  if (!spec.inputs.empty()) {
    s += " inputs=";
    for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
      const auto& o = spec.inputs[i].out_of_range;
      s += (i ? "," : "") + (o ? std::string(name(*o)) : std::string("-"));
    }
  }
  return s;
}

std::size_t fuzzytrack_comment(std::string_view line) noexcept {
  constexpr std::string_view tag = "fuzzytrack:";
  std::size_t p = 0;
  if (line.substr(0, 2) == "//") p = 2;
  else if (!line.empty() && (line[0] == '#' || line[0] == '%')) p = 1;
  else return std::string_view::npos;
  while (p < line.size() && line[p] == ' ') ++p;
  if (line.substr(p, tag.size()) != tag) return std::string_view::npos;
  p += tag.size();
  while (p < line.size() && line[p] == ' ') ++p;
  return p;
}

void apply_semantics_pragma(std::string_view text, const std::string& file, EngineSpec& spec) {
  int line_no = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++line_no;
    start = end + 1;
    std::size_t p = fuzzytrack_comment(line);
    if (p == std::string_view::npos) continue;
    if (line.substr(p, 5) == "names" && (p + 5 == line.size() || line[p + 5] == ' ' || line[p + 5] == '\r'))
      continue;  // the names as written (written_names.hpp)
    const std::string full(line);
    while (p < line.size()) {
      while (p < line.size() && (line[p] == ' ' || line[p] == '\r')) ++p;
      if (p >= line.size()) break;
      const std::size_t word = p;
      while (p < line.size() && line[p] != ' ' && line[p] != '\r') ++p;
      const std::string_view item = line.substr(word, p - word);
      const SourceLocation at{file, line_no, static_cast<int>(word + 1), full};
      const std::size_t eq = item.find('=');
      if (eq == std::string_view::npos) throw Error("expected key=value in the fuzzytrack line", at);
      const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
      try {
        if (key == "sugeno") spec.sugeno = parse_sugeno_semantics(value);
        else if (key == "conclusion_hedges") spec.conclusion_hedges = parse_conclusion_hedges(value);
        else if (key == "out_of_range") spec.out_of_range = parse_out_of_range(value);
        else if (key == "inputs") {
          std::vector<std::string_view> parts;
          std::size_t b = 0;
          while (true) {
            const std::size_t c = value.find(',', b);
            parts.push_back(value.substr(b, c == std::string_view::npos ? std::string_view::npos : c - b));
            if (c == std::string_view::npos) break;
            b = c + 1;
          }
          if (parts.size() != spec.inputs.size())
            throw Error("inputs= lists " + std::to_string(parts.size()) + " values for " +
                        std::to_string(spec.inputs.size()) + " inputs");
          for (std::size_t i = 0; i < parts.size(); ++i) {
            if (parts[i] == "-") spec.inputs[i].out_of_range.reset();
            else spec.inputs[i].out_of_range = parse_out_of_range(parts[i]);
          }
        } else if (key == "defaults") {
          // The .fis writer's: the outputs whose value when no rule fires is NaN ("nan"), where
          // its reader would otherwise take MATLAB's midpoint of the range ("-": as read).
          std::size_t b = 0, o = 0;
          for (; b <= value.size(); ++o) {
            const std::size_t c = std::min(value.find(',', b), value.size());
            const std::string_view part = value.substr(b, c - b);
            if (o >= spec.outputs.size() || (part != "nan" && part != "-"))
              throw Error("defaults= must list 'nan' or '-' for each of the " + std::to_string(spec.outputs.size()) + " outputs");
            if (part == "nan") spec.outputs[o].default_value = std::numeric_limits<double>::quiet_NaN();
            b = c + 1;
          }
          if (o != spec.outputs.size())
            throw Error("defaults= must list 'nan' or '-' for each of the " + std::to_string(spec.outputs.size()) + " outputs");
        } else {
          throw Error("unknown key '" + std::string(key) +
                      "' in the fuzzytrack line (sugeno, conclusion_hedges, out_of_range, inputs, defaults)");
        }
      } catch (const Error& e) {
        throw Error(e.message(), at);
      }
    }
    return;
  }
}

}  // namespace fuzzy::detail
