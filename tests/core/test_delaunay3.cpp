// 3D Delaunay construction: exact validity (validate3) on random and
// degenerate inputs, global emptiness by brute force, agreement with qhull,
// uniqueness of the perturbed result across insertion orders, point
// location, single insertions and the 3D Hilbert order.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/exact/predicates_sos.h"
#include "core/points/merge_duplicates.h"
#include "core/points/spatial_sort.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "tet_test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

namespace vdt {
namespace {

using glm::dvec3;
using testing::grid;
using testing::randomPoints;
using testing::Tet;
namespace pred = predicates;

// The unit cube's surface on an m x m grid per face, plus `interior` random
// points inside: many points coplanar with hull faces.
std::vector<dvec3> cubeShell(int m, std::size_t interior, std::uint64_t seed) {
  std::vector<dvec3> p;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j)
      for (int k = 0; k <= m; ++k)
        if (i == 0 || i == m || j == 0 || j == m || k == 0 || k == m)
          p.push_back(dvec3{i, j, k} / double(m));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  for (std::size_t n = 0; n < interior; ++n)
    p.push_back({u(rng), u(rng), u(rng)});
  return p;
}

// The integer points with x² + y² + z² = r2: exactly cospherical.
std::vector<dvec3> integerSphere(int r2) {
  std::vector<dvec3> p;
  const int r = static_cast<int>(std::sqrt(double(r2))) + 1;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if (x * x + y * y + z * z == r2)
          p.push_back({x, y, z});
  return p;
}

std::string firstProblems(const Validation& v) {
  std::string s;
  for (const auto& p : v.problems)
    s += "\n  " + p;
  return s;
}

void expectValid(const TetComplex& m) {
  const Validation v = validate3(m);
  EXPECT_TRUE(v.ok) << firstProblems(v);
}

std::vector<Tet> sortedTets(const TetComplex& m) {
  std::vector<Tet> out = m.finiteTets();
  for (auto& t : out)
    std::sort(t.begin(), t.end());
  std::sort(out.begin(), out.end());
  return out;
}

double volume(const TetComplex& m) {
  double v = 0;
  for (const Tet& t : m.finiteTets()) {
    const dvec3 a = m.point(t[0]) - m.point(t[3]), b = m.point(t[1]) - m.point(t[3]),
                c = m.point(t[2]) - m.point(t[3]);
    v +=
        (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x)) / 6.0;
  }
  return v;
}

// Every tet's circumsphere is empty of input points: exact insphere, all
// pairs (n² · tets), so small sets only.
void expectEmptyCircumspheres(const TetComplex& m) {
  std::size_t bad = 0;
  for (const Tet& t : m.finiteTets())
    for (VertexId v = 0; v < m.vertexCount(); ++v)
      if (pred::insphere(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]), m.point(v)) > 0)
        ++bad;
  EXPECT_EQ(bad, 0u);
}

// qhull's Delaunay tets (`qdelaunay Qt i`), vertex ids in input order.
std::vector<Tet> qhullTets(const std::vector<dvec3>& pts) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto file = dir / ("vdt_qdelaunay_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(file);
    out.precision(17);
    out << "3\n" << pts.size() << "\n";
    for (const auto& p : pts)
      out << p.x << " " << p.y << " " << p.z << "\n";
  }
  const std::string cmd = "qdelaunay Qt i < '" + file.string() + "' 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string text;
  if (pipe) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe))
      text.append(buf, n);
    const int status = ::pclose(pipe);
    EXPECT_EQ(status, 0) << "qdelaunay failed (is qhull-bin installed?):\n" << text.substr(0, 500);
  } else {
    ADD_FAILURE() << "cannot run qdelaunay";
  }
  std::filesystem::remove(file);
  std::istringstream in(text);
  std::size_t count = 0;
  std::vector<Tet> tets;
  if (!(in >> count)) {
    ADD_FAILURE() << "unexpected qdelaunay output:\n" << text.substr(0, 500);
    return tets;
  }
  for (std::size_t k = 0; k < count; ++k) {
    Tet t{};
    for (auto& v : t)
      in >> v;
    std::sort(t.begin(), t.end());
    tets.push_back(t);
  }
  EXPECT_TRUE(in) << "qdelaunay output ended early";
  std::sort(tets.begin(), tets.end());
  return tets;
}

