// The split view under a virtual X server (`vdt gui --split ENERGY`): two
// energies on the same scene side by side, both stepped to iteration K.
// Each half runs exactly what a window of that energy alone runs (the same
// energy at iteration K), both halves are drawn through one camera (the
// same energy on both sides gives the same picture of the mesh), two
// energies give two pictures, and the capture is the same every time.
#include "cli_test_util.h"

#include <gtest/gtest.h>

#include "png_reader.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>

namespace {

using vdt_test::RunResult;

RunResult runUnderXvfb(const std::string& args) {
  return vdt_test::runVdt(args, "xvfb-run -a -s '-screen 0 1280x800x24' ");
}

// The energy after `key` ("stopped at iteration 20, energy " or "beside it
// odt at iteration 20, energy "), as printed.
std::string energyAfter(const std::string& out, const std::string& key) {
  const auto at = out.find(key);
  if (at == std::string::npos)
    return {};
  const auto from = at + key.size();
  return out.substr(from, out.find_first_of(",;\n", from) - from);
}

// Over the mesh region (the box of the left half's ink below the title; the
// layout keeps the colour bar, right of it in the right half, out of it):
// the pixels that are not the white background in each half, and those
// that differ between the halves.
struct Halves {
  int inkLeft = 0, inkRight = 0, differ = 0, samples = 0;
};
Halves compareHalves(const Png& png) {
  const int half = png.w / 2;
  const std::array<int, 3> white{255, 255, 255};
  int x0 = half, x1 = -1, y0 = png.h, y1 = -1;
  for (int y = png.h / 8; y < png.h; ++y)
    for (int x = 0; x + 2 < half; ++x) // not the rule between the halves
      if (png.at(x, y) != white) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  Halves r;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const auto a = png.at(x, y), b = png.at(half + x, y);
      r.inkLeft += a != white;
      r.inkRight += b != white;
      r.differ += a != b;
      ++r.samples;
    }
  return r;
}

class ViewerSplit : public vdt_test::ScratchDirTest {
protected:
  ViewerSplit() : ScratchDirTest("vdt_viewer_split_") {}
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "xvfb-run not installed";
    ScratchDirTest::SetUp();
  }
};

TEST_F(ViewerSplit, EachHalfRunsWhatItsEnergyRunsAloneToIterationK) {
  const std::string scene = "gui --random 300 --until-iteration 20 ";
  const RunResult split = runUnderXvfb(scene + "--energy hyperbolic --split odt");
  ASSERT_EQ(split.code, 0) << split.out;
  EXPECT_NE(split.out.find("stopped at iteration 20,"), std::string::npos) << split.out;
  EXPECT_NE(split.out.find("beside it odt at iteration 20,"), std::string::npos) << split.out;
  const RunResult hyperbolic = runUnderXvfb(scene + "--energy hyperbolic");
  const RunResult odt = runUnderXvfb(scene + "--energy odt");
  ASSERT_EQ(hyperbolic.code, 0) << hyperbolic.out;
  ASSERT_EQ(odt.code, 0) << odt.out;
  const std::string left = energyAfter(split.out, "stopped at iteration 20, energy ");
  const std::string right = energyAfter(split.out, "beside it odt at iteration 20, energy ");
  ASSERT_FALSE(left.empty()) << split.out;
  ASSERT_FALSE(right.empty()) << split.out;
  EXPECT_EQ(left, energyAfter(hyperbolic.out, "stopped at iteration 20, energy ")) << hyperbolic.out;
  EXPECT_EQ(right, energyAfter(odt.out, "stopped at iteration 20, energy ")) << odt.out;
  EXPECT_NE(left, right);
}

TEST_F(ViewerSplit, BothHalvesShowTheirMeshThroughOneCameraTheSameEveryTime) {
  const std::string scene = "gui --random 300 --energy hyperbolic --until-iteration 20 --no-panels ";
  std::string bytes[2];
  for (int run = 0; run < 2; ++run) {
    const std::string shot = path("odt" + std::to_string(run) + ".png");
    const RunResult r = runUnderXvfb(scene + "--split odt --screenshot " + shot);
    ASSERT_EQ(r.code, 0) << r.out;
    bytes[run] = read(shot);
  }
  ASSERT_FALSE(bytes[0].empty());
  EXPECT_EQ(bytes[0], bytes[1]) << "--until-iteration captures both halves at iteration 20, every time";

  const Png two(path("odt0.png"));
  ASSERT_NE(two.px, nullptr);
  const Halves h = compareHalves(two);
  EXPECT_GT(h.inkLeft, h.samples / 20) << "the left half shows its mesh";
  EXPECT_GT(h.inkRight, h.samples / 20) << "the right half shows its mesh";
  EXPECT_GT(h.differ, h.samples / 100) << "hyperbolic and odt leave different meshes";
  // The rule between the halves.
  const auto rule = two.at(two.w / 2, two.h / 2);
  EXPECT_LT(rule[0], 200) << "a grey rule at the middle";

  // The same energy on both sides: the same mesh through the same camera,
  // pixel for pixel (only the right half has the colour bar, right of the
  // region compared).
  const RunResult same = runUnderXvfb(scene + "--split hyperbolic --screenshot " + path("same.png"));
  ASSERT_EQ(same.code, 0) << same.out;
  const Png one(path("same.png"));
  ASSERT_NE(one.px, nullptr);
  EXPECT_EQ(one.w, two.w);
  const Halves s = compareHalves(one);
  EXPECT_GT(s.inkLeft, s.samples / 20);
  EXPECT_EQ(s.differ, 0);
}

TEST_F(ViewerSplit, ThreeDimensionsTooBothRunsReachIterationK) {
  const std::string scene = "gui --random 800 --dim 3 --until-iteration 3 ";
  const RunResult split = runUnderXvfb(scene + "--split cvt --no-panels --screenshot " + path("s3.png"));
  ASSERT_EQ(split.code, 0) << split.out;
  EXPECT_NE(split.out.find("stopped at iteration 3,"), std::string::npos) << split.out;
  const RunResult cvt = runUnderXvfb(scene + "--energy cvt");
  ASSERT_EQ(cvt.code, 0) << cvt.out;
  const std::string right = energyAfter(split.out, "beside it cvt at iteration 3, energy ");
  ASSERT_FALSE(right.empty()) << split.out;
  EXPECT_EQ(right, energyAfter(cvt.out, "stopped at iteration 3, energy ")) << cvt.out;
  const Png png(path("s3.png"));
  ASSERT_NE(png.px, nullptr);
  const Halves h = compareHalves(png);
  EXPECT_GT(h.inkLeft, h.samples / 20);
  EXPECT_GT(h.inkRight, h.samples / 20);
  EXPECT_GT(h.differ, 0);
}

TEST_F(ViewerSplit, AnUnknownEnergyIsRefusedWithExitCode2) {
  for (const char* option : {"--split", "--energy"}) {
    const RunResult r = vdt_test::runVdt(std::string("gui --random 50 ") + option + " odx");
    EXPECT_EQ(r.code, 2) << option << ": " << r.out;
    EXPECT_NE(r.out.find(option), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("odx"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("odt"), std::string::npos) << "it names the energies there are: " << r.out;
  }
}

} // namespace
