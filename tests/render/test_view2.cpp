#include "render/view/picture_layout.h"
#include "render/view/view2.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

using namespace vdt::render;

namespace {

Box2 box(glm::dvec2 lo, glm::dvec2 hi) {
  return Box2::of(std::array{lo, hi});
}

} // namespace

TEST(Box2, GrowsFromEmpty) {
  Box2 b;
  EXPECT_TRUE(b.empty());
  b.add({1.0, 2.0});
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(b.size(), glm::dvec2(0.0));
  const std::vector<glm::dvec2> points{{-1, 5}, {3, -2}, {0, 0}};
  const Box2 c = Box2::of(points);
  EXPECT_EQ(c.lo, glm::dvec2(-1, -2));
  EXPECT_EQ(c.hi, glm::dvec2(3, 5));
}

TEST(View2, FitFramesTheBoxWithTheMarginInTheTighterDirection) {
  View2 v;
  // 4 x 2 box in an 800 x 600 picture with 50 px margins: width decides (700 / 4).
  const Box2 b = box({-1, 10}, {3, 12});
  v.fit(b, 800, 600, 50.0);
  EXPECT_DOUBLE_EQ(v.pixelsPerUnit, 175.0);
  EXPECT_EQ(v.center, glm::dvec2(1, 11));
  const glm::dvec2 lo = v.meshToPixel(b.lo, 800, 600);
  const glm::dvec2 hi = v.meshToPixel(b.hi, 800, 600);
  EXPECT_NEAR(lo.x, 50.0, 1e-9);
  EXPECT_NEAR(hi.x, 750.0, 1e-9);
  // y is down in pixels: the box's top (mesh y = 12) is the smaller pixel y.
  EXPECT_NEAR(hi.y, 300.0 - 175.0, 1e-9);
  EXPECT_NEAR(lo.y, 300.0 + 175.0, 1e-9);

  // A tall box: the height decides.
  v.fit(box({0, 0}, {1, 10}), 800, 600, 50.0);
  EXPECT_DOUBLE_EQ(v.pixelsPerUnit, 50.0);
}

TEST(View2, FitIntoAreaCentresTheBoxInTheArea) {
  View2 v;
  const Box2 b = box({0, 0}, {2, 2});
  const PixelRect area{100, 50, 400, 300};
  v.fit(b, 800, 600, area, 10.0);
  EXPECT_DOUBLE_EQ(v.pixelsPerUnit, 140.0); // (300 - 20) / 2
  const glm::dvec2 c = v.meshToPixel(b.center(), 800, 600);
  EXPECT_NEAR(c.x, 300.0, 1e-9);
  EXPECT_NEAR(c.y, 200.0, 1e-9);
}

TEST(View2, FitOfDegenerateBoxes) {
  View2 v;
  v.fit(Box2{}, 800, 600, 10.0); // empty: the default view
  EXPECT_EQ(v.center, glm::dvec2(0.0));
  EXPECT_DOUBLE_EQ(v.pixelsPerUnit, 1.0);
  v.fit(box({2, 3}, {2, 3}), 800, 600, 10.0); // a point: centred, finite scale
  EXPECT_EQ(v.center, glm::dvec2(2, 3));
  EXPECT_GT(v.pixelsPerUnit, 0.0);
  v.fit(box({0, 5}, {4, 5}), 800, 600, 0.0); // a horizontal segment: the width decides
  EXPECT_DOUBLE_EQ(v.pixelsPerUnit, 200.0);
}

TEST(View2, PixelMeshRoundTrip) {
  View2 v{{3.25, -7.5}, 123.4};
  for (glm::dvec2 p :
       {glm::dvec2(0, 0), glm::dvec2(3.25, -7.5), glm::dvec2(-100.125, 55.5), glm::dvec2(1e3, -1e3)}) {
    const glm::dvec2 q = v.pixelToMesh(v.meshToPixel(p, 1280, 800), 1280, 800);
    EXPECT_NEAR(q.x, p.x, 1e-9 * (1 + std::abs(p.x)));
    EXPECT_NEAR(q.y, p.y, 1e-9 * (1 + std::abs(p.y)));
  }
  for (glm::dvec2 px : {glm::dvec2(0, 0), glm::dvec2(640, 400), glm::dvec2(1279.5, 0.5)}) {
    const glm::dvec2 q = v.meshToPixel(v.pixelToMesh(px, 1280, 800), 1280, 800);
    EXPECT_NEAR(q.x, px.x, 1e-9);
    EXPECT_NEAR(q.y, px.y, 1e-9);
  }
  // The centre is the picture's middle; mesh +y is up (smaller pixel y).
  EXPECT_EQ(v.meshToPixel(v.center, 1280, 800), glm::dvec2(640, 400));
  EXPECT_LT(v.meshToPixel(v.center + glm::dvec2(0, 1), 1280, 800).y, 400.0);
}

