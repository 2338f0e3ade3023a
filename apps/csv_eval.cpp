/// \file csv_eval.cpp
/// `fuzzy eval`'s CSV reader and writer (csv_eval.hpp).
#include "csv_eval.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/fuzzy.hpp"
#include "fuzzy/io/fis.hpp"

namespace fuzzy_cli {

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::vector<std::string> input_names(const fuzzy::Engine& engine) {
  std::vector<std::string> names;
  names.reserve(engine.spec().inputs.size());
  for (const auto& v : engine.spec().inputs) names.push_back(v.display_name());
  return names;
}

std::size_t find_input(const fuzzy::Engine& engine, std::string_view name) {
  const auto& inputs = engine.spec().inputs;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].is_called(name)) return i;
  }
  // A column named as written ('far left') against an engine converted to a format whose names are
  // identifiers (.fll, .fcl: far_left), through the alias every reader gives that name.
  if (name.empty()) return std::string_view::npos;
  const std::string alias = fuzzy::fis_name_alias(name);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].label.empty() && inputs[i].name == alias) return i;
  }
  return std::string_view::npos;
}

std::size_t refused_input(const fuzzy::Engine& engine, std::span<const double> inputs, fuzzy::Status status) {
  const fuzzy::EngineSpec& spec = engine.spec();
  for (std::size_t i = 0; i < inputs.size() && i < spec.inputs.size(); ++i) {
    const fuzzy::InputVariable& v = spec.inputs[i];
    const bool refused = status == fuzzy::Status::nan_input
                             ? std::isnan(inputs[i])
                             : (inputs[i] < v.min || inputs[i] > v.max) &&
                                   v.out_of_range.value_or(spec.out_of_range) == fuzzy::OutOfRange::error;
    if (refused) return i;
  }
  return 0;
}

std::string refusal(const fuzzy::Engine& engine, std::size_t input, fuzzy::Status status) {
  return "input '" + engine.spec().inputs[input].display_name() + "' is " +
         (status == fuzzy::Status::nan_input ? "nan" : "outside its range (out_of_range = error)") +
         ": the outputs are nan";
}

std::string number_error(const std::string& what, std::string_view text, Number why) {
  if (why == Number::out_of_range) {
    return "'" + printable(text) + "' for " + what + " is out of range for a double (" +
           fuzzy::out_of_range_reason(text) + ")";
  }
  return "expected a number for " + what + ", found '" + printable(text) + "'";
}

namespace {

/// Length of the UTF-8 sequence of a printable character at s[i], 0 for a control byte
/// (C0, DEL, C1) or a byte that does not start a valid sequence.
std::size_t printable_length(std::string_view s, std::size_t i) {
  const auto at = [&](std::size_t k) { return k < s.size() ? static_cast<unsigned char>(s[k]) : 0U; };
  const auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
    return at(k) >= lo && at(k) <= hi;
  };
  const unsigned c = at(i);
  if (c < 0x80) return c >= 0x20 && c != 0x7F ? 1 : 0;
  if (c == 0xC2) return cont(i + 1, 0xA0) ? 2 : 0;  // U+0080..U+009F are control characters
  if (c >= 0xC3 && c <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const bool second = c == 0xE0 ? cont(i + 1, 0xA0) : c == 0xED ? cont(i + 1, 0x80, 0x9F) : cont(i + 1);
    return second && cont(i + 2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const bool second = c == 0xF0 ? cont(i + 1, 0x90) : c == 0xF4 ? cont(i + 1, 0x80, 0x8F) : cont(i + 1);
    return second && cont(i + 2) && cont(i + 3) ? 4 : 0;
  }
  return 0;
}

}  // namespace

std::string printable(std::string_view s, std::size_t limit) {
  static const char hex[] = "0123456789ABCDEF";
  std::string out;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < s.size(); ++shown) {
    if (shown == limit) return out + "…";
    if (const std::size_t n = printable_length(s, i); n > 0) {
      out.append(s, i, n);
      i += n;
      continue;
    }
    const auto c = static_cast<unsigned char>(s[i++]);
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 0xF];
  }
  return out;
}

namespace {

struct Field {
  std::string text;
  int column = 0;  ///< 1-based
};

/// Comma-separated fields, trimmed, surrounding double quotes removed.
std::vector<Field> split_csv(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(',', start);
    if (end == std::string::npos) end = line.size();
    std::size_t b = start;
    std::size_t e = end;
    while (b < e && (line[b] == ' ' || line[b] == '\t')) ++b;
    while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
    if (e - b >= 2 && line[b] == '"' && line[e - 1] == '"') {
      ++b;
      --e;
    }
    out.push_back({line.substr(b, e - b), static_cast<int>(b + 1)});
    if (end == line.size()) break;
    start = end + 1;
  }
  return out;
}

/// The bytes of `s` before its first byte that is neither printable UTF-8 nor a tab.
std::size_t text_prefix(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t n = s[i] == '\t' ? 1 : printable_length(s, i);
    if (n == 0) break;
    i += n;
  }
  return i;
}

/// Whether `s` is text (printable UTF-8 and tabs), not the bytes of a binary file.
bool is_text(std::string_view s) { return text_prefix(s) == s.size(); }

/// When `line` has no ',' but another usual separator, what was found: "has no ',' but 3 ';'";
/// else "".
std::string other_separator(std::string_view line) {
  if (line.find(',') != std::string_view::npos) return "";
  std::string_view trimmed = line;
  while (!trimmed.empty() && trimmed.front() == ' ') trimmed.remove_prefix(1);
  while (!trimmed.empty() && trimmed.back() == ' ') trimmed.remove_suffix(1);
  const std::pair<char, const char*> separators[] = {{';', "';'"}, {'\t', "tabs"}, {'|', "'|'"}, {' ', "spaces"}};
  std::size_t best = 0;
  const char* name = nullptr;
  for (const auto& [c, label] : separators) {
    const auto n = static_cast<std::size_t>(std::count(trimmed.begin(), trimmed.end(), c));
    if (n > best) {
      best = n;
      name = label;
    }
  }
  if (name == nullptr) return "";
  return "has no ',' but " + std::to_string(best) + " " + name;
}