TEST(Delaunay3, RandomPointsAreValid) {
  for (const auto& [n, seed] : {std::pair{5u, 1u}, {10u, 2u}, {100u, 3u}, {1000u, 4u}, {20000u, 5u}}) {
    const auto pts = randomPoints(n, seed);
    const auto r = delaunay3(pts);
    EXPECT_EQ(r.mesh.vertexCount(), pts.size());
    EXPECT_EQ(r.stats.inputPoints, pts.size());
    EXPECT_EQ(r.stats.duplicates, 0u);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      ASSERT_EQ(r.vertexOfInput[i], i);
      ASSERT_EQ(r.mesh.points()[i], pts[i]);
      ASSERT_NE(r.mesh.vertexTet(static_cast<VertexId>(i)), kNoTet);
    }
    expectValid(r.mesh);
  }
}

TEST(Delaunay3, SmallSetsHaveEmptyCircumspheres) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto r = delaunay3(randomPoints(150, seed));
    expectEmptyCircumspheres(r.mesh);
  }
}

TEST(Delaunay3, SameTetsAsQhull) {
  for (std::uint64_t seed : {21u, 22u}) {
    const auto pts = randomPoints(3000, seed);
    const auto r = delaunay3(pts);
    const auto ours = sortedTets(r.mesh);
    const auto theirs = qhullTets(pts);
    EXPECT_EQ(ours.size(), theirs.size());
    EXPECT_TRUE(ours == theirs) << "the tet sets differ (seed " << seed << ")";
  }
}

TEST(Delaunay3, InsertionOrderDoesNotChangeRandomResult) {
  const auto pts = randomPoints(2000, 31);
  const auto a = sortedTets(delaunay3(pts, Delaunay3Method::Incremental, 1).mesh);
  const auto b = sortedTets(delaunay3(pts, Delaunay3Method::Incremental, 2).mesh);
  EXPECT_EQ(a, b);
}

// A lattice: every unit cube's corners are cospherical, every face plane of
// the hull holds a grid. The perturbation makes the result unique.
void checkLattice(const std::vector<dvec3>& pts, double expectedVolume) {
  const auto first = delaunay3(pts, Delaunay3Method::Incremental, 1);
  expectValid(first.mesh);
  EXPECT_GT(first.stats.degenerateTies, 0u);
  EXPECT_NEAR(volume(first.mesh), expectedVolume, 1e-9 * expectedVolume);
  const auto tets = sortedTets(first.mesh);
  for (std::uint64_t seed : {2u, 3u, 77u}) {
    const auto other = delaunay3(pts, Delaunay3Method::Incremental, seed);
    EXPECT_EQ(sortedTets(other.mesh), tets) << "seed " << seed;
  }
  // The input order must not matter either.
  std::vector<dvec3> reversed(pts.rbegin(), pts.rend());
  const auto rev = delaunay3(reversed, Delaunay3Method::Incremental, 1);
  std::vector<Tet> mapped;
  for (Tet t : rev.mesh.finiteTets()) {
    for (auto& v : t)
      v = static_cast<VertexId>(pts.size() - 1 - v);
    std::sort(t.begin(), t.end());
    mapped.push_back(t);
  }
  std::sort(mapped.begin(), mapped.end());
  EXPECT_EQ(mapped, tets);
}

TEST(Delaunay3, Lattice6IsValidAndUnique) {
  checkLattice(grid(6), 125.0);
}

TEST(Delaunay3, Lattice10IsValidAndUnique) {
  checkLattice(grid(10), 729.0);
}

TEST(Delaunay3, LatticeWithRandomInteriorPointsIsValidAndUnique) {
  auto pts = grid(6);
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  for (int k = 0; k < 300; ++k)
    pts.push_back({u(rng), u(rng), u(rng)});
  checkLattice(pts, 125.0);
}

TEST(Delaunay3, CospherePointsAreValidAndUnique) {
  const auto pts = integerSphere(146);
  ASSERT_EQ(pts.size(), 192u);
  const auto r = delaunay3(pts, Delaunay3Method::Incremental, 1);
  expectValid(r.mesh);
  // Every point is on the hull.
  for (VertexId v = 0; v < r.mesh.vertexCount(); ++v)
    EXPECT_TRUE(r.mesh.isOnHull(v));
  for (std::uint64_t seed : {2u, 3u})
    EXPECT_EQ(sortedTets(delaunay3(pts, Delaunay3Method::Incremental, seed).mesh), sortedTets(r.mesh));
  // With the centre added, it is the only interior vertex.
  auto withCentre = pts;
  withCentre.push_back({0, 0, 0});
  const auto c = delaunay3(withCentre);
  expectValid(c.mesh);
  EXPECT_FALSE(c.mesh.isOnHull(static_cast<VertexId>(pts.size())));
}

