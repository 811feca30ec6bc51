#pragma once
// Picking in the 3D view on the CPU: the ray through a pixel of a View3
// picture, and the visible tet it meets first. Pure functions, no GL, so a
// click is answered the same way the picture was drawn and tests need no
// context.
//
// What can be hit is what the renderer draws (tet_geometry3.h): the faces
// of the tets that pass the slice and the filter, each shrunk towards its
// tet's centroid by the same factor. A click in a gap between shrunk tets
// therefore goes through to the tet seen behind it.
#include "core/tet/tet_mesh.h"
#include "render/view/tet_geometry3.h"
#include "render/view/view3.h"

#include <cstdint>
#include <optional>
#include <span>

namespace vdt::render {

struct Ray3 {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0}; // unit
};

// The ray from the eye through the pixel (x, y) of a width x height picture
// (View2's pixel convention: (0, 0) the top-left corner, so a pixel's centre
// is at +0.5): the inverse of projection·view applied to the pixel on the
// near and the far plane. The lens shift is included.
Ray3 pixelRay(const View3& view, const glm::dvec2& pixel, int width, int height);

// Möller–Trumbore: the distance t > 0 along the ray (in units of
// ray.direction) to where it crosses the triangle abc, either side facing;
// nullopt when it misses or runs parallel to the plane.
std::optional<double> rayTriangle(const Ray3& ray, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c);

struct TetHit {
  int tet = -1; // -1: the ray meets no visible tet
  double distance = 0.0;
};

// The visible tet (visible[t] != 0; visible as from visibleTets) whose
// shrunk faces the ray meets nearest to its origin. shrink as in
// TetGeometryOptions (clamped to [0, 1]; >= 1 full size).
TetHit pickTet(const TetMesh& mesh, std::span<const std::uint8_t> visible, double shrink, const Ray3& ray);

// The tet under pixel (x, y) of the picture `view` draws with these
// options (slice, filter and shrink as the renderer applies them; values are
// those the filter compares, bounds those of mesh.points): its index, or -1
// on the background.
int pickTetAtPixel(const TetMesh& mesh, std::span<const double> values, const TetGeometryOptions& options,
                   const Box3& bounds, const View3& view, const glm::dvec2& pixel, int width, int height);

} // namespace vdt::render
