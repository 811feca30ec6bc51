// The ODT and CVT relaxations: their targets against independent
// computations (circumcentres equidistant from the vertices; the Voronoi
// cell of a vertex as the intersection of its bisector half-planes, or a
// box in 3D), and the optimiser's --energy odt|cvt iterations: the mesh
// valid and Delaunay after each, every simplex positive.
#include "core/exact/predicates.h"
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "core/tri/delaunay2.h"
#include "core/tri/validate2.h"
#include "optim/energy/relaxation.h"
#include "optim/report/evaluate2.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace vdt {
namespace {

TEST(Relaxation, CircumcentresAreEquidistant) {
  const glm::dvec2 a(0.1, 0.2), b(1.3, -0.4), c(0.7, 2.9);
  const glm::dvec2 o = circumcentre(a, b, c);
  EXPECT_NEAR(glm::length(o - a), glm::length(o - b), 1e-12);
  EXPECT_NEAR(glm::length(o - a), glm::length(o - c), 1e-12);
  const glm::dvec3 p(0.1, 0.2, 0.3), q(1.3, -0.4, 0.2), r(0.7, 2.9, -1.0), s(-0.5, 0.4, 1.7);
  const glm::dvec3 f = circumcentre(p, q, r);
  EXPECT_NEAR(glm::length(f - p), glm::length(f - q), 1e-12);
  EXPECT_NEAR(glm::length(f - p), glm::length(f - r), 1e-12);
  EXPECT_NEAR(glm::dot(f - p, glm::cross(q - p, r - p)), 0.0, 1e-12) << "in the triangle's plane";
  const glm::dvec3 t = circumcentre(p, q, r, s);
  for (const glm::dvec3& x : {q, r, s})
    EXPECT_NEAR(glm::length(t - p), glm::length(t - x), 1e-12);
}

// A vertex at `centre` inside a regular hexagon of radius 1 (six triangles).
TriangleSoup hexagonStar(const glm::dvec2& centre) {
  Mesh2 m;
  std::vector<Mesh2::VertexHandle> v{m.add_vertex({centre.x, centre.y, 0})};
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    v.push_back(m.add_vertex({std::cos(a), std::sin(a), 0}));
  }
  for (int k = 0; k < 6; ++k)
    m.add_face(v[0], v[1 + k], v[1 + (k + 1) % 6]);
  return TriangleSoup::fromMesh(m);
}

// The Voronoi cell of p among `others` (a counter-clockwise ring around p,
// the domain's boundary), clipped to the domain: a big square clipped by
// each bisector half-plane and by each ring edge's inner half-plane
// (Sutherland–Hodgman), then its area centroid.
glm::dvec2 voronoiCentroid(const glm::dvec2& p, const std::vector<glm::dvec2>& others) {
  std::vector<glm::dvec2> cell{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  std::vector<std::pair<glm::dvec2, glm::dvec2>> halfPlanes; // (point on the line, outward normal)
  for (const glm::dvec2& q : others)
    halfPlanes.push_back({0.5 * (p + q), q - p});
  for (std::size_t i = 0; i < others.size(); ++i) {
    const glm::dvec2 a = others[i], b = others[(i + 1) % others.size()];
    halfPlanes.push_back({a, glm::dvec2(b.y - a.y, a.x - b.x)}); // right of a→b: outside
  }
  for (const auto& [mid, n] : halfPlanes) {
    auto inside = [&](const glm::dvec2& x) { return glm::dot(x - mid, n) <= 0.0; };
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < cell.size(); ++i) {
      const glm::dvec2 a = cell[i], b = cell[(i + 1) % cell.size()];
      if (inside(a))
        out.push_back(a);
      if (inside(a) != inside(b)) {
        const double t = glm::dot(mid - a, n) / glm::dot(b - a, n);
        out.push_back(a + t * (b - a));
      }
    }
    cell = out;
  }
  double area = 0.0;
  glm::dvec2 c(0.0);
  for (std::size_t i = 0; i < cell.size(); ++i) {
    const glm::dvec2 a = cell[i], b = cell[(i + 1) % cell.size()];
    const double w = a.x * b.y - a.y * b.x;
    area += w;
    c += w * (a + b);
  }
  return c / (3.0 * area);
}

