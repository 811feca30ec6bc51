// The tet complex checker: it passes valid complexes and catches each kind
// of corruption (inverted or flat tets, broken links, wrong vertexTet or
// on-hull flags, non-convex hulls, non-Delaunay faces, wrong topology).
#include "core/exact/predicates.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "tet_test_util.h"
#include "validation_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace vdt {
namespace {

using glm::dvec3;
using testing::allProblems;
using testing::mentions;
using testing::randomPoints;
using testing::Tet;
namespace pred = predicates;

TetId someFiniteTet(const TetComplex& m, std::size_t skip = 0) {
  for (TetId t = 0; t < m.tetSlots(); ++t)
    if (m.isFinite(t) && skip-- == 0)
      return t;
  return kNoTet;
}

// A vertex all of whose incident tets are finite.
VertexId someInteriorVertex(const TetComplex& m, VertexId from = 0) {
  for (VertexId v = from; v < m.vertexCount(); ++v)
    if (!m.isOnHull(v))
      return v;
  return kNoVertex;
}

TEST(Validate3, ValidComplexesPass) {
  const auto r = delaunay3(randomPoints(500, 1));
  const Validation v = validate3(r.mesh);
  EXPECT_TRUE(v.ok) << allProblems(v);
  EXPECT_TRUE(v.problems.empty());
  EXPECT_EQ(v.notDelaunay, 0u);
  EXPECT_EQ(v.notPositive, 0u);

  const std::vector<dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Tet t{0, 1, 2, 3};
  const TetComplex single = TetComplex::fromTets(p, std::span(&t, 1));
  const Validation s = validate3(single);
  EXPECT_TRUE(s.ok) << allProblems(s);
}

TEST(Validate3, IsValidIsTheSameCheck) {
  auto m = delaunay3(randomPoints(300, 4)).mesh;
  EXPECT_TRUE(m.isValid());
  const TetId t = someFiniteTet(m, 5);
  std::swap(TetComplexDamage::tetVertices(m, t)[0], TetComplexDamage::tetVertices(m, t)[1]);
  EXPECT_FALSE(m.isValid());
  EXPECT_FALSE(m.isValid(false)) << "a broken tet is invalid with or without the Delaunay test";
}

TEST(Validate3, SwappedVerticesAreCaught) {
  auto m = delaunay3(randomPoints(300, 2)).mesh;
  const TetId t = someFiniteTet(m, 10);
  // Swap two vertices only: the faces no longer match the neighbours.
  auto a = m;
  std::swap(TetComplexDamage::tetVertices(a, t)[0], TetComplexDamage::tetVertices(a, t)[1]);
  const Validation va = validate3(a);
  EXPECT_FALSE(va.ok);
  EXPECT_TRUE(mentions(va, "tet " + std::to_string(t))) << allProblems(va);
  // Swap vertices and neighbours together: adjacency still matches as sets,
  // but the tet is now inverted relative to its neighbours.
  auto b = m;
  std::swap(TetComplexDamage::tetVertices(b, t)[0], TetComplexDamage::tetVertices(b, t)[1]);
  std::swap(TetComplexDamage::tetNeighbors(b, t)[0], TetComplexDamage::tetNeighbors(b, t)[1]);
  const Validation vb = validate3(b);
  EXPECT_FALSE(vb.ok);
  EXPECT_TRUE(mentions(vb, "inconsistently oriented")) << allProblems(vb);
}

TEST(Validate3, InvertedTetFromAMovedVertexIsCaught) {
  auto m = delaunay3(randomPoints(300, 3)).mesh;
  const VertexId v = someInteriorVertex(m);
  ASSERT_NE(v, kNoVertex);
  // Reflect the vertex through one of its star's faces: the tet across it
  // turns inside out while the connectivity stays intact.
  std::vector<TetId> star;
  m.incidentTets(v, star);
  const TetId t = star.front();
  const int i = m.indexOf(t, v);
  const auto& f = kFaceVertex[i];
  const auto& tv = m.tetVertices(t);
  const dvec3 centroid = (m.point(tv[f[0]]) + m.point(tv[f[1]]) + m.point(tv[f[2]])) / 3.0;
  m.setPoint(v, centroid + (centroid - m.point(v)));
  ASSERT_LT(pred::orient3d(m.point(tv[0]), m.point(tv[1]), m.point(tv[2]), m.point(tv[3])), 0);
  const Validation r = validate3(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "tet " + std::to_string(t)) && mentions(r, "inverted")) << allProblems(r);
  EXPECT_GE(r.notPositive, 1u);
}

