// Delaunay construction: exact validity on random, degenerate and nearly
// degenerate inputs, and agreement with CGAL where the triangulation is unique.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/points/merge_duplicates.h"
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "core/tri/flips2.h"
#include "core/tri/validate2.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

namespace vdt {
namespace {

std::vector<glm::dvec2> randomPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec2> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng)};
  return p;
}

std::vector<glm::dvec2> lattice(int m, double jitter = 0.0, std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec2> p;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      p.push_back({i + jitter * u(rng), j + jitter * u(rng)});
  return p;
}

void expectValid(const Mesh2& mesh) {
  const Validation v = validate2(mesh);
  EXPECT_TRUE(v.ok) << v.firstProblem();
  EXPECT_EQ(v.notDelaunay, 0u);
  EXPECT_EQ(v.notPositive, 0u);
}

using Triangle = std::array<int, 3>;
Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

std::set<Triangle> trianglesOf(const Mesh2& mesh) {
  std::set<Triangle> s;
  for (auto f : mesh.faces()) {
    Triangle t{};
    int k = 0;
    for (auto v : mesh.fv_range(f))
      t[static_cast<std::size_t>(k++)] = v.idx();
    s.insert(canonical(t));
  }
  return s;
}

TEST(Delaunay2, RandomPointsAreValidAndDelaunay) {
  const auto pts = randomPoints(10000, 1);
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.mesh.n_vertices(), pts.size());
  expectValid(r.mesh);
}

TEST(Delaunay2, VerticesKeepInputOrder) {
  const auto pts = randomPoints(2000, 2);
  const auto r = delaunay2(pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(r.vertexOfInput[i], i);
    EXPECT_EQ(pos2(r.mesh, Mesh2::VertexHandle(static_cast<int>(i))), pts[i]);
  }
}

TEST(Delaunay2, SameTrianglesAsCgalInGeneralPosition) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using DT = CGAL::Delaunay_triangulation_2<K>;
  const auto pts = randomPoints(5000, 3);
  const auto r = delaunay2(pts);
  DT dt;
  std::vector<std::pair<K::Point_2, int>> input;
  for (std::size_t i = 0; i < pts.size(); ++i)
    input.emplace_back(K::Point_2(pts[i].x, pts[i].y), int(i));
  std::map<DT::Vertex_handle, int> index;
  for (const auto& [p, i] : input)
    index[dt.insert(p)] = i;
  std::set<Triangle> expected;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    expected.insert(canonical({index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]}));
  EXPECT_EQ(trianglesOf(r.mesh), expected);
}

TEST(Delaunay2, LatticeHasNoFlatTriangle) {
  const auto pts = lattice(30);
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.mesh.n_faces(), 2u * 29 * 29); // every unit square split in two
  expectValid(r.mesh);
}

TEST(Delaunay2, NearlyDegenerateLattice) {
  const auto pts = lattice(30, 1e-12);
  expectValid(delaunay2(pts).mesh);
}

TEST(Delaunay2, CircleAndCentreGiveAFan) {
  std::vector<glm::dvec2> pts;
  for (int k = 0; k < 500; ++k) {
    const double t = 2 * std::numbers::pi * k / 500.0;
    pts.push_back({std::cos(t), std::sin(t)});
  }
  pts.push_back({0.0, 0.0});
  const auto r = delaunay2(pts);
  expectValid(r.mesh);
  // The centre is strictly inside every circle through three ring points,
  // so every triangle must use it.
  EXPECT_EQ(r.mesh.n_faces(), 500u);
  const auto centre = Mesh2::VertexHandle(500);
  for (auto f : r.mesh.faces()) {
    bool hasCentre = false;
    for (auto v : r.mesh.fv_range(f))
      hasCentre |= v == centre;
    EXPECT_TRUE(hasCentre);
  }
}

TEST(Delaunay2, ExactlyCocircularPointsOnly) {
  // Points on an integer circle x²+y²=25 are exactly cocircular.
  std::vector<glm::dvec2> pts{{5, 0},  {4, 3},   {3, 4},   {0, 5},  {-3, 4}, {-4, 3},
                              {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.mesh.n_faces(), pts.size() - 2);
  expectValid(r.mesh);
}

TEST(Delaunay2, DuplicatesAreMergedAndCounted) {
  auto pts = randomPoints(1000, 4);
  const auto original = pts.size();
  for (std::size_t i = 0; i < 100; ++i)
    pts.push_back(pts[i * 7]);
  pts.push_back(pts[0]);
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.stats.duplicates, 101u);
  EXPECT_EQ(r.mesh.n_vertices(), original);
  for (std::size_t i = 0; i < 100; ++i)
    EXPECT_EQ(r.vertexOfInput[original + i], r.vertexOfInput[i * 7]);
  expectValid(r.mesh);
}

