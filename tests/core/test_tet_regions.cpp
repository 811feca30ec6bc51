// Regions of a tetrahedral complex (Gmsh physical volumes, Medit
// references): the interface between two regions is a constraint like the
// boundary. Its vertices are fixed, no flip removes one of its faces,
// Lawson repair does not count it as illegal, and flips keep every tet's
// region, so each region keeps its volume.
#include "../optim/kuhn_grid_test_util.h"
#include "core/base/validation.h"
#include "core/tet/tet_complex.h"
#include "core/tet/tet_flips.h"
#include "core/tet/tet_numbering.h"
#include "core/tet/validate3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace vdt {
namespace {

constexpr int kN = 4;

// A jittered Kuhn grid of kN³ cubes (not Delaunay: the jitter leaves faces
// to flip), region 1 for the cubes with x < 2, region 2 for the others.
TetComplex twoRegionGrid(bool withRegions = true) {
  std::vector<glm::dvec3> p = testing::kuhnGridPoints(kN);
  testing::jitterInterior(p, kN, 0.2, 7);
  const auto tets = testing::kuhnGridTets(kN);
  std::vector<std::int32_t> region(tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    region[t] = (t / 6) / (kN * kN) < 2 ? 1 : 2; // cube (i kN + j) kN + k
  return TetComplex::fromTets(std::move(p), tets, withRegions ? region : std::vector<std::int32_t>{});
}

bool hasFace(const TetComplex& m, const std::array<VertexId, 3>& f) {
  for (TetId t = 0; t < m.tetSlots(); ++t)
    for (int i = 0; m.isFinite(t) && i < 4; ++i) {
      std::array<VertexId, 3> g;
      for (int k = 0; k < 3; ++k)
        g[static_cast<std::size_t>(k)] = m.tetVertices(t)[static_cast<std::size_t>(kFaceVertex[i][k])];
      std::sort(g.begin(), g.end());
      if (g == f)
        return true;
    }
  return false;
}

using Face = std::array<VertexId, 3>;

std::set<Face> interfaceFaces(const TetComplex& m) {
  std::set<Face> out;
  for (TetId t = 0; t < m.tetSlots(); ++t)
    for (int i = 0; m.isFinite(t) && i < 4; ++i)
      if (m.isFinite(m.tetNeighbors(t)[i]) && m.isInterface(t, i)) {
        Face f;
        for (int k = 0; k < 3; ++k)
          f[static_cast<std::size_t>(k)] = m.tetVertices(t)[static_cast<std::size_t>(kFaceVertex[i][k])];
        std::sort(f.begin(), f.end());
        out.insert(f);
      }
  return out;
}

std::map<std::int32_t, double> regionVolumes(const TetComplex& m) {
  std::map<std::int32_t, double> v;
  const auto& p = m.points();
  for (TetId t = 0; t < m.tetSlots(); ++t)
    if (m.isFinite(t)) {
      const auto& x = m.tetVertices(t);
      const glm::dvec3 a = p[x[0]] - p[x[3]], b = p[x[1]] - p[x[3]], c = p[x[2]] - p[x[3]];
      v[m.region(t)] +=
          (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x)) /
          6.0;
    }
  return v;
}

TEST(TetRegions, TheInterfaceVerticesAreFixedAndItsFacesCannotBeFlipped) {
  TetComplex m = twoRegionGrid();
  ASSERT_TRUE(m.hasRegions());
  const std::set<Face> interface = interfaceFaces(m);
  EXPECT_EQ(interface.size(), std::size_t(2 * kN * kN)); // the plane x = 2, two triangles a square
  for (const Face& f : interface)
    for (VertexId v : f)
      EXPECT_TRUE(m.isFixed(v)) << v;
  for (TetId t = 0; t < m.tetSlots(); ++t)
    for (int i = 0; m.isFinite(t) && i < 4; ++i)
      if (m.isFinite(m.tetNeighbors(t)[i]) && m.isInterface(t, i)) {
        EXPECT_TRUE(isLocallyDelaunay(m, t, i)) << "an interface is a constraint";
        EXPECT_FALSE(flip23(m, t, i));
      }
}

TEST(TetRegions, LawsonRepairKeepsTheInterfaceAndEachRegionsVolume) {
  TetComplex m = twoRegionGrid();
  m.setDomain(true);
  const std::set<Face> interface = interfaceFaces(m);
  const std::map<std::int32_t, double> before = regionVolumes(m);
  const Repair3Stats r = lawsonRepair3(m);
  EXPECT_GT(r.flips23 + r.flips32 + r.flips44, 0u) << "the jitter leaves faces to flip";
  EXPECT_EQ(interfaceFaces(m), interface);
  // Without the regions the same repair flips some of those faces away: the
  // constraint is what kept them.
  TetComplex free = twoRegionGrid(false);
  lawsonRepair3(free);
  std::size_t gone = 0;
  for (const Face& f : interface)
    gone += hasFace(free, f) ? 0 : 1;
  EXPECT_GT(gone, 0u);
  const std::map<std::int32_t, double> after = regionVolumes(m);
  ASSERT_EQ(after.size(), 2u);
  for (const auto& [tag, volume] : before)
    EXPECT_NEAR(after.at(tag), volume, 1e-12 * volume) << "region " << tag;
  const Validation v = validate3(m, {.requireDelaunay = true, .requireConvexHull = false});
  EXPECT_EQ(v.notDelaunay, r.stuckFaces) << v.firstProblem();
  EXPECT_EQ(v.notPositive, 0u);
  // The plain mesh carries the regions, one per finite tet.
  const TetMesh plain = m.toTetMesh();
  ASSERT_EQ(plain.region.size(), plain.tets.size());
  EXPECT_EQ(std::count(plain.region.begin(), plain.region.end(), 1) +
                std::count(plain.region.begin(), plain.region.end(), 2),
            static_cast<long>(plain.tets.size()));
}

} // namespace
} // namespace vdt
