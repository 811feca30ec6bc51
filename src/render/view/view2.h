#pragma once
// The 2D camera: which point of the mesh is at the centre of the picture and
// how many pixels one mesh unit spans. Pure math, no GL.
//
// Pixel coordinates: x to the right, y downwards, (0, 0) the top-left corner
// of the image, pixel (i, j) covering [i, i+1) x [j, j+1) (so its centre is
// (i + 0.5, j + 0.5)); the same convention as GLFW cursor positions and as
// Image rows. Mesh coordinates: y upwards.
#include "render/view/box.h"

#include <glm/vec2.hpp>

namespace vdt::render {

struct View2 {
  glm::dvec2 center{0.0, 0.0}; // mesh point at the centre of the picture
  double pixelsPerUnit = 1.0;

  // Frames the box in the whole width x height picture, leaving marginPx on
  // every side (the tighter direction decides the scale).
  void fit(const Box2& box, int width, int height, double marginPx);
  // Frames the box in a part of the picture (e.g. left of the colour bar).
  void fit(const Box2& box, int width, int height, const PixelRect& area, double marginPx);

  glm::dvec2 meshToPixel(const glm::dvec2& p, int width, int height) const;
  glm::dvec2 pixelToMesh(const glm::dvec2& pixel, int width, int height) const;

  // Scales by `factor` (> 1 zooms in) keeping the mesh point under `pixel`
  // where it is, as a mouse wheel over the cursor should.
  void zoomAbout(const glm::dvec2& pixel, double factor, int width, int height);
  // Moves the picture by a pixel displacement (a mouse drag of `deltaPx`).
  void panPixels(const glm::dvec2& deltaPx);

  // The same framing for a picture `factor` times as large in each dimension
  // (a 2x screenshot of what the window shows).
  View2 scaled(double factor) const { return {center, pixelsPerUnit * factor}; }
};

} // namespace vdt::render
