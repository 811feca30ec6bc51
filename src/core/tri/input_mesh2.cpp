#include "core/tri/input_mesh2.h"

#include "core/base/errors.h"
#include "core/exact/predicates.h"

namespace vdt {

std::size_t prepareInputMesh2(Mesh2& mesh, const std::string& file) {
  for (auto f : mesh.faces()) {
    Mesh2::VertexHandle v[3];
    int k = 0;
    for (auto u : mesh.fv_range(f))
      v[k++] = u;
    const int o = predicates::orient2d(pos2(mesh, v[0]), pos2(mesh, v[1]), pos2(mesh, v[2]));
    if (o <= 0)
      throw InputError(
          file + ": triangle " + std::to_string(f.idx()) + " (vertices " + std::to_string(v[0].idx()) + ", " +
          std::to_string(v[1].idx()) + ", " + std::to_string(v[2].idx()) + ") " +
          (o == 0 ? "has zero area" : "is clockwise while the mesh's triangles are counter-clockwise") +
          "; vdt improves meshes whose triangles all have positive area");
  }
  std::size_t unused = 0;
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) {
      mesh.delete_vertex(v, false);
      ++unused;
    }
  if (unused > 0)
    mesh.garbage_collection();
  return unused;
}

} // namespace vdt
