// Pixels of offscreen renders (OSMesa, no display): what a user would check
// by looking, asserted.
#include "render/draw/mesh_renderer2.h"
#include "render/draw/picture2.h"
#include "render/draw/screen_text.h"
#include "render/gl/framebuffer.h"
#include "render/gl/gl_loader.h"
#include "render/gl/offscreen_context.h"
#include "render/view/color_map.h"
#include "render/view/picture_layout.h"
#include "render_test_util.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

using namespace vdt;
using namespace vdt::render;
using namespace vdt::render::testing;

namespace {

constexpr int W = 400, H = 300;

// Where mesh point p lands in a picture rendered with renderPicture2's framing.
glm::dvec2 pixelOf(const MeshState2& s, const Style2& style, int w, int h, glm::dvec2 p) {
  return fitView2(Box2::of(s.positions), style, w, h).meshToPixel(p, w, h);
}

std::array<int, 3> expectedColor(float value, float lo, float hi) {
  return rgb(ColorMap::viridis().color8((value - lo) / (hi - lo)));
}

// Pixels in the rectangle within `tolerance` of colour c.
int countNear(const Image& image, PixelRect r, const std::array<int, 3>& c, int tolerance) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(r.y));
       y < std::min(image.height, static_cast<int>(r.y + r.height)); ++y)
    for (int x = std::max(0, static_cast<int>(r.x));
         x < std::min(image.width, static_cast<int>(r.x + r.width)); ++x)
      if (maxDifference(rgb(image.pixel(x, y)), c) <= tolerance)
        ++n;
  return n;
}

} // namespace

TEST(MeshRenderer2, TrianglesAreFilledWithTheColourOfTheirValue) {
  const MeshState2 s = twoTriangles(0.85f, 0.98f);
  const Style2 style; // energy ratio in [0.8, 1]
  const Image image = renderPicture2(s, style, W, H);
  ASSERT_EQ(image.width, W);
  ASSERT_EQ(image.height, H);
  const auto low = pixelAt(image, pixelOf(s, style, W, H, {2.0 / 3, 1.0 / 3}));
  const auto high = pixelAt(image, pixelOf(s, style, W, H, {1.0 / 3, 2.0 / 3}));
  EXPECT_LE(maxDifference(low, expectedColor(0.85f, 0.8f, 1.0f)), 3) << show(low);
  EXPECT_LE(maxDifference(high, expectedColor(0.98f, 0.8f, 1.0f)), 3) << show(high);
  EXPECT_GT(maxDifference(low, high), 60); // clearly different colours
  // Every pixel is opaque.
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    ASSERT_EQ(image.rgba[i], 255);
}

TEST(MeshRenderer2, OtherQuantitiesAndRanges) {
  MeshState2 s = twoTriangles();
  s.minAngleDeg = {15.0f, 45.0f};
  Style2 style;
  style.quantity = Quantity2::MinAngle; // [0, 60] degrees
  Image image = renderPicture2(s, style, W, H);
  EXPECT_LE(
      maxDifference(pixelAt(image, pixelOf(s, style, W, H, {2.0 / 3, 1.0 / 3})), expectedColor(15, 0, 60)),
      3);
  EXPECT_LE(
      maxDifference(pixelAt(image, pixelOf(s, style, W, H, {1.0 / 3, 2.0 / 3})), expectedColor(45, 0, 60)),
      3);

  // Automatic range: the two values are the ends of the colour map.
  style.range().automatic = true;
  image = renderPicture2(s, style, W, H);
  EXPECT_LE(
      maxDifference(pixelAt(image, pixelOf(s, style, W, H, {2.0 / 3, 1.0 / 3})), expectedColor(0, 0, 1)), 3);
  EXPECT_LE(
      maxDifference(pixelAt(image, pixelOf(s, style, W, H, {1.0 / 3, 2.0 / 3})), expectedColor(1, 0, 1)), 3);

  // Values outside a fixed range take the end colours.
  style = Style2{};
  style.quantity = Quantity2::RadiusRatio;
  style.range() = {false, 0.9f, 0.95f};
  image = renderPicture2(s, style, W, H); // both 0.83: below
  EXPECT_LE(
      maxDifference(pixelAt(image, pixelOf(s, style, W, H, {2.0 / 3, 1.0 / 3})), expectedColor(0, 0, 1)), 3);
}

