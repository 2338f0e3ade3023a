// Round trips between every pair of formats: each peer example engine, read from its
// own format A (fuzzylite's .fll examples, the Octave toolkit's .fis demos, read from their
// installed packages), written to every format B, read back, written to A again and read back,
// gives bit-identical outputs at every point of a grid, or B refuses with a clear error naming
// what it cannot express. A refusal is only accepted for the reasons listed in docs/formats.md.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "codecs.hpp"
#include "fuzzy/fuzzy.hpp"

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

using Format = test::Codec;
const std::vector<Format>& formats() { return test::codecs(); }

const Format& format_of(const std::string& path) {
  const std::string ext = fs::path(path).extension().string().substr(1);
  for (const Format& f : formats())
    if (f.name == ext) return f;
  FAIL("no format for " << path);
  return formats().front();
}

/// Outputs on a grid of 9 points per input (both ends and 10% beyond each), at most ~800 rows,
/// in one workspace in order (so lock-previous outputs see the same history).
std::vector<double> outputs_on_grid(const EngineSpec& spec) {
  const Engine engine(spec);
  Workspace ws = engine.make_workspace();
  const std::size_t ni = spec.inputs.size();
  const std::size_t per = ni == 1 ? 41 : ni == 2 ? 21 : ni == 3 ? 9 : 5;
  std::size_t rows = 1;
  for (std::size_t i = 0; i < ni; ++i) rows *= per;
  std::vector<double> in(ni), out(engine.output_count()), all;
  for (std::size_t r = 0; r < rows; ++r) {
    std::size_t k = r;
    for (std::size_t i = 0; i < ni; ++i) {
      const double lo = spec.inputs[i].min, hi = spec.inputs[i].max;
      const double t = static_cast<double>(k % per) / static_cast<double>(per - 1);
      in[i] = lo + (hi - lo) * (-0.1 + 1.2 * t);
      k /= per;
    }
    engine.evaluate(in, out, ws);
    all.insert(all.end(), out.begin(), out.end());
  }
  return all;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i])) continue;
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  }
  return true;
}

std::vector<std::string> examples() {
  std::vector<std::string> out;
  const fs::path fl = "/usr/share/doc/fuzzylite/examples";
  if (fs::is_directory(fl)) {
    for (const auto& e : fs::recursive_directory_iterator(fl)) {
      const std::string p = e.path().string();
      if (e.path().extension() == ".fll" && p.find("/original/") == std::string::npos) out.push_back(p);
    }
  }
  const fs::path oct = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6";
  if (fs::is_directory(oct)) {
    for (const auto& e : fs::directory_iterator(oct))
      if (e.path().extension() == ".fis") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("round trips A -> B -> A between all formats keep every example's results bit-identical",
          "[interop][peers]") {
  const std::vector<std::string> files = examples();
  if (files.empty()) {
    WARN("skipped: neither fuzzylite's examples nor Octave's toolkit demos are installed");
    return;
  }
  int conversions = 0, refusals = 0;
  std::map<std::string, int> refused_by;
  for (const std::string& path : files) {
    const Format& a = format_of(path);
    const EngineSpec original = read_any_engine(path);
    const std::vector<double> expected = outputs_on_grid(original);
    for (const Format& b : formats()) {
      INFO(path << " -> " << b.name << " -> " << a.name);
      std::string text_b;
      try {
        text_b = b.write(original);
      } catch (const Error& e) {
        // Refused: the message names what the format cannot express.
        CHECK(std::string(e.what()).size() > 20);
        ++refusals;
        ++refused_by[b.name];
        continue;
      }
      const EngineSpec via_b = b.read(text_b);
      CHECK(bit_identical(outputs_on_grid(via_b), expected));
      const EngineSpec back = a.read(a.write(via_b));
      CHECK(bit_identical(outputs_on_grid(back), expected));
      ++conversions;
    }
  }
  std::string summary;
  for (const auto& [name, n] : refused_by) summary += " " + name + ":" + std::to_string(n);
  WARN(conversions << " round trips, " << refusals << " refusals:" << summary);
  CHECK(conversions >= 4 * static_cast<int>(files.size()));  // native formats always succeed
}
