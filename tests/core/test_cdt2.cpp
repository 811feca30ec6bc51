// Constrained Delaunay triangulation of a PSLG: exact CDT properties on a
// non-convex domain with holes and an interior segment, in general position
// and on a cocircular, collinear grid; the same triangles for every order of
// points and segments; the errors for segments that cross; and the
// optimiser's flips leaving segments in place.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos2.h"
#include "core/tri/cdt2.h"
#include "core/tri/constraints2.h"
#include "core/tri/flips2.h"

#include "cdt_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

namespace vdt {
namespace {

using testing::Domain;
using testing::Polygon;

void addLoop(Pslg& pslg, const Polygon& loop) {
  const auto first = static_cast<std::uint32_t>(pslg.points.size());
  const auto n = static_cast<std::uint32_t>(loop.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    pslg.points.push_back(loop[i]);
    pslg.segments.push_back({first + i, first + (i + 1) % n});
  }
}

Polygon regular(glm::dvec2 center, double radius, int n, double phase) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double t = phase + 2 * std::numbers::pi * k / n;
    p.push_back(center + radius * glm::dvec2(std::cos(t), std::sin(t)));
  }
  return p;
}

// A ten-pointed star (not convex) with a triangular and a square hole, an
// interior segment, and random points everywhere in its bounding box: in the
// holes and outside the star too, so that carving has work. Coordinates are
// arbitrary doubles: no four points cocircular, no three collinear.
struct Scene {
  Pslg pslg;
  Domain domain;
  double areaTolerance = 0; // relative; 0 where every area is exact
};

Scene starWithHoles(std::uint64_t seed) {
  Scene s;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.1 + 2 * std::numbers::pi * k / 10, r = k % 2 ? 0.7 : 1.0;
    s.domain.outer.push_back({r * std::cos(t), r * std::sin(t)});
  }
  s.domain.holes = {regular({-0.3, 0.1}, 0.12, 3, 0.3), regular({0.25, -0.2}, 0.1, 4, 0.2)};
  addLoop(s.pslg, s.domain.outer);
  for (const auto& h : s.domain.holes)
    addLoop(s.pslg, h);
  s.pslg.holes = {{-0.3, 0.1}, {0.25, -0.2}};
  s.areaTolerance = 1e-12; // arbitrary doubles: the area sum rounds
  const auto a = static_cast<std::uint32_t>(s.pslg.points.size());
  s.pslg.points.push_back({-0.1, -0.45});
  s.pslg.points.push_back({0.2, 0.35});
  s.pslg.segments.push_back({a, a + 1});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 400; ++i)
    s.pslg.points.push_back({u(rng), u(rng)});
  return s;
}

// A 16 x 16 square of unit cells, every point of the integer grid an input
// point: every cell's corners are cocircular. Its sides are four long
// segments through the grid points on them, the 4 x 4 hole [9,13] x [2,6]
// four more, and an interior segment runs diagonally from (2,8) to (7,13)
// through four grid points. (Large enough that delaunay2 alone gives
// different diagonals for different insertion orders.)
Scene gridWithHole() {
  Scene s;
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j)
      s.pslg.points.push_back({i, j});
  const auto at = [](int i, int j) { return static_cast<std::uint32_t>(17 * i + j); };
  s.pslg.segments = {{at(0, 0), at(16, 0)}, {at(16, 0), at(16, 16)}, {at(16, 16), at(0, 16)},
                     {at(0, 16), at(0, 0)}, {at(9, 2), at(13, 2)},   {at(13, 2), at(13, 6)},
                     {at(13, 6), at(9, 6)}, {at(9, 6), at(9, 2)},    {at(2, 8), at(7, 13)}};
  s.pslg.holes = {{11.5, 3.5}};
  s.domain.outer = {{0, 0}, {16, 0}, {16, 16}, {0, 16}};
  s.domain.holes = {{{9, 2}, {13, 2}, {13, 6}, {9, 6}}};
  return s;
}

// The same PSLG with its points renumbered, its segments reordered and
// some of them reversed.
Pslg shuffled(const Pslg& in, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> perm(in.points.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  Pslg out;
  out.points.resize(in.points.size());
  for (std::size_t i = 0; i < perm.size(); ++i)
    out.points[perm[i]] = in.points[i];
  for (const auto& s : in.segments) {
    std::array<std::uint32_t, 2> t{perm[s[0]], perm[s[1]]};
    if (rng() % 2)
      std::swap(t[0], t[1]);
    out.segments.push_back(t);
  }
  std::shuffle(out.segments.begin(), out.segments.end(), rng);
  out.holes = in.holes;
  std::shuffle(out.holes.begin(), out.holes.end(), rng);
  return out;
}

TEST(Cdt2, StarWithHolesIsExactlyConstrainedDelaunay) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Scene s = starWithHoles(seed);
    const Cdt2Result r = constrainedDelaunay2(s.pslg);
    testing::expectConstrainedDelaunay(s.pslg, s.domain, r, s.areaTolerance);
    EXPECT_GT(r.stats.removedVertices, 0u); // the random points in the holes and outside the star
    EXPECT_GT(r.stats.recoveryFlips, 0u);   // the segments were not all Delaunay edges
  }
}