TEST(MeshRenderer2, BackgroundOutsideTheMesh) {
  const MeshState2 s = twoTriangles();
  Style2 style;
  style.background = {0.2f, 0.4f, 0.6f, 1.0f};
  const Image image = renderPicture2(s, style, W, H);
  const auto bg = rgb(style.background);
  // Left of the square, below it, and in the picture's corners.
  EXPECT_LE(maxDifference(pixelAt(image, pixelOf(s, style, W, H, {-0.15, 0.5})), bg), 1);
  EXPECT_LE(maxDifference(pixelAt(image, pixelOf(s, style, W, H, {0.5, -0.05})), bg), 1);
  EXPECT_LE(maxDifference(rgb(image.pixel(0, H - 1)), bg), 1);
  EXPECT_LE(maxDifference(rgb(image.pixel(W - 1, H - 1)), bg), 1);
}

TEST(MeshRenderer2, EdgesAreDrawnOnSharedEdgesWhenOn) {
  const MeshState2 s = twoTriangles();
  Style2 style;
  style.edgeWidth = 3.0f; // the pixel containing the point is then fully covered
  const glm::dvec2 mid = pixelOf(s, style, W, H, {0.5, 0.5}); // on the diagonal
  Image image = renderPicture2(s, style, W, H);
  EXPECT_LE(maxDifference(pixelAt(image, mid), rgb(style.edgeColor)), 3) << show(pixelAt(image, mid));
  // The default 1-pixel line: anti-aliased, but clearly darker than both fills.
  style.edgeWidth = 1.0f;
  image = renderPicture2(s, style, W, H);
  double darkest = 1.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      darkest = std::min(darkest, luminance(pixelAt(image, mid + glm::dvec2(dx, dy))));
  EXPECT_LT(darkest, 0.5 * luminance(expectedColor(0.85f, 0.8f, 1.0f)));

  style.showEdges = false;
  image = renderPicture2(s, style, W, H);
  const auto c = pixelAt(image, mid);
  EXPECT_TRUE(maxDifference(c, expectedColor(0.85f, 0.8f, 1.0f)) <= 3 ||
              maxDifference(c, expectedColor(0.98f, 0.8f, 1.0f)) <= 3)
      << show(c);
}

TEST(MeshRenderer2, FixedVerticesAreMarked) {
  const MeshState2 s = twoTriangles(); // vertex 0 at (0, 0) is fixed
  Style2 style;
  style.showEdges = false;
  Image image = renderPicture2(s, style, W, H);
  const auto fixedPixel = pixelAt(image, pixelOf(s, style, W, H, {0, 0}));
  EXPECT_LE(maxDifference(fixedPixel, rgb(style.fixedColor)), 3) << show(fixedPixel);
  // The dot has the marker's size: dark a few pixels from the centre, not 10 pixels away.
  const glm::dvec2 c = pixelOf(s, style, W, H, {0, 0});
  EXPECT_LE(maxDifference(pixelAt(image, c + glm::dvec2(1.0, -1.0)), rgb(style.fixedColor)), 3);
  EXPECT_GT(maxDifference(pixelAt(image, c + glm::dvec2(10.0, -10.0)), rgb(style.fixedColor)), 40);
  // A vertex that is not fixed has no dot.
  const auto freePixel = pixelAt(image, pixelOf(s, style, W, H, {1, 1}));
  EXPECT_GT(maxDifference(freePixel, rgb(style.fixedColor)), 40) << show(freePixel);

  style.showFixed = false;
  image = renderPicture2(s, style, W, H);
  EXPECT_GT(maxDifference(pixelAt(image, pixelOf(s, style, W, H, {0, 0})), rgb(style.fixedColor)), 40);
}

