// The 3D quality report Q (SPEC §3): exact Delaunay test on hand-built
// configurations whose answer is known, orientation counts that never throw,
// aggregates that agree with per-tet values, and (when qhull is installed)
// qdelaunay's Delaunay tetrahedralisation of random points.
#include "core/base/errors.h"
#include "core/tet/quality3.h"
#include "core/tet/tet_complex.h"
#include "kuhn_grid_test_util.h"
#include "optim/energy/tet_energy.h"
#include "optim/report/evaluate3.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <unistd.h>

namespace vdt {
namespace {

using V3 = glm::dvec3;
using Tet = std::array<std::uint32_t, 4>;

// The Kuhn grid (kuhn_grid_test_util.h), its tets positively oriented.
// Every cube's eight corners are cospherical, so the mesh is Delaunay only
// in the non-strict sense.
TetMesh kuhnGrid(int n) {
  TetMesh mesh;
  mesh.points = testing::kuhnGridPoints(n);
  // Half of them are negative; the tests below invert some on purpose.
  mesh.tets = TetComplex::fromTets(mesh.points, testing::kuhnGridTets(n)).finiteTets();
  return mesh;
}

// The parts of two reports of the same tets that must agree exactly.
void expectSameReport(const Quality3& a, const Quality3& b) {
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.delaunay, b.delaunay);
  EXPECT_EQ(a.dihedralHistogram, b.dihedralHistogram);
  EXPECT_EQ(a.radiusRatioMin, b.radiusRatioMin);
  EXPECT_EQ(a.interiorSlivers, b.interiorSlivers);
  EXPECT_EQ(a.notDelaunayFaces, b.notDelaunayFaces);
}

// Two tets on the face abc, apexes d above and e below it.
TetMesh bipyramid(double up, double down) {
  TetMesh m;
  m.points = {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.3, 0.3, up), V3(0.3, 0.3, -down)};
  m.tets = {{0, 1, 2, 3}, {1, 0, 2, 4}};
  return m;
}

// The same five points as three tets around the edge de (the 2-3 flip).
TetMesh threeAroundEdge(double up, double down) {
  TetMesh m = bipyramid(up, down);
  m.tets = {{0, 1, 3, 4}, {1, 2, 3, 4}, {2, 0, 3, 4}};
  return m;
}

void orientAll(TetMesh& m) {
  m.tets = TetComplex::fromTets(m.points, m.tets).finiteTets();
}

TEST(Evaluate3, LocalDelaunayOnFivePoints) {
  // Apexes at ±1: the circumsphere of abcd reaches only to z ≈ −0.42 below
  // the face's centre, so e is outside; the three-tet form is then not
  // Delaunay. Apexes at ±0.1: the other way round.
  for (double h : {1.0, 0.1}) {
    SCOPED_TRACE(h);
    TetMesh two = bipyramid(h, h), three = threeAroundEdge(h, h);
    orientAll(two);
    orientAll(three);
    const Quality3 q2 = evaluate3(two), q3 = evaluate3(three);
    EXPECT_EQ(q2.delaunay, h == 1.0);
    EXPECT_EQ(q3.delaunay, h != 1.0);
    EXPECT_EQ(q2.inverted, 0u);
    EXPECT_EQ(q3.inverted, 0u);
    // The complex's adjacency gives the same answer as face matching.
    EXPECT_EQ(evaluate3(TetComplex::fromTets(two.points, two.tets)).delaunay, q2.delaunay);
    EXPECT_EQ(evaluate3(TetComplex::fromTets(three.points, three.tets)).delaunay, q3.delaunay);
  }
}

TEST(Evaluate3, FoldedPairIsNotDelaunayWhicheverTetComesFirst) {
  // Both apexes above the shared face: e (low) is inside the sphere of abcd,
  // but d is outside the sphere of abce, so one direction alone is not enough.
  TetMesh m = bipyramid(1.0, -0.1);
  for (int order = 0; order < 2; ++order) {
    SCOPED_TRACE(order);
    orientAll(m);
    EXPECT_FALSE(evaluate3(m).delaunay);
    EXPECT_FALSE(evaluate3(TetComplex::fromTets(m.points, m.tets)).delaunay);
    std::swap(m.tets[0], m.tets[1]);
  }
}

