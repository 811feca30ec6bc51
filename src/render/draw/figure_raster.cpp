#include "render/draw/figure_raster.h"

#include "render/draw/screen_text.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>

namespace vdt::render {
namespace {

struct Rgb {
  float r, g, b;
};

Rgb parseColour(const char* hex) {
  const unsigned long v = std::strtoul(hex + 1, nullptr, 16);
  return {float((v >> 16) & 0xff), float((v >> 8) & 0xff), float(v & 0xff)};
}

class RasterCanvas : public FigureCanvas {
public:
  RasterCanvas(int width, int height, int scale) : image_(width * scale, height * scale), s_(double(scale)) {
    std::fill(image_.rgba.begin(), image_.rgba.end(), std::uint8_t{255});
  }
  Image take() { return std::move(image_); }

  void line(glm::dvec2 a, glm::dvec2 b, const char* colour, double width) override {
    polyline({a, b}, colour, width);
  }
  // Coverage per pixel is the largest over the segments (joints are not
  // blended twice), from the distance of the pixel's centre to the segment.
  void polyline(const std::vector<glm::dvec2>& points, const char* colour, double width) override {
    if (points.empty())
      return;
    const double half = 0.5 * std::max(width * s_, 1.0);
    glm::dvec2 lo = points.front() * s_, hi = lo;
    for (const glm::dvec2& p : points) {
      lo = glm::min(lo, p * s_);
      hi = glm::max(hi, p * s_);
    }
    const int x0 = std::max(0, int(std::floor(lo.x - half - 1))),
              x1 = std::min(image_.width - 1, int(std::ceil(hi.x + half + 1)));
    const int y0 = std::max(0, int(std::floor(lo.y - half - 1))),
              y1 = std::min(image_.height - 1, int(std::ceil(hi.y + half + 1)));
    if (x0 > x1 || y0 > y1)
      return;
    const int w = x1 - x0 + 1;
    std::vector<float> cover(std::size_t(w) * std::size_t(y1 - y0 + 1), 0.0f);
    for (std::size_t k = 0; k + 1 < std::max<std::size_t>(points.size(), 2); ++k) {
      const glm::dvec2 a = points[k] * s_, b = points[std::min(k + 1, points.size() - 1)] * s_;
      const glm::dvec2 d = b - a;
      const double len2 = glm::dot(d, d);
      const int sx0 = std::max(x0, int(std::floor(std::min(a.x, b.x) - half - 1))),
                sx1 = std::min(x1, int(std::ceil(std::max(a.x, b.x) + half + 1)));
      const int sy0 = std::max(y0, int(std::floor(std::min(a.y, b.y) - half - 1))),
                sy1 = std::min(y1, int(std::ceil(std::max(a.y, b.y) + half + 1)));
      for (int y = sy0; y <= sy1; ++y)
        for (int x = sx0; x <= sx1; ++x) {
          const glm::dvec2 p(x + 0.5, y + 0.5);
          const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
          const double dist = glm::length(p - (a + t * d));
          const float c = float(std::clamp(half + 0.5 - dist, 0.0, 1.0));
          float& slot = cover[std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0)];
          slot = std::max(slot, c);
        }
    }
    const Rgb rgb = parseColour(colour);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        blend(x, y, rgb, cover[std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0)]);
  }
  void outline(double x, double y, double w, double h, const char* colour) override {
    polyline({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}}, colour, 1.0);
  }
  // The SVG text's size is its em; stb_easy_font's capitals are 7 units:
  // a cap height of 0.7 em, in whole pixels per unit for crisp strokes.
  void text(glm::dvec2 at, const std::string& t, TextAnchor anchor, int size, bool vertical) override {
    const float unit = std::max(1.0f, std::round(float(size * s_) / 10.0f));
    const float width = textWidth(t, unit);
    const float shift = anchor == TextAnchor::Start    ? 0.0f
                        : anchor == TextAnchor::Middle ? -0.5f * width
                                                       : -width;
    const glm::vec2 origin(float(at.x * s_), float(at.y * s_));
    const Rgb ink = parseColour("#222222");
    // Laid out at the origin, the baseline through it, then turned when vertical.
    for (const TextRect& r : textRects(t, {shift, -kTextCapHeight * unit}, unit)) {
      float rx = r.x, ry = r.y, rw = r.w, rh = r.h;
      if (vertical) { // (u, v) -> (v, -u): reading upwards
        rx = r.y;
        ry = -(r.x + r.w);
        rw = r.h;
        rh = r.w;
      }
      fillRect(origin.x + rx, origin.y + ry, rw, rh, ink);
    }
  }

private:
  void blend(int x, int y, const Rgb& c, float a) {
    if (a <= 0.0f)
      return;
    std::uint8_t* p = &image_.rgba[(std::size_t(y) * std::size_t(image_.width) + std::size_t(x)) * 4];
    p[0] = std::uint8_t(std::lround(p[0] + (c.r - p[0]) * a));
    p[1] = std::uint8_t(std::lround(p[1] + (c.g - p[1]) * a));
    p[2] = std::uint8_t(std::lround(p[2] + (c.b - p[2]) * a));
  }
  void fillRect(float x, float y, float w, float h, const Rgb& c) {
    const int xa = std::max(0, int(std::lround(x))), xb = std::min(image_.width, int(std::lround(x + w)));
    const int ya = std::max(0, int(std::lround(y))), yb = std::min(image_.height, int(std::lround(y + h)));
    for (int yy = ya; yy < yb; ++yy)
      for (int xx = xa; xx < xb; ++xx)
        blend(xx, yy, c, 1.0f);
  }

  Image image_;
  double s_;
};

} // namespace

Image linePlotImage(const SvgPlot& plot, int scale) {
  RasterCanvas canvas(kFigureWidth, kFigureHeight, std::max(scale, 1));
  drawLinePlot(canvas, plot);
  return canvas.take();
}

Image histogramImage(const SvgHistogram& histogram, int scale) {
  RasterCanvas canvas(kFigureWidth, kFigureHeight, std::max(scale, 1));
  drawHistogram(canvas, histogram);
  return canvas.take();
}

} // namespace vdt::render
