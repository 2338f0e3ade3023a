// Conversions keep results (docs/interoperability.md, "Conversions"): every engine file of the
// tests (tests/data/engines, tests/data/accepted, tests/data/roundtrip, rules/, and the peers'
// installed examples when present), written to every format B and read back, then written to its
// own format A again and read back, gives bit-identical exact-mode outputs on 64 seeded points per
// file, or B's writer refuses with an error that says what B cannot express.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "codecs.hpp"
#include "fuzzy/fuzzy.hpp"

namespace fs = std::filesystem;
using namespace fuzzy;

namespace {

using test::Codec;
using test::codecs;

/// The engine files under `dir` (recursively) with an extension a codec reads.
void collect(const fs::path& dir, std::vector<fs::path>& out) {
  if (!fs::is_directory(dir)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    for (const Codec& c : codecs())
      if ("." + c.name == ext) out.push_back(e.path());
  }
}

/// Outputs at 64 points drawn from a generator seeded with the file's name (inputs over their
/// ranges and 10% beyond), bit patterns compared; NaN equals NaN.
std::vector<double> outputs_at_seeded_points(const EngineSpec& spec, const std::string& seed) {
  const Engine engine(spec);
  Workspace ws = engine.make_workspace();
  std::seed_seq seq(seed.begin(), seed.end());
  std::mt19937_64 gen(seq);
  std::uniform_real_distribution<double> unit(-0.1, 1.1);
  std::vector<double> in(spec.inputs.size()), out(engine.output_count()), all;
  for (int p = 0; p < 64; ++p) {
    for (std::size_t i = 0; i < in.size(); ++i)
      in[i] = spec.inputs[i].min + (spec.inputs[i].max - spec.inputs[i].min) * unit(gen);
    engine.evaluate(in, out, ws);
    all.insert(all.end(), out.begin(), out.end());
  }
  return all;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::isnan(a[i]) && std::isnan(b[i])) && std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  return true;
}

}  // namespace

TEST_CASE("every conversion of every engine file keeps the exact results bit for bit, or refuses",
          "[roundtrip]") {
  const fs::path source = FUZZYTRACK_SOURCE_DIR, data = FUZZYTRACK_DATA_DIR;
  std::vector<fs::path> files;
  for (const char* d : {"engines", "accepted", "roundtrip"}) collect(data / d, files);
  collect(source / "rules", files);
  const std::size_t ours = files.size();
  collect("/usr/share/doc/fuzzylite/examples", files);
  collect("/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6", files);
  std::sort(files.begin() + static_cast<std::ptrdiff_t>(ours), files.end());
  int engines = 0, conversions = 0, refusals = 0;
  for (const fs::path& path : files) {
    if (path.string().find("/original/") != std::string::npos) continue;  // fuzzylite's pre-6.0 copies
    EngineSpec original;
    try {
      original = read_any_engine(path.string());
    } catch (const Error&) {
      continue;  // not an engine (a tuning or scenario description): nothing to convert
    }
    ++engines;
    const std::vector<double> expected = outputs_at_seeded_points(original, path.filename().string());
    const Codec* own = nullptr;
    for (const Codec& c : codecs())
      if ("." + c.name == path.extension().string()) own = &c;
    REQUIRE(own != nullptr);
    // A file its own writer cannot write (a fuzzylite .fis with a Function term) is not written
    // back either: that refusal is the writer's, not the conversion's.
    bool own_refuses = false;
    try {
      own->write(original);
    } catch (const Error&) {
      own_refuses = true;
    }
    for (const Codec& b : codecs()) {
      INFO(path.string() << " -> " << b.name << " -> " << own->name);
      std::string text;
      try {
        text = b.write(original);
      } catch (const Error& e) {
        // A refusal names the construct and the format.
        CHECK(std::string(e.what()).size() > 20);
        ++refusals;
        continue;
      }
      const EngineSpec via = b.read(text);
      CHECK(same_bits(outputs_at_seeded_points(via, path.filename().string()), expected));
      std::string again;
      try {
        again = own->write(via);
      } catch (const Error& e) {
        if (!own_refuses) FAIL_CHECK("the file's own format refuses what it read from " << b.name << ": " << e.what());
        ++refusals;
        continue;
      }
      CHECK(same_bits(outputs_at_seeded_points(own->read(again), path.filename().string()), expected));
      ++conversions;
    }
  }
  WARN(engines << " engines, " << conversions << " round trips, " << refusals << " refusals");
  CHECK(engines >= 10);
}

TEST_CASE("a Sugeno .fis with AggMethod 'sum' keeps Octave's results through .fll and back",
          "[roundtrip]") {
  // sugeno_sum.fis: two rules conclude the same constant, merged with the sum (the toolkit's
  // reading); with max the results change (x = 5 gives 10 instead of 9).
  const fs::path data = FUZZYTRACK_DATA_DIR;
  const EngineSpec fis = read_fis_file((data / "roundtrip" / "sugeno_sum.fis").string());
  const EngineSpec back = read_fis(write_fis(read_fll(write_fll(fis), "sugeno_sum.fll")), "back.fis");
  std::ifstream csv(data / "roundtrip" / "sugeno_sum_octave.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  for (const EngineSpec* spec : {&fis, &back}) {
    const Engine engine(*spec);
    csv.clear();
    csv.seekg(0);
    std::getline(csv, line);
    while (std::getline(csv, line)) {
      std::istringstream row(line);
      double x = 0.0, y = 0.0;
      char comma = 0;
      row >> x >> comma >> y;
      const double got = engine.evaluate({{"x", x}}).at("y");
      INFO("x = " << x);
      CHECK(std::fabs(got - y) <= 1e-12 * std::max(1.0, std::fabs(y)));
      ++rows;
    }
  }
  CHECK(rows == 22);
}
