// The generated K_P on an emulated ARM core (docs/codegen.md, "Embedded targets"): built with
// arm-linux-gnueabihf-gcc -static (the toolchain's default hard-float ABI and VFP unit) together
// with the generic driver, run under qemu-arm on seeded points, and compared with fuzzy::Engine on
// the host: in double each output within 1 ulp and the same status.
#include <algorithm>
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
  const fs::path dir = fresh_dir("arm_qemu_kp_double");
  write_generated(dir, "kp", fuzzy::generate_c(engine, options("kp", fuzzy::CScalar::double_)));
  // -static: qemu-arm then needs no ARM sysroot at run time
  const fs::path exe = build_driver(cc, dir, {.name = "kp", .extra = "-static"});
  const std::vector<double> points = seeded_points(engine, 100000, 2016);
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
  WARN("K_P on qemu-arm: " << ref.size() << " points, " << differ << " differ by " << worst << " ulp");
}

}  // namespace