TEST(View2, ZoomAboutKeepsThePointUnderTheCursor) {
  View2 v{{0.5, 0.5}, 400.0};
  const glm::dvec2 cursor{913.0, 121.0};
  const glm::dvec2 under = v.pixelToMesh(cursor, 1280, 800);
  for (double factor : {1.25, 0.5, 8.0, 1.0 / 3.0}) {
    const double before = v.pixelsPerUnit;
    v.zoomAbout(cursor, factor, 1280, 800);
    EXPECT_DOUBLE_EQ(v.pixelsPerUnit, before * factor);
    const glm::dvec2 still = v.pixelToMesh(cursor, 1280, 800);
    EXPECT_NEAR(still.x, under.x, 1e-12);
    EXPECT_NEAR(still.y, under.y, 1e-12);
  }
  const View2 same = v;
  v.zoomAbout(cursor, 0.0, 1280, 800); // ignored
  v.zoomAbout(cursor, -2.0, 1280, 800);
  EXPECT_EQ(v.center, same.center);
  EXPECT_EQ(v.pixelsPerUnit, same.pixelsPerUnit);
}

TEST(View2, PanMovesTheMeshWithTheDrag) {
  View2 v{{0, 0}, 100.0};
  const glm::dvec2 p{0.3, -0.2};
  const glm::dvec2 before = v.meshToPixel(p, 640, 480);
  v.panPixels({25.0, -10.0});
  const glm::dvec2 after = v.meshToPixel(p, 640, 480);
  EXPECT_NEAR(after.x - before.x, 25.0, 1e-9);
  EXPECT_NEAR(after.y - before.y, -10.0, 1e-9);
}

TEST(View2, ScaledViewFramesTheSamePartOfTheMesh) {
  const View2 v{{1.5, 2.5}, 80.0};
  const View2 w = v.scaled(2.0);
  for (glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(3, -1)}) {
    const glm::dvec2 a = v.meshToPixel(p, 640, 400);
    const glm::dvec2 b = w.meshToPixel(p, 1280, 800);
    EXPECT_NEAR(b.x, 2.0 * a.x, 1e-9);
    EXPECT_NEAR(b.y, 2.0 * a.y, 1e-9);
  }
}

TEST(PictureLayout, FitViewKeepsTheMeshClearOfTitleAndLegend) {
  Style2 style;
  const Box2 disk = box({-1, -1}, {1, 1});
  for (auto [w, h] : {std::pair{1280, 800}, std::pair{800, 800}, std::pair{400, 900}}) {
    const View2 v = fitView2(disk, style, w, h);
    const LegendLayout legend = legendLayout2(style, w, h);
    const glm::dvec2 lo = v.meshToPixel(disk.lo, w, h), hi = v.meshToPixel(disk.hi, w, h);
    EXPECT_GE(lo.x, 0.0) << w << "x" << h;
    EXPECT_LE(hi.x, legend.column.x) << w << "x" << h;
    EXPECT_GE(hi.y, meshArea2(style, w, h).y) << w << "x" << h; // below the title line
    EXPECT_LE(lo.y, h);
    EXPECT_LT(legend.bar.x + legend.bar.width, w);
    EXPECT_GT(legend.bar.height, 0.0);
  }
  // Without the legend and title, the mesh may use the whole picture.
  style.showLegend = style.showTitle = false;
  const PixelRect all = meshArea2(style, 1280, 800);
  EXPECT_EQ(all.width, 1280.0);
  EXPECT_EQ(all.height, 800.0);
}

TEST(PictureLayout, UiScalesWithUiScale) {
  Style2 one, two;
  two.uiScale = 2.0f;
  const LegendLayout a = legendLayout2(one, 640, 400), b = legendLayout2(two, 1280, 800);
  EXPECT_NEAR(b.bar.width, 2.0 * a.bar.width, 1.0);
  EXPECT_NEAR(b.bar.height, 2.0 * a.bar.height, 2.0);
  EXPECT_NEAR(b.bar.x, 2.0 * a.bar.x, 2.0);
  EXPECT_EQ(uiMetrics2(two).textScale, 2.0f * uiMetrics2(one).textScale);
}