TEST(MeshRenderer2, FlippedEdgesAndHighlightedTriangle) {
  MeshState2 s = twoTriangles();
  s.flippedEdges = {{2, 0}};
  Style2 style;
  Image image = renderPicture2(s, style, W, H);
  const glm::dvec2 diagonal = pixelOf(s, style, W, H, {0.5, 0.5});
  EXPECT_LE(maxDifference(pixelAt(image, diagonal), rgb(style.flippedColor)), 3)
      << show(pixelAt(image, diagonal));
  style.showFlipped = false;
  image = renderPicture2(s, style, W, H);
  EXPECT_GT(maxDifference(pixelAt(image, diagonal), rgb(style.flippedColor)), 60);

  style = Style2{};
  style.highlightTriangle = 0; // (0,0) (1,0) (1,1)
  image = renderPicture2(s, style, W, H);
  const glm::dvec2 bottom = pixelOf(s, style, W, H, {0.5, 0.0});
  const glm::dvec2 top = pixelOf(s, style, W, H, {0.5, 1.0}); // an edge of triangle 1 only
  EXPECT_LE(maxDifference(pixelAt(image, bottom), rgb(style.highlightColor)), 3)
      << show(pixelAt(image, bottom));
  EXPECT_GT(maxDifference(pixelAt(image, top), rgb(style.highlightColor)), 60);
}

TEST(MeshRenderer2, NotANumberShowsTheNanColour) {
  const MeshState2 s = twoTriangles(std::numeric_limits<float>::quiet_NaN(), 0.9f);
  const Style2 style;
  const Image image = renderPicture2(s, style, W, H);
  EXPECT_LE(maxDifference(pixelAt(image, pixelOf(s, style, W, H, {2.0 / 3, 1.0 / 3})), rgb(style.nanColor)),
            3);
  EXPECT_LE(maxDifference(pixelAt(image, pixelOf(s, style, W, H, {1.0 / 3, 2.0 / 3})),
                          expectedColor(0.9f, 0.8f, 1)),
            3);
}

TEST(MeshRenderer2, FarFromTheOriginLooksTheSame) {
  // Positions are uploaded relative to the mesh, so a square at 10^6 keeps
  // its sub-pixel geometry (absolute floats would be off by ~12 pixels here).
  const glm::dvec2 offset{1.0e6, -2.0e6};
  const MeshState2 near = twoTriangles(), far = twoTriangles(0.85f, 0.98f, offset);
  Style2 style;
  style.edgeWidth = 3.0f;
  const Image a = renderPicture2(near, style, W, H), b = renderPicture2(far, style, W, H);
  int different = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    different += std::abs(a.rgba[i] - b.rgba[i]) > 8 ? 1 : 0;
  EXPECT_LT(different, 20);
}

TEST(MeshRenderer2, ColourBarFollowsTheColourMapWithLabels) {
  const MeshState2 s = twoTriangles();
  Style2 style;
  style.textColor = {0.8f, 0.0f, 0.6f, 1.0f}; // unlike anything else in the picture
  const Image image = renderPicture2(s, style, W, H);
  const LegendLayout L = legendLayout2(style, W, H);
  ASSERT_GT(L.bar.height, 50.0);
  const ColorMap map = ColorMap::viridis();
  const int x = static_cast<int>(L.bar.x + L.bar.width / 2);
  double previous = -1.0;
  const int samples = 24;
  for (int k = 0; k < samples; ++k) { // bottom to top
    const int y = static_cast<int>(L.bar.y + L.bar.height * (1.0 - (k + 0.5) / samples));
    const auto c = rgb(image.pixel(x, y));
    const float t = static_cast<float>((L.bar.y + L.bar.height - (y + 0.5)) / L.bar.height);
    EXPECT_LE(maxDifference(c, rgb(map.color8(t))), 4) << "t = " << t << " " << show(c);
    EXPECT_GT(luminance(c), previous) << "t = " << t;
    previous = luminance(c);
  }
  // Tick labels right of the bar ("1.00" at the top, "0.80" at the bottom)
  // and the quantity's name above it are drawn in the text colour.
  const UiMetrics m = uiMetrics2(style);
  const auto ink = rgb(style.textColor);
  const double labelW = textWidth("0.00", m.textScale);
  EXPECT_GT(countNear(image, {L.labelX, L.bar.y - m.textHeight, labelW, 2 * m.textHeight}, ink, 10), 20);
  EXPECT_GT(
      countNear(image, {L.labelX, L.bar.y + L.bar.height - m.textHeight, labelW, 2 * m.textHeight}, ink, 10),
      20);
  EXPECT_GT(countNear(image, {L.labelPos.x, L.labelPos.y, 60, m.textHeight + 2}, ink, 10), 20);
  // The title line at the top left.
  EXPECT_GT(countNear(image, {m.margin, m.margin, 200, m.textHeight + 2}, ink, 10), 50);

  // No legend, no labels.
  style.showLegend = false;
  style.showTitle = false;
  const Image bare = renderPicture2(s, style, W, H);
  EXPECT_EQ(countNear(bare, {L.labelX, L.bar.y - m.textHeight, labelW, 2 * m.textHeight}, ink, 10), 0);
  EXPECT_EQ(countNear(bare, {m.margin, m.margin, 200, m.textHeight + 2}, ink, 10), 0);
}

