// Tests of robot/disturbance.hpp: the bit-exact generator and the held, bounded noise.
#include <catch2/catch.hpp>
#include <cmath>

#include "robot/disturbance.hpp"

TEST_CASE("the generator reproduces numpy RandomState(2016).uniform(-1 1) bit for bit",
          "[robot][disturbance]") {
  // docs/tracking.md, "The experiment in one paragraph": the first values of numpy's legacy stream
  robot::NumpyUniform rng(2016);
  CHECK(rng.uniform(-1.0, 1.0) == 0.7934107129886905);
  CHECK(rng.uniform(-1.0, 1.0) == 0.4604784287125929);
  CHECK(rng.uniform(-1.0, 1.0) == 0.5665515160115022);
  CHECK(rng.uniform(-1.0, 1.0) == 0.48330333175082396);

  // ... consumed row-major (n[0,0], n[0,1], n[1,0], ...), each row held 10 steps, bounded by ε
  const robot::BiasNoise c{};  // the defaults: the dist case of docs/tracking.md
  const auto d = robot::make_disturbance(c, 0.01, 6000);
  REQUIRE(d.size() == 6000);
  CHECK(d.at(0)[0] == Approx(0.02 + 0.03 * 0.7934107129886905).epsilon(1e-15));
  CHECK(d.at(0)[1] == Approx(-0.02 + 0.03 * 0.4604784287125929).epsilon(1e-15));
  CHECK(d.at(9) == d.at(0));
  CHECK(d.at(10)[0] == Approx(0.02 + 0.03 * 0.5665515160115022).epsilon(1e-15));
  CHECK(d.at(10)[1] == Approx(-0.02 + 0.03 * 0.48330333175082396).epsilon(1e-15));
  for (std::size_t k = 0; k < d.size(); ++k) {
    CHECK(std::abs(d.at(k)[0]) <= c.bound);
    CHECK(std::abs(d.at(k)[1]) <= c.bound);
  }
}
