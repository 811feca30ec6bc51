// TetComplex: fromTets refuses each kind of bad input with a message naming
// it; the named operations (renumbering, moving a point, fixing vertices,
// adopting rebuilt tets, insertion's hull flags) keep the complex valid and
// change what they say and nothing else; "fixed" and "on the hull" are
// separate facts. And the plain-mesh views: finiteTets() and
// finiteNeighbours() agree, each neighbour shares exactly the face opposite
// the vertex, and exactly the hull faces have none.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tet/delaunay3.h"
#include "tet_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace vdt {
namespace {

using glm::dvec3;
using testing::ComplexState;
using testing::grid;
using testing::randomPoints;
using testing::Tet;
using testing::tetSet;

// The message of the InputError fromTets throws, or "" when it accepts.
std::string refusal(std::vector<dvec3> points, const std::vector<Tet>& tets) {
  try {
    (void)TetComplex::fromTets(std::move(points), tets);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// The corner tet of the unit cube and points around it.
std::vector<dvec3> cornerPoints() {
  return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, 0.3, -1}, {0.2, 0.2, 2}};
}

VertexId firstVertex(const TetComplex& m, bool onHull) {
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (m.vertexTet(v) != kNoTet && m.isOnHull(v) == onHull)
      return v;
  return kNoVertex;
}

TEST(TetComplexFromTets, BuildsAClosedComplexOverTheTets) {
  // Two tets on face (0, 1, 2), the first given negatively oriented; vertex
  // 5 in no tet.
  const std::vector<Tet> tets{{1, 0, 2, 3}, {0, 1, 2, 4}};
  const TetComplex m = TetComplex::fromTets(cornerPoints(), tets);
  EXPECT_TRUE(m.isValid(false));
  EXPECT_EQ(m.finiteTetCount(), 2u);
  EXPECT_EQ(m.liveTetCount(), 2u + 6u) << "one ghost per hull face";
  for (const Tet& t : m.finiteTets())
    EXPECT_GT(predicates::orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])), 0);
  for (VertexId v = 0; v < 5; ++v) {
    EXPECT_TRUE(m.isOnHull(v) && m.isFixed(v)) << "vertex " << v;
    EXPECT_GE(m.indexOf(m.vertexTet(v), v), 0) << "vertex " << v;
  }
  EXPECT_EQ(m.vertexTet(5), kNoTet);
  EXPECT_FALSE(m.isOnHull(5) || m.isFixed(5));
  // Only an exactly flat tet is refused: one a hair thick is a tet.
  std::vector<dvec3> thin = cornerPoints();
  thin[4] = {0.3, 0.3, -1e-300};
  EXPECT_EQ(refusal(thin, tets), "");
}

TEST(TetComplexFromTets, RefusesAnExactlyFlatTet) {
  std::vector<dvec3> p = cornerPoints();
  p[4] = {0.3, 0.3, 0}; // in the plane of face (0, 1, 2)
  EXPECT_EQ(refusal(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}), "tet 1 is flat (its four vertices are coplanar)");
}

TEST(TetComplexFromTets, RefusesARepeatedVertex) {
  EXPECT_EQ(refusal(cornerPoints(), {{0, 1, 2, 3}, {0, 1, 4, 1}}), "tet 1 repeats vertex 1");
}

TEST(TetComplexFromTets, RefusesAVertexOutOfRange) {
  std::vector<dvec3> p = cornerPoints();
  p.resize(4);
  EXPECT_EQ(refusal(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}), "tet 1 refers to vertex 4 of 4");
  EXPECT_EQ(refusal(p, {{0, 1, kInfinite, 3}}),
            "tet 0 refers to vertex " + std::to_string(kInfinite) + " of 4");
}

TEST(TetComplexFromTets, RefusesAFaceInMoreThanTwoTets) {
  EXPECT_EQ(refusal(cornerPoints(), {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}}),
            "face (0, 1, 2) is shared by more than two tets");
}

TEST(TetComplexFromTets, RefusesABoundaryThatIsNotAClosedManifold) {
  // Two tets that share edge (0, 1) and nothing else: four boundary faces
  // meet at that edge.
  std::vector<dvec3> p = cornerPoints();
  p[4] = {0.5, -1, -1};
  p[5] = {0.5, 0, -1};
  EXPECT_EQ(refusal(p, {{0, 1, 2, 3}, {0, 1, 4, 5}}),
            "the mesh boundary is not a closed manifold surface at edge (0, 1)");
}

