// The 3D optimiser: energy never decreases (fast), the complex is valid and
// Delaunay after every iteration on random, lattice and cube-shell input,
// fixed vertices (the hull's, or any the caller fixes) stay put, the flip repair reaches exactly the complex
// a rebuild gives, results do not depend on the thread count, and quality improves the way the issue asks.
#include "core/base/errors.h"
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer3.h"

#include "scene_mesh_test_util.h"
#include <algorithm>

#include <gtest/gtest.h>
#include <random>

namespace vdt {
namespace {

using vdt_test::sceneMesh3;

// A lattice with jittered interior points: many nearly cospherical
// configurations, where flips are most likely to meet degenerate cases.
TetComplex jitteredLattice(int k, double jitter, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<glm::dvec3> pts;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) {
        glm::dvec3 p(i, j, l);
        const bool inside = i > 0 && j > 0 && l > 0 && i < k - 1 && j < k - 1 && l < k - 1;
        if (inside)
          p += glm::dvec3(u(rng), u(rng), u(rng));
        pts.push_back(p / double(k - 1));
      }
  return delaunay3(pts).mesh;
}

std::vector<std::array<VertexId, 4>> sortedTets(const TetComplex& m) {
  auto tets = m.finiteTets();
  for (auto& t : tets)
    std::sort(t.begin(), t.end());
  std::sort(tets.begin(), tets.end());
  return tets;
}

void expectValidDelaunay(const TetComplex& m, int iteration) {
  const Validation v = validate3(m);
  ASSERT_TRUE(v.ok) << "after iteration " << iteration << ": "
                    << (v.problems.empty() ? std::string("?") : v.problems.front());
}

void runAndCheck(TetComplex mesh, Scheme scheme, int iterations, bool energyMonotone) {
  Optimizer3Options o;
  o.scheme = scheme;
  const std::vector<glm::dvec3> start = mesh.points();
  std::vector<bool> onHull, fixed;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    onHull.push_back(mesh.isOnHull(v));
    fixed.push_back(mesh.isFixed(v));
  }
  Optimizer3 opt(std::move(mesh), o);
  double previous = opt.energy();
  for (int k = 0; k < iterations && !opt.converged(); ++k) {
    const IterationRecord3 r = opt.iterate();
    if (energyMonotone) {
      EXPECT_GE(r.energy, previous) << "iteration " << r.iteration;
    }
    previous = r.energy;
    expectValidDelaunay(opt.mesh(), r.iteration);
  }
  for (VertexId v = 0; v < start.size(); ++v) {
    EXPECT_EQ(opt.mesh().isOnHull(v), onHull[v]);
    EXPECT_EQ(opt.mesh().isFixed(v), fixed[v]);
    if (fixed[v]) {
      EXPECT_EQ(opt.mesh().point(v), start[v]) << "fixed vertex " << v << " moved";
    }
  }
}

TEST(Optimizer3Fast, RandomCubeStaysValidDelaunayAndEnergyRises) {
  runAndCheck(sceneMesh3("cube", 400, 2), Scheme::Fast, 25, true);
}

TEST(Optimizer3Fast, CubeShellStaysValidDelaunay) {
  runAndCheck(sceneMesh3("cube-shell", 600, 3), Scheme::Fast, 20, true);
}

TEST(Optimizer3Fast, JitteredLatticeStaysValidDelaunay) {
  runAndCheck(jitteredLattice(7, 0.05, 4), Scheme::Fast, 15, true);
}

TEST(Optimizer3Fast, ExactLatticeStaysValidDelaunay) {
  // Every cube of the lattice is cospherical: the starting complex is the
  // perturbed one, and the first moves leave a nearly degenerate mesh.
  runAndCheck(jitteredLattice(6, 0.0, 1), Scheme::Fast, 10, true);
}

TEST(Optimizer3Thesis, StaysValidDelaunay) {
  runAndCheck(sceneMesh3("cube", 200, 5), Scheme::Thesis, 4, false);
}

TEST(Optimizer3Thesis, VertexStepsAddUpToIterationsExactly) {
  Optimizer3Options o;
  o.scheme = Scheme::Thesis;
  o.step = 0.01;
  o.threads = 1;
  const TetComplex mesh = sceneMesh3("cube", 150, 8);
  Optimizer3 byIteration(mesh, o), byVertex(mesh, o);
  const std::size_t interior = byVertex.interiorVertexCount();
  ASSERT_GT(interior, 20u);
  for (int k = 0; k < 3; ++k)
    byIteration.iterate();
  // One and a half iterations by vertex, then whole iterations: the mix
  // visits the vertices in the same order, and the mesh is valid and
  // Delaunay after every vertex.
  std::size_t moved = 0, flips = 0;
  int completed = 0;
  for (std::size_t steps = 0; steps < interior + interior / 2; ++steps) {
    const double before = byVertex.energy();
    const VertexStep3 s = byVertex.stepVertex();
    ASSERT_NE(s.vertex, VertexStep3::kNone);
    ASSERT_FALSE(byVertex.mesh().isFixed(s.vertex));
    // Each step shows its effect: the energy is the complex's now.
    EXPECT_EQ(s.energy, byVertex.energy());
    EXPECT_EQ(s.energyChange, s.energy - before);
    const double fresh = evaluate3(byVertex.mesh()).energy;
    EXPECT_NEAR(s.energy, fresh, 1e-12 * std::abs(fresh)) << "step " << steps;
    EXPECT_EQ(byVertex.mesh().point(s.vertex), s.to);
    if (s.moved) {
      ++moved;
      EXPECT_NEAR(glm::length(s.to - s.from), o.step, 1e-12);
    } else {
      EXPECT_EQ(s.to, s.from);
    }
    flips += s.repair.flips;
    completed += s.iterationDone ? 1 : 0;
    const Validation v = validate3(byVertex.mesh());
    ASSERT_TRUE(v.ok) << "after vertex step " << steps << ": " << v.problems.front();
  }
  EXPECT_EQ(completed, 1);
  EXPECT_EQ(byVertex.verticesDoneThisIteration(), interior / 2);
  EXPECT_GT(moved, interior);
  EXPECT_GT(flips, 0u);
  byVertex.iterate(); // finishes the second iteration
  byVertex.iterate();
  EXPECT_EQ(byVertex.iterations(), 3);
  EXPECT_EQ(byVertex.mesh().points(), byIteration.mesh().points());
  EXPECT_EQ(byVertex.mesh().finiteTets(), byIteration.mesh().finiteTets());
  EXPECT_EQ(byVertex.energy(), byIteration.energy());
}

