// Bistellar flips and the 3D Lawson repair: every flip leaves a valid complex
// (validate3, exact predicates) or refuses and changes nothing; flips undo
// each other; the repair of jittered Delaunay meshes gives exactly the
// Delaunay tetrahedralisation of the moved points (unique under the
// perturbation) whenever it reports success.
#include "core/exact/predicates.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_flips.h"
#include "core/tet/validate3.h"
#include "tet_test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace vdt {
namespace {

using namespace vdt::testing; // tet_test_util.h

::testing::AssertionResult isValid(const TetComplex& mesh, bool delaunay, bool convexHull = true) {
  ValidateOptions o;
  o.requireDelaunay = delaunay;
  o.requireConvexHull = convexHull;
  return testing::passes(validate3(mesh, o));
}

// The face of finite tet t shared with a finite neighbour, or -1.
int interiorFace(const TetComplex& mesh, TetId t) {
  for (int i = 0; i < 4; ++i)
    if (mesh.isFinite(mesh.tetNeighbors(t)[i]))
      return i;
  return -1;
}

// Finite tets containing both a and b, counted independently of the flips'
// own ring walk.
int edgeDegree(const TetComplex& mesh, VertexId a, VertexId b) {
  int n = 0;
  for (TetId t : mesh.liveTets())
    if (mesh.indexOf(t, a) >= 0 && mesh.indexOf(t, b) >= 0)
      ++n;
  return n;
}

TEST(TetFlips, Flip23ThenFlip32RestoresTheBipyramid) {
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1}};
  const std::vector<Tet> tets{{0, 1, 2, 3}, {0, 1, 2, 4}};
  TetComplex mesh = TetComplex::fromTets(p, tets);
  const auto before = tetSet(mesh);
  ASSERT_TRUE(isValid(mesh, false));

  std::vector<TetId> created;
  ASSERT_TRUE(flip23(mesh, 0, interiorFace(mesh, 0), &created));
  EXPECT_EQ(created.size(), 3u);
  EXPECT_EQ(mesh.finiteTetCount(), 3u);
  EXPECT_TRUE(isValid(mesh, false));
  for (TetId t : created) {
    EXPECT_GE(mesh.indexOf(t, 3), 0);
    EXPECT_GE(mesh.indexOf(t, 4), 0);
  }
  EXPECT_EQ(edgeDegree(mesh, 3, 4), 3);

  ASSERT_TRUE(flip32(mesh, created[1], 4, 3));
  EXPECT_TRUE(isValid(mesh, false));
  EXPECT_EQ(tetSet(mesh), before);
}

TEST(TetFlips, Flip23RefusesANonConvexPair) {
  // Segment de passes outside edge (1, 2) of the shared face.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {3, 3, -0.2}};
  const std::vector<Tet> tets{{0, 1, 2, 3}, {0, 1, 2, 4}};
  TetComplex mesh = TetComplex::fromTets(p, tets);
  const ComplexState before(mesh);
  EXPECT_FALSE(flip23(mesh, 0, interiorFace(mesh, 0)));
  EXPECT_FALSE(flip23(mesh, 1, interiorFace(mesh, 1)));
  EXPECT_TRUE(ComplexState(mesh) == before);
  // A face to a ghost, and out-of-range arguments.
  int hullFace = 0;
  while (mesh.isFinite(mesh.tetNeighbors(0)[hullFace]))
    ++hullFace;
  EXPECT_FALSE(flip23(mesh, 0, hullFace));
  EXPECT_FALSE(flip23(mesh, 0, 4));
  EXPECT_FALSE(flip23(mesh, static_cast<TetId>(mesh.tetSlots()), 0));
  EXPECT_TRUE(ComplexState(mesh) == before);
}

// Edge (a, b) = (0, 1) on the x axis with four tets around it; link
// 2, 3, 4, 5 in rotational order, 2 and 4 in the plane z = 0 with a and b.
std::vector<glm::dvec3> fourRingPoints(double lift) {
  return {{-1, 0, 0}, {1, 0, 0}, {0, 1, lift}, {0.1, 0.2, 1}, {0.2, -1, 0}, {-0.1, 0.1, -1}};
}
const std::vector<Tet> kFourRing{{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 5}, {0, 1, 5, 2}};

