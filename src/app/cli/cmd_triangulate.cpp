#include "app/cli/commands.h"

#include "core/base/errors.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "core/tet/tet_flips.h"
#include "core/tet/tet_groups.h"
#include "core/tri/flips2.h"

#include <iostream>

namespace vdt {

int runTriangulate(const SceneOptions& scene, const std::string& out, const MshOptions& msh) {
  if (sceneDimension(scene) == 3) {
    if (!isMesh3Path(out))
      throw InputError("--out " + out +
                       ": a 3D mesh is written as .mesh, .ele (with its .node), .msh or .vtk");
    SceneMesh3 s = loadScene3(scene);
    std::size_t stuck = 0;
    if (s.domain) // Delaunay within the domain as far as flips reach
      stuck = lawsonRepair3(s.mesh).stuckFaces;
    TetMesh mesh = s.mesh.toTetMesh();
    carryGroups(s.groups, mesh);
    toInputUnits(mesh, s.scaleExponent);
    writeMesh3(out, mesh, nullptr, msh);
    std::cout << "wrote " << out << ": " << s.mesh.vertexCount() << " vertices, " << s.mesh.finiteTetCount()
              << " tets (" << s.description << "; ";
    if (s.domain) // the file's own tets, flipped as far as flips reach
      std::cout << "the file's mesh flipped towards Delaunay, " << stuck << " faces left not Delaunay)\n";
    else
      std::cout << scene.delaunay << " construction, " << s.seconds << " s)\n";
    return 0;
  }
  if (!isMesh2Path(out))
    throw InputError("--out " + out + ": a 2D mesh is written as .off, .obj, .ply or .msh");
  SceneMesh2 s = loadScene2(scene);
  if (s.domain) // the constrained Delaunay mesh of the file's boundary and vertices
    lawsonRepairAll2(s.mesh);
  Mesh2 inUnits;
  writeMesh2(out, inInputUnits(s.mesh, s.scaleExponent, inUnits), msh);
  std::cout << "wrote " << out << ": " << s.mesh.n_vertices() << " vertices, " << s.mesh.n_faces()
            << " triangles (" << s.description << ")\n";
  return 0;
}

} // namespace vdt
