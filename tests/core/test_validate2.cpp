// The 2D mesh checker: it passes valid triangulations and catches each kind
// of damage it checks for (broken half-edge links, a face that is not a
// triangle, isolated vertices, inverted or flat triangles, holes, a boundary
// off the convex hull, wrong topology, triangles covering the hull twice,
// non-Delaunay edges, an empty mesh).
//
// Two of its link checks cannot be broken through OpenMesh and have no test
// here: the opposite of a halfedge is its index with the last bit flipped,
// and its start vertex is read as the end vertex of that opposite, so
// "opposite of opposite differs" and "halfedge endpoints disagree with its
// opposite" hold by construction in ArrayKernel.
#include "core/exact/predicates.h"
#include "core/tri/delaunay2.h"
#include "core/tri/flips2.h"
#include "core/tri/validate2.h"
#include "validation_test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace vdt {
namespace {

using glm::dvec2;
using testing::allProblems;
using testing::catches;
using FH = Mesh2::FaceHandle;
using HH = Mesh2::HalfedgeHandle;
using VH = Mesh2::VertexHandle;

// The Delaunay triangulation of n random points in [-1, 1]^2: valid.
Mesh2 randomMesh(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<dvec2> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng)};
  return delaunay2(p).mesh;
}

int boundaryEdges(const Mesh2& mesh, FH f) {
  int n = 0;
  for (auto e : mesh.fe_range(f))
    n += mesh.is_boundary(e) ? 1 : 0;
  return n;
}

bool allVerticesInterior(const Mesh2& mesh, FH f) {
  for (auto v : mesh.fv_range(f))
    if (mesh.is_boundary(v))
      return false;
  return true;
}

// A triangle with `edges` boundary edges whose vertices off those edges are
// interior (so that deleting it leaves one vertex more on the boundary, or a
// hole), or an invalid handle.
FH faceWith(const Mesh2& mesh, int edges) {
  for (auto f : mesh.faces()) {
    if (boundaryEdges(mesh, f) != edges)
      continue;
    if (edges == 0 && allVerticesInterior(mesh, f))
      return f;
    if (edges == 1) {
      for (auto h : mesh.fh_range(f))
        if (mesh.is_boundary(mesh.edge_handle(h))) {
          const VH apex = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
          if (!mesh.is_boundary(apex))
            return f;
        }
    }
  }
  return FH();
}

// A random mesh less one triangle with `edges` boundary edges (faceWith):
// 0 leaves a hole, 1 a dent in the boundary.
Mesh2 withTriangleRemoved(std::uint64_t seed, int edges) {
  Mesh2 m = randomMesh(300, seed);
  const FH f = faceWith(m, edges);
  EXPECT_TRUE(f.is_valid()) << "no triangle with " << edges << " boundary edges";
  if (f.is_valid()) {
    m.delete_face(f, false);
    m.garbage_collection();
  }
  return m;
}

HH someInteriorHalfedge(const Mesh2& mesh) {
  for (auto h : mesh.halfedges())
    if (!mesh.is_boundary(mesh.edge_handle(h)))
      return h;
  return HH();
}

TEST(Validate2, ValidMeshesPass) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Mesh2 m = randomMesh(300, seed);
    const Validation v = validate2(m);
    EXPECT_TRUE(v.ok) << allProblems(v);
    EXPECT_TRUE(v.problems.empty());
    EXPECT_EQ(v.notDelaunay, 0u);
    EXPECT_EQ(v.notPositive, 0u);
    EXPECT_TRUE(validate2(m, {.requireDelaunay = false, .requireConvexHull = false}).ok);
  }
  // A lattice: collinear points on every hull edge, cocircular quads inside.
  std::vector<dvec2> grid;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j)
      grid.push_back({i, j});
  const Validation g = validate2(delaunay2(grid).mesh);
  EXPECT_TRUE(g.ok) << allProblems(g);
  // One triangle.
  Mesh2 one;
  one.add_face(one.add_vertex({0, 0, 0}), one.add_vertex({1, 0, 0}), one.add_vertex({0, 1, 0}));
  EXPECT_TRUE(testing::passes(validate2(one)));
}

TEST(Validate2, AMeshWithoutTrianglesIsCaught) {
  EXPECT_TRUE(catches(validate2(Mesh2()), "no triangles"));

  Mesh2 points;
  for (int k = 0; k < 3; ++k)
    points.add_vertex({double(k), double(k * k), 0.0});
  EXPECT_TRUE(catches(validate2(points), "no triangles"));
}

TEST(Validate2, BrokenLinksAreCaught) {
  const Mesh2 base = randomMesh(200, 4);
  const HH h = someInteriorHalfedge(base);
  ASSERT_TRUE(h.is_valid());
  const HH next = base.next_halfedge_handle(h);

  Mesh2 prev = base; // next's prev is its own opposite, not h
  prev.set_prev_halfedge_handle(next, prev.opposite_halfedge_handle(next));
  EXPECT_TRUE(catches(validate2(prev), "prev of next differs"));

  Mesh2 face = base; // next claims the face across h
  face.set_face_handle(next, face.face_handle(face.opposite_halfedge_handle(h)));
  EXPECT_TRUE(catches(validate2(face), "face cycle leaves its face"));
}