TEST(Delaunay3, CubeShellIsValidAndUnique) {
  const auto pts = cubeShell(8, 500, 51);
  const auto r = delaunay3(pts, Delaunay3Method::Incremental, 1);
  expectValid(r.mesh);
  EXPECT_NEAR(volume(r.mesh), 1.0, 1e-9);
  // Boundary flags: exactly the points on the cube's surface.
  for (VertexId v = 0; v < r.mesh.vertexCount(); ++v) {
    const dvec3& p = r.mesh.point(v);
    const bool onSurface = p.x == 0 || p.x == 1 || p.y == 0 || p.y == 1 || p.z == 0 || p.z == 1;
    EXPECT_EQ(r.mesh.isOnHull(v), onSurface) << "vertex " << v;
  }
  for (std::uint64_t seed : {2u, 3u})
    EXPECT_EQ(sortedTets(delaunay3(pts, Delaunay3Method::Incremental, seed).mesh), sortedTets(r.mesh));
}

TEST(Delaunay3, PointsOnAFewPlanes) {
  // Points on three parallel planes plus a few off them: coplanar
  // insertions inside and on the hull.
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<dvec3> pts;
  for (int k = 0; k < 600; ++k)
    pts.push_back({u(rng), u(rng), double(k % 3)});
  const auto r = delaunay3(pts);
  expectValid(r.mesh);
}

TEST(Delaunay3, DuplicatesAreMerged) {
  auto pts = randomPoints(300, 71);
  std::vector<dvec3> input = pts;
  for (std::size_t k = 0; k < 100; ++k)
    input.push_back(pts[(k * 37) % pts.size()]);
  input.push_back(pts[0]);
  std::shuffle(input.begin() + 1, input.end(), std::mt19937_64(72));
  const auto r = delaunay3(input);
  EXPECT_EQ(r.stats.inputPoints, input.size());
  EXPECT_EQ(r.stats.duplicates, input.size() - pts.size());
  EXPECT_EQ(r.mesh.vertexCount(), pts.size());
  ASSERT_EQ(r.vertexOfInput.size(), input.size());
  // Vertices in first-occurrence order; each input maps to its coordinates.
  VertexId next = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const VertexId v = r.vertexOfInput[i];
    EXPECT_EQ(r.mesh.point(v), input[i]);
    if (v == next) {
      ++next;
    } else {
      EXPECT_LT(v, next) << "vertex ids must follow first occurrence";
    }
  }
  EXPECT_EQ(next, pts.size());
  expectValid(r.mesh);
}

// Duplicates are found during insertion, in BRIO order, so a later copy may
// be inserted before the first occurrence; hull corners (a cube's) are
// duplicated too. The numbering must be mergeDuplicates' and the tets those
// of the distinct points, by both methods.
TEST(Delaunay3, DuplicatesAnywhereAreNumberedByFirstOccurrence) {
  std::vector<dvec3> distinct = randomPoints(1500, 73);
  for (int k = 0; k < 8; ++k)
    distinct.push_back({k & 1, (k >> 1) & 1, (k >> 2) & 1}); // the unit cube's corners hold the hull
  std::mt19937_64 rng(74);
  std::vector<dvec3> input;
  for (const auto& p : distinct)
    for (std::uint64_t copies = 1 + rng() % 3; copies > 0; --copies)
      input.push_back(p);
  std::shuffle(input.begin(), input.end(), rng);
  const auto merged = mergeDuplicates(input);
  const auto reference = sortedTets(delaunay3(merged.points).mesh);
  for (const auto method : {Delaunay3Method::Incremental, Delaunay3Method::QuickHull}) {
    const auto r = delaunay3(input, method);
    EXPECT_EQ(r.stats.duplicates, input.size() - distinct.size());
    EXPECT_EQ(r.vertexOfInput, merged.indexOf);
    ASSERT_EQ(r.mesh.vertexCount(), merged.points.size());
    for (VertexId v = 0; v < r.mesh.vertexCount(); ++v)
      ASSERT_EQ(r.mesh.point(v), merged.points[v]);
    expectValid(r.mesh);
    EXPECT_EQ(sortedTets(r.mesh), reference);
  }
}

