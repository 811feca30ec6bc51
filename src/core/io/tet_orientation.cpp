#include "core/io/tet_orientation.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/file_orientation.h"

#include <utility>

namespace vdt {
namespace {

int orientation(std::span<const glm::dvec3> p, const std::array<std::uint32_t, 4>& t) {
  return predicates::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
}

// In the field's words: orient3d > 0 is a negative det[b-a, c-a, d-a].
const char* volumeSign(int orient) {
  return orient > 0 ? "negative volume (det[b-a, c-a, d-a] < 0)" : "positive volume (det[b-a, c-a, d-a] > 0)";
}

} // namespace

std::array<std::uint32_t, 4> fileOrder(std::span<const glm::dvec3> points, std::array<std::uint32_t, 4> tet) {
  if (orientation(points, tet) >= 0)
    std::swap(tet[2], tet[3]);
  return tet;
}

void orientFromFile(TetMesh& mesh, const TetLocator& where) {
  const std::span<const glm::dvec3> p(mesh.points);
  const int sign = fileOrientation(
      mesh.tets.size(), [&](std::size_t t) { return orientation(p, mesh.tets[t]); }, where, "tetrahedron",
      "tetrahedra", 1, [](int s) { return std::string("has ") + volumeSign(s); });
  if (sign < 0)
    for (auto& tet : mesh.tets)
      std::swap(tet[2], tet[3]);
}

} // namespace vdt