TEST(TetFlips, Flip44SwapsThePlanarDiagonalAndBack) {
  TetComplex mesh = TetComplex::fromTets(fourRingPoints(0.0), kFourRing);
  const auto before = tetSet(mesh);
  ASSERT_TRUE(isValid(mesh, false));
  EXPECT_FALSE(flip32(mesh, 0, 0, 1)); // degree 4, not 3

  std::vector<TetId> created;
  ASSERT_TRUE(flip44(mesh, 0, 1, 0, 4, &created));
  EXPECT_EQ(created.size(), 4u);
  EXPECT_TRUE(isValid(mesh, false));
  EXPECT_EQ(edgeDegree(mesh, 0, 1), 0);
  EXPECT_EQ(edgeDegree(mesh, 2, 4), 4);

  ASSERT_TRUE(flip44(mesh, created[2], 2, 4, 1));
  EXPECT_TRUE(isValid(mesh, false));
  EXPECT_EQ(tetSet(mesh), before);
}

TEST(TetFlips, Flip44OnAnOctahedronTakesTheNamedDiagonal) {
  // Both pairs of opposite link vertices of edge (0, 1) are coplanar with it.
  const std::vector<glm::dvec3> p{{-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
  for (VertexId c : {2u, 3u, 4u, 5u}) {
    TetComplex mesh = TetComplex::fromTets(p, kFourRing);
    std::vector<TetId> created;
    ASSERT_TRUE(flip44(mesh, 0, 0, 1, c, &created));
    EXPECT_TRUE(isValid(mesh, false));
    const VertexId opposite = c < 4 ? c + 2 : c - 2;
    EXPECT_EQ(edgeDegree(mesh, c, opposite), 4);
    EXPECT_EQ(edgeDegree(mesh, 0, 1), 0);
  }
}

TEST(TetFlips, Flip44AndFlip32RefuseAndChangeNothing) {
  // No pair of opposite link vertices coplanar with the edge.
  TetComplex mesh = TetComplex::fromTets(fourRingPoints(0.05), kFourRing);
  const ComplexState before(mesh);
  EXPECT_FALSE(flip44(mesh, 0, 0, 1, 2));
  EXPECT_FALSE(flip44(mesh, 0, 0, 1, 3));
  EXPECT_FALSE(flip44(mesh, 0, 0, 1, 0)); // not a link vertex
  EXPECT_FALSE(flip32(mesh, 0, 0, 1));
  EXPECT_FALSE(flip32(mesh, 0, 0, 0));    // not an edge
  EXPECT_FALSE(flip44(mesh, 0, 2, 4, 0)); // not an edge of tet 0
  EXPECT_TRUE(ComplexState(mesh) == before);

  // Degree 3 but a and b on the same side of the link plane (a reflex edge):
  // point 3 lies beyond the plane of the other link vertices.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {-0.5, 0.8, 0.5}, {-0.5, -0.8, 0.5}};
  const std::vector<Tet> tets{{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 2}};
  TetComplex ring = TetComplex::fromTets(p, tets);
  ASSERT_TRUE(isValid(ring, false));
  ASSERT_TRUE(flip32(ring, 0, 0, 1)); // the convex case first: link plane z = 0.5 between a and b
  TetComplex reflex = TetComplex::fromTets(
      std::vector<glm::dvec3>{{0, 0, 0}, {0, 0, 1}, {1, 0, 1.5}, {-0.5, 0.8, 1.5}, {-0.5, -0.8, 1.5}}, tets);
  ASSERT_TRUE(isValid(reflex, false, false));
  const ComplexState reflexBefore(reflex);
  EXPECT_FALSE(flip32(reflex, 0, 0, 1));
  EXPECT_TRUE(ComplexState(reflex) == reflexBefore);
}

TEST(TetFlips, Flip14SplitsOnlyFromStrictlyInside) {
  // Integer coordinates, so "on the face" is exact.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 4}};
  const std::vector<Tet> tets{{0, 1, 2, 3}};
  TetComplex mesh = TetComplex::fromTets(p, tets);
  const VertexId onFace = mesh.addPoint({1, 1, 0});
  const VertexId onEdge = mesh.addPoint({2, 0, 0});
  const VertexId outside = mesh.addPoint({-1, 1, 1});
  const VertexId inside = mesh.addPoint({1, 1, 1});
  const ComplexState before(mesh);
  EXPECT_FALSE(flip14(mesh, 0, onFace));
  EXPECT_FALSE(flip14(mesh, 0, onEdge));
  EXPECT_FALSE(flip14(mesh, 0, outside));
  EXPECT_FALSE(flip14(mesh, 0, 2));      // already in the complex
  EXPECT_FALSE(flip14(mesh, 1, inside)); // a ghost
  EXPECT_TRUE(ComplexState(mesh) == before);

  std::vector<TetId> created;
  ASSERT_TRUE(flip14(mesh, 0, inside, &created));
  EXPECT_EQ(created.size(), 4u);
  EXPECT_EQ(mesh.finiteTetCount(), 4u);
  EXPECT_TRUE(isValid(mesh, false));
  std::vector<TetId> star;
  mesh.incidentTets(inside, star);
  EXPECT_EQ(star.size(), 4u);
}

// Inside a Delaunay mesh: the split of the tet containing a new point, then
// the Lawson repair, give the Delaunay tetrahedralisation with the point.
TEST(TetFlips, Flip14ThenRepairInsertsAPoint) {
  Delaunay3Result d = delaunay3(randomPoints(100, 12));
  TetComplex& mesh = d.mesh;
  const glm::dvec3 q{0.5, 0.45, 0.55};
  const TetId t = locatePoint(mesh, q, 0);
  ASSERT_TRUE(mesh.isFinite(t));
  const VertexId v = mesh.addPoint(q);
  std::vector<TetId> created;
  ASSERT_TRUE(flip14(mesh, t, v, &created));
  ASSERT_TRUE(isValid(mesh, false));
  const Repair3Stats s = lawsonRepair3(mesh, created);
  ASSERT_TRUE(s.delaunay); // insertion by flips never gets stuck (Joe 1991)
  EXPECT_TRUE(isValid(mesh, true));
  EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
}

// Random 2-3 flips on a Delaunay mesh: refused flips change nothing, accepted
// ones give a valid complex, and 3-2 on the new edge restores the tet set.
TEST(TetFlips, RandomFlip23AndInverse) {
  Delaunay3Result d = delaunay3(randomPoints(200, 3));
  TetComplex& mesh = d.mesh;
  const auto original = tetSet(mesh);
  std::mt19937_64 rng(5);
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const TetId t = static_cast<TetId>(rng() % mesh.tetSlots());
    if (!mesh.isFinite(t))
      continue;
    const int i = static_cast<int>(rng() % 4);
    const VertexId dApex = mesh.tetVertices(t)[i];
    const VertexId eApex = mesh.isLive(mesh.tetNeighbors(t)[i]) ? mesh.mirrorVertex(t, i) : kNoVertex;
    const ComplexState before(mesh);
    std::vector<TetId> created;
    if (!flip23(mesh, t, i, &created)) {
      ++refused;
      ASSERT_TRUE(ComplexState(mesh) == before);
      continue;
    }
    ++accepted;
    ASSERT_TRUE(isValid(mesh, false));
    ASSERT_EQ(edgeDegree(mesh, dApex, eApex), 3);
    ASSERT_TRUE(flip32(mesh, created[0], dApex, eApex));
    ASSERT_TRUE(isValid(mesh, false));
    ASSERT_EQ(tetSet(mesh), original);
  }
  EXPECT_GT(accepted, 20);
  EXPECT_GT(refused, 20);
}

// 3-2 on random edges: accepted exactly when an independent count says the
// edge has degree 3 and the flip is geometric; result valid.
TEST(TetFlips, RandomFlip32) {
  Delaunay3Result d = delaunay3(randomPoints(200, 4));
  TetComplex& mesh = d.mesh;
  std::mt19937_64 rng(6);
  int accepted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const TetId t = static_cast<TetId>(rng() % mesh.tetSlots());
    if (!mesh.isFinite(t))
      continue;
    const VertexId a = mesh.tetVertices(t)[rng() % 4], b = mesh.tetVertices(t)[rng() % 4];
    const int degree = a == b ? 0 : edgeDegree(mesh, a, b);
    const ComplexState before(mesh);
    const std::size_t finite = mesh.finiteTetCount();
    if (flip32(mesh, t, a, b)) {
      ++accepted;
      ASSERT_EQ(degree, 3);
      ASSERT_EQ(mesh.finiteTetCount(), finite - 1);
      ASSERT_EQ(edgeDegree(mesh, a, b), 0);
      ASSERT_TRUE(isValid(mesh, false));
    } else {
      ASSERT_TRUE(ComplexState(mesh) == before);
    }
  }
  EXPECT_GT(accepted, 0);
}