TEST(Cdt2, InteriorSegmentIsAnInteriorConstrainedEdge) {
  const Scene s = starWithHoles(4);
  const Cdt2Result r = constrainedDelaunay2(s.pslg);
  const glm::dvec2 p{-0.1, -0.45}, q{0.2, 0.35};
  std::size_t found = 0;
  for (auto e : r.mesh.edges()) {
    const auto h = r.mesh.halfedge_handle(e, 0);
    const glm::dvec2 x = pos2(r.mesh, r.mesh.from_vertex_handle(h)),
                     y = pos2(r.mesh, r.mesh.to_vertex_handle(h));
    if ((x == p && y == q) || (x == q && y == p)) {
      ++found;
      EXPECT_TRUE(isConstrained(r.mesh, e));
      EXPECT_FALSE(r.mesh.is_boundary(e));
    }
  }
  EXPECT_EQ(found, 1u);
}

TEST(Cdt2, GridWithCollinearAndCocircularPointsIsExactlyConstrainedDelaunay) {
  const Scene s = gridWithHole();
  const Cdt2Result r = constrainedDelaunay2(s.pslg);
  // Integer coordinates: every area is exact, and so is their sum.
  testing::expectConstrainedDelaunay(s.pslg, s.domain, r, s.areaTolerance);
  EXPECT_EQ(r.mesh.n_faces(), 2u * (256 - 16));
  EXPECT_EQ(r.stats.constrainedEdges, 4u * 16 + 4 * 4 + 5); // sides, hole, diagonal: an edge a piece
  EXPECT_EQ(r.stats.removedVertices, 9u);                   // the 3 x 3 points inside the hole
}

// In general position the CDT is unique, so any correct construction gives
// the same one. On the grid it is not (each cell has two Delaunay
// diagonals, and a strict incircle test would keep whichever the insertion
// order made first), but the symbolic perturbation of predicates_sos2.h
// picks one by the coordinates alone: the same triangles there too.
TEST(Cdt2, SameTrianglesForEveryOrderOfPointsAndSegments) {
  for (const Scene& s : {starWithHoles(5), gridWithHole()}) {
    const Cdt2Result ref = constrainedDelaunay2(s.pslg);
    const auto triangles = testing::triangleKeys(ref.mesh);
    const auto constrained = testing::constrainedEdgeKeys(ref.mesh);
    for (std::uint64_t seed = 10; seed < 16; ++seed) {
      const Pslg p = shuffled(s.pslg, seed);
      const Cdt2Result r = constrainedDelaunay2(p);
      testing::expectConstrainedDelaunay(p, s.domain, r, s.areaTolerance);
      EXPECT_EQ(testing::triangleKeys(r.mesh), triangles) << "seed " << seed;
      EXPECT_EQ(testing::constrainedEdgeKeys(r.mesh), constrained) << "seed " << seed;
    }
  }
}

TEST(Cdt2, SoSPicksOneDiagonalOfACocircularQuadrilateral) {
  const glm::dvec2 a{0, 0}, b{1, 0}, c{1, 1}, d{0, 1};
  ASSERT_EQ(predicates::incircle(a, b, c, d), 0);
  // Diagonal a–c is illegal when d is inside (a, b, c); diagonal b–d when a
  // is inside (b, c, d). Exactly one of the two is kept.
  const int ac = predicates::incircleSoS(a, b, c, d), bd = predicates::incircleSoS(b, c, d, a);
  EXPECT_NE(ac, bd);
  // The answer is the triangle's, not the argument order's.
  EXPECT_EQ(predicates::incircleSoS(b, c, a, d), ac);
  EXPECT_EQ(predicates::incircleSoS(c, a, b, d), ac);
  // And equal to the exact test whenever that decides.
  EXPECT_EQ(predicates::incircleSoS(a, b, c, {0.5, 0.5}), 1);
  EXPECT_EQ(predicates::incircleSoS(a, b, c, {3, 3}), -1);
}

TEST(Cdt2, SegmentsThatCrossAreAnInputErrorNamingBoth) {
  Pslg p;
  p.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 3}, {1, 3}, {3, 1}};
  p.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {6, 7}};
  try {
    constrainedDelaunay2(p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("segment 5 (points 6 and 7)"), std::string::npos) << m;
    EXPECT_NE(m.find("segment 4 (points 4 and 5)"), std::string::npos) << m;
    EXPECT_NE(m.find("cross"), std::string::npos) << m;
  }
}