TEST(Validate2, AQuadrilateralFaceIsCaught) {
  // Two triangles over the diagonal b-d of a square, merged into one face.
  Mesh2 m;
  const VH a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({1, 1, 0}),
           d = m.add_vertex({0, 1, 0});
  m.add_face(a, b, d);
  m.add_face(b, c, d);
  ASSERT_TRUE(validate2(m).ok) << allProblems(validate2(m));
  const HH bd = m.find_halfedge(b, d);
  ASSERT_TRUE(bd.is_valid());
  ASSERT_TRUE(m.remove_edge(m.edge_handle(bd)).is_valid());
  m.garbage_collection();
  ASSERT_EQ(m.n_faces(), 1u);
  EXPECT_TRUE(catches(validate2(m), "not a triangle"));
}

TEST(Validate2, AnIsolatedVertexIsCaught) {
  Mesh2 m = randomMesh(100, 6);
  const VH lone = m.add_vertex({0.01, 0.02, 0}); // inside the hull, in no triangle
  EXPECT_TRUE(catches(validate2(m), "isolated vertex " + std::to_string(lone.idx())));
}

TEST(Validate2, AnInvertedTriangleIsCaught) {
  Mesh2 one;
  const VH a = one.add_vertex({0, 0, 0}), b = one.add_vertex({1, 0, 0}), c = one.add_vertex({0, 1, 0});
  one.add_face(a, c, b); // clockwise
  const Validation v = validate2(one);
  EXPECT_TRUE(catches(v, "triangle 0 is not positively oriented"));
  EXPECT_EQ(v.notPositive, 1u);

  // An interior vertex reflected through the far edge of one of its
  // triangles: that triangle turns inside out, the links stay intact.
  Mesh2 m = randomMesh(200, 7);
  const FH f = faceWith(m, 0);
  ASSERT_TRUE(f.is_valid());
  const HH h = m.halfedge_handle(f);
  const VH tip = m.to_vertex_handle(h);
  const HH far = m.next_halfedge_handle(m.next_halfedge_handle(h)); // the edge opposite tip
  const dvec2 p = pos2(m, m.from_vertex_handle(far)), q = pos2(m, m.to_vertex_handle(far));
  const dvec2 mid = 0.5 * (p + q), moved = mid + (mid - pos2(m, tip));
  m.set_point(tip, {moved.x, moved.y, 0.0});
  ASSERT_LT(predicates::orient2d(pos2(m, tip), p, q), 0);
  const Validation r = validate2(m);
  EXPECT_TRUE(catches(r, "triangle " + std::to_string(f.idx()) + " is not positively oriented"));
  EXPECT_GE(r.notPositive, 1u);
}

TEST(Validate2, AFlatTriangleIsCaught) {
  // Apex c on the line through a and b, beyond b: area zero.
  Mesh2 m;
  m.add_face(m.add_vertex({0, 0, 0}), m.add_vertex({1, 1, 0}), m.add_vertex({2, 2, 0}));
  const Validation v = validate2(m);
  EXPECT_TRUE(catches(v, "not positively oriented"));
  EXPECT_EQ(v.notPositive, 1u);
}

TEST(Validate2, AHoleIsCaughtOnAConvexHullAndKeptInADomain) {
  const Mesh2 m = withTriangleRemoved(8, 0);
  EXPECT_TRUE(catches(validate2(m), "expected one boundary loop, found 2"));
  // Without the hull it is a domain with one hole, and valid as such.
  const Validation domain = validate2(m, {.requireConvexHull = false});
  EXPECT_TRUE(domain.ok) << domain.firstProblem();
}

TEST(Validate2, ABoundaryOffTheConvexHullIsCaught) {
  // One triangle on the hull taken away: its apex, an interior vertex, joins
  // the boundary, and the triangles leave a dent in the hull unfilled.
  const Mesh2 m = withTriangleRemoved(9, 1);
  const Validation v = validate2(m);
  EXPECT_TRUE(catches(v, "boundary vertices differ from the convex hull's points"));
  EXPECT_TRUE(catches(v, "boundary is not convex at"));
  // Without the convex hull the dented mesh is a valid triangulation of
  // what its boundary encloses.
  const Validation relaxed = validate2(m, {.requireConvexHull = false});
  EXPECT_TRUE(relaxed.ok) << allProblems(relaxed);
}

TEST(Validate2, AVertexDeletedButNotCollectedFailsEuler) {
  // OpenMesh counts deleted elements until garbage_collection(): the mesh has
  // one vertex more than its triangles use, and only the Euler
  // characteristic sees it (the vertex is skipped by every iteration).
  Mesh2 m = randomMesh(100, 10);
  const VH extra = m.add_vertex({0.0, 0.0, 0.0});
  m.status(extra).set_deleted(true);
  const Validation v = validate2(m);
  EXPECT_TRUE(catches(v, "Euler characteristic 2, a disk with 0 holes has 1"));
  EXPECT_EQ(v.problems.size(), 1u) << allProblems(v);
}