// On a grid every cube is cospherical and coplanar quadruples abound: 4-4
// flips are possible on many edges, each valid and undone by the reverse 4-4.
TEST(TetFlips, GridFlip44AndInverse) {
  Delaunay3Result d = delaunay3(grid(4));
  TetComplex& mesh = d.mesh;
  const auto original = tetSet(mesh);
  int accepted = 0;
  // Tries every edge of tet t and both diagonals; false once t's slot changed
  // hands.
  auto tryEdges = [&](TetId t) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) {
          if (i >= j || k == i || k == j)
            continue;
          const VertexId a = mesh.tetVertices(t)[i], b = mesh.tetVertices(t)[j], c = mesh.tetVertices(t)[k];
          const ComplexState before(mesh);
          std::vector<TetId> created;
          if (!flip44(mesh, t, a, b, c, &created)) {
            EXPECT_TRUE(ComplexState(mesh) == before);
            continue;
          }
          ++accepted;
          EXPECT_TRUE(isValid(mesh, false));
          EXPECT_EQ(edgeDegree(mesh, a, b), 0);
          // The new diagonal: c and the other vertex all four new tets share.
          std::vector<VertexId> common(mesh.tetVertices(created[0]).begin(),
                                       mesh.tetVertices(created[0]).end());
          std::erase_if(common, [&](VertexId w) {
            return std::any_of(created.begin(), created.end(),
                               [&](TetId n) { return mesh.indexOf(n, w) < 0; });
          });
          EXPECT_EQ(common.size(), 2u);
          if (common.size() != 2)
            return false;
          EXPECT_TRUE(common[0] == c || common[1] == c);
          EXPECT_TRUE(flip44(mesh, created[1], common[0], common[1], a));
          EXPECT_TRUE(isValid(mesh, false));
          EXPECT_EQ(tetSet(mesh), original);
          if (!mesh.isFinite(t))
            return false;
        }
    return true;
  };
  for (TetId t = 0; t < mesh.tetSlots(); ++t)
    if (mesh.isFinite(t))
      tryEdges(t);
  EXPECT_GT(accepted, 10);
}

