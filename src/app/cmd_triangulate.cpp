#include "commands.h"

#include "core/errors.h"
#include "core/mesh_io2d.h"

#include <iostream>

namespace vdt {

int runTriangulate(const SceneOptions& scene, const std::string& out) {
  if (!isMesh2Path(out))
    throw InputError("--out " + out + ": a 2D mesh is written as .off, .obj or .ply");
  SceneMesh s = loadScene(scene);
  writeMesh2(s.mesh, out);
  std::cout << "wrote " << out << ": " << s.mesh.n_vertices() << " vertices, " << s.mesh.n_faces()
            << " triangles (" << s.description << ")\n";
  return 0;
}

} // namespace vdt
