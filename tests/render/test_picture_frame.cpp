// The frame both mesh renderers draw a picture in (picture_frame.h), with a
// stand-in mesh: each part is drawn when, and only when, the style and the
// presence of a mesh call for it, the title line in the text colour at the
// top-left margin, and the colour range helper both renderers use.
#include "render/draw/picture_frame.h"
#include "render/gl/gl_loader.h"
#include "render/gl/offscreen_context.h"
#include "render_test_util.h"

#include <gtest/gtest.h>

#include <string>

using namespace vdt::render;
using namespace vdt::render::testing;

namespace {

constexpr int W = 320, H = 200;

// The fields of Style2 and Style3 that drawPicture reads.
struct FrameStyle {
  bool clear = true;
  glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f};
  bool showLegend = true;
  bool showTitle = true;
  std::string title;
  glm::vec4 textColor{0.8f, 0.0f, 0.6f, 1.0f}; // unlike the background and the stand-in mesh
};

// margin, gap, text scale, capital height, line width.
const UiMetrics kMetrics{6.0f, 4.0f, 2.0f, 14.0f, 1.0f};

struct Calls {
  int mesh = 0, legend = 0, defaultTitle = 0;
};

// Pixels of the text colour in the title line's box.
int titleInk(const Image& image, const FrameStyle& style, const UiMetrics& m) {
  int n = 0;
  for (int y = static_cast<int>(m.margin); y < static_cast<int>(m.margin + m.textHeight) + 2; ++y)
    for (int x = static_cast<int>(m.margin); x < 200; ++x)
      if (maxDifference(rgb(image.pixel(x, y)), rgb(style.textColor)) <= 10)
        ++n;
  return n;
}

// A renderer whose mesh is blue everywhere and whose legend is a black bar.
struct StandIn {
  ScreenLayer screen;
  ColorMapTexture colorMap;
  Calls& calls;

  void drawMesh(int, const FrameStyle&, int, int) {
    ++calls.mesh;
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  void buildLegend(OverlayGeometry& ui, const FrameStyle&, int, int) const {
    ++calls.legend;
    ui.addRect(W - 20.0f, 20.0f, 10.0f, 100.0f, {0.0f, 0.0f, 0.0f, 1.0f});
  }
  std::string defaultTitle() const {
    ++calls.defaultTitle;
    return "DEFAULT TITLE";
  }
};

Image frame(const FrameStyle& style, bool hasMesh, Calls& calls) {
  OffscreenContext context(W, H);
  StandIn renderer{{}, {}, calls};
  drawPicture(renderer, 0, style, hasMesh, kMetrics, W, H);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  return readPixels(W, H);
}

TEST(PictureFrame, EachPartIsDrawnWhenTheStyleAndTheMeshCallForIt) {
  FrameStyle style;
  Calls calls;
  Image image = frame(style, true, calls);
  EXPECT_EQ(calls.mesh, 1);
  EXPECT_EQ(calls.legend, 1);
  EXPECT_EQ(calls.defaultTitle, 1);
  EXPECT_GT(titleInk(image, style, kMetrics), 50);
  EXPECT_EQ(rgb(image.pixel(W / 2, H - 5)), (std::array<int, 3>{0, 0, 255})); // the mesh, under nothing
  EXPECT_EQ(rgb(image.pixel(W - 15, 70)), (std::array<int, 3>{0, 0, 0}));     // the legend over it

  // No mesh: no default title, the background shows.
  calls = {};
  image = frame(style, false, calls);
  EXPECT_EQ(calls.mesh, 0);
  EXPECT_EQ(calls.defaultTitle, 0);
  EXPECT_EQ(calls.legend, 1);
  EXPECT_EQ(titleInk(image, style, kMetrics), 0);
  EXPECT_EQ(rgb(image.pixel(W / 2, H - 5)), (std::array<int, 3>{255, 255, 255}));

  // An explicit title is drawn without a mesh, and the default is not asked for.
  style.title = "GIVEN";
  calls = {};
  image = frame(style, false, calls);
  EXPECT_EQ(calls.defaultTitle, 0);
  EXPECT_GT(titleInk(image, style, kMetrics), 20);

  // Legend and title off.
  style.showLegend = style.showTitle = false;
  calls = {};
  image = frame(style, true, calls);
  EXPECT_EQ(calls.legend, 0);
  EXPECT_EQ(calls.defaultTitle, 0);
  EXPECT_EQ(titleInk(image, style, kMetrics), 0);
  EXPECT_EQ(rgb(image.pixel(W - 15, 70)), (std::array<int, 3>{0, 0, 255}));
}

TEST(PictureFrame, AnEmptyPictureDrawsNothing) {
  OffscreenContext context(W, H);
  Calls calls;
  StandIn renderer{{}, {}, calls};
  drawPicture(renderer, 0, FrameStyle{}, true, kMetrics, 0, H);
  drawPicture(renderer, 0, FrameStyle{}, true, kMetrics, W, -1);
  EXPECT_EQ(calls.mesh, 0);
  EXPECT_EQ(calls.legend, 0);
  EXPECT_EQ(calls.defaultTitle, 0);
}

TEST(ColorRange, DataWhenAutomaticElseTheFixedRange) {
  const std::optional<std::pair<double, double>> data = std::pair(0.2, 0.7), none;
  EXPECT_EQ(colorRange(true, 0.0, 1.0, data), std::pair(0.2, 0.7));
  EXPECT_EQ(colorRange(false, 0.0, 1.0, data), std::pair(0.0, 1.0));
  EXPECT_EQ(colorRange(true, 0.0, 1.0, none), std::pair(0.0, 1.0)); // no data: the fixed range
  const auto [lo, hi] = colorRange(true, 0.0, 1.0, std::optional(std::pair(3.0, 3.0)));
  EXPECT_LT(lo, 3.0); // one value: widened around it
  EXPECT_GT(hi, 3.0);
}

} // namespace
