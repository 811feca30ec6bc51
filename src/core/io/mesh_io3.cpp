#include "core/io/mesh_io3.h"

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/io/file_extension.h"
#include "core/io/gmsh_msh.h"
#include "core/io/mesh_io3_detail.h"
#include "core/io/mesh_write.h"
#include "core/io/tet_file_checks.h"
#include "core/io/tet_orientation.h"
#include "core/tet/tet_numbering.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace vdt {
namespace mesh_io3_detail {

std::vector<std::array<std::uint32_t, 3>> boundaryFaces(const TetMesh& mesh) {
  // Face i of a tet is the one opposite vertex i; kFaceVertex's orders make
  // all four faces of a positively oriented tet (orient3d > 0)
  // counter-clockwise from outside.
  constexpr const auto& kFace = kFaceVertex;
  // Faces are bucketed by their smallest vertex (a counting sort), and each
  // bucket, a few dozen faces, is sorted on the other two: a face used once is
  // a run of length one. Deterministic, and about ten times faster than one
  // sort of all 4 * #tets faces.
  struct Entry {
    std::uint32_t b, c; // the two larger vertex ids
    std::size_t id;     // 4 * tet + face
  };
  const std::size_t nv = mesh.points.size();
  std::vector<std::size_t> start(nv + 2, 0);
  auto sortedFace = [&](std::size_t t, int f) {
    const auto& tet = mesh.tets[t];
    std::array<std::uint32_t, 3> key{tet[static_cast<std::size_t>(kFace[f][0])],
                                     tet[static_cast<std::size_t>(kFace[f][1])],
                                     tet[static_cast<std::size_t>(kFace[f][2])]};
    std::sort(key.begin(), key.end());
    return key;
  };
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f)
      ++start[sortedFace(t, f)[0] + 2];
  for (std::size_t v = 2; v < start.size(); ++v)
    start[v] += start[v - 1];
  std::vector<Entry> entries(mesh.tets.size() * 4);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      const auto key = sortedFace(t, f);
      entries[start[key[0] + 1]++] = {key[1], key[2], 4 * t + static_cast<std::size_t>(f)};
    }
  std::vector<std::size_t> single;
  for (std::size_t v = 0; v < nv; ++v) {
    const auto first = entries.begin() + static_cast<std::ptrdiff_t>(start[v]);
    const auto last = entries.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    std::sort(first, last, [](const Entry& x, const Entry& y) {
      return x.b != y.b ? x.b < y.b : x.c != y.c ? x.c < y.c : x.id < y.id;
    });
    for (auto i = first; i != last;) {
      auto j = i + 1;
      while (j != last && j->b == i->b && j->c == i->c)
        ++j;
      if (j == i + 1)
        single.push_back(i->id);
      i = j;
    }
  }
  std::sort(single.begin(), single.end()); // back to tet order

  std::vector<std::array<std::uint32_t, 3>> faces;
  faces.reserve(single.size());
  for (std::size_t e : single) {
    const auto& tet = mesh.tets[e / 4];
    const auto f = static_cast<int>(e % 4);
    std::array<std::uint32_t, 3> face{tet[static_cast<std::size_t>(kFace[f][0])],
                                      tet[static_cast<std::size_t>(kFace[f][1])],
                                      tet[static_cast<std::size_t>(kFace[f][2])]};
    const auto& apex = mesh.points[tet[static_cast<std::size_t>(f)]];
    // A negatively oriented tet: its faces come out clockwise, so reverse.
    if (predicates::orient3d(mesh.points[face[0]], mesh.points[face[1]], mesh.points[face[2]], apex) < 0)
      std::swap(face[1], face[2]);
    faces.push_back(face);
  }
  return faces;
}

} // namespace mesh_io3_detail