TEST(Delaunay3, TooFewDistinctCollinearOrCoplanarPointsAreRefused) {
  const auto message = [](const std::vector<dvec3>& pts) {
    try {
      delaunay3(pts);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const dvec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1}, e{2, 0, 0};
  EXPECT_EQ(message({a, a, a}), "need at least 4 distinct points to tetrahedralise, got 1");
  EXPECT_EQ(message({a, a, a, a, a}), "need at least 4 distinct points to tetrahedralise, got 1");
  EXPECT_EQ(message({a, b, a, b}), "need at least 4 distinct points to tetrahedralise, got 2");
  EXPECT_EQ(message({a, b, c, b, a, c}), "need at least 4 distinct points to tetrahedralise, got 3");
  EXPECT_EQ(message({a, b, e, b, e, a}), "need at least 4 distinct points to tetrahedralise, got 3");
  EXPECT_EQ(message({a, b, e, {3, 0, 0}, a}), "all 4 distinct points are collinear");
  EXPECT_EQ(message({a, b, c, {1, 1, 0}, c}), "all 4 distinct points are coplanar");
  EXPECT_EQ(message({a, a, b, c, d}), "accepted");
}

TEST(Delaunay3, DegenerateInputThrows) {
  EXPECT_THROW(delaunay3(std::vector<dvec3>{}), InputError);
  EXPECT_THROW(delaunay3(std::vector<dvec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), InputError);
  // Four points, but only three distinct.
  EXPECT_THROW(delaunay3(std::vector<dvec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}}), InputError);
  std::vector<dvec3> line, plane;
  for (int k = 0; k < 50; ++k)
    line.push_back({k, 2 * k, -k});
  for (int k = 0; k < 50; ++k)
    plane.push_back({k % 7, k / 7, 0.5 * (k % 7) + 0.25 * (k / 7)});
  EXPECT_THROW(delaunay3(line), InputError);
  EXPECT_THROW(delaunay3(plane), InputError);
  try {
    delaunay3(plane);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }
  auto nan = randomPoints(10, 81);
  nan[4].y = std::nan("");
  EXPECT_THROW(delaunay3(nan), InputError);
}

TEST(Delaunay3, LocatePointFindsAContainingTet) {
  const auto r = delaunay3(randomPoints(2000, 91));
  const TetComplex& m = r.mesh;
  std::mt19937_64 rng(92);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  std::uniform_int_distribution<TetId> hint(0, static_cast<TetId>(m.tetSlots() - 1));
  for (int k = 0; k < 2000; ++k) {
    const dvec3 q{u(rng), u(rng), u(rng)};
    std::size_t steps = 0;
    const TetId t = locatePoint(m, q, hint(rng), &steps);
    ASSERT_TRUE(m.isLive(t));
    EXPECT_GT(steps, 0u);
    const auto& v = m.tetVertices(t);
    const int inf = m.infiniteIndex(t);
    if (inf < 0) {
      for (int i = 0; i < 4; ++i) {
        const auto& f = kFaceVertex[i];
        EXPECT_GE(pred::orient3d(m.point(v[f[0]]), m.point(v[f[1]]), m.point(v[f[2]]), q), 0);
      }
    } else {
      const auto& f = kFaceVertex[inf];
      EXPECT_GT(pred::orient3d(m.point(v[f[0]]), m.point(v[f[1]]), m.point(v[f[2]]), q), 0);
    }
  }
  // A vertex is located in a tet that has it.
  for (VertexId v = 0; v < 50; ++v) {
    const TetId t = locatePoint(m, m.point(v), 0);
    for (int i = 0; i < 4; ++i) {
      const auto& f = kFaceVertex[i];
      if (m.isGhost(t))
        break;
      const auto& tv = m.tetVertices(t);
      EXPECT_GE(pred::orient3d(m.point(tv[f[0]]), m.point(tv[f[1]]), m.point(tv[f[2]]), m.point(v)), 0);
    }
  }
}