TEST(TetComplex, RenumberingMovesPointsTetsAndFlagsTogether) {
  TetComplex original = delaunay3(randomPoints(300, 11)).mesh;
  const VertexId inner = firstVertex(original, false), hull = firstVertex(original, true);
  original.setFixed(inner, true); // flags must follow their vertex
  original.setFixed(hull, false);
  // A random permutation into a complex with three more vertex ids, which
  // are then vertices outside the triangulation.
  const std::size_t n = original.vertexCount(), extra = 3;
  std::vector<VertexId> newId(n + extra);
  std::iota(newId.begin(), newId.end(), VertexId{0});
  std::shuffle(newId.begin(), newId.end(), std::mt19937_64(12));
  newId.resize(n);
  std::vector<dvec3> pts(n + extra);
  for (std::size_t k = 0; k < pts.size(); ++k)
    pts[k] = {5.0 + double(k), 0, 0};
  for (VertexId v = 0; v < n; ++v)
    pts[newId[v]] = original.point(v);

  TetComplex m = original;
  m.renumberVertices(newId, pts);
  EXPECT_TRUE(testing::passes(validate3(m)));
  ASSERT_EQ(m.vertexCount(), n + extra);
  EXPECT_EQ(m.points(), pts);
  EXPECT_EQ(tetSet(m), tetSet(original, newId));
  for (VertexId v = 0; v < n; ++v) {
    const VertexId w = newId[v];
    EXPECT_EQ(m.isOnHull(w), original.isOnHull(v)) << "vertex " << v;
    EXPECT_EQ(m.isFixed(w), original.isFixed(v)) << "vertex " << v;
    EXPECT_GE(m.indexOf(m.vertexTet(w), w), 0) << "vertex " << v;
  }
  EXPECT_TRUE(m.isFixed(newId[inner]) && !m.isOnHull(newId[inner]));
  EXPECT_TRUE(!m.isFixed(newId[hull]) && m.isOnHull(newId[hull]));
  std::size_t outside = 0;
  for (VertexId w = 0; w < m.vertexCount(); ++w)
    if (m.vertexTet(w) == kNoTet) {
      ++outside;
      EXPECT_FALSE(m.isOnHull(w) || m.isFixed(w)) << "vertex " << w;
    }
  EXPECT_EQ(outside, extra);
}

TEST(TetComplex, RenumberingRefusesIdsThatDoNotFitAndChangesNothing) {
  TetComplex m = delaunay3(randomPoints(50, 13)).mesh;
  const ComplexState before(m);
  const std::size_t n = m.vertexCount();
  std::vector<VertexId> same(n);
  std::iota(same.begin(), same.end(), VertexId{0});
  const std::vector<dvec3>& pts = m.points();

  EXPECT_THROW(m.renumberVertices(std::span(same).first(n - 1), pts), std::logic_error) << "one id short";
  std::vector<VertexId> twice = same;
  twice[1] = twice[0];
  EXPECT_THROW(m.renumberVertices(twice, pts), std::logic_error) << "two vertices onto one id";
  std::vector<VertexId> beyond = same;
  beyond[0] = static_cast<VertexId>(n);
  EXPECT_THROW(m.renumberVertices(beyond, pts), std::logic_error) << "an id past the points";
  std::vector<dvec3> moved = pts;
  moved[3].x += 0.5;
  EXPECT_THROW(m.renumberVertices(same, moved), std::logic_error) << "a point that is not the vertex's";
  EXPECT_TRUE(ComplexState(m) == before);
}

TEST(TetComplex, FixedIsIndependentOfOnHull) {
  TetComplex m = delaunay3(randomPoints(200, 14)).mesh;
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    ASSERT_EQ(m.isFixed(v), m.isOnHull(v)) << "by default the hull vertices are the fixed ones";
  const VertexId inner = firstVertex(m, false), hull = firstVertex(m, true);
  m.setFixed(inner, true);
  m.setFixed(hull, false);
  auto expectChoice = [&] {
    EXPECT_TRUE(m.isFixed(inner));
    EXPECT_FALSE(m.isOnHull(inner));
    EXPECT_FALSE(m.isFixed(hull));
    EXPECT_TRUE(m.isOnHull(hull));
  };
  expectChoice();
  EXPECT_TRUE(testing::passes(validate3(m))) << "the checker compares only the on-hull flags with the hull";
  m.markHullVertices(false); // on-hull again from the tets, fixed as chosen
  expectChoice();
  m.markHullVertices(); // the default again
  EXPECT_FALSE(m.isFixed(inner));
  EXPECT_TRUE(m.isFixed(hull));
}