TEST(Validate2, TrianglesCoveringTheHullTwiceAreCaught) {
  // Seven triangles around the centre of a regular heptagon, each spanning
  // two of its sides (p0 p2, p2 p4, ... p5 p0): all positive, links and
  // boundary sound, but the fan winds twice round the centre.
  Mesh2 m;
  const VH centre = m.add_vertex({0, 0, 0});
  std::vector<VH> rim;
  for (int k = 0; k < 7; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 7.0;
    rim.push_back(m.add_vertex({std::cos(t), std::sin(t), 0}));
  }
  for (std::size_t k = 0; k < 7; ++k)
    ASSERT_TRUE(m.add_face(centre, rim[2 * k % 7], rim[(2 * k + 2) % 7]).is_valid());
  const Validation v = validate2(m, {.requireDelaunay = false});
  EXPECT_TRUE(catches(v, "boundary loop winds 2 times round the hull, not once"));
  EXPECT_EQ(v.problems.size(), 1u) << allProblems(v);
  // As a domain, too: its one boundary loop overlaps itself.
  const Validation d = validate2(m, {.requireDelaunay = false, .requireConvexHull = false});
  EXPECT_TRUE(catches(d, "2 times, not once (the boundary winds round it 2 times)")) << allProblems(d);
  EXPECT_EQ(d.problems.size(), 1u) << allProblems(d);
}

TEST(Validate2, ANonDelaunayEdgeIsCaughtAndAFlipRepairsIt) {
  // Diagonal b-d of the convex quad a b c d, with c inside the circle of abd.
  Mesh2 mesh;
  auto a = mesh.add_vertex({0, 0, 0}), b = mesh.add_vertex({2, 0, 0}), c = mesh.add_vertex({1.2, 1.2, 0}),
       d = mesh.add_vertex({0, 2, 0});
  mesh.add_face(a, b, d);
  mesh.add_face(b, c, d);
  const Validation v = validate2(mesh);
  EXPECT_TRUE(catches(v, "is not locally Delaunay"));
  EXPECT_EQ(v.notDelaunay, 1u);
  const Validation relaxed = validate2(mesh, {.requireDelaunay = false});
  EXPECT_TRUE(relaxed.ok) << allProblems(relaxed);
  EXPECT_EQ(relaxed.notDelaunay, 0u) << "not counted when not asked for";
  EXPECT_EQ(lawsonRepairAll2(mesh).flips, 1u);
  EXPECT_TRUE(testing::passes(validate2(mesh)));
}

// A vertex moved a little keeps its triangles positive but can break the
// empty circle property; whenever a brute-force check says it did, the
// checker must say so too, and count the edges.
TEST(Validate2, AMovedVertexBreakingDelaunayIsCaught) {
  const Mesh2 base = randomMesh(150, 11);
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0.0, 0.05);
  int broken = 0;
  for (auto v : base.vertices()) {
    if (base.is_boundary(v) || broken >= 5)
      continue;
    Mesh2 m = base;
    const dvec2 p = pos2(m, v) + dvec2(g(rng), g(rng));
    m.set_point(v, {p.x, p.y, 0.0});
    std::vector<std::array<dvec2, 3>> triangles;
    for (auto f : m.faces()) {
      std::array<dvec2, 3> t;
      std::size_t k = 0;
      for (auto u : m.fv_range(f))
        t[k++] = pos2(m, u);
      triangles.push_back(t);
    }
    bool positive = true;
    for (const auto& t : triangles)
      positive = positive && predicates::orient2d(t[0], t[1], t[2]) > 0;
    if (!positive)
      continue;
    bool empty = true;
    for (const auto& t : triangles)
      for (auto w : m.vertices())
        empty = empty && predicates::incircle(t[0], t[1], t[2], pos2(m, w)) <= 0;
    const Validation r = validate2(m);
    if (empty) {
      EXPECT_TRUE(r.ok) << allProblems(r);
      continue;
    }
    ++broken;
    EXPECT_TRUE(catches(r, "is not locally Delaunay")) << "vertex " << v.idx();
    EXPECT_GE(r.notDelaunay, 1u);
    EXPECT_TRUE(validate2(m, {.requireDelaunay = false}).ok);
  }
  EXPECT_GE(broken, 1); // the experiment did produce non-Delaunay cases
}

TEST(Validate2, ManyProblemsAreListedBriefly) {
  // Every triangle turned clockwise by mirroring the points in x.
  Mesh2 m = randomMesh(300, 13);
  for (auto v : m.vertices()) {
    const auto p = m.point(v);
    m.set_point(v, {-p[0], p[1], 0.0});
  }
  const Validation v = validate2(m);
  EXPECT_TRUE(catches(v, "not positively oriented"));
  EXPECT_EQ(v.notPositive, m.n_faces()) << "every one counted, a few listed";
  ASSERT_EQ(v.problems.size(), ValidationReport::kMaxListed + 1);
  EXPECT_NE(v.problems.back().find("more problems"), std::string::npos) << allProblems(v);
}

} // namespace
} // namespace vdt
