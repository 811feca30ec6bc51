// OpenMesh 9.0's OFF, OBJ and PLY readers and writers go through Vec3f: every
// coordinate is rounded to float on write *and* on read (even "property double"
// PLY data), whatever precision write_mesh is given. Rounding a Delaunay mesh
// to float can break its Delaunay property or invert thin triangles, and the
// numbers in `vdt eval` would not match the optimiser's. So the three ASCII
// formats are read and written here, exactly, and OpenMesh is only used to
// build the half-edge structure.
#include "core/io/mesh_io2.h"

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/file_extension.h"
#include "core/io/file_orientation.h"
#include "core/io/mesh_io2_detail.h"
#include "core/io/mesh_write.h"
#include "core/io/parallel_text.h"
#include "core/io/text_scan.h"
#include "core/io/text_write.h"
#include "core/tri/constraints2.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace vdt {
namespace mesh_io2_detail {

void addTriangle(RawMesh& raw, const std::vector<long>& face, const std::string& file, long line) {
  if (face.size() != 3)
    text::fail(file, line,
               "a face with " + std::to_string(face.size()) +
                   " vertices; only triangle meshes are supported");
  raw.triangles.push_back({face[0], face[1], face[2]});
  raw.triangleLines.push_back(line);
}

} // namespace mesh_io2_detail

namespace {

using mesh_io2_detail::RawMesh;

enum class Format { Off, Obj, Ply, Gmsh };

constexpr std::pair<std::string_view, Format> kFormats[] = {
    {".off", Format::Off}, {".obj", Format::Obj}, {".ply", Format::Ply}, {".msh", Format::Gmsh}};

std::optional<Format> formatOf(const std::string& path) {
  return formatByExtension<Format>(path, kFormats);
}

// OpenMesh reports a rejected face on omerr and has no way to hand the reason
// back; we name the face ourselves, so its chatter is silenced for the
// duration. Restores the previous state (a caller may have silenced OpenMesh
// already) and drops any half line written meanwhile, which would otherwise
// surface with the next message after re-enabling. Not thread-safe: OpenMesh's
// streams are process-wide.
class QuietOpenMesh {
public:
  QuietOpenMesh() : err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~QuietOpenMesh() {
    omerr().flush();
    omlog().flush();
    omout().flush();
    if (err_)
      omerr().enable();
    if (log_)
      omlog().enable();
    if (out_)
      omout().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

private:
  bool err_, log_, out_;
};

// Whether the file's triangles are clockwise, decided by its first triangle
// that is not degenerate (exact orient2d); every other one that is not
// degenerate must agree. Degenerate ones do not count (they are reversed
// with the others, whose edges they share).
bool clockwise(const RawMesh& raw, const std::string& file) {
  auto at = [&](long v) {
    const auto& p = raw.points[static_cast<std::size_t>(v)];
    return glm::dvec2(p[0], p[1]);
  };
  auto where = [&](std::size_t t) {
    const long line = raw.triangleLines[t];
    return line > 0 ? file + ":" + std::to_string(line) : file;
  };
  const int sign = fileOrientation(
      raw.triangles.size(),
      [&](std::size_t t) {
        const auto& tri = raw.triangles[t];
        return predicates::orient2d(at(tri[0]), at(tri[1]), at(tri[2]));
      },
      where, "triangle", "triangles", 0,
      [](int s) { return std::string("is ") + (s > 0 ? "counter-clockwise" : "clockwise"); });
  return sign < 0;
}

Mesh2 buildMesh(const RawMesh& raw, const std::string& file) {
  const long nv = static_cast<long>(raw.points.size());
  for (long i = 0; i < nv; ++i) {
    const auto& p = raw.points[static_cast<std::size_t>(i)];
    const long line = raw.pointLines[static_cast<std::size_t>(i)];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      text::fail(file, line, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    if (p[2] != 0.0)
      text::fail(file, line,
                 "vertex " + std::to_string(i) + " has z != 0; 3D meshes are not supported by readMesh2");
  }
  if (raw.triangles.empty())
    text::fail(file, 0, "the mesh has no triangles");

  Mesh2 mesh;
  mesh.reserve(raw.points.size(), raw.points.size() * 3, raw.triangles.size());
  std::vector<Mesh2::VertexHandle> handles;
  handles.reserve(raw.points.size());
  for (const auto& p : raw.points)
    handles.push_back(mesh.add_vertex(p));

  // Indices and repeats first, so that the orientation test below only sees
  // real triangles.
  for (std::size_t t = 0; t < raw.triangles.size(); ++t) {
    const auto& tri = raw.triangles[t];
    const long line = raw.triangleLines[t];
    const std::string which = "triangle " + std::to_string(t);
    for (long v : tri)
      if (v < 0 || v >= nv)
        text::fail(file, line,
                   which + " refers to vertex " + std::to_string(v) + " but the vertices are 0.." +
                       std::to_string(nv - 1) + " (counted from 0)");
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      text::fail(file, line, which + " uses the same vertex twice");
  }
  const bool reverse = clockwise(raw, file);

  QuietOpenMesh quiet;
  for (std::size_t t = 0; t < raw.triangles.size(); ++t) {
    auto tri = raw.triangles[t];
    if (reverse)
      std::swap(tri[1], tri[2]);
    auto h = [&](long v) { return handles[static_cast<std::size_t>(v)]; };
    if (!mesh.add_face(h(tri[0]), h(tri[1]), h(tri[2])).is_valid())
      text::fail(file, raw.triangleLines[t],
                 "triangle " + std::to_string(t) + " (" + std::to_string(raw.triangles[t][0]) + ", " +
                     std::to_string(raw.triangles[t][1]) + ", " + std::to_string(raw.triangles[t][2]) +
                     ") makes the mesh non-manifold: an edge would get a third triangle, or the triangle's "
                     "orientation disagrees with its neighbours'");
  }
  // The interfaces between regions are constraints (constraints2.h): faces
  // were added in triangle order, so face k is triangle k.
  if (raw.triangleRegion.size() == raw.triangles.size())
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e))
        continue;
      const auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0)),
                 f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
      if (raw.triangleRegion[static_cast<std::size_t>(f0.idx())] !=
          raw.triangleRegion[static_cast<std::size_t>(f1.idx())])
        setConstrained(mesh, e);
    }
  return mesh;
}

} // namespace

