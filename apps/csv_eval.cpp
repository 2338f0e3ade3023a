/// \file csv_eval.cpp
/// `fuzzy eval`'s CSV reader and writer (csv_eval.hpp).
#include "csv_eval.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "fuzzy/analysis.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/fuzzy.hpp"

namespace fuzzy_cli {

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::vector<std::string> input_names(const fuzzy::Engine& engine) {
  std::vector<std::string> names;
  names.reserve(engine.spec().inputs.size());
  for (const auto& v : engine.spec().inputs) names.push_back(v.name);
  return names;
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

/// `s` with control bytes written as \xNN, so that a binary file's header prints readably.
std::string printable(const std::string& s) {
  static const char hex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xF];
    } else {
      out += ch;
    }
  }
  return out;
}

fuzzy::SourceLocation csv_at(const std::string& file, int line, int column, const std::string& text) {
  return fuzzy::SourceLocation{file, line, column, text};
}

}  // namespace

bool parse_value(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::general);
  return ec == std::errc() && ptr == s.data() + s.size();
}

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
  std::map<std::string, int> seen;
  for (const Field& f : columns) {
    const auto it = std::find(known.begin(), known.end(), f.text);
    if (f.text.empty()) {
      throw fuzzy::Error("empty column name (the first line names the inputs: " + join(known, ",") + ")",
                         csv_at(file, 1, f.column, header));
    }
    if (it == known.end()) {
      throw fuzzy::Error("unknown column '" + printable(f.text) + "': not an input of engine '" + engine.spec().name +
                             "'" + fuzzy::suggest(f.text, known),
                         csv_at(file, 1, f.column, header));
    }
    if (seen.count(f.text))
      throw fuzzy::Error("duplicate column '" + printable(f.text) + "'", csv_at(file, 1, f.column, header));
    seen[f.text] = f.column;
    index.push_back(static_cast<std::size_t>(it - known.begin()));
  }
  for (const std::string& name : known) {
    if (!seen.count(name)) {
      throw fuzzy::Error("missing column for input '" + name +
                             "' (the first line must name every input: " + join(known, ",") + ")",
                         csv_at(file, 1, static_cast<int>(header.size()) + 1, header));
    }
  }

  std::string line_out;
  for (const Field& f : columns) line_out += f.text + ",";
  for (std::size_t o = 0; o < engine.output_count(); ++o)
    line_out += engine.spec().outputs[o].name + (o + 1 < engine.output_count() ? "," : "\n");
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
      throw fuzzy::Error("expected " + std::to_string(columns.size()) + " fields as in the header, found " +
                             std::to_string(fields.size()),
                         csv_at(file, line_no, 1, line));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (!parse_value(fields[c].text, read[c])) {
        throw fuzzy::Error("expected a number for '" + columns[c].text + "', found '" + printable(fields[c].text) + "'",
                           csv_at(file, line_no, fields[c].column, line));
      }
      inputs[index[c]] = read[c];
    }
    const fuzzy::Status status = engine.evaluate(inputs, outputs, ws);
    if (status != fuzzy::Status::ok) {
      // The row is still written (NaN outputs) so nothing is lost; the run exits with 1.
      ++bad_rows;
      std::size_t c = 0;
      while (c + 1 < fields.size() &&
             !(status == fuzzy::Status::nan_input ? std::isnan(read[c])
                                                  : read[c] < engine.spec().inputs[index[c]].min ||
                                                        read[c] > engine.spec().inputs[index[c]].max)) {
        ++c;
      }
      const std::string what = status == fuzzy::Status::nan_input
                                   ? "input '" + columns[c].text + "' is nan: the outputs are nan"
                                   : "input '" + columns[c].text +
                                         "' is outside its range (out_of_range = error): the outputs are nan";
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
