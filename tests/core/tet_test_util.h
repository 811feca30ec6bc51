#pragma once
// Point sets, tet sets and complex comparisons shared by the 3D complex
// tests (construction, validation, flips, vertex removal and relocation).
#include "core/exact/predicates.h"
#include "core/tet/tet_complex.h"
#include "core/tet/validate3.h"
#include "validation_test_util.h" // passes

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

namespace vdt::testing {

using Tet = std::array<VertexId, 4>;

// n points uniform in the unit cube.
inline std::vector<glm::dvec3> randomPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<glm::dvec3> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng), u(rng)};
  return p;
}

// The m x m x m integer lattice: as degenerate as inputs get (cospherical
// groups of eight everywhere).
inline std::vector<glm::dvec3> grid(int m) {
  std::vector<glm::dvec3> p;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        p.push_back({i, j, k});
  return p;
}

// The finite tets as sorted vertex quadruples, vertex ids mapped by `id`
// (none: as they are): equal for complexes with the same tets, whatever the
// slots and the vertex order.
inline std::set<Tet> tetSet(const TetComplex& mesh, const std::vector<VertexId>& id = {}) {
  std::set<Tet> s;
  for (Tet t : mesh.finiteTets()) {
    if (!id.empty())
      for (VertexId& w : t)
        w = id[w];
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

// Everything a refused operation must leave alone, as the accessors read it.
struct ComplexState {
  std::vector<glm::dvec3> points;
  std::vector<std::array<VertexId, 4>> tetVertices;
  std::vector<std::array<TetId, 4>> tetNeighbors;
  std::vector<TetId> vertexTet;
  std::vector<bool> onHull, fixed;
  std::size_t live;
  explicit ComplexState(const TetComplex& m) : points(m.points()), live(m.liveTetCount()) {
    for (TetId t = 0; t < m.tetSlots(); ++t) {
      tetVertices.push_back(m.tetVertices(t));
      tetNeighbors.push_back(m.tetNeighbors(t));
    }
    for (VertexId v = 0; v < m.vertexCount(); ++v) {
      vertexTet.push_back(m.vertexTet(v));
      onHull.push_back(m.isOnHull(v));
      fixed.push_back(m.isFixed(v));
    }
  }
  bool operator==(const ComplexState&) const = default;
};

// Whether every tet around v is positively oriented (exactly), with `star`
// as scratch for its tets.
inline bool starPositive(const TetComplex& mesh, VertexId v, std::vector<TetId>& star) {
  mesh.incidentTets(v, star);
  return std::all_of(star.begin(), star.end(), [&](TetId t) {
    const auto& tv = mesh.tetVertices(t);
    const auto& p = mesh.points();
    return predicates::orient3d(p[tv[0]], p[tv[1]], p[tv[2]], p[tv[3]]) > 0;
  });
}

// Moves every interior vertex by up to `step` in each coordinate; a move that
// would make an incident tet non-positive (exact orient3d) is undone, so the
// complex stays valid (maybe no longer Delaunay).
inline std::size_t jitter(TetComplex& mesh, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-step, step);
  std::vector<TetId> star;
  std::size_t moved = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (mesh.isOnHull(v) || mesh.vertexTet(v) == kNoTet)
      continue;
    const glm::dvec3 old = mesh.point(v);
    const double dx = u(rng), dy = u(rng), dz = u(rng); // in this order, whatever the compiler
    mesh.setPoint(v, old + glm::dvec3(dx, dy, dz));
    const bool ok = starPositive(mesh, v, star);
    if (ok)
      ++moved;
    else
      mesh.setPoint(v, old);
  }
  return moved;
}

} // namespace vdt::testing

namespace vdt {

// Writes no operation of TetComplex allows, for the tests that damage a
// complex on purpose to see the checker catch it (TetComplex befriends it).
struct TetComplexDamage {
  static std::array<VertexId, 4>& tetVertices(TetComplex& m, TetId t) { return m.tetVertices_[t]; }
  static std::array<TetId, 4>& tetNeighbors(TetComplex& m, TetId t) { return m.tetNeighbors_[t]; }
  static void setVertexTet(TetComplex& m, VertexId v, TetId t) { m.vertexTet_[v] = t; }
  static void flipOnHull(TetComplex& m, VertexId v) { m.vertexFlags_[v] ^= TetComplex::kOnHull; }
};

} // namespace vdt