TEST(Evaluate3, GridIsDelaunayWithCosphericalCubes) {
  const TetMesh m = kuhnGrid(3);
  const Quality3 q = evaluate3(m);
  EXPECT_EQ(q.simplices, 6u * 27u);
  EXPECT_TRUE(q.delaunay);
  EXPECT_EQ(q.inverted, 0u);
  // The Kuhn tet's dihedral angles are 45°, 60° and 90° (two of each).
  EXPECT_NEAR(q.dihedralMinDeg, 45.0, 1e-12);
  EXPECT_NEAR(q.dihedralMaxDeg, 90.0, 1e-12);
  EXPECT_EQ(q.dihedralHistogram[45] + q.dihedralHistogram[44], 2 * q.simplices);
  EXPECT_EQ(q.fracMinDihedralLt10, 0.0);
  EXPECT_EQ(q.fracMaxDihedralGt160, 0.0);
  EXPECT_EQ(q.interiorSlivers, 0u);
  // A vertex pushed into a neighbouring cube's circumsphere: not Delaunay.
  TetMesh moved = m;
  moved.points[(1 * 4 + 1) * 4 + 1] += V3(0.01, 0.02, -0.015);
  EXPECT_FALSE(evaluate3(moved).delaunay);
}

TEST(Evaluate3, AggregatesAgreeWithPerTetValues) {
  TetMesh m = kuhnGrid(3);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const V3 p = m.points[v];
    if (p.x > 0 && p.y > 0 && p.z > 0 && p.x < 3 && p.y < 3 && p.z < 3)
      m.points[v] += V3(u(rng), u(rng), u(rng));
  }
  const Quality3 q = evaluate3(m);
  const std::vector<TetQuality> tq = tetQualities(m.points, m.tets);
  double energy = 0, minD = 180, maxD = 0, minS = 1, minVL = 1, minRR = 1;
  std::size_t lt10 = 0, lt20 = 0, gt160 = 0, inverted = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& v = m.tets[t];
    energy += tetEnergy(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]);
    minD = std::min(minD, tq[t].minDihedralDeg);
    maxD = std::max(maxD, tq[t].maxDihedralDeg);
    minS = std::min(minS, tq[t].minSine);
    minVL = std::min(minVL, tq[t].volumeLength);
    minRR = std::min(minRR, tq[t].radiusRatio);
    lt10 += tq[t].minDihedralDeg < 10;
    lt20 += tq[t].minDihedralDeg < 20;
    gt160 += tq[t].maxDihedralDeg > 160;
    inverted += tq[t].volumeLength <= 0;
  }
  const double n = double(m.tets.size());
  EXPECT_NEAR(q.energy, energy, 1e-13 * energy);
  EXPECT_NEAR(q.energyRatio, energy / (n * kTetEnergyMax), 1e-13);
  EXPECT_GT(q.energyRatio, 0.5);
  EXPECT_LT(q.energyRatio, 1.0);
  EXPECT_EQ(q.dihedralMinDeg, minD);
  EXPECT_EQ(q.dihedralMaxDeg, maxD);
  EXPECT_EQ(q.minSineMin, minS);
  EXPECT_EQ(q.volumeLengthMin, minVL);
  EXPECT_EQ(q.radiusRatioMin, minRR);
  EXPECT_EQ(q.fracMinDihedralLt10, double(lt10) / n);
  EXPECT_EQ(q.fracMinDihedralLt20, double(lt20) / n);
  EXPECT_EQ(q.fracMaxDihedralGt160, double(gt160) / n);
  EXPECT_EQ(q.inverted, inverted);
  ASSERT_EQ(q.dihedralHistogram.size(), 180u);
  EXPECT_EQ(std::accumulate(q.dihedralHistogram.begin(), q.dihedralHistogram.end(), std::size_t{0}),
            6 * m.tets.size());
  // The overload on a complex reads the same tets (fromTets keeps their order).
  expectSameReport(evaluate3(TetComplex::fromTets(m.points, m.tets)), q);
}