namespace {

enum class Format { Medit, Tetgen, Vtk, Gmsh };

constexpr std::pair<std::string_view, Format> kFormats[] = {
    {".mesh", Format::Medit}, {".ele", Format::Tetgen}, {".vtk", Format::Vtk}, {".msh", Format::Gmsh}};

std::optional<Format> formatOf(const std::string& path) {
  return formatByExtension<Format>(path, kFormats);
}

// Everything a formatter relies on, checked before any file is created, so a
// bad mesh never costs an existing file.
void checkWritable(const std::string& path, const TetMesh& mesh, const TetFields* fields) {
  const std::string prefix = "cannot write " + path + ": ";
  const std::size_t nv = mesh.points.size();
  for (std::size_t i = 0; i < nv; ++i)
    requireFiniteVertex(path, i, mesh.points[i]);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (std::uint32_t v : mesh.tets[t])
      if (v >= nv)
        throw InputError(prefix + "tet " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                         " but the mesh has " + std::to_string(nv) + " vertices");
  if (!mesh.region.empty() && mesh.region.size() != mesh.tets.size())
    throw InputError(prefix + "the region tags are for " + std::to_string(mesh.region.size()) +
                     " tets but the mesh has " + std::to_string(mesh.tets.size()));
  if (mesh.faceTag.size() != mesh.faces.size())
    throw InputError(prefix + "there are " + std::to_string(mesh.faceTag.size()) + " face tags for " +
                     std::to_string(mesh.faces.size()) + " faces");
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t v : mesh.faces[f])
      if (v >= nv)
        throw InputError(prefix + "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                         " but the mesh has " + std::to_string(nv) + " vertices");
  if (!mesh.boundary.empty() && mesh.boundary.size() != nv)
    throw InputError(prefix + "the boundary flags are for " + std::to_string(mesh.boundary.size()) +
                     " vertices but the mesh has " + std::to_string(nv));
  if (!fields)
    return;
  for (const auto& [name, values] : fields->cell) {
    const bool badName = name.empty() || std::any_of(name.begin(), name.end(), [](char c) {
                           return static_cast<unsigned char>(c) <= 0x20 || c == 0x7f;
                         });
    if (badName)
      throw InputError(prefix + "the cell field name '" + name +
                       "' must be non-empty, without blanks or control characters");
    if (values.size() != mesh.tets.size())
      throw InputError(prefix + "the cell field '" + name + "' has " + std::to_string(values.size()) +
                       " values but the mesh has " + std::to_string(mesh.tets.size()) + " tets");
    for (std::size_t t = 0; t < values.size(); ++t)
      if (!std::isfinite(values[t]))
        throw InputError(prefix + "the cell field '" + name + "' is not a finite number at tet " +
                         std::to_string(t));
  }
}

} // namespace

bool isMesh3Path(const std::string& path) {
  return formatOf(path).has_value();
}

bool isMesh3File(const std::string& path) {
  const std::optional<Format> format = formatOf(path);
  if (format != Format::Gmsh)
    return format.has_value();
  try {
    const gmsh::MshFile file = gmsh::readMsh(path);
    return file.tets.size() > 0 || file.triangles.size() == 0;
  } catch (const InputError&) {
    return true;
  }
}

TetMesh readMesh3(const std::string& path) {
  const Format format = readFormatOf<Format>(
      path, "unknown tetrahedral mesh file extension (accepted: .mesh, .ele, .msh)", kFormats);
  mesh_io3_detail::TetFile file;
  switch (format) {
  case Format::Medit:
    file = mesh_io3_detail::readMedit(path);
    break;
  case Format::Tetgen:
    file = mesh_io3_detail::readTetgen(path);
    break;
  case Format::Vtk:
    throw InputError(path + ": .vtk files are written, not read; give a .mesh, .ele or .msh file");
  case Format::Gmsh:
    file = mesh_io3_detail::readGmsh(path);
    break;
  }
  const TetLocator where =
      file.where ? file.where
                 : TetLocator([&](std::size_t t) { return path + ":" + std::to_string(file.tetLine[t]); });
  orientFromFile(file.mesh, where);
  checkTetComplex(file.mesh, where);
  return std::move(file.mesh);
}

void writeMesh3(const std::string& path, const TetMesh& mesh, const TetFields* fields, MshOptions msh) {
  const Format format = writeFormatOf<Format>(path, "tetrahedral mesh", kFormats);
  checkWritable(path, mesh, fields);
  switch (format) {
  case Format::Medit:
    writeTextAtomically(path, mesh_io3_detail::formatMedit(mesh));
    return;
  case Format::Tetgen:
    mesh_io3_detail::writeTetgen(path, mesh);
    return;
  case Format::Vtk:
    writeTextAtomically(path, mesh_io3_detail::formatVtk(mesh, fields));
    return;
  case Format::Gmsh:
    mesh_io3_detail::writeGmsh(path, mesh, msh);
    return;
  }
}

} // namespace vdt
