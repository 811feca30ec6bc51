#include "app/cli/commands.h"

#include "app/cli/picture.h"
#include "core/base/errors.h"
#include "core/io/mesh_io2.h"
#include "core/io/mesh_io3.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/triangle_soup.h"

#include <iostream>

namespace vdt {
namespace {

int renderTetFile(const std::string& file, const PictureOptions& picture, const std::string& out) {
  PictureOptions p = picture;
  if (p.title.empty())
    p.title = file;
  TetMesh mesh = readMesh3(file); // drawn as it is, at a scale it can be drawn at
  normaliseScale(std::span(mesh.points), file);
  writeMeshPicture3(mesh, p, out);
  std::cout << "wrote " << out << " (" << p.width << "x" << p.height << ", " << file << ")\n";
  return 0;
}

} // namespace

int runRender(const SceneOptions& scene, const std::string& file, const PictureOptions& picture,
              const std::string& out) {
  if (out.size() < 4 || out.substr(out.size() - 4) != ".png")
    throw InputError("--out " + out + ": expected a .png file");
  if (!file.empty() && (!scene.in.empty() || scene.random != 0))
    throw InputError("give a FILE or a SCENE (--in/--random), not both");
  if (!file.empty() && isMesh3File(file))
    return renderTetFile(file, picture, out);
  {
    SceneOptions s = scene;
    if (!file.empty())
      s.in = file;
    if (sceneDimension(s) == 3) {
      SceneMesh3 sm = loadScene3(s);
      PictureOptions p = picture;
      if (p.title.empty())
        p.title = sm.description;
      writeMeshPicture3(sm.mesh.toTetMesh(), p, out);
      std::cout << "wrote " << out << " (" << p.width << "x" << p.height << ", " << sm.description << ")\n";
      return 0;
    }
  }
  Mesh2 mesh;
  std::string what;
  if (!file.empty() && isMesh2Path(file)) {
    mesh = readMesh2(file); // drawn as it is, at a scale it can be drawn at
    normaliseScale(mesh, file);
    what = file;
  } else {
    SceneOptions s = scene;
    if (!file.empty())
      s.in = file;
    SceneMesh2 sm = loadScene2(s);
    mesh = std::move(sm.mesh);
    what = sm.description;
  }
  const TriangleSoup soup = TriangleSoup::fromMesh(mesh);
  EnergyWorkspace2 ws;
  const double energy = MeshEnergy2::energy(soup, soup.pos, ws);
  PictureOptions p = picture;
  if (p.title.empty())
    p.title = what;
  writeMeshPicture2(mesh, 0, energy, p, out);
  std::cout << "wrote " << out << " (" << p.width << "x" << p.height << ", " << what << ")\n";
  return 0;
}

} // namespace vdt