TEST(Validate3, FlatTetIsCaught) {
  // Integer lattice 3x3x3: one interior vertex, (1, 1, 1). Moved to the
  // midpoint of an edge of its link, its tet over that edge becomes flat.
  std::vector<dvec3> pts;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        pts.push_back({i, j, k});
  auto m = delaunay3(pts).mesh;
  const VertexId centre = 13;
  ASSERT_EQ(m.point(centre), dvec3(1, 1, 1));
  std::vector<TetId> star;
  m.incidentTets(centre, star);
  const TetId t = star.front();
  const int i = m.indexOf(t, centre);
  const auto& tv = m.tetVertices(t);
  m.setPoint(centre, (m.point(tv[kFaceVertex[i][0]]) + m.point(tv[kFaceVertex[i][1]])) / 2.0);
  const Validation r = validate3(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "flat")) << allProblems(r);
  EXPECT_GE(r.notPositive, 1u);
}

TEST(Validate3, BrokenNeighbourLinksAreCaught) {
  const auto m = delaunay3(randomPoints(300, 4)).mesh;
  const TetId t = someFiniteTet(m, 5), u = someFiniteTet(m, 40);
  ASSERT_NE(m.tetNeighbors(t)[2], u);
  auto a = m;
  TetComplexDamage::tetNeighbors(a, t)[2] = u; // one-sided link to an unrelated tet
  const Validation va = validate3(a);
  EXPECT_FALSE(va.ok);
  EXPECT_TRUE(mentions(va, "does not have it back")) << allProblems(va);

  auto b = m;
  TetComplexDamage::tetNeighbors(b, t)[1] = kNoTet;
  const Validation vb = validate3(b);
  EXPECT_FALSE(vb.ok);
  EXPECT_TRUE(mentions(vb, "not a live tet")) << allProblems(vb);

  auto c = m;
  TetComplexDamage::tetVertices(c, t)[3] =
      static_cast<VertexId>(c.vertexCount() + 5); // out of range: no crash
  const Validation vc = validate3(c);
  EXPECT_FALSE(vc.ok);
  EXPECT_TRUE(mentions(vc, "refers to vertex")) << allProblems(vc);
}

TEST(Validate3, WrongVertexTetAndOnHullFlagsAreCaught) {
  const auto m = delaunay3(randomPoints(300, 5)).mesh;
  const VertexId v = someInteriorVertex(m);
  ASSERT_NE(v, kNoVertex);
  auto a = m;
  for (TetId t = 0; t < a.tetSlots(); ++t)
    if (a.isLive(t) && a.indexOf(t, v) < 0) {
      TetComplexDamage::setVertexTet(a, v, t);
      break;
    }
  const Validation va = validate3(a);
  EXPECT_FALSE(va.ok);
  EXPECT_TRUE(mentions(va, "vertexTet of vertex " + std::to_string(v))) << allProblems(va);

  auto b = m;
  TetComplexDamage::flipOnHull(b, v);
  const Validation vb = validate3(b);
  EXPECT_FALSE(vb.ok);
  EXPECT_TRUE(mentions(vb, "flagged on-hull")) << allProblems(vb);
}

// Two tets on one face whose apexes lie so that the segment between them
// misses the face: the union is not convex.
TEST(Validate3, NonConvexHullIsCaught) {
  const std::vector<dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1}, {2, 2, -0.1}};
  const std::vector<Tet> tets{{0, 1, 2, 3}, {0, 1, 2, 4}};
  const TetComplex m = TetComplex::fromTets(p, tets);
  const Validation r = validate3(m, {.requireDelaunay = false, .requireConvexHull = true});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "not convex")) << allProblems(r);
  const Validation relaxed = validate3(m, {.requireDelaunay = false, .requireConvexHull = false});
  EXPECT_TRUE(relaxed.ok) << allProblems(relaxed);
}

// A flat triangle with one apex on each side, so close that each apex is
// inside the other tet's circumsphere: convex, valid, but not Delaunay
// (the Delaunay tetrahedralisation has three tets around the apex edge).
TEST(Validate3, NonDelaunayFaceIsCaught) {
  const std::vector<dvec3> p{{-10, -10, 0}, {10, -10, 0}, {0, 10, 0}, {0, 0, 1}, {0, 0, -1}};
  const std::vector<Tet> tets{{0, 1, 2, 3}, {0, 1, 2, 4}};
  const TetComplex m = TetComplex::fromTets(p, tets);
  const Validation r = validate3(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "not locally Delaunay")) << allProblems(r);
  EXPECT_EQ(r.notDelaunay, 1u);
  EXPECT_EQ(r.notPositive, 0u);
  const Validation relaxed = validate3(m, {.requireDelaunay = false});
  EXPECT_TRUE(relaxed.ok) << allProblems(relaxed);
  EXPECT_EQ(relaxed.notDelaunay, 0u);
  // The construction gives the Delaunay one: three tets around edge 3-4.
  const auto d = delaunay3(p);
  EXPECT_TRUE(validate3(d.mesh).ok);
  EXPECT_EQ(d.mesh.finiteTetCount(), 3u);
}

