// Issue 13, item 3: `--check` is exact. Points on a tilted plane (3D) or line
// (2D), written in decimal, are off it only by rounding: their simplices are
// nearly flat, and a floating area or volume sum said a valid mesh was broken.
#include "cli_test_util.h"

#include <gtest/gtest.h>

#include <string>

using vdt_test::RunResult;
using vdt_test::runVdt;

namespace {

class CliExactChecks : public vdt_test::ScratchDirTest {
protected:
  CliExactChecks() : ScratchDirTest("vdt_exact_checks_") {}
  void expectChecked(const std::string& file) const {
    const RunResult r = runVdt("optimize --in " + vdt_test::corpusFile(file) +
                               " --check --iters 5 --quiet --out " + path("o"));
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out.find("invalid"), std::string::npos) << r.out;
  }
};

TEST_F(CliExactChecks, NearlyCoplanarPointsOnATiltedPlanePassTheCheck) {
  expectChecked("xyz/coplanar3tilt.xyz");
}

TEST_F(CliExactChecks, NearlyCollinearPointsOnATiltedLinePassTheCheck) {
  expectChecked("xyz/collinear2tilt.xyz");
}

} // namespace