// Fixed is the caller's choice, not "on the hull": interior vertices fixed
// by hand stay where they are through flips and rebuilds, stay fixed, and
// the other interior vertices still move.
TEST(Optimizer3, FixedInteriorVerticesStayPut) {
  for (const Scheme scheme : {Scheme::Fast, Scheme::Thesis})
    for (const bool rebuild : {false, true}) {
      TetComplex mesh = sceneMesh3("cube", 300, 3);
      std::vector<VertexId> pinned;
      std::size_t free = 0;
      for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
        if (mesh.isOnHull(v))
          continue;
        if (v % 3 == 0) {
          mesh.setFixed(v, true);
          pinned.push_back(v);
        } else {
          ++free;
        }
      }
      ASSERT_GE(pinned.size(), 20u);
      const std::vector<glm::dvec3> start = mesh.points();
      Optimizer3Options o;
      o.scheme = scheme;
      o.alwaysRebuild = rebuild;
      Optimizer3 opt(std::move(mesh), o);
      EXPECT_EQ(opt.interiorVertexCount(), free);
      for (int k = 0; k < 2; ++k)
        opt.iterate();
      expectValidDelaunay(opt.mesh(), 2);
      for (VertexId v : pinned) {
        EXPECT_TRUE(opt.mesh().isFixed(v)) << "vertex " << v;
        EXPECT_FALSE(opt.mesh().isOnHull(v)) << "vertex " << v;
        EXPECT_EQ(opt.mesh().point(v), start[v]) << "fixed vertex " << v << " moved";
      }
      std::size_t moved = 0;
      for (VertexId v = 0; v < start.size(); ++v)
        moved += opt.mesh().isFixed(v) || opt.mesh().point(v) == start[v] ? 0 : 1;
      EXPECT_GT(moved, free / 2) << "the free vertices move";
    }
}

TEST(Optimizer3Fast, RefusesVertexSteps) {
  Optimizer3 opt(sceneMesh3("cube", 60, 1), {});
  EXPECT_THROW(opt.stepVertex(), InputError);
}

TEST(Optimizer3Fast, FlipRepairEqualsRebuild) {
  // The perturbed Delaunay tetrahedralisation is unique: whatever the flips
  // did, it must be the complex that rebuilding from the moved points gives.
  Optimizer3Options flipsFirst, rebuildAlways;
  rebuildAlways.alwaysRebuild = true;
  Optimizer3 a(sceneMesh3("cube", 500, 6), flipsFirst);
  Optimizer3 b(sceneMesh3("cube", 500, 6), rebuildAlways);
  const IterationRecord3 ra = a.iterate();
  const IterationRecord3 rb = b.iterate();
  EXPECT_GT(ra.flips, 0u) << "the first iteration of a random cube should flip";
  EXPECT_EQ(a.mesh().points(), b.mesh().points()) << "same positions before the repair";
  EXPECT_EQ(sortedTets(a.mesh()), sortedTets(b.mesh()));
  EXPECT_NEAR(ra.energy, rb.energy, 1e-12 * std::abs(ra.energy));
}

TEST(Optimizer3Fast, ThreadCountDoesNotChangeTheResult) {
  Optimizer3Options one, two;
  one.threads = 1;
  two.threads = 2;
  Optimizer3 a(sceneMesh3("cube", 300, 7), one);
  Optimizer3 b(sceneMesh3("cube", 300, 7), two);
  for (int k = 0; k < 5; ++k) {
    const IterationRecord3 ra = a.iterate(), rb = b.iterate();
    EXPECT_EQ(ra.energy, rb.energy) << "iteration " << k + 1;
  }
  EXPECT_EQ(a.mesh().points(), b.mesh().points());
}

TEST(Optimizer3Fast, FewerBadTetsOnTheCube) {
  // The target for the pure ascent, on a small cube: the fraction of
  // tets with a min dihedral angle below 10° falls by at least 70 %.
  TetComplex mesh = sceneMesh3("cube", 1000, 1);
  const Quality3 before = evaluate3(mesh);
  Optimizer3Options pure;
  pure.keepWorst = false;
  Optimizer3 opt(std::move(mesh), pure);
  for (int k = 0; k < 200 && !opt.converged(); ++k)
    opt.iterate();
  const Quality3 after = evaluate3(opt.mesh());
  EXPECT_GT(after.energy, before.energy);
  EXPECT_LE(after.fracMinDihedralLt10, 0.3 * before.fracMinDihedralLt10)
      << "before " << before.fracMinDihedralLt10 << ", after " << after.fracMinDihedralLt10;
  EXPECT_TRUE(after.delaunay);
  EXPECT_EQ(after.inverted, 0u);
}

} // namespace
} // namespace vdt
