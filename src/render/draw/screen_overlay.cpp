#include "render/draw/screen_overlay.h"

#include "render/gl/gl_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace vdt::render {
namespace {

std::uint8_t to8(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

OverlayVertex vertex(glm::vec2 p, float t, const glm::vec4& c) {
  return {p.x, p.y, t, {to8(c.r), to8(c.g), to8(c.b), to8(c.a)}};
}

} // namespace

void OverlayGeometry::addTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, const glm::vec4& color) {
  vertices_.insert(vertices_.end(),
                   {vertex(a, -1.0f, color), vertex(b, -1.0f, color), vertex(c, -1.0f, color)});
}

void OverlayGeometry::addRect(float x, float y, float w, float h, const glm::vec4& color) {
  addTriangle({x, y}, {x + w, y}, {x + w, y + h}, color);
  addTriangle({x, y}, {x + w, y + h}, {x, y + h}, color);
}

void OverlayGeometry::addGradientRect(float x, float y, float w, float h, float tBottom, float tTop) {
  const glm::vec4 white(1.0f);
  const OverlayVertex tl = vertex({x, y}, tTop, white), tr = vertex({x + w, y}, tTop, white);
  const OverlayVertex bl = vertex({x, y + h}, tBottom, white), br = vertex({x + w, y + h}, tBottom, white);
  vertices_.insert(vertices_.end(), {tl, tr, br, tl, br, bl});
}

void OverlayGeometry::addMappedTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, float t) {
  const glm::vec4 white(1.0f);
  vertices_.insert(vertices_.end(), {vertex(a, t, white), vertex(b, t, white), vertex(c, t, white)});
}

OverlayRenderer::OverlayRenderer() : program_("overlay.vert", "overlay.frag") {
  setVertexLayout(vao_.id(), vbo_.id(), static_cast<GLsizei>(sizeof(OverlayVertex)),
                  {{2, GL_FLOAT, GL_FALSE, offsetof(OverlayVertex, x)},
                   {1, GL_FLOAT, GL_FALSE, offsetof(OverlayVertex, t)},
                   {4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(OverlayVertex, rgba)}});
}

void OverlayRenderer::draw(const OverlayGeometry& geometry, int width, int height, int mapUnit, int mapSize) {
  const auto& v = geometry.vertices();
  if (v.empty())
    return;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  const std::size_t bytes = v.size() * sizeof(OverlayVertex);
  if (bytes > capacity_) {
    capacity_ = std::max(bytes, capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), v.data());
  program_.use();
  glUniform2f(program_.uniform("uViewport"), static_cast<float>(width), static_cast<float>(height));
  glUniform1i(program_.uniform("uColorMap"), mapUnit);
  glUniform1f(program_.uniform("uMapSize"), static_cast<float>(mapSize));
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
}

} // namespace vdt::render