TEST(Evaluate3, SameReportForAnyThreadCount) {
  TetMesh m = kuhnGrid(6);
  testing::jitterInterior(m.points, 6, 0.2, 2);
  auto run = [&](std::size_t threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return evaluate3(m);
  };
  expectSameReport(run(1), run(2));
}

TEST(Evaluate3, InvertedAndFlatTetsAreCountedNotRejected) {
  TetMesh m = kuhnGrid(2);
  std::swap(m.tets[5][0], m.tets[5][1]); // negatively oriented
  Quality3 q = evaluate3(m);
  EXPECT_EQ(q.inverted, 1u);
  EXPECT_LT(q.volumeLengthMin, 0.0);
  EXPECT_NEAR(q.volumeLengthMin, -evaluate3(kuhnGrid(2)).volumeLengthMin, 1e-15);
  // Its faces pass the insphere test (the circumsphere does not depend on
  // orientation), but a mesh with an inverted tet is no triangulation.
  EXPECT_FALSE(q.delaunay);
  // The centre vertex moved onto the bottom face: its tets with three
  // vertices there become exactly flat, some others inverted.
  TetMesh flat = kuhnGrid(2);
  const std::uint32_t centre = (1 * 3 + 1) * 3 + 1;
  flat.points[centre] = V3(0.5, 0.5, 0);
  ASSERT_NO_THROW(q = evaluate3(flat));
  EXPECT_GT(q.inverted, 0u);
  EXPECT_FALSE(q.delaunay);
  EXPECT_EQ(q.dihedralMinDeg, 0.0);
  EXPECT_EQ(q.dihedralMaxDeg, 180.0);
  EXPECT_GT(q.dihedralHistogram[179], 0u); // 180° exactly lands in the last bin
  EXPECT_EQ(std::accumulate(q.dihedralHistogram.begin(), q.dihedralHistogram.end(), std::size_t{0}),
            6 * flat.tets.size());
  // A lone flat tet has no circumsphere, hence no Delaunay claim.
  TetMesh lone;
  lone.points = {V3(0, 0, 0), V3(1, 1, 0), V3(1, 0, 0), V3(0, 1, 0)};
  lone.tets = {{0, 1, 2, 3}};
  EXPECT_FALSE(evaluate3(lone).delaunay);
  EXPECT_EQ(evaluate3(lone).inverted, 1u);
  // A vertex id out of range is bad input.
  TetMesh bad = kuhnGrid(1);
  bad.tets[0][2] = 99;
  EXPECT_THROW(evaluate3(bad), InputError);
}

TEST(Evaluate3, RegularTetAndEmptyMesh) {
  TetMesh m;
  m.points = {V3(1, 1, 1), V3(1, -1, -1), V3(-1, 1, -1), V3(-1, -1, 1)};
  m.tets = {{0, 1, 2, 3}};
  const Quality3 q = evaluate3(m);
  EXPECT_NEAR(q.energyRatio, 1.0, 1e-14);
  EXPECT_NEAR(q.volumeLengthMin, 1.0, 1e-14);
  EXPECT_NEAR(q.radiusRatioMin, 1.0, 1e-14);
  EXPECT_NEAR(q.minSineMin, 2 * std::sqrt(2.0) / 3, 1e-14);
  EXPECT_EQ(q.dihedralHistogram[70], 6u);
  EXPECT_TRUE(q.delaunay);
  const Quality3 e = evaluate3(TetMesh{});
  EXPECT_EQ(e.simplices, 0u);
  EXPECT_EQ(e.energyRatio, 0.0);
  EXPECT_EQ(e.dihedralHistogram.size(), 180u);
}

