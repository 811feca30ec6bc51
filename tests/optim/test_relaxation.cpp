// The ODT and CVT relaxations: their targets against independent
// computations (circumcentres equidistant from the vertices; the Voronoi
// cell of a vertex as the intersection of its bisector half-planes, or a
// box in 3D; a cube cut by planes), and the optimiser's --energy odt|cvt iterations: the mesh
// valid and Delaunay after each, every simplex positive.
#include "core/exact/predicates.h"
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "core/tri/delaunay2.h"
#include "core/tri/validate2.h"
#include "optim/energy/convex_polyhedron.h"
#include "optim/energy/relaxation.h"
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"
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
  // faces (a Delaunay star for small d). Its Voronoi cell clipped to the
  // octahedron (the domain; the cell's corners reach past its faces): the
  // centroid, measured independently by sampling a fine grid (each sample
  // in the cell when d is its nearest point and it is in the octahedron),
  // agrees to the grid's accuracy; at d = 0 the cell is the cube
  // [-1/2, 1/2]³ less its corners and the target is 0.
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
          bool nearest = std::abs(x.x) + std::abs(x.y) + std::abs(x.z) <= 1.0;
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

TEST(ConvexPolyhedron, TheUnitCubeCutByPlanesHasTheKnownVolumeAndCentroid) {
  auto expectNear = [](const glm::dvec3& got, const glm::dvec3& want, const char* what) {
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(got[a], want[a], 1e-14) << what << " axis " << a;
  };
  const ConvexPolyhedron cube = ConvexPolyhedron::box(glm::dvec3(0.0), glm::dvec3(1.0));
  EXPECT_NEAR(cube.volume(), 1.0, 1e-15);
  expectNear(cube.centroid({}), glm::dvec3(0.5), "cube");
  // x <= 0.3: a slab.
  ConvexPolyhedron slab = cube;
  slab.clip({1, 0, 0}, 0.3);
  EXPECT_NEAR(slab.volume(), 0.3, 1e-15);
  expectNear(slab.centroid({}), {0.15, 0.5, 0.5}, "slab");
  // x + y <= 1, through two edges: a prism on the right triangle.
  ConvexPolyhedron prism = cube;
  prism.clip({1, 1, 0}, 1.0);
  EXPECT_NEAR(prism.volume(), 0.5, 1e-15);
  expectNear(prism.centroid({}), {1.0 / 3.0, 1.0 / 3.0, 0.5}, "prism");
  // x + y + z <= 1, through three corners: the corner tet.
  ConvexPolyhedron corner = cube;
  corner.clip({1, 1, 1}, 1.0);
  EXPECT_NEAR(corner.volume(), 1.0 / 6.0, 1e-15);
  expectNear(corner.centroid({}), glm::dvec3(0.25), "corner");
  // x + y + z <= 1.5 through the middle: half the cube, a hexagonal cut, its
  // centroid on the diagonal; then z >= 0.5 too (-z <= -0.5), twice.
  ConvexPolyhedron half = cube;
  half.clip({1, 1, 1}, 1.5);
  EXPECT_NEAR(half.volume(), 0.5, 1e-15);
  const glm::dvec3 c = half.centroid({});
  EXPECT_NEAR(c.x, c.y, 1e-15);
  EXPECT_NEAR(c.x, c.z, 1e-15);
  EXPECT_LT(c.x, 0.5);
  // Its part with z >= 1/2: the cross-section at z is x + y <= 3/2 - z in
  // the unit square, of area (3/2 - z)² / 2, so the volume is
  // ∫_{1/2}^{1} (3/2 - z)² / 2 dz = 7/48.
  half.clip({0, 0, -1}, -0.5);
  half.clip({0, 0, -1}, -0.5); // again: nothing changes
  EXPECT_NEAR(half.volume(), 7.0 / 48.0, 1e-15);
  // Everything cut off, or nothing.
  ConvexPolyhedron none = cube;
  none.clip({1, 0, 0}, -0.1);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.centroid({7, 7, 7}), glm::dvec3(7, 7, 7));
  ConvexPolyhedron all = cube;
  all.clip({1, 0, 0}, 1.0);
  EXPECT_EQ(all.faces(), cube.faces());
}

// A Delaunay mesh of the unit cube's surface grid and random points inside,
// as a soup.
struct CubeShell {
  TetComplex mesh;
  TetSoup soup;
  CubeShell(std::size_t n, std::uint64_t seed)
      : mesh(delaunay3(makeScene({"cube-shell", n, seed})).mesh), soup(TetSoup::fromComplex(mesh)) {}
};

TEST(Relaxation, CvtIn3DAwayFromTheBoundaryTheClippedCellIsTheChamberSum) {
  // Far from the boundary relaxationTarget3 keeps the chamber sum; the
  // polyhedron of clippedCellCentroid3 with no facet to clip by is the same
  // cell, built the other way (a box cut by the bisectors).
  const CubeShell m(1500, 2);
  const auto& pos = m.mesh.points();
  int far = 0;
  for (std::uint32_t v = 0; v < m.soup.numVertices(); ++v) {
    if (m.mesh.isFixed(v) || m.soup.incStart[v] == m.soup.incStart[v + 1] ||
        !nearbyBoundary3(m.soup, v).empty())
      continue;
    ++far;
    const glm::dvec3 chambers = relaxationTarget3(Relaxation::Cvt, m.soup, pos, v);
    const glm::dvec3 cell = clippedCellCentroid3(m.soup, pos, v, {});
    // Relative to the distance from v to its target, the scale of the cell.
    const double scale = glm::length(chambers - pos[v]) + 1e-3;
    EXPECT_LT(glm::length(cell - chambers), 1e-9 * scale) << "vertex " << v;
  }
  EXPECT_GT(far, 200);
}