TEST(Relaxation, CvtTargetIsTheVoronoiCellsCentroidAlsoWithObtuseTriangles) {
  for (const glm::dvec2 centre : {glm::dvec2(0.0, 0.0), glm::dvec2(0.2, 0.1), glm::dvec2(-0.3, 0.25)}) {
    const TriangleSoup s = hexagonStar(centre);
    // The star is Delaunay (no ring vertex inside a triangle's circle), so
    // the cell is the bisectors' intersection.
    std::vector<glm::dvec2> ring(s.pos.begin() + 1, s.pos.end());
    for (const auto& t : s.tris)
      for (const glm::dvec2& x : ring)
        ASSERT_LE(predicates::incircle(s.pos[t[0]], s.pos[t[1]], s.pos[t[2]], x), 0);
    const glm::dvec2 got = relaxationTarget2(Relaxation::Cvt, s, s.pos, 0);
    const glm::dvec2 want = voronoiCentroid(centre, ring);
    EXPECT_NEAR(got.x, want.x, 1e-12) << centre.x;
    EXPECT_NEAR(got.y, want.y, 1e-12) << centre.y;
  }
  // An obtuse triangle in the star (the centre close to a ring edge, so its
  // circumcentre lies outside the triangle and the cell reaches past the
  // boundary): the cell is clipped to the hexagon, the domain, so that it
  // does not pull the vertex onto the boundary.
  const glm::dvec2 nearEdge(0.62, 0.33);
  const TriangleSoup s = hexagonStar(nearEdge);
  for (const auto& t : s.tris)
    for (std::size_t x = 1; x < s.pos.size(); ++x)
      ASSERT_LE(predicates::incircle(s.pos[t[0]], s.pos[t[1]], s.pos[t[2]], s.pos[x]), 0);
  bool obtuse = false;
  for (const auto& t : s.tris) {
    const glm::dvec2 o = circumcentre(s.pos[t[0]], s.pos[t[1]], s.pos[t[2]]);
    obtuse = obtuse || predicates::orient2d(s.pos[t[1]], s.pos[t[2]], o) < 0 ||
             predicates::orient2d(s.pos[t[0]], s.pos[t[1]], o) < 0 ||
             predicates::orient2d(s.pos[t[2]], s.pos[t[0]], o) < 0;
  }
  ASSERT_TRUE(obtuse);
  const glm::dvec2 got = relaxationTarget2(Relaxation::Cvt, s, s.pos, 0);
  const glm::dvec2 want = voronoiCentroid(nearEdge, std::vector<glm::dvec2>(s.pos.begin() + 1, s.pos.end()));
  EXPECT_NEAR(got.x, want.x, 1e-12);
  EXPECT_NEAR(got.y, want.y, 1e-12);
}

TEST(Relaxation, OdtTargetIsTheAreaWeightedMeanOfCircumcentres) {
  const TriangleSoup s = hexagonStar({0.2, -0.1});
  glm::dvec2 sum(0.0);
  double weight = 0.0;
  for (const auto& t : s.tris) {
    const glm::dvec2 a = s.pos[t[0]], b = s.pos[t[1]], c = s.pos[t[2]];
    // The circumcentre by solving |x-a|² = |x-b|² = |x-c|² as a 2x2 system.
    const double m11 = 2 * (b.x - a.x), m12 = 2 * (b.y - a.y), m21 = 2 * (c.x - a.x), m22 = 2 * (c.y - a.y);
    const double r1 = glm::dot(b, b) - glm::dot(a, a), r2 = glm::dot(c, c) - glm::dot(a, a);
    const double det = m11 * m22 - m12 * m21;
    const glm::dvec2 o((r1 * m22 - m12 * r2) / det, (m11 * r2 - r1 * m21) / det);
    const double area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    sum += area * o;
    weight += area;
  }
  const glm::dvec2 got = relaxationTarget2(Relaxation::Odt, s, s.pos, 0);
  EXPECT_NEAR(got.x, sum.x / weight, 1e-12);
  EXPECT_NEAR(got.y, sum.y / weight, 1e-12);
  // Symmetric: the centre of a regular hexagon stays.
  const TriangleSoup r = hexagonStar({0.0, 0.0});
  EXPECT_NEAR(glm::length(relaxationTarget2(Relaxation::Odt, r, r.pos, 0)), 0.0, 1e-15);
}

