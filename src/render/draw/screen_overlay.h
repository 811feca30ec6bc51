#pragma once
// Screen-space UI geometry (colour bar, ticks, text) in pixels, y downwards,
// independent of the view: built on the CPU each frame as coloured
// triangles, drawn in one call.
#include "render/gl/gl_objects.h"
#include "render/gl/shader_program.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace vdt::render {

struct OverlayVertex {
  float x, y;           // pixels, y down
  float t;              // colour-map coordinate in [0, 1]; < 0: use rgba
  std::uint8_t rgba[4]; // sRGB
};

class OverlayGeometry {
public:
  void clear() { vertices_.clear(); }
  void addTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, const glm::vec4& color);
  void addRect(float x, float y, float w, float h, const glm::vec4& color);
  // A rectangle filled through the colour map: t = tBottom at its bottom
  // edge, tTop at its top, linear between.
  void addGradientRect(float x, float y, float w, float h, float tBottom, float tTop);
  // A triangle of one colour-map colour.
  void addMappedTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, float t);
  const std::vector<OverlayVertex>& vertices() const { return vertices_; }

private:
  std::vector<OverlayVertex> vertices_;
};

// Draws OverlayGeometry; needs a current GL context.
class OverlayRenderer {
public:
  OverlayRenderer();
  // Blending must be set by the caller; the colour map is a 1D texture with
  // `mapSize` texels bound to texture unit `mapUnit`.
  void draw(const OverlayGeometry& geometry, int width, int height, int mapUnit, int mapSize);

private:
  ShaderProgram program_;
  GlVertexArray vao_;
  GlBuffer vbo_;
  std::size_t capacity_ = 0;
};

} // namespace vdt::render
