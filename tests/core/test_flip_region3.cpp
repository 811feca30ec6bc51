// The tets a flip replaced, as flip_region3.h rebuilds them from the tets it
// made, are exactly the tets that were there before it and are gone after:
// checked against the complex itself, flip by flip, through a real Lawson
// repair of jittered meshes (2-3 and 3-2) and on the lattice's planar
// octahedra (4-4); the edge that marks each flip is made or removed by it.
#include "core/tet/delaunay3.h"
#include "core/tet/flip_region3.h"
#include "core/tet/tet_flips.h"
#include "tet_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

namespace vdt {
namespace {

using namespace vdt::testing; // tet_test_util.h

std::set<Tet> sortedSet(std::span<const Tet> tets) {
  std::set<Tet> s;
  for (Tet t : tets) {
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

std::set<Tet> minus(const std::set<Tet>& a, const std::set<Tet>& b) {
  std::set<Tet> d;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(d, d.end()));
  return d;
}

bool hasEdge(const std::set<Tet>& tets, VertexId a, VertexId b) {
  return std::any_of(tets.begin(), tets.end(), [&](const Tet& t) {
    return std::find(t.begin(), t.end(), a) != t.end() && std::find(t.begin(), t.end(), b) != t.end();
  });
}

// Checks one flip that turned the finite tets `before` into the mesh's now.
void expectReplacedAndMark(const TetComplex& mesh, const std::set<Tet>& before, const FaceFlip& flip,
                           const std::vector<TetId>& created) {
  const std::set<Tet> after = tetSet(mesh);
  std::array<Tet, 4> replaced;
  const std::size_t n = tetsReplacedByFlip(mesh, flip, created, replaced);
  EXPECT_EQ(n, flip.kind == FlipKind::F23 ? 2u : flip.kind == FlipKind::F32 ? 3u : 4u);
  EXPECT_EQ(sortedSet(std::span<const Tet>(replaced.data(), n)), minus(before, after));
  std::vector<Tet> made;
  for (TetId c : created)
    made.push_back(mesh.tetVertices(c));
  EXPECT_EQ(sortedSet(made), minus(after, before));
  const FlipMark3 mark = flipMarkEdge(flip);
  EXPECT_EQ(mark.removed, flip.kind == FlipKind::F32);
  // A 3-2 removes its edge; a 2-3 or 4-4 makes one that was not there.
  EXPECT_NE(hasEdge(before, mark.edge[0], mark.edge[1]), hasEdge(after, mark.edge[0], mark.edge[1]));
  EXPECT_EQ(hasEdge(after, mark.edge[0], mark.edge[1]), !mark.removed);
}

TEST(FlipRegion3, RepairFlipsReplaceExactlyTheTetsRebuiltFromTheirNewOnes) {
  std::size_t seen23 = 0, seen32 = 0;
  for (std::uint64_t trial = 0; trial < 3; ++trial) {
    TetComplex mesh = trial == 0 ? delaunay3(randomPoints(250, 7)).mesh : delaunay3(grid(5)).mesh;
    ASSERT_GT(jitter(mesh, trial == 0 ? 0.03 : 0.15, 90 + trial), 0u);
    std::set<Tet> before = tetSet(mesh);
    std::size_t heard = 0;
    const Repair3Stats s = lawsonRepair3(mesh, {}, nullptr, {}, [&](const FaceFlip& f, const auto& created) {
      ++heard;
      seen23 += f.kind == FlipKind::F23 ? 1 : 0;
      seen32 += f.kind == FlipKind::F32 ? 1 : 0;
      expectReplacedAndMark(mesh, before, f, created);
      before = tetSet(mesh);
    });
    EXPECT_EQ(heard, s.flips23 + s.flips32 + s.flips44);
  }
  EXPECT_GT(seen23, 0u);
  EXPECT_GT(seen32, 0u);
}

TEST(FlipRegion3, LatticeFlip44ReplacesTheFourTetsAroundItsEdge) {
  TetComplex mesh = delaunay3(grid(4)).mesh;
  // One 4-4 from tet t, by any of its edges and either other corner as c;
  // false when none is possible.
  auto flipOne = [&](TetId t) {
    const Tet tv = mesh.tetVertices(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        for (int k = 0; k < 4; ++k) {
          if (k == i || k == j)
            continue;
          const std::set<Tet> before = tetSet(mesh);
          std::vector<TetId> created;
          if (!flip44(mesh, t, tv[i], tv[j], tv[k], &created))
            continue;
          // The new edge: c and the vertex every new tet shares with it.
          FaceFlip f{FlipKind::F44, {tv[k], kNoVertex}, {tv[i], tv[j]}};
          for (VertexId w : mesh.tetVertices(created[0]))
            if (w != tv[k] &&
                std::all_of(created.begin(), created.end(), [&](TetId c) { return mesh.indexOf(c, w) >= 0; }))
              f.apexes[1] = w;
          EXPECT_NE(f.apexes[1], kNoVertex);
          if (f.apexes[1] != kNoVertex)
            expectReplacedAndMark(mesh, before, f, created);
          return true; // t's slot has changed hands
        }
    return false;
  };
  int flipped = 0;
  for (TetId t = 0; t < mesh.tetSlots() && flipped < 6; ++t)
    if (mesh.isFinite(t) && flipOne(t))
      ++flipped;
  EXPECT_GT(flipped, 0);
}

} // namespace
} // namespace vdt