TEST(MeshRenderer2, DoubleSizeRenderHasTheSameColoursAtScaledPositions) {
  const MeshState2 s = twoTriangles(0.85f, 0.98f);
  Style2 one, two;
  two.uiScale = 2.0f;
  const Image a = renderPicture2(s, one, W, H);
  const Image b = renderPicture2(s, two, 2 * W, 2 * H);
  ASSERT_EQ(b.width, 2 * a.width);
  ASSERT_EQ(b.height, 2 * a.height);
  for (glm::dvec2 p : {glm::dvec2(2.0 / 3, 1.0 / 3), glm::dvec2(1.0 / 3, 2.0 / 3), glm::dvec2(0.9, 0.1)}) {
    const glm::dvec2 pa = pixelOf(s, one, W, H, p);
    EXPECT_LE(maxDifference(pixelAt(a, pa), pixelAt(b, 2.0 * pa)), 3) << p.x << ", " << p.y;
  }
  // The colour bar too: the UI scales with the picture.
  const LegendLayout L = legendLayout2(one, W, H);
  const glm::dvec2 barMiddle{L.bar.x + L.bar.width / 2, L.bar.y + L.bar.height / 2};
  EXPECT_LE(maxDifference(pixelAt(a, barMiddle), pixelAt(b, 2.0 * barMiddle)), 6);
}

TEST(MeshRenderer2, FramebufferLargerThanTheContextGivesTheSamePicture) {
  const MeshState2 s = twoTriangles();
  const Style2 style;
  const Image direct = renderPicture2(s, style, 640, 480);

  OffscreenContext context(32, 32);
  Image viaFbo;
  {
    MeshRenderer2 renderer;
    renderer.update(s);
    Framebuffer fbo(640, 480);
    fbo.bind();
    renderer.draw(fitView2(renderer.bounds(), style, 640, 480), style, 640, 480);
    viaFbo = readPixels(640, 480);
    Framebuffer::bindDefault();
  }
  ASSERT_EQ(viaFbo.rgba.size(), direct.rgba.size());
  int different = 0;
  for (std::size_t i = 0; i < direct.rgba.size(); ++i)
    different += std::abs(direct.rgba[i] - viaFbo.rgba[i]) > 2 ? 1 : 0;
  EXPECT_EQ(different, 0);
}

TEST(MeshRenderer2, UploadsOnlyWhatChanged) {
  OffscreenContext context(64, 64);
  MeshRenderer2 renderer;
  MeshState2 s = twoTriangles();
  const Style2 style;
  renderer.update(s);
  EXPECT_EQ(renderer.uploads().connectivity, 1u);
  EXPECT_EQ(renderer.uploads().positions, 1u);
  EXPECT_EQ(renderer.uploads().values, 0u); // on the first draw
  EXPECT_EQ(renderer.edgeCount(), 5u);      // 4 sides and the diagonal
  renderer.draw(View2{}, style, 64, 64);
  EXPECT_EQ(renderer.uploads().values, 1u);

  renderer.update(s); // the same snapshot again: nothing
  renderer.draw(View2{}, style, 64, 64);
  EXPECT_EQ(renderer.uploads().connectivity, 1u);
  EXPECT_EQ(renderer.uploads().positions, 1u);
  EXPECT_EQ(renderer.uploads().values, 1u);

  // The optimiser moved vertices: positions and values, not connectivity.
  s.positions[2] += glm::dvec2(0.01, -0.02);
  s.energyRatio = {0.9f, 0.91f};
  ++s.positionsVersion;
  ++s.iteration;
  renderer.update(s);
  renderer.draw(View2{}, style, 64, 64);
  EXPECT_EQ(renderer.uploads().connectivity, 1u);
  EXPECT_EQ(renderer.uploads().positions, 2u);
  EXPECT_EQ(renderer.uploads().values, 2u);
  EXPECT_DOUBLE_EQ(renderer.bounds().hi.x, 1.01);

  // Another quantity: values only.
  Style2 angles;
  angles.quantity = Quantity2::MinAngle;
  renderer.draw(View2{}, angles, 64, 64);
  EXPECT_EQ(renderer.uploads().values, 3u);
  EXPECT_EQ(renderer.uploads().positions, 2u);

  // A flip: connectivity, not positions.
  s.triangles = {{0, 1, 3}, {1, 2, 3}};
  ++s.connectivityVersion;
  ++s.iteration;
  renderer.update(s);
  EXPECT_EQ(renderer.uploads().connectivity, 2u);
  EXPECT_EQ(renderer.uploads().positions, 2u);
  EXPECT_EQ(renderer.edgeCount(), 5u);

  renderer.invalidate();
  renderer.update(s);
  EXPECT_EQ(renderer.uploads().connectivity, 3u);
  EXPECT_EQ(renderer.uploads().positions, 3u);
}