// Duplicates are found during insertion, in BRIO order, so a point's later
// copy may be inserted before its first occurrence: the numbering must still
// be the contract's (distinct points by first occurrence, as mergeDuplicates
// numbers them), and the triangles those of the distinct points.
TEST(Delaunay2, DuplicatesAnywhereAreNumberedByFirstOccurrence) {
  const auto distinct = randomPoints(2000, 41);
  std::mt19937_64 rng(42);
  std::vector<glm::dvec2> pts;
  for (const auto& p : distinct)
    for (std::uint64_t copies = 1 + rng() % 3; copies > 0; --copies)
      pts.push_back(p);
  std::shuffle(pts.begin(), pts.end(), rng);
  pts.push_back({0.0, 0.0});
  pts.push_back({-0.0, 0.0}); // == (0, 0): one point
  const auto merged = mergeDuplicates(pts);
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.stats.duplicates, pts.size() - merged.points.size());
  EXPECT_EQ(r.vertexOfInput, merged.indexOf);
  ASSERT_EQ(r.mesh.n_vertices(), merged.points.size());
  for (auto v : r.mesh.vertices()) {
    const auto q = r.mesh.point(v);
    ASSERT_EQ(glm::dvec2(q[0], q[1]), merged.points[static_cast<std::size_t>(v.idx())]);
  }
  expectValid(r.mesh);
  const auto triangles = [](const Mesh2& m) {
    std::set<std::array<int, 3>> out;
    for (auto f : m.faces()) {
      std::array<int, 3> t{};
      int k = 0;
      for (auto v : m.fv_range(f))
        t[static_cast<std::size_t>(k++)] = v.idx();
      std::sort(t.begin(), t.end());
      out.insert(t);
    }
    return out;
  };
  EXPECT_EQ(triangles(r.mesh), triangles(delaunay2(merged.points).mesh));
}

TEST(Delaunay2, AGridGivenTwiceIsTheGrid) {
  auto pts = lattice(30);
  const auto once = pts.size();
  pts.insert(pts.end(), pts.rbegin(), pts.rend());
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.stats.duplicates, once);
  EXPECT_EQ(r.mesh.n_vertices(), once);
  EXPECT_EQ(r.mesh.n_faces(), 2 * 29u * 29u);
  expectValid(r.mesh);
}

