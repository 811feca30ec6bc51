// Gmsh .msh as a 2D mesh: gmsh_msh.h parses and formats, this file maps
// the triangles to a RawMesh and a Mesh2 to triangles and boundary lines.
// Mesh2 has no per-face tags, so physical groups are not written back in
// 2D; the edges between two physical surfaces are kept as constraints.
#include "core/base/errors.h"
#include "core/io/gmsh_msh.h"
#include "core/io/mesh_io2_detail.h"

namespace vdt::mesh_io2_detail {

RawMesh parseMsh(const std::string& path) {
  const gmsh::MshFile file = gmsh::readMsh(path);
  if (file.tets.size() > 0)
    throw InputError(path + ": a tetrahedral mesh (" + std::to_string(file.tets.size()) +
                     " tetrahedra); 2D meshes hold triangles only");
  RawMesh raw;
  raw.points.reserve(file.nodes.size());
  for (const glm::dvec3& p : file.nodes)
    raw.points.emplace_back(p.x, p.y, p.z);
  // Binary files have no lines; their messages name the file.
  for (long long w : file.nodeWhere)
    raw.pointLines.push_back(file.binary ? 0 : static_cast<long>(w));
  for (std::size_t t = 0; t < file.triangles.size(); ++t) {
    const auto& tri = file.triangles.nodes[t];
    raw.triangles.push_back({tri[0], tri[1], tri[2]});
    raw.triangleLines.push_back(file.binary ? 0 : static_cast<long>(file.triangles.where[t]));
  }
  raw.triangleRegion = file.triangles.physical;
  return raw;
}

std::string formatMsh(const Mesh2& mesh, const std::vector<long>& index, MshOptions options) {
  std::vector<glm::dvec3> nodes;
  nodes.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    nodes.emplace_back(p[0], p[1], p[2]);
  }
  gmsh::MshOut out;
  out.nodes = nodes;
  out.elements.resize(2);
  // The boundary as lines along it, the domain on their left (the
  // direction of the triangle's half-edge), then the triangles.
  gmsh::MshElementsOut& lines = out.elements[0];
  lines.type = 1;
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) {
      lines.nodes.push_back(
          static_cast<std::uint32_t>(index[static_cast<std::size_t>(mesh.to_vertex_handle(h).idx())]));
      lines.nodes.push_back(
          static_cast<std::uint32_t>(index[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())]));
    }
  lines.physical.assign(lines.nodes.size() / 2, 0);
  gmsh::MshElementsOut& tris = out.elements[1];
  tris.type = 2;
  for (auto f : mesh.faces())
    for (auto v : mesh.fv_range(f))
      tris.nodes.push_back(static_cast<std::uint32_t>(index[static_cast<std::size_t>(v.idx())]));
  tris.physical.assign(tris.nodes.size() / 3, 0);
  return gmsh::formatMsh(out, options);
}

} // namespace vdt::mesh_io2_detail
