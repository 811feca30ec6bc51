#include "app/cli/commands.h"

#include "core/base/errors.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "core/tet/tet_flips.h"
#include "core/tri/flips2.h"

#include <iostream>

namespace vdt {

int runTriangulate(const SceneOptions& scene, const std::string& out) {
  if (sceneDimension(scene) == 3) {
    if (!isMesh3Path(out))
      throw InputError("--out " + out + ": a 3D mesh is written as .mesh, .ele (with its .node) or .vtk");
    SceneMesh3 s = loadScene3(scene);
    std::size_t stuck = 0;
    if (s.domain) // Delaunay within the domain as far as flips reach
      stuck = lawsonRepair3(s.mesh).stuckFaces;
    writeMesh3(out, s.mesh.toTetMesh());
    std::cout << "wrote " << out << ": " << s.mesh.vertexCount() << " vertices, " << s.mesh.finiteTetCount()
              << " tets (" << s.description << "; " << scene.delaunay << " construction, " << s.seconds
              << " s"
              << (s.domain ? ", the file's mesh flipped towards Delaunay: " + std::to_string(stuck) +
                                 " faces left not Delaunay"
                           : std::string())
              << ")\n";
    return 0;
  }
  if (!isMesh2Path(out))
    throw InputError("--out " + out + ": a 2D mesh is written as .off, .obj or .ply");
  SceneMesh2 s = loadScene2(scene);
  if (s.domain) // the constrained Delaunay mesh of the file's boundary and vertices
    lawsonRepairAll2(s.mesh);
  writeMesh2(out, s.mesh);
  std::cout << "wrote " << out << ": " << s.mesh.n_vertices() << " vertices, " << s.mesh.n_faces()
            << " triangles (" << s.description << ")\n";
  return 0;
}

} // namespace vdt
