#include "core/io/tet_orientation.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"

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
  std::size_t first = mesh.tets.size();
  int sign = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const int s = orientation(p, mesh.tets[t]);
    if (s == 0)
      continue;
    if (sign == 0) {
      sign = s;
      first = t;
    } else if (s != sign) {
      throw InputError(where(t) + ": tetrahedron " + std::to_string(t + 1) + " has " + volumeSign(s) +
                       " but the file's first tetrahedron, " + std::to_string(first + 1) + " at " +
                       where(first) + ", has " + volumeSign(sign) +
                       "; a mesh's tetrahedra must all have one orientation");
    }
  }
  if (sign < 0)
    for (auto& tet : mesh.tets)
      std::swap(tet[2], tet[3]);
}

} // namespace vdt
