#pragma once
/// \file csv_reader.hpp
/// A small reader for the reference tables in tests/data/ (header-only, for the tests).
///
///     auto table = fuzzytrack::test::read_csv(fuzzytrack::test::data_path("norms_hedges_fuzzylite.csv"));
///     for (const auto& row : table.rows)
///       double a = table.number(row, "a");
///
/// The files are plain CSV written by tests/data/generate/: a header line naming the columns, one
/// record per line, no quoting (no field contains a comma). Numbers are read with strtod, so they read
/// back to exactly the double that was printed (%.17g or shortest round-trip).
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzytrack::test {

/// Path of a file in tests/data/.
inline std::string data_path(std::string_view file) {
  return std::string(FUZZYTRACK_DATA_DIR) + "/" + std::string(file);
}

/// Path of a file relative to the repository root.
inline std::string source_path(std::string_view file) {
  return std::string(FUZZYTRACK_SOURCE_DIR) + "/" + std::string(file);
}

/// Parses a whole field as a double ("nan", "inf" accepted). @throws std::runtime_error otherwise.
inline double to_double(const std::string& field) {
  if (field.empty()) throw std::runtime_error("empty numeric field");
  const char* begin = field.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end != begin + field.size()) throw std::runtime_error("not a number: '" + field + "'");
  return v;
}

/// Space-separated doubles ("-1 0 1" -> {-1, 0, 1}).
inline std::vector<double> to_doubles(const std::string& field) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < field.size()) {
    while (i < field.size() && field[i] == ' ') ++i;
    std::size_t j = i;
    while (j < field.size() && field[j] != ' ') ++j;
    if (j > i) out.push_back(to_double(field.substr(i, j - i)));
    i = j;
  }
  return out;
}

struct CsvRow {
  std::vector<std::string> fields;
  int line = 0;  ///< 1-based line number in the file (for messages)
};

struct CsvTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<CsvRow> rows;

  /// Index of a column. @throws std::runtime_error when the file has no such column.
  std::size_t column(std::string_view name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::runtime_error(path + ": no column '" + std::string(name) + "'");
  }
  const std::string& text(const CsvRow& row, std::string_view name) const {
    return row.fields.at(column(name));
  }
  double number(const CsvRow& row, std::string_view name) const {
    try {
      return to_double(text(row, name));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where(row) + ": column '" + std::string(name) + "': " + e.what());
    }
  }
  std::vector<double> numbers(const CsvRow& row, std::string_view name) const {
    return to_doubles(text(row, name));
  }
  /// "path:line" of a row, for INFO messages.
  std::string where(const CsvRow& row) const { return path + ":" + std::to_string(row.line); }
};

/// Reads a whole table. @throws std::runtime_error when the file is missing, empty or ragged.
inline CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      f.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return f;
  };
  CsvTable table;
  table.path = path;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.find('"') != std::string::npos)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": quoted fields are not supported");
    if (table.columns.empty()) {
      table.columns = split(line);
      continue;
    }
    CsvRow row{split(line), number};
    if (row.fields.size() != table.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected " +
                               std::to_string(table.columns.size()) + " fields");
    table.rows.push_back(std::move(row));
  }
  if (table.columns.empty()) throw std::runtime_error(path + ": empty file");
  return table;
}

}  // namespace fuzzytrack::test
