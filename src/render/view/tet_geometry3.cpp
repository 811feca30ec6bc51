#include "render/view/tet_geometry3.h"

#include "core/tet/tet_numbering.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vdt::render {
namespace {

struct FaceKey {
  std::array<std::uint32_t, 3> v; // sorted vertex ids
  std::uint32_t slot;             // tet * 4 + face
};

double valueOf(std::span<const double> values, std::size_t t) {
  return t < values.size() ? values[t] : std::numeric_limits<double>::quiet_NaN();
}

glm::dvec3 centroid(const TetMesh& mesh, const std::array<std::uint32_t, 4>& tet) {
  return 0.25 * (mesh.points[tet[0]] + mesh.points[tet[1]] + mesh.points[tet[2]] + mesh.points[tet[3]]);
}

} // namespace

void checkTetIndices(const TetMesh& mesh) {
  const std::size_t n = mesh.points.size();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (std::uint32_t v : mesh.tets[t])
      if (v >= n)
        throw std::invalid_argument("tet " + std::to_string(t) + " names vertex " + std::to_string(v) +
                                    " of " + std::to_string(n));
}

double sliceOffset(const SlicePlane& slice, const Box3& bounds) {
  if (bounds.empty())
    return 0.0;
  // The box's lowest and highest values of dot(normal, x) are at the corners
  // that the normal's signs pick.
  double lo = 0.0, hi = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double n = slice.normal[a];
    lo += n * (n >= 0.0 ? bounds.lo[a] : bounds.hi[a]);
    hi += n * (n >= 0.0 ? bounds.hi[a] : bounds.lo[a]);
  }
  return lo + slice.position * (hi - lo);
}

TetNeighbours tetNeighbours(const TetMesh& mesh) {
  checkTetIndices(mesh);
  if (mesh.tets.size() > std::numeric_limits<std::int32_t>::max() / 4)
    throw std::invalid_argument("too many tets to draw: " + std::to_string(mesh.tets.size()));
  // Faces bucketed by their smallest vertex (a counting sort, linear), then
  // sorted within each bucket, which holds a few dozen: several times faster
  // than sorting all 4T faces at 10^5 tets.
  const std::size_t n = mesh.points.size();
  auto sortedFace = [&](std::size_t t, int f) {
    std::array<std::uint32_t, 3> v{};
    for (int j = 0; j < 3; ++j)
      v[static_cast<std::size_t>(j)] = mesh.tets[t][static_cast<std::size_t>(kFaceVertexReversed[f][j])];
    std::sort(v.begin(), v.end());
    return v;
  };
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f)
      ++start[sortedFace(t, f)[0] + 1];
  for (std::size_t v = 0; v < n; ++v)
    start[v + 1] += start[v];
  std::vector<FaceKey> faces(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      const auto v = sortedFace(t, f);
      faces[fill[v[0]]++] = {v, static_cast<std::uint32_t>(t * 4 + static_cast<std::size_t>(f))};
    }
  TetNeighbours result(mesh.tets.size(), {-1, -1, -1, -1});
  // Buckets are independent and each (tet, face) entry is written once: in
  // parallel, the matching of 4·10^5 faces takes a fraction of the time.
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
    const auto first = faces.begin() + start[v], last = faces.begin() + start[v + 1];
    std::sort(first, last, [](const FaceKey& a, const FaceKey& b) {
      return a.v[1] != b.v[1] ? a.v[1] < b.v[1] : a.v[2] != b.v[2] ? a.v[2] < b.v[2] : a.slot < b.slot;
    });
    for (auto i = first; i != last;) {
      auto j = i + 1;
      while (j != last && j->v == i->v)
        ++j;
      if (j - i == 2) { // a face of two tets; more is a broken mesh: left open
        const std::uint32_t a = i->slot, b = (i + 1)->slot;
        result[a / 4][a % 4] = static_cast<std::int32_t>(b / 4);
        result[b / 4][b % 4] = static_cast<std::int32_t>(a / 4);
      }
      i = j;
    }
  });
  return result;
}