TEST(Relaxation, CvtIn3DNearTheBoundaryTargetsStayInsideTheDomain) {
  // Next to the cube's flat faces the Voronoi cell of an interior vertex can
  // reach past them; clipped, its centroid lies strictly inside the cube and
  // on the inner side of every boundary facet near the vertex, nearer the
  // inside than the unclipped cell's centroid.
  const CubeShell m(1500, 2);
  const auto& pos = m.mesh.points();
  // The hull's vertices are the fixed ones, and those with a boundary face.
  std::vector<char> onBoundary(m.soup.numVertices());
  for (std::uint32_t v = 0; v < m.soup.numVertices(); ++v) {
    onBoundary[v] = hasBoundaryFace3(m.soup, v) ? 1 : 0;
    ASSERT_EQ(onBoundary[v] != 0, m.mesh.isFixed(v)) << "vertex " << v;
    ASSERT_EQ(onBoundary[v] != 0, m.mesh.isOnHull(v)) << "vertex " << v; // the flags Optimizer3 passes
  }
  int near = 0, past = 0;
  for (std::uint32_t v = 0; v < m.soup.numVertices(); ++v) {
    if (m.mesh.isFixed(v) || m.soup.incStart[v] == m.soup.incStart[v + 1])
      continue;
    const auto facets = nearbyBoundary3(m.soup, v);
    // The flags computed once (as the optimiser passes them) change nothing.
    EXPECT_EQ(relaxationTarget3(Relaxation::Cvt, m.soup, pos, v, onBoundary),
              relaxationTarget3(Relaxation::Cvt, m.soup, pos, v));
    EXPECT_EQ(nearbyBoundary3(m.soup, v, onBoundary).size(), facets.size());
    if (facets.empty())
      continue;
    ++near;
    const glm::dvec3 target = relaxationTarget3(Relaxation::Cvt, m.soup, pos, v);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GT(target[a], 0.0) << "vertex " << v;
      EXPECT_LT(target[a], 1.0) << "vertex " << v;
    }
    for (const BoundaryFacet& f : facets) {
      EXPECT_TRUE(m.mesh.isFixed(f.face[0]) && m.mesh.isFixed(f.face[1]) && m.mesh.isFixed(f.face[2]));
      const glm::dvec3 a = pos[f.face[0]], b = pos[f.face[1]], c = pos[f.face[2]];
      EXPECT_GT(predicates::orient3d(a, b, c, target) * predicates::orient3d(a, b, c, pos[f.opposite]), 0)
          << "vertex " << v << ": the target is not on the domain's side of a boundary facet";
    }
    // The unclipped cell: its centroid outside the cube for some vertices,
    // farther out than the clipped one along the face it passes.
    const glm::dvec3 unclipped = clippedCellCentroid3(m.soup, pos, v, {});
    for (int a = 0; a < 3; ++a) {
      if (unclipped[a] < 0.0 || unclipped[a] > 1.0) {
        ++past;
        EXPECT_LT(std::abs(target[a] - 0.5), std::abs(unclipped[a] - 0.5)) << "vertex " << v;
      }
    }
  }
  EXPECT_GT(near, 100);
  EXPECT_GT(past, 0);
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

// Lloyd's iteration in 3D on a domain (a constrained complex, not rebuilt):
// valid after every iteration, and with the cells clipped to the cube the
// tets near its faces no longer flatten: in 40 iterations the tets below
// 10° go from 7.4% to 0.4% and the worst from 0.186° to 1.9° (unclipped:
// to 3.8%, and the worst held at 0.186° by the never-worse floor only).
TEST(Relaxation, CvtIn3DOnADomainStaysValidAndImproves) {
  TetComplex mesh = delaunay3(makeScene({"cube-shell", 800, 1})).mesh;
  mesh.setDomain(true);
  Optimizer3Options o;
  o.energy = Energy::Cvt;
  Optimizer3 opt(std::move(mesh), o);
  const Quality3 before = evaluate3(opt.mesh());
  for (int k = 0; k < 40; ++k) {
    opt.iterate();
    // A domain's complex may keep faces that are not Delaunay (stuck flips).
    ValidateOptions check;
    check.requireDelaunay = false;
    const Validation v = validate3(opt.mesh(), check);
    ASSERT_TRUE(v.ok) << "iteration " << k << ": " << v.firstProblem();
  }
  const Quality3 after = evaluate3(opt.mesh());
  EXPECT_EQ(after.inverted, 0u);
  EXPECT_GT(after.dihedralMinDeg, 5.0 * before.dihedralMinDeg);
  EXPECT_LT(after.fracMinDihedralLt10, 0.25 * before.fracMinDihedralLt10);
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
