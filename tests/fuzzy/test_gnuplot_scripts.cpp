// fuzzy/analysis.hpp, the gnuplot scripts of `fuzzy surface` (fuzzy/src/gnuplot_scripts.cpp):
// the colour bar and the contour lines are labelled.
#include <catch2/catch.hpp>
#include <string>

#include "fuzzy/analysis.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"

TEST_CASE("surface script: colour bar named after the output, contours labelled with their levels",
          "[fuzzy][analysis][surface]") {
  const fuzzy::Engine kp = fuzzy::load_engine(std::string(FUZZYTRACK_SOURCE_DIR) + "/rules/paper/kp.ini");
  const std::string script =
      fuzzy::gnuplot_surface_script(fuzzy::sample_surface(kp, 5), 0, "surface", {"pngcairo", true});
  CHECK_THAT(script, Catch::Contains("set cblabel \"kp\" noenhanced"));
  CHECK_THAT(script, Catch::Contains("set cntrlabel onecolor format '%.3g'"));
  CHECK_THAT(script, Catch::Contains("$surface using 1:2:3 with labels nosurface notitle"));
}