TEST(MeshRenderer2, DataRangeAndDisplayRange) {
  OffscreenContext context(16, 16);
  MeshRenderer2 renderer;
  EXPECT_FALSE(renderer.dataRange(Quantity2::EnergyRatio));
  MeshState2 s = twoTriangles(0.3f, std::numeric_limits<float>::quiet_NaN());
  renderer.update(s);
  const auto r = renderer.dataRange(Quantity2::EnergyRatio);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 0.3f); // NaN ignored
  EXPECT_EQ(r->second, 0.3f);
  Style2 style;
  EXPECT_EQ(renderer.displayRange(style), std::pair(0.8f, 1.0f));
  style.range().automatic = true;
  const auto [lo, hi] = renderer.displayRange(style); // one value: widened around it
  EXPECT_LT(lo, 0.3f);
  EXPECT_GT(hi, 0.3f);
}

TEST(MeshRenderer2, EmptySnapshotAndBadInput) {
  OffscreenContext context(64, 64);
  MeshRenderer2 renderer;
  renderer.draw(View2{}, Style2{}, 64, 64); // before any update: background and legend only
  MeshState2 empty;
  renderer.update(empty);
  renderer.draw(View2{}, Style2{}, 64, 64);
  EXPECT_TRUE(renderer.bounds().empty());

  MeshState2 bad = twoTriangles();
  bad.triangles[1][2] = 7;
  ++bad.connectivityVersion;
  EXPECT_THROW(renderer.update(bad), std::invalid_argument);
  // Missing per-triangle values are drawn as not-a-number, not read past the end.
  MeshState2 partial = twoTriangles();
  partial.energyRatio.clear();
  const Image image = renderPicture2(partial, Style2{}, W, H);
  EXPECT_LE(maxDifference(pixelAt(image, pixelOf(partial, Style2{}, W, H, {2.0 / 3, 1.0 / 3})),
                          rgb(Style2{}.nanColor)),
            3);
}

TEST(OffscreenContext, ReportsTheContextAndRejectsBadSizes) {
  {
    OffscreenContext context(8, 8);
    EXPECT_NE(glDescription().find("Core"), std::string::npos) << glDescription();
    EXPECT_THROW(Framebuffer(0, 10), std::runtime_error);
    EXPECT_THROW(Framebuffer(1 << 20, 10), std::runtime_error);
  }
  EXPECT_THROW(loadGl(nullptr), std::runtime_error);
  EXPECT_THROW(OffscreenContext(0, 10), std::runtime_error);
  EXPECT_THROW(OffscreenContext(10, -1), std::runtime_error);
  try {
    OffscreenContext context(1 << 20, 16);
    FAIL() << "a 2^20-wide context should be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1048576x16"), std::string::npos) << e.what();
  }
}

TEST(MeshRenderer2, EdgeCountOfAGrid) {
  // An n x n grid of squares, each split in two: (n+1)^2 vertices, 2n^2
  // triangles, n(n+1) horizontal + n(n+1) vertical + n^2 diagonal edges.
  const std::uint32_t n = 7;
  MeshState2 s;
  for (std::uint32_t j = 0; j <= n; ++j)
    for (std::uint32_t i = 0; i <= n; ++i)
      s.positions.push_back({i, j});
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  OffscreenContext context(16, 16);
  MeshRenderer2 renderer;
  renderer.update(s);
  EXPECT_EQ(renderer.edgeCount(), 2u * n * (n + 1) + n * n);
}