TEST(TetComplex, InsertionKeepsOnHullCurrentAndFixedAsItWas) {
  TetComplex m = delaunay3(randomPoints(200, 15)).mesh;
  const std::size_t n = m.vertexCount();
  std::vector<bool> wasFixed;
  for (VertexId v = 0; v < n; ++v)
    wasFixed.push_back(m.isFixed(v));
  // Far outside the cube's x = 1 face: it joins the hull and encloses the
  // hull vertices it sees.
  const VertexId far = m.addPoint({3, 0.5, 0.5});
  ASSERT_NE(insertVertex(m, far, m.vertexTet(0)), kNoTet);
  EXPECT_TRUE(testing::passes(validate3(m)));
  EXPECT_TRUE(m.isOnHull(far));
  EXPECT_FALSE(m.isFixed(far)) << "a new vertex is not fixed";
  std::size_t enclosed = 0;
  for (VertexId v = 0; v < n; ++v) {
    EXPECT_EQ(m.isFixed(v), wasFixed[v]) << "vertex " << v;
    enclosed += wasFixed[v] && !m.isOnHull(v) ? 1 : 0;
  }
  EXPECT_GT(enclosed, 0u) << "some old hull vertices are inside now, and still fixed";
}

TEST(TetComplex, SetPointMovesOneVertexAndNothingElse) {
  TetComplex m = delaunay3(randomPoints(100, 16)).mesh;
  const VertexId v = firstVertex(m, false);
  const ComplexState before(m);
  const dvec3 to = m.point(v) + dvec3(1e-3, -2e-3, 0);
  m.setPoint(v, to);
  EXPECT_EQ(m.point(v), to);
  EXPECT_EQ(m.points()[v], to);
  ComplexState after(m);
  EXPECT_NE(after.points, before.points);
  after.points[v] = before.points[v];
  EXPECT_TRUE(after == before) << "tets, vertexTet and flags stay";
}

TEST(TetComplex, AdoptedTetsKeepTheFixedFlags) {
  TetComplex m = delaunay3(randomPoints(200, 17)).mesh;
  const VertexId inner = firstVertex(m, false), hull = firstVertex(m, true);
  m.setFixed(inner, true);
  m.setFixed(hull, false);
  // Move interior vertices until the tets are no longer Delaunay.
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (VertexId v = 0; v < m.vertexCount() && m.isValid(); ++v)
    if (!m.isOnHull(v))
      m.setPoint(v, m.point(v) + dvec3(u(rng), u(rng), u(rng)));
  ASSERT_FALSE(m.isValid());
  const std::vector<dvec3> pts = m.points();
  m.adoptTets(delaunay3(pts).mesh);
  EXPECT_TRUE(testing::passes(validate3(m)));
  EXPECT_EQ(m.points(), pts);
  EXPECT_EQ(tetSet(m), tetSet(delaunay3(pts).mesh));
  EXPECT_TRUE(m.isFixed(inner));
  EXPECT_FALSE(m.isFixed(hull));
  EXPECT_THROW(m.adoptTets(delaunay3(randomPoints(200, 19)).mesh), std::logic_error) << "other points";
}

Tet faceOpposite(const Tet& t, std::size_t i) {
  Tet f = t;
  f[i] = kNoVertex;
  std::sort(f.begin(), f.end());
  return f;
}

void expectNeighboursAreSharedFaces(const TetComplex& mesh) {
  const std::vector<Tet> tets = mesh.finiteTets();
  const TetNeighbours nb = mesh.finiteNeighbours();
  ASSERT_EQ(nb.size(), tets.size());
  std::size_t open = 0;
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (std::size_t i = 0; i < 4; ++i) {
      const std::int32_t n = nb[t][i];
      if (n < 0) {
        ++open;
        continue;
      }
      ASSERT_LT(std::size_t(n), tets.size());
      const std::size_t u = std::size_t(n);
      // u has t's face i, and names t across it.
      const auto back = std::find(nb[u].begin(), nb[u].end(), std::int32_t(t));
      ASSERT_NE(back, nb[u].end()) << "tet " << t << " face " << i;
      const std::size_t j = std::size_t(back - nb[u].begin());
      EXPECT_EQ(faceOpposite(tets[t], i), faceOpposite(tets[u], j)) << "tet " << t << " face " << i;
    }
  // The open faces are the hull's: one ghost tet each.
  std::size_t ghosts = 0;
  for (TetId t = 0; t < mesh.tetSlots(); ++t)
    ghosts += mesh.isLive(t) && mesh.isGhost(t) ? 1 : 0;
  EXPECT_EQ(open, ghosts);
}

TEST(TetComplex, FiniteNeighboursAreTheSharedFaces) {
  expectNeighboursAreSharedFaces(delaunay3(randomPoints(400, 3)).mesh);
  expectNeighboursAreSharedFaces(delaunay3(grid(4)).mesh); // cospherical everywhere
}

TEST(TetComplex, FiniteNeighboursSkipFreedSlots) {
  // Insertion frees and reuses slots; the indices still follow finiteTets().
  TetComplex mesh = delaunay3(randomPoints(200, 5)).mesh;
  const VertexId v = mesh.addPoint({0.5, 0.5, 0.5});
  ASSERT_NE(insertVertex(mesh, v, mesh.vertexTet(0)), kNoTet);
  expectNeighboursAreSharedFaces(mesh);
}

} // namespace
} // namespace vdt