TEST(Relaxation, CvtTargetIn3DIsTheCentroidOfTheVoronoiCell) {
  // A vertex d near the centre of the octahedron ±e_i, joined to its eight
  // faces (a Delaunay star for small d). Its Voronoi cell's centroid,
  // measured independently by sampling a fine grid (each sample in the
  // cell when d is its nearest point), agrees to the grid's accuracy; at
  // d = 0 the cell is the cube [-1/2, 1/2]³ and the target is 0 exactly.
  for (const glm::dvec3 d : {glm::dvec3(0.0), glm::dvec3(0.1, -0.05, 0.08)}) {
    std::vector<glm::dvec3> p{d, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<std::array<std::uint32_t, 4>> tets;
    for (std::uint32_t x : {1u, 2u})
      for (std::uint32_t y : {3u, 4u})
        for (std::uint32_t z : {5u, 6u}) {
          std::array<std::uint32_t, 4> t{0, x, y, z};
          if (predicates::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0)
            std::swap(t[2], t[3]);
          tets.push_back(t);
        }
    const TetSoup s = TetSoup::fromTets(p.size(), tets);
    const glm::dvec3 got = relaxationTarget3(Relaxation::Cvt, s, p, 0);
    constexpr int kSamples = 120;
    glm::dvec3 sum(0.0);
    double count = 0.0;
    for (int i = 0; i < kSamples; ++i)
      for (int j = 0; j < kSamples; ++j)
        for (int k = 0; k < kSamples; ++k) {
          const glm::dvec3 x = -0.8 + 1.6 * (glm::dvec3(i, j, k) + 0.5) / double(kSamples);
          bool nearest = true;
          for (std::size_t q = 1; q < p.size() && nearest; ++q)
            nearest = glm::length(x - p[0]) <= glm::length(x - p[q]);
          if (nearest) {
            sum += x;
            count += 1.0;
          }
        }
    const glm::dvec3 want = sum / count;
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(got[a], want[a], 2e-3) << "axis " << a << " at d.x = " << d.x;
    if (d == glm::dvec3(0.0)) {
      EXPECT_NEAR(glm::length(got), 0.0, 1e-15);
    }
  }
}

TEST(Relaxation, OdtAndCvtIterationsKeepTheMeshValidAndDelaunay) {
  const auto pts2 = makeScene({"disk-ring", 400, 3});
  std::vector<glm::dvec2> flat;
  for (const auto& q : pts2)
    flat.emplace_back(q.x, q.y);
  for (Energy e : {Energy::Odt, Energy::Cvt}) {
    Optimizer2Options o;
    o.energy = e;
    Optimizer2 opt(delaunay2(flat).mesh, o);
    const double before = evaluate2(opt.mesh()).angleMinDeg;
    for (int k = 0; k < 15; ++k) {
      const IterationRecord2 r = opt.iterate();
      EXPECT_GT(r.maxDisplacement, 0.0) << energyName(e) << " iteration " << k;
      const Validation v = validate2(opt.mesh());
      ASSERT_TRUE(v.ok) << energyName(e) << " iteration " << k << ": " << v.firstProblem();
    }
    // Both raise the smallest angle: CVT too, now that cells are clipped to
    // the domain (unclipped, cells past the boundary pulled their vertices
    // onto it: 0.001° after 150 iterations of disk-ring 600).
    EXPECT_GT(evaluate2(opt.mesh()).angleMinDeg, before) << energyName(e);
  }
  for (Energy e : {Energy::Odt, Energy::Cvt}) {
    Optimizer3Options o;
    o.energy = e;
    Optimizer3 opt(delaunay3(makeScene({"cube", 400, 2})).mesh, o);
    for (int k = 0; k < 5; ++k) {
      const IterationRecord3 r = opt.iterate();
      EXPECT_GT(r.maxDisplacement, 0.0) << energyName(e);
      const Validation v = validate3(opt.mesh());
      ASSERT_TRUE(v.ok) << energyName(e) << " iteration " << k << ": " << v.firstProblem();
    }
  }
}

// Lloyd's iteration near the boundary: with the cells clipped to the
// domain, no triangle is flattened against it.
TEST(Relaxation, CvtKeepsTrianglesNearTheBoundaryFromFlattening) {
  std::vector<glm::dvec2> flat;
  for (const auto& q : makeScene({"disk-ring", 600, 1}))
    flat.emplace_back(q.x, q.y);
  Optimizer2Options o;
  o.energy = Energy::Cvt;
  Optimizer2 opt(delaunay2(flat).mesh, o);
  for (int k = 0; k < 150 && !opt.converged(); ++k)
    opt.iterate();
  EXPECT_GT(evaluate2(opt.mesh()).angleMinDeg, 20.0);
}

} // namespace
} // namespace vdt
