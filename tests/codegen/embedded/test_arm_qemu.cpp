// The generated K_P on an emulated ARM core (docs/codegen.md, "Embedded targets"): built with
// arm-linux-gnueabihf-gcc -static (the toolchain's default hard-float ABI and VFP unit) together
// with the generic driver, run under qemu-arm on seeded points, and compared with fuzzy::Engine on
// the host: in double each output within 1 ulp and the same status; in float within the bound the
// header certifies (KP_ERROR_BOUND), the exact value being the engine's at the same float input.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "embedded.hpp"
#include "fuzzy/io/description.hpp"

#ifndef FUZZYTRACK_ARM_LINUX_CC
#define FUZZYTRACK_ARM_LINUX_CC ""
#endif
#ifndef FUZZYTRACK_QEMU_ARM
#define FUZZYTRACK_QEMU_ARM ""
#endif

namespace {

using namespace codegen_test;

TEST_CASE("arm_qemu_kp", "[codegen][arm]") {
  const std::string cc = FUZZYTRACK_ARM_LINUX_CC, qemu = FUZZYTRACK_QEMU_ARM;
  if (cc.empty()) {
    WARN("skipped: arm-linux-gnueabihf-gcc not found (scripts/peers.sh installs it)");
    return;
  }
  if (qemu.empty()) {
    WARN("skipped: qemu-arm-static not found (scripts/peers.sh installs qemu-user-static)");
    return;
  }
  const fuzzy::Engine engine = fuzzy::load_engine(source_path("rules/paper/kp.ini").string());
  std::vector<double> points = seeded_points(engine, 100000, 2016);

  SECTION("double") {
    const fs::path dir = fresh_dir("arm_qemu_kp_double");
    write_generated(dir, "kp", fuzzy::generate_c(engine, options("kp", fuzzy::CScalar::double_)));
    // -static: qemu-arm then needs no ARM sysroot at run time
    const fs::path exe = build_driver(cc, dir, {.name = "kp", .extra = "-static"});
    const std::vector<Row> arm = run_driver(exe, dir, points, 2, 1, qemu);
    const std::vector<Row> ref = engine_rows(engine, points);
    REQUIRE(arm.size() == ref.size());
    std::uint64_t worst = 0;
    std::size_t differ = 0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      INFO("point " << k << ": e = " << points[2 * k] << ", de = " << points[2 * k + 1]);
      REQUIRE(arm[k].status == ref[k].status);
      const std::uint64_t d = ulp_distance(arm[k].out[0], ref[k].out[0]);
      REQUIRE(d <= 1);
      worst = std::max(worst, d);
      differ += d != 0 ? 1 : 0;
    }
    WARN("K_P in double on qemu-arm: " << ref.size() << " points, " << differ << " differ, by at most " << worst
                                       << " ulp");
  }

  SECTION("float") {
    for (double& x : points) x = static_cast<float>(x);  // the generated code's input, exactly
    const fs::path dir = fresh_dir("arm_qemu_kp_float");
    const fuzzy::GeneratedC g = fuzzy::generate_c(engine, options("kp", fuzzy::CScalar::float_));
    write_generated(dir, "kp", g);
    const auto at = g.header.find("#define KP_ERROR_BOUND ");
    REQUIRE(at != std::string::npos);
    const double bound = std::strtod(g.header.c_str() + at + 23, nullptr);
    REQUIRE(bound > 0.0);
    REQUIRE(bound < 1e-3);  // not vacuous: the outputs lie in [0, 1]
    const fs::path exe = build_driver(cc, dir, {.name = "kp", .type = "float", .extra = "-static"});
    const std::vector<Row> arm = run_driver(exe, dir, points, 2, 1, qemu);
    const std::vector<Row> ref = engine_rows(engine, points);
    REQUIRE(arm.size() == ref.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      INFO("point " << k << ": e = " << points[2 * k] << ", de = " << points[2 * k + 1]);
      REQUIRE(arm[k].status == ref[k].status);
      const double d = std::abs(arm[k].out[0] - ref[k].out[0]);
      REQUIRE(d <= bound);
      worst = std::max(worst, d);
    }
    WARN("K_P in float on qemu-arm: " << ref.size() << " points, max |generated - exact| " << worst << " <= bound "
                                      << bound);
  }
}

}  // namespace