std::vector<std::uint8_t> visibleTets(const TetMesh& mesh, std::span<const double> values,
                                      const TetGeometryOptions& options, const Box3& bounds) {
  std::vector<std::uint8_t> visible(mesh.tets.size(), 1);
  const double offset = sliceOffset(options.slice, bounds);
  const bool slicing = options.slice.enabled && glm::length(options.slice.normal) > 0.0;
  // Centroids exactly on the plane are kept, so the default plane through a
  // lattice's middle keeps a whole layer rather than half of it by rounding.
  const double tolerance = 1e-12 * (glm::length(bounds.size()) + 1.0) * glm::length(options.slice.normal);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    bool keep = true;
    if (slicing)
      keep = glm::dot(options.slice.normal, centroid(mesh, mesh.tets[t])) <= offset + tolerance;
    if (keep && options.filter.enabled) {
      const double v = valueOf(values, t);
      keep = !std::isfinite(v) ||
             (options.filter.showBelow ? v < options.filter.threshold : v > options.filter.threshold);
    }
    visible[t] = keep ? 1 : 0;
  }
  return visible;
}

TetGeometry3 buildTetGeometry(const TetMesh& mesh, std::span<const double> values,
                              const TetNeighbours& neighbours, const TetGeometryOptions& options,
                              const Box3& bounds) {
  if (neighbours.size() != mesh.tets.size())
    throw std::invalid_argument("buildTetGeometry: neighbours of " + std::to_string(neighbours.size()) +
                                " tets for a mesh of " + std::to_string(mesh.tets.size()));
  checkTetIndices(mesh);
  TetGeometry3 out;
  out.origin = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
  const std::vector<std::uint8_t> visible = visibleTets(mesh, values, options, bounds);
  const double shrink = std::clamp(std::isfinite(options.shrink) ? options.shrink : 1.0, 0.0, 1.0);
  const bool allFaces = shrink < 1.0;

  // Which faces each tet draws, then where its vertices go (a prefix sum),
  // then the vertices themselves in parallel: the same order as a serial
  // loop, so the picture does not depend on the thread count.
  auto drawsFace = [&](std::size_t t, int f) {
    const std::int32_t n = neighbours[t][static_cast<std::size_t>(f)];
    return allFaces || n < 0 || !visible[static_cast<std::size_t>(n)];
  };
  std::vector<std::size_t> firstVertex(mesh.tets.size() + 1, 0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    std::size_t faces = 0;
    if (visible[t]) {
      ++out.visibleTetCount;
      for (int f = 0; f < 4; ++f)
        faces += drawsFace(t, f) ? 1 : 0;
    }
    firstVertex[t + 1] = firstVertex[t] + 3 * faces;
  }
  out.vertices.resize(firstVertex.back());

  tbb::parallel_for(std::size_t{0}, mesh.tets.size(), [&](std::size_t t) {
    if (!visible[t])
      return;
    const auto& tet = mesh.tets[t];
    const glm::dvec3 c = centroid(mesh, tet);
    glm::dvec3 p[4];
    for (std::size_t i = 0; i < 4; ++i)
      p[i] = c + shrink * (mesh.points[tet[i]] - c);
    const double v = valueOf(values, t);
    const float value = std::isfinite(v) ? static_cast<float>(v) : kNoValue;
    std::size_t k = firstVertex[t];
    for (int f = 0; f < 4; ++f) {
      if (!drawsFace(t, f))
        continue;
      const glm::dvec3& a = p[kFaceVertexReversed[f][0]];
      const glm::dvec3* b = &p[kFaceVertexReversed[f][1]];
      const glm::dvec3* d = &p[kFaceVertexReversed[f][2]];
      glm::dvec3 normal = glm::cross(*b - a, *d - a);
      const double length = glm::length(normal);
      // Out of the tet and counter-clockwise seen from outside, whatever the
      // tet's orientation (inverted tets are drawn too).
      if (glm::dot(normal, a - p[f]) < 0.0) {
        normal = -normal;
        std::swap(b, d);
      }
      // A flat face has no direction; any unit vector keeps the shader's
      // normalize() finite (the face covers no pixels anyway).
      normal = length > 0.0 && std::isfinite(length) ? normal / length : glm::dvec3(0.0, 0.0, 1.0);
      for (const glm::dvec3* q : {&a, b, d}) {
        const glm::dvec3 r = *q - out.origin;
        out.vertices[k++] = {
            {static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.z)},
            {static_cast<float>(normal.x), static_cast<float>(normal.y), static_cast<float>(normal.z)},
            value};
      }
    }
  });
  return out;
}

} // namespace vdt::render
