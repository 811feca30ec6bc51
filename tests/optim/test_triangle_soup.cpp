// TriangleSoup's own Delaunay scan and its update after flips (the 2D fast
// repair, optimizer2.cpp): the scan lists exactly the edges the mesh's scan
// (flips2.h) lists, constrained edges and hull edges never, and the soup
// updated around the flips equals one built again from the mesh.
#include "core/exact/predicates.h"
#include "core/tri/cdt2.h"
#include "core/tri/constraints2.h"
#include "core/tri/delaunay2.h"
#include "core/tri/flips2.h"
#include "optim/energy/triangle_soup.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace vdt {
namespace {

// Moves the free vertices by up to `amount` each, keeping every triangle
// positive, in the soup and in the mesh alike.
void jiggle(Mesh2& mesh, TriangleSoup& soup, double amount, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (auto v : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(v.idx());
    if (soup.fixed[i])
      continue;
    const glm::dvec2 old = soup.pos[i];
    soup.pos[i] = old + glm::dvec2(u(rng), u(rng));
    bool positive = true;
    for (auto f : mesh.vf_range(v)) {
      const auto& t = soup.tris[static_cast<std::size_t>(f.idx())];
      positive = positive && predicates::orient2d(soup.pos[t[0]], soup.pos[t[1]], soup.pos[t[2]]) > 0;
    }
    if (!positive)
      soup.pos[i] = old;
    mesh.set_point(v, {soup.pos[i].x, soup.pos[i].y, 0.0});
  }
}

void expectSameConnectivity(const TriangleSoup& a, const TriangleSoup& b) {
  EXPECT_EQ(a.tris, b.tris);
  EXPECT_EQ(a.apexAcross, b.apexAcross);
  EXPECT_EQ(a.scanSides, b.scanSides);
  EXPECT_EQ(a.incStart, b.incStart);
  EXPECT_EQ(a.incCorner, b.incCorner);
}

// Rounds of moves, scan and repair. Large moves make many flips (the
// update rebuilds everything), small ones few (it patches the soup around
// them): both must give the soup built again from the mesh.
void checkScanAndUpdate(Mesh2& mesh, std::uint64_t seed) {
  TriangleSoup soup = TriangleSoup::fromMesh(mesh);
  std::size_t illegalSeen = 0, fewFlipRounds = 0, manyFlipRounds = 0;
  int round = 0;
  for (double amount : {0.02, 0.0005, 0.002, 0.0001, 0.01, 0.00003}) {
    jiggle(mesh, soup, amount, seed + static_cast<std::uint64_t>(round));
    const std::vector<Mesh2::EdgeHandle> fromSoup = illegalEdges(soup, mesh);
    EXPECT_EQ(fromSoup, illegalEdges(mesh)) << "round " << round;
    illegalSeen += fromSoup.size();
    for (auto e : fromSoup)
      EXPECT_FALSE(mesh.is_boundary(e) || isConstrained(mesh, e));
    const Repair2Stats flips = lawsonRepair2(mesh, fromSoup);
    if (flips.flips > 0)
      ++(200 * flips.flips > soup.tris.size() ? manyFlipRounds : fewFlipRounds);
    const std::uint64_t stamp = soup.connectivityStamp;
    soup.updateAfterFlips(mesh, flips.flippedEdges);
    EXPECT_NE(soup.connectivityStamp, stamp);
    TriangleSoup fresh = TriangleSoup::fromMesh(mesh);
    expectSameConnectivity(soup, fresh);
    EXPECT_TRUE(illegalEdges(soup, mesh).empty()) << "round " << round;
    ++round;
  }
  EXPECT_GT(illegalSeen, 0u); // the moves made the repair work
  EXPECT_GT(fewFlipRounds, 0u);
  EXPECT_GT(manyFlipRounds, 0u);
}

TEST(TriangleSoup, ScanAndUpdateAfterFlipsMatchTheMesh) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<glm::dvec2> pts(3000);
  for (auto& p : pts)
    p = {u(rng), u(rng)};
  Mesh2 mesh = delaunay2(pts).mesh;
  checkScanAndUpdate(mesh, 7);
}

// A domain with a hole and an interior segment: constrained edges are
// never listed (the mesh's scan leaves them out too).
TEST(TriangleSoup, ScanLeavesConstrainedEdgesOut) {
  Pslg pslg;
  pslg.points = {{0, 0},     {4, 0},     {4, 4},     {0, 4},   {2.5, 2.5},
                 {3.5, 2.5}, {3.5, 3.5}, {2.5, 3.5}, {0.5, 2}, {2, 3.5}};
  pslg.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {8, 9}};
  pslg.holes = {{3, 3}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.05, 3.95);
  while (pslg.points.size() < 600) {
    const glm::dvec2 p{u(rng), u(rng)};
    if (!(p.x > 2.4 && p.x < 3.6 && p.y > 2.4 && p.y < 3.6))
      pslg.points.push_back(p);
  }
  Mesh2 mesh = constrainedDelaunay2(pslg).mesh;
  std::size_t constrained = 0;
  for (auto e : mesh.edges())
    constrained += isConstrained(mesh, e) && !mesh.is_boundary(e) ? 1 : 0;
  EXPECT_GT(constrained, 0u); // the interior segment
  checkScanAndUpdate(mesh, 13);
}

} // namespace
} // namespace vdt