TEST(Cdt2, ASegmentThroughAPointIsSplitThere) {
  Pslg p;
  p.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}, {1, 2}, {3, 2}, {2, 2}};
  p.segments = {
      {0, 1}, {1, 2}, {2, 3}, {3, 0}, {5, 6}}; // (0,0)-(4,0) through (2,0), (1,2)-(3,2) through (2,2)
  const Cdt2Result r = constrainedDelaunay2(p);
  testing::expectConstrainedDelaunay(p, {{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {}}, r, 0.0);
  EXPECT_EQ(r.stats.constrainedEdges, 7u);
}

std::string errorOf(const Pslg& p) {
  try {
    constrainedDelaunay2(p);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(Cdt2, RejectsDegenerateSegmentsAndEmptyDomains) {
  Pslg p;
  p.points = {{0, 0}, {1, 0}, {0, 1}, {0, 0}};
  p.segments = {{0, 3}};
  EXPECT_NE(errorOf(p).find("segment 0 (points 0 and 3) joins two points at the same position"),
            std::string::npos)
      << errorOf(p);
  p.segments = {{0, 5}};
  EXPECT_NE(errorOf(p).find("refers to a point that does not exist"), std::string::npos) << errorOf(p);
  p.segments = {{0, 1}}; // not closed: "outside" reaches every triangle
  EXPECT_NE(errorOf(p).find("no triangle is left inside the domain"), std::string::npos) << errorOf(p);
  p.segments = {{0, 1}, {1, 2}, {2, 0}};
  p.holes = {{0.5, 0}}; // on a segment: which side is the hole?
  EXPECT_NE(errorOf(p).find("hole 0 at (0.5, 0) lies on a segment"), std::string::npos) << errorOf(p);
  p.holes = {{0.2, 0.2}}; // inside the only triangle: nothing left
  EXPECT_NE(errorOf(p).find("no triangle is left inside the domain"), std::string::npos) << errorOf(p);
  p.holes = {{5, 5}}; // outside the hull: nothing to remove, Triangle ignores it too
  EXPECT_EQ(constrainedDelaunay2(p).stats.holesOutsideHull, 1u);
}

TEST(Cdt2, RepeatedSegmentsCountOnce) {
  Pslg p;
  p.points = {{0, 0}, {1, 0}, {0, 1}};
  p.segments = {{0, 1}, {1, 2}, {2, 0}, {1, 0}, {0, 1}};
  const Cdt2Result r = constrainedDelaunay2(p);
  EXPECT_EQ(r.stats.duplicateSegments, 2u);
  EXPECT_EQ(r.mesh.n_faces(), 1u);
}

// The optimiser's repair (lawsonRepairAll2) after a vertex moved: a
// constrained edge that the incircle test calls illegal stays.
TEST(Cdt2, OptimiserFlipsLeaveConstrainedEdgesAlone) {
  Pslg p;
  p.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2}, {2, 1}, {2, 3}};
  p.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}};
  Cdt2Result r = constrainedDelaunay2(p);
  Mesh2& mesh = r.mesh;
  const Mesh2::VertexHandle a(static_cast<int>(r.vertexOfInput[4])), b(static_cast<int>(r.vertexOfInput[5])),
      top(static_cast<int>(r.vertexOfInput[7]));
  const auto ab = mesh.find_halfedge(a, b);
  ASSERT_TRUE(ab.is_valid());
  const auto e = mesh.edge_handle(ab);
  ASSERT_TRUE(isConstrained(mesh, e));
  ASSERT_FALSE(mesh.is_boundary(top));
  // Towards the segment: the circle through (1,2), (3,2), (2,2.2) holds (2,1).
  mesh.set_point(top, {2.0, 2.2, 0.0});
  const EdgeQuad q = edgeQuad(mesh, e);
  ASSERT_GT(predicates::incircle(q.a, q.b, q.c, q.d), 0);

  Mesh2 unconstrained = mesh;
  setConstrained(unconstrained, e, false);
  lawsonRepairAll2(unconstrained);
  EXPECT_FALSE(unconstrained.find_halfedge(a, b).is_valid()) << "control: without the flag the edge flips";

  lawsonRepairAll2(mesh);
  const auto after = mesh.find_halfedge(a, b);
  ASSERT_TRUE(after.is_valid());
  EXPECT_TRUE(isConstrained(mesh, mesh.edge_handle(after)));
  EXPECT_TRUE(illegalEdges(mesh).empty());
}

} // namespace
} // namespace vdt