// Moving a vertex a little keeps every tet positive but can break the empty
// sphere property; whenever a brute-force check says it did, the checker
// must say so too.
TEST(Validate3, MovedVertexBreakingDelaunayIsCaught) {
  const auto base = delaunay3(randomPoints(200, 6)).mesh;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  int nonDelaunay = 0;
  for (VertexId v = someInteriorVertex(base); v != kNoVertex && nonDelaunay < 5;
       v = someInteriorVertex(base, v + 1)) {
    auto m = base;
    m.setPoint(v, m.point(v) + 0.04 * dvec3(g(rng), g(rng), g(rng)));
    bool positive = true;
    for (const Tet& t : m.finiteTets())
      positive = positive && pred::orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])) > 0;
    if (!positive)
      continue;
    bool empty = true;
    for (const Tet& t : m.finiteTets())
      for (VertexId w = 0; w < m.vertexCount() && empty; ++w)
        empty = pred::insphere(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]), m.point(w)) <= 0;
    const Validation r = validate3(m);
    if (empty)
      continue;
    ++nonDelaunay;
    EXPECT_FALSE(r.ok) << "vertex " << v;
    EXPECT_TRUE(mentions(r, "not locally Delaunay")) << allProblems(r);
    EXPECT_TRUE(validate3(m, {.requireDelaunay = false}).ok);
  }
  EXPECT_GE(nonDelaunay, 1); // the experiment did produce non-Delaunay cases
}

TEST(Validate3, DisconnectedComplexFailsEulerAsAHullButIsTwoBallsAsADomain) {
  const std::vector<dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                             {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}};
  const std::vector<Tet> tets{{0, 1, 2, 3}, {4, 5, 6, 7}};
  TetComplex m = TetComplex::fromTets(p, tets);
  const Validation r = validate3(m, {.requireDelaunay = false, .requireConvexHull = true});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r, "Euler characteristic V - E + F - T = 8 - 12 + 8 - 2 = 2, not 1"))
      << allProblems(r);
  // A domain of two components: V - E + F - T = 2, half its boundary's 4.
  m.setDomain(true);
  const Validation d = validate3(m, {.requireDelaunay = true, .requireConvexHull = false});
  EXPECT_TRUE(d.ok) << allProblems(d);
}

TEST(Validate3, TetsCoveringTheHullTwiceAreCaught) {
  // The 2D heptagram fan (each triangle spanning two sides of a regular
  // heptagon) coned to a top and a bottom apex: 14 positive tets, every face
  // in two tets, each hull edge convex, Euler characteristic 1, and the
  // signed volumes sum to what the hull faces enclose; but the hull surface
  // winds twice round the axis.
  std::vector<dvec3> p{{0, 0, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < 7; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 7.0;
    p.push_back({std::cos(t), std::sin(t), 0});
  }
  std::vector<Tet> tets;
  for (VertexId k = 0; k < 7; ++k)
    for (VertexId apex : {1u, 2u}) {
      Tet t{0, 3 + 2 * k % 7, 3 + (2 * k + 2) % 7, apex};
      if (pred::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0)
        std::swap(t[1], t[2]);
      tets.push_back(t);
    }
  const TetComplex m = TetComplex::fromTets(p, tets);
  const Validation r = validate3(m, {.requireDelaunay = false});
  EXPECT_TRUE(mentions(r, "times, not once (the hull surface winds round it 2 times)")) << allProblems(r);
  EXPECT_EQ(r.problems.size(), 1u) << allProblems(r);
}

TEST(Validate3, ManyProblemsAreListedBriefly) {
  auto m = delaunay3(randomPoints(300, 8)).mesh;
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    TetComplexDamage::flipOnHull(m, v); // every flag wrong
  const Validation r = validate3(m);
  EXPECT_FALSE(r.ok);
  EXPECT_LE(r.problems.size(), 11u);
  EXPECT_GE(r.problems.size(), 10u);
  EXPECT_NE(r.problems.back().find("more problems"), std::string::npos) << allProblems(r);
}

} // namespace
} // namespace vdt