/// file:line:column with the line for the caret display: its text part (up to the first byte
/// that is neither printable UTF-8 nor a tab), cut 40 bytes after the column (at least 100 bytes)
/// with "…"; no line when the column is beyond that part.
fuzzy::SourceLocation csv_at(const std::string& file, int line, int column, const std::string& text) {
  const std::size_t clean = text_prefix(text);
  const std::size_t col = column > 0 ? static_cast<std::size_t>(column - 1) : 0;
  std::size_t keep = std::min(clean, std::max<std::size_t>(col + 40, 100));
  while (keep > 0 && keep < text.size() && (static_cast<unsigned char>(text[keep]) & 0xC0U) == 0x80U) --keep;
  fuzzy::SourceLocation where{file, line, column, {}};
  if (col <= keep) where.line_text = text.substr(0, keep) + (keep < text.size() ? "…" : "");
  return where;
}

}  // namespace

int eval_csv(const fuzzy::Engine& engine, std::istream& in, const std::string& file, std::ostream& out,
             std::ostream& err) {
  std::string header;
  int line_no = 1;
  if (!std::getline(in, header)) {
    throw fuzzy::Error(
        "empty CSV input: the first line must name the inputs (" + join(input_names(engine), ",") + ")",
        fuzzy::SourceLocation{file, 0, 0, {}});
  }
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (header.rfind("\xEF\xBB\xBF", 0) == 0) header.erase(0, 3);

  const std::vector<std::string> known = input_names(engine);
  const std::vector<Field> columns = split_csv(header);
  std::vector<std::size_t> index;  // column -> engine input
  std::vector<int> seen(known.size(), 0);  // input -> its column, 0 when none
  for (const Field& f : columns) {
    if (f.text.empty()) {
      throw fuzzy::Error("empty column name (the first line names the inputs: " + join(known, ",") + ")",
                         csv_at(file, 1, f.column, header));
    }
    const std::size_t i = find_input(engine, f.text);
    if (i == std::string_view::npos) {
      if (const std::string other = other_separator(header); !other.empty() && columns.size() == 1 && is_text(header)) {
        throw fuzzy::Error("the header " + other + ": this reader expects ',' between the columns (" +
                               join(known, ",") + ")",
                           csv_at(file, 1, f.column, header));
      }
      throw fuzzy::Error("unknown column '" + printable(f.text) + "': not an input of engine '" + engine.spec().name +
                             "'" + fuzzy::suggest(f.text, known),
                         csv_at(file, 1, f.column, header));
    }
    if (seen[i] != 0) {
      throw fuzzy::Error("duplicate column '" + printable(f.text) + "' (input '" + known[i] + "' is column " +
                             std::to_string(seen[i]) + ")",
                         csv_at(file, 1, f.column, header));
    }
    seen[i] = static_cast<int>(index.size()) + 1;
    index.push_back(i);
  }
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (seen[i] == 0) {
      throw fuzzy::Error("missing column for input '" + known[i] +
                             "' (the first line must name every input: " + join(known, ",") + ")",
                         csv_at(file, 1, static_cast<int>(header.size()) + 1, header));
    }
  }

  // The columns in the header's order, the variables named as the engine's file names them.
  std::string line_out;
  for (const std::size_t i : index) line_out += known[i] + ",";
  for (std::size_t o = 0; o < engine.output_count(); ++o)
    line_out += engine.spec().outputs[o].display_name() + (o + 1 < engine.output_count() ? "," : "\n");
  out << line_out;

  fuzzy::Workspace ws = engine.make_workspace();
  std::vector<double> inputs(engine.input_count());
  std::vector<double> read(columns.size());
  std::vector<double> outputs(engine.output_count());
  std::size_t bad_rows = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<Field> fields = split_csv(line);
    if (fields.size() != columns.size()) {
      std::string msg = "expected " + std::to_string(columns.size()) + " fields as in the header, found " +
                        std::to_string(fields.size());
      if (const std::string other = other_separator(line); !other.empty() && fields.size() == 1)
        msg += ": the line " + other + " (this reader expects ',')";
      throw fuzzy::Error(msg, csv_at(file, line_no, 1, line));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (const Number n = read_value(fields[c].text, read[c]); n != Number::ok) {
        throw fuzzy::Error(number_error("'" + known[index[c]] + "'", fields[c].text, n),
                           csv_at(file, line_no, fields[c].column, line));
      }
      inputs[index[c]] = read[c];
    }
    const fuzzy::Status status = engine.evaluate(inputs, outputs, ws);
    if (status != fuzzy::Status::ok) {
      // The row is still written (NaN outputs) so nothing is lost; the run exits with 1.
      ++bad_rows;
      const std::size_t i = refused_input(engine, inputs, status);
      const std::size_t c = static_cast<std::size_t>(seen[i] - 1);
      const std::string what = refusal(engine, i, status);
      err << fuzzy::Error(what, csv_at(file, line_no, fields[c].column, line)).what() << "\n";
    }
    line_out.clear();
    for (double v : read) line_out += fuzzy::format_number(v) + ",";
    for (std::size_t o = 0; o < outputs.size(); ++o)
      line_out += fuzzy::format_number(outputs[o]) + (o + 1 < outputs.size() ? "," : "\n");
    out << line_out;
  }
  return bad_rows == 0 ? 0 : 1;
}

}  // namespace fuzzy_cli