TEST(LawsonRepair3, DelaunayMeshNeedsNoFlip) {
  Delaunay3Result d = delaunay3(randomPoints(300, 8));
  const Repair3Stats s = lawsonRepair3(d.mesh);
  EXPECT_TRUE(s.delaunay);
  EXPECT_EQ(s.flips23 + s.flips32 + s.flips44, 0u);
  EXPECT_EQ(s.stuckFaces, 0u);
}

TEST(LawsonRepair3, AGuardThatRefusesEveryTetUndoesEveryFlip) {
  // The optimiser's never-worse floor on a domain: a flip whose new tets the
  // guard refuses is taken back by its inverse, and its face counts as
  // stuck. Refusing all leaves the complex's tets as they were, valid.
  for (std::uint64_t trial = 0; trial < 6; ++trial) {
    Delaunay3Result d = delaunay3(randomPoints(250, 300 + trial));
    TetComplex& mesh = d.mesh;
    ASSERT_GT(jitter(mesh, 0.01, 400 + trial), 0u);
    const auto before = tetSet(mesh);
    const Repair3Stats s =
        lawsonRepair3(mesh, {}, nullptr, [](const std::array<glm::dvec3, 4>&) { return false; });
    EXPECT_EQ(s.flips23 + s.flips32 + s.flips44, 0u);
    EXPECT_EQ(tetSet(mesh), before) << "trial " << trial;
    EXPECT_TRUE(isValid(mesh, false));
    TetComplex free = mesh;
    const Repair3Stats unguarded = lawsonRepair3(free);
    if (unguarded.flips23 + unguarded.flips32 + unguarded.flips44 > 0) {
      EXPECT_GT(s.stuckFaces, 0u) << "trial " << trial;
      EXPECT_FALSE(s.delaunay);
    }
  }
}

