#include "render/view/view2.h"

#include <algorithm>
#include <cmath>

namespace vdt::render {

void View2::fit(const Box2& box, int width, int height, double marginPx) {
  fit(box, width, height, PixelRect::whole(width, height), marginPx);
}

void View2::fit(const Box2& box, int width, int height, const PixelRect& area, double marginPx) {
  if (box.empty()) {
    *this = View2{};
    return;
  }
  const double availW = std::max(area.width - 2.0 * marginPx, 1.0);
  const double availH = std::max(area.height - 2.0 * marginPx, 1.0);
  const glm::dvec2 extent = box.size();
  double scale = 0.0;
  if (extent.x > 0.0)
    scale = availW / extent.x;
  if (extent.y > 0.0)
    scale = scale > 0.0 ? std::min(scale, availH / extent.y) : availH / extent.y;
  // A single point (or coincident points): any scale frames it; keep one unit visible.
  pixelsPerUnit = scale > 0.0 ? scale : std::min(availW, availH);
  // Put the box centre at the area centre: the picture centre maps to `center`.
  const glm::dvec2 shift = area.center() - glm::dvec2(width, height) * 0.5; // pixels, y down
  center = box.center() - glm::dvec2(shift.x, -shift.y) / pixelsPerUnit;
}

glm::dvec2 View2::meshToPixel(const glm::dvec2& p, int width, int height) const {
  const glm::dvec2 d = (p - center) * pixelsPerUnit;
  return {width * 0.5 + d.x, height * 0.5 - d.y};
}

glm::dvec2 View2::pixelToMesh(const glm::dvec2& pixel, int width, int height) const {
  const glm::dvec2 d{pixel.x - width * 0.5, height * 0.5 - pixel.y};
  return center + d / pixelsPerUnit;
}

void View2::zoomAbout(const glm::dvec2& pixel, double factor, int width, int height) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    return;
  const glm::dvec2 anchor = pixelToMesh(pixel, width, height);
  pixelsPerUnit *= factor;
  // anchor = center' + d / ppu'  =>  center' = anchor - d / ppu'
  const glm::dvec2 d{pixel.x - width * 0.5, height * 0.5 - pixel.y};
  center = anchor - d / pixelsPerUnit;
}

void View2::panPixels(const glm::dvec2& deltaPx) {
  center -= glm::dvec2(deltaPx.x, -deltaPx.y) / pixelsPerUnit;
}

} // namespace vdt::render
