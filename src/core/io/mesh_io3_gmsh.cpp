// Gmsh .msh as a TetMesh: gmsh_msh.h parses and formats, this file maps
// physical volumes to TetMesh::region, physical surfaces to faces/faceTag.
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/io/gmsh_msh.h"
#include "core/io/mesh_io3_detail.h"
#include "core/io/tet_orientation.h"

#include <algorithm>
#include <memory>

namespace vdt::mesh_io3_detail {

TetFile readGmsh(const std::string& path) {
  auto file = std::make_shared<gmsh::MshFile>(gmsh::readMsh(path));
  if (file->tets.size() == 0)
    throw InputError(path +
                     (file->triangles.size() > 0
                          ? ": a 2D mesh (triangles, no tetrahedra); tetrahedral meshes need tetrahedra"
                          : ": the mesh has no tetrahedra"));
  TetFile out;
  TetMesh& m = out.mesh;
  m.points = std::move(file->nodes);
  m.tets = std::move(file->tets.nodes);
  // No physical volume at all: the file has no regions, not one region 0.
  if (std::any_of(file->tets.physical.begin(), file->tets.physical.end(),
                  [](std::int32_t p) { return p != 0; }))
    m.region = std::move(file->tets.physical);
  m.faces = std::move(file->triangles.nodes);
  m.faceTag = std::move(file->triangles.physical);
  for (PhysicalName& n : file->names)
    if (n.dim == 2 || n.dim == 3)
      m.names.push_back(std::move(n));
  out.where = [file, path](std::size_t t) { return file->locate(path, file->tets.where[t]); };
  return out;
}

void writeGmsh(const std::string& path, const TetMesh& mesh, MshOptions options) {
  // checkWritable (mesh_io3.cpp) has checked the regions and tagged faces.
  gmsh::MshOut out;
  out.elements.reserve(2); // tris and tets stay valid
  out.nodes = mesh.points;
  out.names = mesh.names;
  // The surfaces first, as Gmsh writes them: without tagged faces, the
  // boundary as one physical surface.
  gmsh::MshElementsOut& tris = out.elements.emplace_back();
  tris.type = 2;
  if (mesh.faces.empty()) {
    for (const auto& f : boundaryFaces(mesh))
      tris.nodes.insert(tris.nodes.end(), f.begin(), f.end());
    tris.physical.assign(tris.nodes.size() / 3, 1);
  } else {
    for (const auto& f : mesh.faces)
      tris.nodes.insert(tris.nodes.end(), f.begin(), f.end());
    tris.physical = mesh.faceTag;
  }
  gmsh::MshElementsOut& tets = out.elements.emplace_back();
  tets.type = 4;
  tets.nodes.reserve(mesh.tets.size() * 4);
  for (const auto& t : mesh.tets) {
    const auto f = fileOrder(mesh.points, t);
    tets.nodes.insert(tets.nodes.end(), f.begin(), f.end());
  }
  if (mesh.region.empty())
    tets.physical.assign(mesh.tets.size(), 0);
  else
    tets.physical = mesh.region;
  gmsh::checkMshOut(path, out, options);
  writeTextAtomically(path, gmsh::formatMsh(out, options));
}

} // namespace vdt::mesh_io3_detail