TEST(LawsonRepair3, AGuardKeepsEveryNewTetItsTestAccepts) {
  // A guard on the smallest dihedral angle: every tet the guarded repair
  // leaves that was not there before passes it.
  auto minSine = [](const std::array<glm::dvec3, 4>& p) {
    // 6V·|edge| / (2 areas): the sine of the dihedral angle at each edge.
    const double v6 = std::abs(glm::dot(p[1] - p[0], glm::cross(p[2] - p[0], p[3] - p[0])));
    double lowest = 1.0;
    const int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& e : edges) {
      int o[2], k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != e[0] && i != e[1])
          o[k++] = i;
      const glm::dvec3 a = p[std::size_t(e[0])], b = p[std::size_t(e[1])];
      const double f1 = glm::length(glm::cross(b - a, p[std::size_t(o[0])] - a));
      const double f2 = glm::length(glm::cross(b - a, p[std::size_t(o[1])] - a));
      lowest = std::min(lowest, v6 * glm::length(b - a) / (f1 * f2));
    }
    return lowest;
  };
  const double floor = 0.05; // sin of about 2.9°
  int refusedSomewhere = 0;
  for (std::uint64_t trial = 0; trial < 6; ++trial) {
    Delaunay3Result d = delaunay3(randomPoints(250, 500 + trial));
    TetComplex& mesh = d.mesh;
    ASSERT_GT(jitter(mesh, 0.01, 600 + trial), 0u);
    const auto before = tetSet(mesh);
    const Repair3Stats s = lawsonRepair3(
        mesh, {}, nullptr, [&](const std::array<glm::dvec3, 4>& p) { return minSine(p) >= floor; });
    ASSERT_TRUE(isValid(mesh, false));
    refusedSomewhere += s.delaunay ? 0 : 1;
    for (TetId t = 0; t < mesh.tetSlots(); ++t) {
      if (!mesh.isFinite(t))
        continue;
      const Tet& tv = mesh.tetVertices(t);
      Tet key = tv;
      std::sort(key.begin(), key.end());
      if (before.count(key) != 0)
        continue;
      const auto& P = mesh.points();
      EXPECT_GE(minSine({P[tv[0]], P[tv[1]], P[tv[2]], P[tv[3]]}), floor) << "trial " << trial;
    }
  }
  EXPECT_GT(refusedSomewhere, 0) << "the guard never had to refuse: the test shows nothing";
}

TEST(LawsonRepair3, JitteredMeshRepairsToTheDelaunayOfTheMovedPoints) {
  int repaired = 0, flipped = 0;
  for (std::uint64_t trial = 0; trial < 12; ++trial) {
    Delaunay3Result d = delaunay3(randomPoints(250, 100 + trial));
    TetComplex& mesh = d.mesh;
    ASSERT_GT(jitter(mesh, 0.01, 200 + trial), 0u);
    ASSERT_TRUE(isValid(mesh, false));
    const Repair3Stats s = lawsonRepair3(mesh);
    ASSERT_TRUE(isValid(mesh, false)); // valid whether or not it got stuck
    flipped += s.flips23 + s.flips32 + s.flips44 > 0 ? 1 : 0;
    if (!s.delaunay) {
      EXPECT_GT(s.stuckFaces, 0u);
      continue;
    }
    ++repaired;
    EXPECT_EQ(s.stuckFaces, 0u);
    EXPECT_TRUE(isValid(mesh, true));
    EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
  }
  EXPECT_GE(repaired, 9); // small moves: Lawson in 3D seldom gets stuck
  EXPECT_GE(flipped, 9);  // and the moves did break the Delaunay property
}

