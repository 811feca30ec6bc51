// Legacy ASCII VTK (version 3.0 of the "VTK File Formats" document): the one
// format ParaView, VisIt and meshio all read without plugins, and the one
// with room for per-tet quality arrays.
#include "core/io/mesh_io3_detail.h"
#include "core/io/tet_orientation.h"
#include "core/io/text_write.h"

namespace vdt::mesh_io3_detail {

std::string formatVtk(const TetMesh& mesh, const TetFields* fields) {
  const std::size_t nv = mesh.points.size();
  const std::size_t nt = mesh.tets.size();
  std::size_t fieldCount = fields ? fields->cell.size() : 0;
  std::string out;
  out.reserve(nv * 64 + nt * (40 + 24 * fieldCount) + 512);
  out += "# vtk DataFile Version 3.0\nvdt tetrahedral mesh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ";
  text::appendInteger(out, static_cast<long long>(nv));
  out += " double\n";
  for (const auto& p : mesh.points) {
    for (int k = 0; k < 3; ++k) {
      text::appendNumber(out, p[k]);
      out += k < 2 ? ' ' : '\n';
    }
  }
  out += "CELLS ";
  text::appendInteger(out, static_cast<long long>(nt));
  out += ' ';
  text::appendInteger(out, static_cast<long long>(5 * nt));
  out += '\n';
  for (const auto& t : mesh.tets) {
    // VTK's tetra has p3 on the side (p1-p0)x(p2-p0) points to: positive
    // volume; filters such as Mesh Quality report negative volumes otherwise.
    const std::array<std::uint32_t, 4> v = fileOrder(mesh.points, t);
    out += '4';
    for (std::uint32_t i : v) {
      out += ' ';
      text::appendInteger(out, static_cast<long long>(i));
    }
    out += '\n';
  }
  out += "CELL_TYPES ";
  text::appendInteger(out, static_cast<long long>(nt));
  out += '\n';
  for (std::size_t t = 0; t < nt; ++t)
    out += "10\n"; // VTK_TETRA
  if (fieldCount > 0) {
    out += "CELL_DATA ";
    text::appendInteger(out, static_cast<long long>(nt));
    out += '\n';
    for (const auto& [name, values] : fields->cell) {
      out += "SCALARS " + name + " double 1\nLOOKUP_TABLE default\n";
      for (double v : values) {
        text::appendNumber(out, v);
        out += '\n';
      }
    }
  }
  if (!mesh.boundary.empty()) {
    out += "POINT_DATA ";
    text::appendInteger(out, static_cast<long long>(nv));
    out += "\nSCALARS boundary int 1\nLOOKUP_TABLE default\n";
    for (std::uint8_t b : mesh.boundary)
      out += b ? "1\n" : "0\n";
  }
  return out;
}

} // namespace vdt::mesh_io3_detail
