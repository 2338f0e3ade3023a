// peer_compare: the two ends of a conformance test against a peer's own numbers.
//
//   peer_compare inputs ENGINE REF IN.csv
//       writes the engine's input columns of REF (a fuzzylite .fld table, space separated, or a
//       CSV) to IN.csv, the form `fuzzy eval` reads.
//   peer_compare compare REF OUT.csv TOL [OUTPUT...]
//       compares the outputs `fuzzy eval` wrote (OUT.csv) with REF, row by row, for every output
//       column present in both (or only the OUTPUTs named); NaN equals NaN. Prints the largest
//       difference per output and exits 1 when one exceeds TOL, or when the rows differ in number
//       or in their inputs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"

namespace {

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  // Names match with '-' and '_' left out ('Food-Quality' in a .fis is the identifier
  // Food__Quality in the rule language).
  int column(const std::string& name) const {
    auto norm = [](std::string n) {
      std::erase_if(n, [](char c) { return c == '-' || c == '_'; });
      return n;
    };
    for (std::size_t i = 0; i < names.size(); ++i)
      if (norm(names[i]) == norm(name)) return static_cast<int>(i);
    return -1;
  }
};

double number(const std::string& s) {
  if (s == "nan" || s == "-nan" || s == "NaN") return std::nan("");
  if (s == "inf" || s == "Inf") return INFINITY;
  if (s == "-inf" || s == "-Inf") return -INFINITY;
  return std::stod(s);
}

Table read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  const bool csv = path.size() > 4 && path.substr(path.size() - 4) == ".csv";
  auto split = [csv](const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    if (csv) {
      std::stringstream ss(line);
      while (std::getline(ss, cell, ',')) out.push_back(cell);
    } else {
      std::istringstream ss(line);
      while (ss >> cell) out.push_back(cell);
    }
    return out;
  };
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (t.names.empty()) {
      t.names = split(line);
      continue;
    }
    std::vector<double> row;
    for (const std::string& c : split(line)) row.push_back(number(c));
    if (row.size() != t.names.size()) throw std::runtime_error(path + ": a row has the wrong number of fields");
    t.rows.push_back(std::move(row));
  }
  return t;
}

bool same(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= tol;
}

int inputs(const std::string& engine_path, const std::string& ref_path, const std::string& out_path) {
  const fuzzy::EngineSpec spec = fuzzy::read_any_engine(engine_path);
  const Table ref = read_table(ref_path);
  std::vector<int> cols;
  std::ofstream out(out_path);
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const int c = ref.column(spec.inputs[i].name);
    if (c < 0) throw std::runtime_error(ref_path + " has no column for input '" + spec.inputs[i].name + "'");
    cols.push_back(c);
    out << (i ? "," : "") << spec.inputs[i].name;
  }
  out << "\n";
  char buf[64];
  for (const auto& row : ref.rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", row[static_cast<std::size_t>(cols[i])]);
      out << (i ? "," : "") << buf;
    }
    out << "\n";
  }
  return 0;
}

int compare(const std::string& ref_path, const std::string& out_path, double tol,
            const std::vector<std::string>& only) {
  const Table ref = read_table(ref_path);
  const Table got = read_table(out_path);
  if (ref.rows.size() != got.rows.size()) {
    std::fprintf(stderr, "%zu rows in %s, %zu in %s\n", ref.rows.size(), ref_path.c_str(), got.rows.size(),
                 out_path.c_str());
    return 1;
  }
  int failures = 0, compared = 0;
  for (std::size_t g = 0; g < got.names.size(); ++g) {
    const int r = ref.column(got.names[g]);
    if (r < 0) continue;
    bool wanted = only.empty();
    for (const auto& o : only) wanted = wanted || o == got.names[g];
    double worst = 0.0;
    std::size_t worst_row = 0, bad = 0;
    for (std::size_t i = 0; i < got.rows.size(); ++i) {
      const double a = got.rows[i][g], b = ref.rows[i][static_cast<std::size_t>(r)];
      if (!same(a, b, tol)) ++bad;
      const double d = std::isnan(a) && std::isnan(b) ? 0.0 : std::fabs(a - b);
      if (!(d <= worst)) {
        worst = d;
        worst_row = i;
      }
    }
    if (!wanted) continue;  // input columns, and outputs not asked for
    ++compared;
    std::printf("%-24s max |difference| = %.3g (row %zu), %zu of %zu rows beyond %g\n", got.names[g].c_str(),
                worst, worst_row + 1, bad, got.rows.size(), tol);
    if (bad) ++failures;
  }
  if (compared == 0) {
    std::fprintf(stderr, "no output column in common\n");
    return 1;
  }
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "inputs" && argc == 5) return inputs(argv[2], argv[3], argv[4]);
    if (mode == "compare" && argc >= 5) {
      return compare(argv[2], argv[3], std::stod(argv[4]), std::vector<std::string>(argv + 5, argv + argc));
    }
    std::fprintf(stderr, "usage: peer_compare inputs ENGINE REF IN.csv | compare REF OUT.csv TOL [OUTPUT...]\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "peer_compare: %s\n", e.what());
    return 2;
  }
}