TEST(Evaluate3, InteriorSliversNeedFourInteriorVertices) {
  TetMesh m;
  m.points = {V3(0, 0, 0), V3(1, 1, 0), V3(1, 0, 1e-3), V3(0, 1, 1e-3)};
  m.tets = {{0, 1, 2, 3}};
  EXPECT_EQ(evaluate3(m).interiorSlivers, 0u); // no flags: the faces of one tet are all boundary
  m.boundary = {0, 0, 0, 0};
  EXPECT_EQ(evaluate3(m).interiorSlivers, 1u);
  m.boundary = {0, 0, 1, 0};
  EXPECT_EQ(evaluate3(m).interiorSlivers, 0u);
}

// qdelaunay's tetrahedralisation of random points (a tool independent of
// this project) must be Delaunay. scripts/setup.sh installs qhull-bin, so a
// missing tool is a failure, as in the other qhull cross-checks.
TEST(Evaluate3, QhullDelaunayIsDelaunay) {
  ASSERT_EQ(access("/usr/bin/qdelaunay", X_OK), 0) << "qdelaunay not installed (Debian qhull-bin)";
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  TetMesh m;
  for (int k = 0; k < 300; ++k)
    m.points.push_back(V3(u(rng), u(rng), u(rng)));
  char name[] = "/tmp/vdt_eval3_XXXXXX";
  const int fd = mkstemp(name);
  ASSERT_GE(fd, 0);
  {
    FILE* f = fdopen(fd, "w");
    std::fprintf(f, "3\n%zu\n", m.points.size());
    for (const V3& p : m.points)
      std::fprintf(f, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    std::fclose(f);
  }
  FILE* out = popen(("/usr/bin/qdelaunay Qt i < " + std::string(name)).c_str(), "r");
  ASSERT_NE(out, nullptr);
  std::size_t count = 0;
  ASSERT_EQ(std::fscanf(out, "%zu", &count), 1);
  for (std::size_t k = 0; k < count; ++k) {
    Tet t;
    ASSERT_EQ(std::fscanf(out, "%u %u %u %u", &t[0], &t[1], &t[2], &t[3]), 4);
    m.tets.push_back(t);
  }
  pclose(out);
  std::remove(name);
  ASSERT_GT(m.tets.size(), m.points.size());
  orientAll(m);
  const Quality3 q = evaluate3(m);
  EXPECT_TRUE(q.delaunay);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GT(q.interiorSlivers, 0u); // random Delaunay meshes have slivers
  // Swap one interior face by a 2-3 flip where it is legal geometrically:
  // the result is a valid mesh that is not Delaunay.
  const TetComplex c = TetComplex::fromTets(m.points, m.tets);
  bool flipped = false;
  for (TetId t = 0; t < c.tetSlots() && !flipped; ++t) {
    if (!c.isFinite(t))
      continue;
    for (int i = 0; i < 4 && !flipped; ++i) {
      const TetId n = c.tetNeighbors(t)[i];
      if (!c.isFinite(n))
        continue;
      const VertexId d = c.tetVertices(t)[i], e = c.mirrorVertex(t, i);
      const int* f = kFaceVertex[i];
      const VertexId a = c.tetVertices(t)[f[0]], b = c.tetVertices(t)[f[1]], cc = c.tetVertices(t)[f[2]];
      const std::vector<Tet> three = {{a, b, d, e}, {b, cc, d, e}, {cc, a, d, e}};
      TetMesh tm;
      tm.points = m.points;
      tm.tets = three;
      const Quality3 local = evaluate3(tm);
      if (local.inverted != 0 && local.inverted != 3)
        continue; // the union is not convex across this face
      std::vector<Tet> rest;
      for (TetId s = 0; s < c.tetSlots(); ++s)
        if (c.isFinite(s) && s != t && s != n)
          rest.push_back(c.tetVertices(s));
      rest.insert(rest.end(), three.begin(), three.end());
      TetMesh fm;
      fm.points = m.points;
      fm.tets = rest;
      orientAll(fm);
      EXPECT_FALSE(evaluate3(fm).delaunay);
      flipped = true;
    }
  }
  EXPECT_TRUE(flipped);
}

} // namespace
} // namespace vdt
