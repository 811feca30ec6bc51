// --polish in 3D (polish3.h): on an optimised mesh it raises the worst tets
// without ever making the dihedral extremes worse, keeps the mesh valid
// (exactly, Delaunay aside), moves no fixed vertex and keeps the volume.
#include "core/tet/validate3.h"
#include "optim/polish/polish3.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer3.h"

#include "scene_mesh_test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

namespace vdt {
namespace {

using vdt_test::sceneMesh3;

TetComplex optimised(const std::string& domain, std::size_t n, std::uint64_t seed, bool asDomain) {
  TetComplex mesh = sceneMesh3(domain, n, seed);
  mesh.setDomain(asDomain);
  Optimizer3 opt(std::move(mesh), {});
  for (int k = 0; k < 100 && !opt.converged(); ++k)
    opt.iterate();
  return opt.mesh();
}

double volume(const TetComplex& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.finiteTets()) {
    const auto& P = mesh.points();
    v += glm::dot(P[t[1]] - P[t[0]], glm::cross(P[t[2]] - P[t[0]], P[t[3]] - P[t[0]])) / 6.0;
  }
  return v;
}

void expectPolished(const TetComplex& before, const TetComplex& after, const PolishReport3& r,
                    const std::string& what) {
  const Quality3 qb = evaluate3(before), qa = evaluate3(after);
  const Validation check =
      validate3(after, {.requireDelaunay = false, .requireConvexHull = !after.isDomain()});
  EXPECT_TRUE(check.ok) << what << ": " << check.firstProblem();
  EXPECT_EQ(qa.inverted, 0u) << what;
  // Never worse, and the worst tets really better.
  EXPECT_GE(qa.dihedralMinDeg, qb.dihedralMinDeg) << what;
  EXPECT_LE(qa.dihedralMaxDeg, qb.dihedralMaxDeg) << what;
  EXPECT_GT(qa.dihedralMinDeg, qb.dihedralMinDeg + 5.0) << what << ": the polish did little";
  EXPECT_LT(r.belowTargetAfter, r.belowTargetBefore / 4) << what;
  EXPECT_DOUBLE_EQ(r.minDihedralAfter, qa.dihedralMinDeg) << what;
  EXPECT_GT(r.flips + r.moves, 0u) << what;
  // The vertex set: fixed vertices stay, the count is the same.
  ASSERT_EQ(after.vertexCount(), before.vertexCount());
  for (VertexId v = 0; v < before.vertexCount(); ++v)
    if (before.isFixed(v)) {
      ASSERT_EQ(after.point(v), before.point(v)) << what << ": fixed vertex " << v << " moved";
    }
  EXPECT_NEAR(volume(after), volume(before), 1e-12 * std::abs(volume(before))) << what;
}

TEST(Polish3, RaisesTheWorstTetsOfAnOptimisedPointCloud) {
  for (std::uint64_t seed : {1u, 2u}) {
    const TetComplex before = optimised("cube-shell", 2000, seed, false);
    TetComplex after = before;
    const PolishReport3 r = polish3(after);
    expectPolished(before, after, r, "cube-shell seed " + std::to_string(seed));
  }
}

TEST(Polish3, OnADomainTheBoundaryFacesStay) {
  // As a domain the hull faces are constraints (ghost-adjacent, never
  // flipped) and their vertices fixed: the boundary surface is the same.
  const TetComplex before = optimised("cube-shell", 2000, 3, true);
  TetComplex after = before;
  const PolishReport3 r = polish3(after);
  expectPolished(before, after, r, "cube-shell as a domain");
  auto hullFaces = [](const TetComplex& m) {
    std::set<std::array<VertexId, 3>> faces;
    for (TetId t = 0; t < m.tetSlots(); ++t)
      if (m.isLive(t) && m.isGhost(t)) {
        std::array<VertexId, 3> f{};
        int k = 0;
        for (VertexId v : m.tetVertices(t))
          if (v != kInfinite)
            f[std::size_t(k++)] = v;
        std::sort(f.begin(), f.end());
        faces.insert(f);
      }
    return faces;
  };
  EXPECT_EQ(hullFaces(after), hullFaces(before));
}

TEST(Polish3, AMeshWithNothingBelowTheTargetIsLeftAlone) {
  TetComplex mesh = optimised("cube-shell", 800, 4, false);
  const auto before = mesh.finiteTets();
  const auto points = mesh.points();
  const PolishReport3 r = polish3(mesh, {.targetDeg = 0.0, .rounds = 10});
  EXPECT_EQ(r.belowTargetBefore, 0u);
  EXPECT_EQ(r.flips + r.moves, 0u);
  EXPECT_EQ(mesh.finiteTets(), before);
  EXPECT_EQ(mesh.points(), points);
}

} // namespace
} // namespace vdt