bool isMesh2Path(const std::string& path) {
  return formatOf(path).has_value();
}

Mesh2 readMesh2(const std::string& path) {
  const Format format = readFormatOf<Format>(
      path, "unknown mesh file extension (accepted for 2D meshes: .off, .obj, .ply, .msh)", kFormats);
  if (format == Format::Gmsh)
    return buildMesh(mesh_io2_detail::parseMsh(path), path);
  const std::string data = text::readWholeFile(path);
  switch (format) {
  case Format::Off:
    return buildMesh(mesh_io2_detail::parseOff(data, path), path);
  case Format::Obj:
    return buildMesh(mesh_io2_detail::parseObj(data, path), path);
  case Format::Ply:
    return buildMesh(mesh_io2_detail::parsePly(data, path), path);
  case Format::Gmsh:
    break;
  }
  throw InputError(path + ": unknown mesh format");
}

void writeMesh2(const std::string& path, const Mesh2& mesh, MshOptions msh) {
  const Format format = writeFormatOf<Format>(path, "mesh", kFormats);

  // Deleted elements awaiting garbage_collection() are skipped and the rest
  // renumbered, so the file never refers to a vertex it does not contain.
  std::vector<long> index(mesh.n_vertices(), -1);
  long nv = 0;
  for (auto v : mesh.vertices())
    index[static_cast<std::size_t>(v.idx())] = nv++;
  long nf = 0;
  for ([[maybe_unused]] auto f : mesh.faces())
    ++nf;
  if (format == Format::Gmsh) {
    for (auto v : mesh.vertices())
      requireFiniteVertex(path, static_cast<std::size_t>(v.idx()), mesh.point(v));
    writeTextAtomically(path, mesh_io2_detail::formatMsh(mesh, index, msh));
    return;
  }

  std::string out;
  out.reserve(static_cast<std::size_t>(nv) * 60 + static_cast<std::size_t>(nf) * 24 + 256);
  const bool obj = format == Format::Obj;
  switch (format) {
  case Format::Off:
    out += "OFF\n";
    text::appendInteger(out, nv);
    out += ' ';
    text::appendInteger(out, nf);
    out += " 0\n";
    break;
  case Format::Obj:
    out += "# 2D triangle mesh written by vdt: ";
    text::appendInteger(out, nv);
    out += " vertices, ";
    text::appendInteger(out, nf);
    out += " triangles\n";
    break;
  case Format::Gmsh:
    break;
  case Format::Ply:
    out += "ply\nformat ascii 1.0\ncomment written by vdt\nelement vertex ";
    text::appendInteger(out, nv);
    out += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
    text::appendInteger(out, nf);
    out += "\nproperty list uchar int vertex_indices\nend_header\n";
    break;
  }
  // The vertices and faces the file holds, in order (deleted ones skipped).
  std::vector<Mesh2::VertexHandle> vertices;
  vertices.reserve(static_cast<std::size_t>(nv));
  for (auto v : mesh.vertices()) {
    requireFiniteVertex(path, static_cast<std::size_t>(v.idx()), mesh.point(v));
    vertices.push_back(v);
  }
  std::vector<Mesh2::FaceHandle> faces;
  faces.reserve(static_cast<std::size_t>(nf));
  for (auto f : mesh.faces())
    faces.push_back(f);
  text::appendInParallel(out, vertices.size(), 60, [&](std::string& s, std::size_t i) {
    const auto& p = mesh.point(vertices[i]);
    if (obj)
      s += "v ";
    for (std::size_t k = 0; k < 3; ++k) {
      text::appendNumber(s, p[k]);
      s += k < 2 ? ' ' : '\n';
    }
  });
  // A triangle's corners as fv_range gives them (from its half-edge's end,
  // along next), without the circulator's bookkeeping: half of writing a
  // large mesh went into it.
  const bool renumbered = nv != static_cast<long>(mesh.n_vertices()); // else index[v] is v
  text::appendInParallel(out, faces.size(), 24, [&](std::string& s, std::size_t i) {
    s += obj ? "f" : "3";
    Mesh2::HalfedgeHandle h = mesh.halfedge_handle(faces[i]);
    for (int k = 0; k < 3; ++k, h = mesh.next_halfedge_handle(h)) {
      const int v = mesh.to_vertex_handle(h).idx();
      s += ' ';
      text::appendInteger(s, (renumbered ? index[static_cast<std::size_t>(v)] : v) + (obj ? 1 : 0));
    }
    s += '\n';
  });
  writeTextAtomically(path, out);
}

} // namespace vdt