TEST(Delaunay3, InsertVertexKeepsTheComplexValid) {
  auto r = delaunay3(cubeShell(4, 100, 101));
  TetComplex& m = r.mesh;
  std::mt19937_64 rng(102);
  std::uniform_real_distribution<double> inside(0.05, 0.95), wide(-0.6, 1.6);
  std::vector<dvec3> extra;
  for (int k = 0; k < 30; ++k)
    extra.push_back({inside(rng), inside(rng), inside(rng)}); // interior
  extra.push_back({0.375, 0.625, 1.0}); // on a hull face: coplanar, inside hull faces' circumcircles
  extra.push_back({0.125, 0.0, 0.375}); // on the hull plane y = 0
  extra.push_back({0.0, 0.125, 0.0});   // on a hull edge
  for (int k = 0; k < 10; ++k)
    extra.push_back({wide(rng), wide(rng), wide(rng)}); // mostly outside
  extra.push_back({3.0, 3.0, 3.0});                     // far outside: many old hull vertices become interior
  TetId hint = 0;
  for (const dvec3& p : extra) {
    const VertexId v = m.addPoint(p);
    const TetId t = insertVertex(m, v, hint);
    ASSERT_NE(t, kNoTet) << "(" << p.x << ", " << p.y << ", " << p.z << ") was taken for a duplicate";
    ASSERT_NE(m.indexOf(t, v), -1);
    hint = t;
    if (p.y == 0.0 || p.z == 1.0 || p.x == 0.0) {
      EXPECT_TRUE(m.isOnHull(v));
    }
    const Validation check = validate3(m);
    ASSERT_TRUE(check.ok) << "after inserting (" << p.x << ", " << p.y << ", " << p.z << ")"
                          << firstProblems(check);
  }
  // The result equals the construction from scratch (uniqueness).
  EXPECT_EQ(sortedTets(m), sortedTets(delaunay3(m.points()).mesh));
  // An existing point: nothing changes.
  const auto before = sortedTets(m);
  const VertexId dup = m.addPoint(m.point(7));
  EXPECT_EQ(insertVertex(m, dup, kNoTet), kNoTet);
  EXPECT_EQ(m.vertexTet(dup), kNoTet);
  EXPECT_EQ(sortedTets(m), before);
}

TEST(Delaunay3, InsertVertexIntoALatticeOnFacesEdgesAndCentres) {
  auto r = delaunay3(grid(4));
  TetComplex& m = r.mesh;
  std::vector<dvec3> extra;
  for (double a : {0.5, 1.5, 2.5}) {
    extra.push_back({a, 0.0, 1.5}); // hull face y = 0, cocircular with a grid square
    extra.push_back({3.0, a, a});   // hull face x = 3
    extra.push_back({0.0, 0.0, a}); // hull edge
    extra.push_back({a, 1.5, 1.5}); // interior, cospherical with the cube around it
    extra.push_back({1.0, a, 2.0}); // interior grid edge midpoint
  }
  for (const dvec3& p : extra) {
    const VertexId v = m.addPoint(p);
    ASSERT_NE(insertVertex(m, v, m.vertexTet(0)), kNoTet);
    const Validation check = validate3(m);
    ASSERT_TRUE(check.ok) << "after inserting (" << p.x << ", " << p.y << ", " << p.z << ")"
                          << firstProblems(check);
  }
  EXPECT_EQ(sortedTets(m), sortedTets(delaunay3(m.points()).mesh));
}

TEST(Delaunay3, StatsAreFilled) {
  const auto r = delaunay3(randomPoints(5000, 111));
  EXPECT_GE(r.stats.walkSteps, 5000u - 4u);
  // Each insertion removes at least the tet it lands in.
  EXPECT_GE(r.stats.cavityTets, 5000u - 4u);
  EXPECT_EQ(r.stats.degenerateTies, 0u); // random doubles are in general position
  EXPECT_GT(r.mesh.bytesPerTet(), 31.9);
}

TEST(Delaunay3, QuickHullGivesTheSameTets) {
  for (const auto& pts : {randomPoints(2000, 121), grid(5), cubeShell(5, 100, 122)}) {
    const auto inc = delaunay3(pts, Delaunay3Method::Incremental);
    const auto qh = delaunay3(pts, Delaunay3Method::QuickHull);
    expectValid(qh.mesh);
    EXPECT_EQ(sortedTets(qh.mesh), sortedTets(inc.mesh));
    EXPECT_EQ(qh.vertexOfInput, inc.vertexOfInput);
  }
}

// --- 3D Hilbert order ------------------------------------------------------

TEST(SpatialSort3, HilbertIndexIsABijectionWithUnitSteps) {
  for (int order = 1; order <= 4; ++order) {
    const std::uint32_t n = 1u << order;
    std::vector<std::array<std::uint32_t, 3>> cell(std::size_t{n} * n * n, {n, n, n});
    for (std::uint32_t x = 0; x < n; ++x)
      for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t z = 0; z < n; ++z) {
          const std::uint64_t d = hilbertIndex3(x, y, z, order);
          ASSERT_LT(d, cell.size());
          ASSERT_EQ(cell[d][0], n) << "index " << d << " used twice";
          cell[d] = {x, y, z};
        }
    for (std::size_t d = 1; d < cell.size(); ++d) {
      int step = 0;
      for (int i = 0; i < 3; ++i)
        step += std::abs(static_cast<int>(cell[d][i]) - static_cast<int>(cell[d - 1][i]));
      ASSERT_EQ(step, 1) << "order " << order << ", index " << d;
    }
  }
}

