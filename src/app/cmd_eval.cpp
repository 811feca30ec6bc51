#include "commands.h"

#include "core/mesh_io2d.h"
#include "report_json.h"

#include <iostream>

namespace vdt {

int runEval(const std::string& file) {
  // A mesh is evaluated as it is; a point file is triangulated first.
  Mesh2 mesh;
  if (isMesh2Path(file)) {
    mesh = readMesh2(file);
  } else {
    SceneOptions scene;
    scene.in = file;
    mesh = loadScene(scene).mesh;
    std::cerr << "note: " << file << " holds points; evaluating their Delaunay triangulation\n";
  }
  std::cout << toJson(evaluate2d(mesh)).dump(2) << "\n";
  return 0;
}

} // namespace vdt