TEST(LawsonRepair3, SeededRepairOfOneMovedVertex) {
  Delaunay3Result d = delaunay3(randomPoints(400, 21));
  TetComplex& mesh = d.mesh;
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  std::vector<TetId> star;
  int repaired = 0;
  for (int trial = 0; trial < 100 && repaired < 15; ++trial) {
    const VertexId v = static_cast<VertexId>(rng() % mesh.vertexCount());
    if (mesh.isOnHull(v))
      continue;
    const glm::dvec3 old = mesh.point(v);
    const double dx = u(rng), dy = u(rng), dz = u(rng);
    mesh.setPoint(v, old + glm::dvec3(dx, dy, dz));
    const bool ok = starPositive(mesh, v, star);
    if (!ok) {
      mesh.setPoint(v, old);
      continue;
    }
    // Only the star's faces can have become illegal.
    const Repair3Stats s = lawsonRepair3(mesh, star);
    ASSERT_TRUE(isValid(mesh, false));
    if (!s.delaunay)
      break; // the remaining trials would start from a non-Delaunay mesh
    ++repaired;
    ASSERT_TRUE(isValid(mesh, true));
  }
  EXPECT_GE(repaired, 10);
  EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
}

// Lawson flipping can get stuck in 3D. Whatever happens, the complex stays
// valid, `delaunay` says whether it is, and stuckFaces counts exactly the
// illegal faces left. (Seeds 169 and 231 got stuck when this was written:
// segment de beyond an edge of degree 4 or 5.)
TEST(LawsonRepair3, StuckRepairReportsItsIllegalFaces) {
  int stuck = 0;
  for (std::uint64_t trial : {169u, 231u, 5u}) {
    Delaunay3Result d = delaunay3(randomPoints(250, 1000 + trial));
    TetComplex& mesh = d.mesh;
    jitter(mesh, 0.09, trial);
    const Repair3Stats s = lawsonRepair3(mesh);
    ASSERT_TRUE(isValid(mesh, false));
    std::size_t illegal = 0;
    for (TetId t = 0; t < mesh.tetSlots(); ++t)
      if (mesh.isLive(t))
        for (int i = 0; i < 4; ++i)
          if (mesh.tetNeighbors(t)[i] > t && !isLocallyDelaunay(mesh, t, i))
            ++illegal;
    EXPECT_EQ(s.stuckFaces, illegal);
    EXPECT_EQ(s.delaunay, illegal == 0);
    EXPECT_EQ(s.delaunay, isValid(mesh, true));
    stuck += s.delaunay ? 0 : 1;
  }
  EXPECT_GT(stuck, 0) << "the stuck path was not exercised: pick new seeds";
}

TEST(LawsonRepair3, GridWithJitterUsesAllFlipKinds) {
  // A jittered grid near its cospherical configuration: the repair meets
  // coplanar configurations through the perturbation.
  Repair3Stats total;
  for (std::uint64_t trial = 0; trial < 4; ++trial) {
    Delaunay3Result d = delaunay3(grid(6));
    TetComplex& mesh = d.mesh;
    jitter(mesh, 0.15, 300 + trial);
    const Repair3Stats s = lawsonRepair3(mesh);
    ASSERT_TRUE(isValid(mesh, false));
    total.flips23 += s.flips23;
    total.flips32 += s.flips32;
    total.flips44 += s.flips44;
    if (s.delaunay) {
      EXPECT_EQ(tetSet(mesh), tetSet(delaunay3(mesh.points()).mesh));
    }
  }
  EXPECT_GT(total.flips23, 0u);
  EXPECT_GT(total.flips32, 0u);
}

TEST(LawsonRepair3, RaisedCancelStopsWithAValidComplex) {
  Delaunay3Result d = delaunay3(randomPoints(300, 31));
  jitter(d.mesh, 0.02, 32);
  std::atomic<bool> cancel{true};
  const Repair3Stats s = lawsonRepair3(d.mesh, {}, &cancel);
  EXPECT_FALSE(s.delaunay);
  EXPECT_TRUE(isValid(d.mesh, false));
}

} // namespace
} // namespace vdt