TEST(Delaunay2, TooFewDistinctOrCollinearPointsAreRefused) {
  const auto message = [](const std::vector<glm::dvec2>& pts) {
    try {
      delaunay2(pts);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const glm::dvec2 a{1, 2}, b{3, 5}, c{5, 8}, d{0, 1};
  EXPECT_EQ(message({a, a}), "need at least 3 distinct points to triangulate, got 1");
  EXPECT_EQ(message({a, a, a, a}), "need at least 3 distinct points to triangulate, got 1");
  EXPECT_EQ(message({a, b, a, b, b}), "need at least 3 distinct points to triangulate, got 2");
  EXPECT_EQ(message({a, b, c, a, c, b}), "all 3 distinct points are collinear");
  EXPECT_EQ(message({a, a, b, c, d}), "accepted");
}

TEST(Delaunay2, CollinearHullPointsStayOnTheBoundary) {
  std::vector<glm::dvec3> p3 = makeScene({"square", 2000, 5});
  std::vector<glm::dvec2> pts;
  for (const auto& p : p3)
    pts.push_back({p.x, p.y});
  const auto r = delaunay2(pts);
  expectValid(r.mesh); // includes: boundary vertices == hull points, collinear ones too
  std::size_t boundary = 0;
  for (auto v : r.mesh.vertices())
    boundary += r.mesh.is_boundary(v);
  EXPECT_EQ(boundary, 4u * 45); // round(sqrt(2000)) = 45 per side
}

TEST(Delaunay2, PointsOnALineThenOffIt) {
  // Many collinear points first in any order, one point off the line: a fan.
  std::vector<glm::dvec2> pts;
  for (int i = 0; i < 50; ++i)
    pts.push_back({double(i), 2.0 * i});
  pts.push_back({10.0, -3.0});
  const auto r = delaunay2(pts);
  EXPECT_EQ(r.mesh.n_faces(), 49u);
  expectValid(r.mesh);
}

TEST(Delaunay2, RejectsCollinearAndTooFewPoints) {
  std::vector<glm::dvec2> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_THROW(delaunay2(line), InputError);
  std::vector<glm::dvec2> two{{0, 0}, {1, 1}, {0, 0}};
  EXPECT_THROW(delaunay2(two), InputError);
  std::vector<glm::dvec2> nan{{0, 0}, {1, 0}, {0, std::nan("")}};
  EXPECT_THROW(delaunay2(nan), InputError);
}

TEST(LawsonRepair2, RestoreDelaunayAfterVerticesMove) {
  auto r = delaunay2(randomPoints(3000, 6));
  Mesh2& mesh = r.mesh;
  // Move interior vertices a little, keeping every triangle positive.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 0.004);
  for (auto v : mesh.vertices()) {
    if (mesh.is_boundary(v))
      continue;
    const auto old = mesh.point(v);
    mesh.set_point(v, old + Mesh2::Point(n(rng), n(rng), 0.0));
    bool ok = true;
    for (auto f : mesh.vf_range(v)) {
      glm::dvec2 p[3];
      int k = 0;
      for (auto u : mesh.fv_range(f))
        p[k++] = pos2(mesh, u);
      ok &= predicates::orient2d(p[0], p[1], p[2]) > 0;
    }
    if (!ok)
      mesh.set_point(v, old);
  }
  ASSERT_FALSE(validate2(mesh).ok) << "the perturbation should have broken the Delaunay property";
  EXPECT_TRUE(validate2(mesh, {.requireDelaunay = false}).ok);
  const Repair2Stats fr = lawsonRepairAll2(mesh);
  EXPECT_GT(fr.flips, 0u);
  expectValid(mesh);
}

void expectSameMesh(const Mesh2& a, const Mesh2& b) {
  ASSERT_EQ(a.n_halfedges(), b.n_halfedges());
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (auto v : b.vertices()) {
    ASSERT_EQ(a.halfedge_handle(v), b.halfedge_handle(v)) << "vertex " << v.idx();
    ASSERT_EQ(a.point(v), b.point(v)) << "vertex " << v.idx();
    ASSERT_EQ(a.status(v).bits(), b.status(v).bits()) << "vertex " << v.idx();
  }
  for (auto f : b.faces()) {
    ASSERT_EQ(a.halfedge_handle(f), b.halfedge_handle(f)) << "face " << f.idx();
    ASSERT_EQ(a.status(f).bits(), b.status(f).bits()) << "face " << f.idx();
  }
  for (auto e : b.edges())
    ASSERT_EQ(a.status(e).bits(), b.status(e).bits()) << "edge " << e.idx();
  for (auto h : b.halfedges()) {
    ASSERT_EQ(a.next_halfedge_handle(h), b.next_halfedge_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.prev_halfedge_handle(h), b.prev_halfedge_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.to_vertex_handle(h), b.to_vertex_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.face_handle(h), b.face_handle(h)) << "half-edge " << h.idx();
    ASSERT_EQ(a.status(h).bits(), b.status(h).bits()) << "half-edge " << h.idx();
  }
}

// The half-edge mesh is filled in parallel blocks of faces, and with more
// than one thread its arrays are sized for the most the points can need
// while the insertion runs, then cut to the real counts (issue 14). It must
// be the mesh a single thread makes, handle for handle and flag for flag,
// since the handles fix the order every circulator and so every later sum
// follows. So must a mesh built into one that held a larger triangulation
// before (the arrays then shrink from their old contents, cleaned).
TEST(Delaunay2, TheHalfedgeMeshIsTheSameOnAnyNumberOfThreads) {
  std::vector<glm::dvec2> pts, larger;
  for (const auto& p : makeScene({"disk", 20000, 3}))
    pts.emplace_back(p.x, p.y);
  for (const auto& p : makeScene({"square", 30000, 5}))
    larger.emplace_back(p.x, p.y);
  const Mesh2 parallel = delaunay2(pts).mesh;
  Mesh2 reused;
  delaunay2Into(larger, reused);
  delaunay2Into(pts, reused);
  Mesh2 single;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    single = delaunay2(pts).mesh;
  }
  expectSameMesh(parallel, single);
  expectSameMesh(reused, single);
  EXPECT_TRUE(validate2(parallel).ok);
}

} // namespace
} // namespace vdt
