#include "app/cli/commands.h"

#include "app/cli/report_json.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "core/io/poly_io.h"
#include "optim/report/evaluate3.h"

#include <iostream>

namespace vdt {

int runEval(const std::string& file) {
  // A mesh is evaluated as it is; a point file is triangulated first.
  // The measures are scale-invariant: a mesh is evaluated at a scale where
  // they can be computed (normaliseScale), as a scene is loaded.
  if (isMesh3File(file)) {
    TetMesh mesh = readMesh3(file);
    normaliseScale(std::span(mesh.points), file);
    std::cout << toJson(evaluate3(mesh)).dump(2) << "\n";
    return 0;
  }
  Mesh2 mesh;
  if (isMesh2Path(file)) {
    mesh = readMesh2(file);
    normaliseScale(mesh, file);
  } else {
    SceneOptions scene;
    scene.in = file;
    if (isPolyPath(file))
      std::cerr << "note: " << file
                << " is a planar graph; evaluating its constrained Delaunay triangulation\n";
    else
      std::cerr << "note: " << file << " holds points; evaluating their Delaunay triangulation\n";
    if (sceneDimension(scene) == 3) {
      std::cout << toJson(evaluate3(loadScene3(scene).mesh)).dump(2) << "\n";
      return 0;
    }
    mesh = loadScene2(scene).mesh;
  }
  std::cout << toJson(evaluate2(mesh)).dump(2) << "\n";
  return 0;
}

} // namespace vdt