// Orders 1..8 take every path through the four-level table (order % 4 = 0..3
// levels done one by one first).
TEST(SpatialSort2, HilbertIndexIsABijectionWithUnitSteps) {
  for (int order = 1; order <= 8; ++order) {
    const std::uint32_t n = 1u << order;
    std::vector<std::array<std::uint32_t, 2>> cell(std::size_t{n} * n, {n, n});
    for (std::uint32_t x = 0; x < n; ++x)
      for (std::uint32_t y = 0; y < n; ++y) {
        const std::uint64_t d = hilbertIndex2(x, y, order);
        ASSERT_LT(d, cell.size());
        ASSERT_EQ(cell[d][0], n) << "index " << d << " used twice";
        cell[d] = {x, y};
      }
    EXPECT_EQ(cell.front(), (std::array<std::uint32_t, 2>{0, 0})); // the curve starts at the origin
    for (std::size_t d = 1; d < cell.size(); ++d) {
      const int step = std::abs(static_cast<int>(cell[d][0]) - static_cast<int>(cell[d - 1][0])) +
                       std::abs(static_cast<int>(cell[d][1]) - static_cast<int>(cell[d - 1][1]));
      ASSERT_EQ(step, 1) << "order " << order << ", index " << d;
    }
  }
}

// Each BRIO round is sorted along the curve: the last (half the points) by
// the index itself, computed as brioHilbertOrder3 scales the points.
TEST(SpatialSort3, TheLastBrioRoundIsInHilbertOrder) {
  const auto pts = randomPoints(5000, 132);
  const auto order = brioHilbertOrder3(pts, 3);
  glm::dvec3 lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double scale = (double(1u << 21) - 1.0) / std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const auto key = [&](std::uint32_t i) {
    const glm::dvec3 q = (pts[i] - lo) * scale;
    return hilbertIndex3(std::uint32_t(q.x), std::uint32_t(q.y), std::uint32_t(q.z), 21);
  };
  for (std::size_t k = pts.size() / 2 + 1; k < pts.size(); ++k)
    ASSERT_LE(key(order[k - 1]), key(order[k])) << k;
}

TEST(SpatialSort3, BrioOrderIsAReproduciblePermutation) {
  const auto pts = randomPoints(5000, 131);
  const auto a = brioHilbertOrder3(pts, 1), b = brioHilbertOrder3(pts, 1), c = brioHilbertOrder3(pts, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  auto sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i)
    ASSERT_EQ(sorted[i], i);
  // The last round (half the points) follows the curve: consecutive points
  // are close, far closer than random pairs (mean distance ~0.66).
  double sum = 0;
  for (std::size_t k = a.size() / 2 + 1; k < a.size(); ++k)
    sum += glm::length(pts[a[k]] - pts[a[k - 1]]);
  EXPECT_LT(sum / double(a.size() / 2), 0.15);
}

// How delaunay2 and delaunay3 pick their first simplex from the insertion
// order: the first fitting entry from a position on moves there, the
// skipped ones keep their order behind it, and nothing moves when none fits.
TEST(SpatialSort, BringForwardMovesTheFirstFitAndKeepsTheRestInOrder) {
  using Order = std::vector<std::uint32_t>;
  Order order{7, 3, 8, 4, 9, 6, 5};
  const auto odd = [](std::uint32_t i) { return i % 2 == 1; };
  ASSERT_TRUE(bringForward(order, 2, odd));
  EXPECT_EQ(order, (Order{7, 3, 9, 8, 4, 6, 5}));
  ASSERT_TRUE(bringForward(order, 3, odd));
  EXPECT_EQ(order, (Order{7, 3, 9, 5, 8, 4, 6}));
  EXPECT_FALSE(bringForward(order, 4, odd));
  EXPECT_EQ(order, (Order{7, 3, 9, 5, 8, 4, 6}));
  ASSERT_TRUE(bringForward(order, 4, [](std::uint32_t i) { return i == 8; })); // already in place
  EXPECT_EQ(order, (Order{7, 3, 9, 5, 8, 4, 6}));
}

} // namespace
} // namespace vdt
