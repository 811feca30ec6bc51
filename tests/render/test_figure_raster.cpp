// The figures as pictures (figure_raster.h): the same layout as the SVG
// (figure_plots.h) on the CPU. A series' line passes through its data
// points in the series' colour, the y label reads upwards, the picture has
// the figure's size times the scale, and a histogram's steps are at its
// counts.
#include "render/draw/figure_raster.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace vdt::render {
namespace {

// The first series' colour, Okabe and Ito's blue #0072B2.
bool isBlue(const std::array<std::uint8_t, 4>& p) {
  return std::abs(p[0] - 0x00) < 40 && std::abs(p[1] - 0x72) < 40 && std::abs(p[2] - 0xB2) < 40;
}
bool isWhite(const std::array<std::uint8_t, 4>& p) {
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}
// The line is 2 pixels wide: its centre is within one pixel of the point.
bool blueNear(const Image& image, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (isBlue(image.pixel(x + dx, y + dy)))
        return true;
  return false;
}

TEST(FigureRaster, ALinePlotPassesThroughItsPointsInItsColour) {
  SvgPlot plot{"y = x", "x", "y", {{"y = x", {0.0, 10.0}, {0.0, 10.0}}}, false, false};
  const Image image = linePlotImage(plot, 1);
  ASSERT_EQ(image.width, kFigureWidth);
  ASSERT_EQ(image.height, kFigureHeight);
  // The frame is (90, 50)-(560, 370); y has 4 % of padding on each side.
  auto pixelOf = [](double x, double y) {
    const double ylo = -0.4, yhi = 10.4;
    return std::pair<int, int>(int(90 + x / 10.0 * 470), int(370 - (y - ylo) / (yhi - ylo) * 320));
  };
  for (double t : {2.5, 5.0, 7.5}) {
    const auto [x, y] = pixelOf(t, t);
    EXPECT_TRUE(blueNear(image, x, y)) << "at " << t;
  }
  // Off the line, inside the frame and away from the grid: background.
  const auto [ox, oy] = pixelOf(7.0, 2.0);
  EXPECT_TRUE(isWhite(image.pixel(ox + 3, oy + 3)));
}

TEST(FigureRaster, TheYLabelReadsUpwardsAndTheScaleMultipliesTheFigure) {
  SvgPlot plot{"", "", "a long label on y", {{"s", {0.0, 1.0}, {0.0, 1.0}}}, false, false};
  const Image image = linePlotImage(plot, 2);
  ASSERT_EQ(image.width, 2 * kFigureWidth);
  ASSERT_EQ(image.height, 2 * kFigureHeight);
  // The label is centred on (38, 210) in figure pixels, turned: its ink
  // spans far more rows than columns.
  int top = image.height, bottom = -1, left = image.width, right = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 2 * 20; x < 2 * 50; ++x)
      if (image.pixel(x, y)[0] < 128) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
        left = std::min(left, x);
        right = std::max(right, x);
      }
  ASSERT_GE(bottom, 0) << "no label drawn";
  EXPECT_GT(bottom - top, 5 * (right - left));
  EXPECT_LT(top, 2 * 210);
  EXPECT_GT(bottom, 2 * 210);
}

TEST(FigureRaster, AHistogramsStepsAreAtItsCounts) {
  SvgHistogram h{"", "x", 0.0, 1.0, {{"counts", {}, {10.0, 40.0}}}};
  const Image image = histogramImage(h, 1);
  // x spans [0, 2] over 470 pixels, y [0, 42] over 320: the top of the
  // second bin (count 40) is at y = 370 - 40 / 42 * 320 (x = 1.3 and 0.3
  // are between the grid lines).
  const int x = int(90 + 1.3 / 2.0 * 470), y = int(370 - 40.0 / 42.0 * 320);
  EXPECT_TRUE(blueNear(image, x, y));
  EXPECT_TRUE(isWhite(image.pixel(x, y - 6)));
  EXPECT_TRUE(isWhite(image.pixel(x, y + 6)));
  const int y1 = int(370 - 10.0 / 42.0 * 320), x1 = int(90 + 0.3 / 2.0 * 470);
  EXPECT_TRUE(blueNear(image, x1, y1));
  EXPECT_TRUE(isWhite(image.pixel(x1, y1 - 6)));
}

} // namespace
} // namespace vdt::render
