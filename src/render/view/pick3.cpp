#include "render/view/pick3.h"

#include "core/tet/tet_numbering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace vdt::render {

Ray3 pixelRay(const View3& view, const glm::dvec2& pixel, int width, int height) {
  const double w = double(std::max(width, 1)), h = double(std::max(height, 1));
  const glm::dvec2 ndc(2.0 * pixel.x / w - 1.0, 1.0 - 2.0 * pixel.y / h);
  const glm::dmat4 inverse = glm::inverse(view.projectionMatrix(width, height) * view.viewMatrix());
  auto unproject = [&](double z) {
    const glm::dvec4 q = inverse * glm::dvec4(ndc, z, 1.0);
    return glm::dvec3(q) / q.w;
  };
  const glm::dvec3 nearPoint = unproject(-1.0), farPoint = unproject(1.0);
  // From the eye, not the near plane: a tet nearer than the near plane is
  // clipped from the picture, but its distance still orders it correctly.
  Ray3 ray;
  ray.origin = view.eye();
  const glm::dvec3 d = farPoint - nearPoint;
  const double length = glm::length(d);
  ray.direction = length > 0.0 ? d / length : view.forward();
  return ray;
}

std::optional<double> rayTriangle(const Ray3& ray, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  // Relative to the triangle's size, so tiny and huge meshes pick alike.
  const double scale = glm::length(e1) * glm::length(e2);
  if (!(std::abs(det) > 1e-14 * scale))
    return std::nullopt;
  const double inv = 1.0 / det;
  const glm::dvec3 s = ray.origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0)
    return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) * inv;
  if (v < 0.0 || u + v > 1.0)
    return std::nullopt;
  const double t = glm::dot(e2, q) * inv;
  if (!(t > 0.0))
    return std::nullopt;
  return t;
}

TetHit pickTet(const TetMesh& mesh, std::span<const std::uint8_t> visible, double shrink, const Ray3& ray) {
  const double k = std::clamp(std::isfinite(shrink) ? shrink : 1.0, 0.0, 1.0);
  TetHit best;
  const std::size_t n = std::min(mesh.tets.size(), visible.size());
  for (std::size_t t = 0; t < n; ++t) {
    if (!visible[t])
      continue;
    const auto& tet = mesh.tets[t];
    if (std::any_of(tet.begin(), tet.end(), [&](std::uint32_t v) { return v >= mesh.points.size(); }))
      continue;
    std::array<glm::dvec3, 4> p;
    glm::dvec3 c(0.0);
    for (std::size_t i = 0; i < 4; ++i)
      c += (p[i] = mesh.points[tet[i]]);
    c *= 0.25;
    for (auto& q : p)
      q = c + k * (q - c);
    for (const auto& f : kFaceVertexReversed) {
      const std::optional<double> hit =
          rayTriangle(ray, p[std::size_t(f[0])], p[std::size_t(f[1])], p[std::size_t(f[2])]);
      if (hit && (best.tet < 0 || *hit < best.distance)) {
        best.tet = int(t);
        best.distance = *hit;
      }
    }
  }
  return best;
}

int pickTetAtPixel(const TetMesh& mesh, std::span<const double> values, const TetGeometryOptions& options,
                   const Box3& bounds, const View3& view, const glm::dvec2& pixel, int width, int height) {
  const std::vector<std::uint8_t> visible = visibleTets(mesh, values, options, bounds);
  return pickTet(mesh, visible, options.shrink, pixelRay(view, pixel, width, height)).tet;
}

} // namespace vdt::render
