// The optimiser schemes: energy never decreases (fast), the mesh is valid and
// Delaunay after every iteration, and the thesis' Chapter 4 findings on the
// disk-ring scene are reproduced at the converged optimum.
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "core/tri/validate2.h"
#include "optim/report/evaluate2.h"
#include "optim/scheme/optimizer2.h"

#include "scene_mesh_test_util.h"
#include <glm/geometric.hpp>

#include <gtest/gtest.h>

namespace vdt {
namespace {

using vdt_test::sceneMesh2;

std::vector<glm::dvec2> positions(const Mesh2& m) {
  std::vector<glm::dvec2> p;
  for (auto v : m.vertices())
    p.push_back(pos2(m, v));
  return p;
}

TEST(FastScheme, EnergyNeverDecreasesAndMeshStaysDelaunay) {
  Optimizer2 opt(sceneMesh2("disk", 400, 3), {});
  const auto boundaryBefore = positions(opt.mesh());
  double previous = opt.energy();
  std::size_t flips = 0;
  for (int k = 0; k < 60 && !opt.converged(); ++k) {
    const IterationRecord2 r = opt.iterate();
    EXPECT_GE(r.energy, previous) << "iteration " << r.iteration;
    previous = r.energy;
    flips += r.flips;
    const Validation v = validate2(opt.mesh());
    ASSERT_TRUE(v.ok) << "after iteration " << r.iteration << ": " << v.firstProblem();
  }
  EXPECT_GT(flips, 0u) << "a random disk should need flips while it relaxes";
  // Boundary vertices did not move.
  const auto after = positions(opt.mesh());
  for (auto v : opt.mesh().vertices()) {
    if (!opt.mesh().is_boundary(v))
      continue;
    EXPECT_EQ(after[std::size_t(v.idx())], boundaryBefore[std::size_t(v.idx())]);
  }
}

// The thesis' Chapter 4 findings on disk-ring with 1000 points. The optimum
// is unique for fixed connectivity, but flips make the Delaunay-restricted
// energy have several local maxima, so the figures vary a little with the
// seed: measured here (fast scheme, converged) the minimum angle is 22.2–28.0°
// over seeds 1–8, with at most one triangle below 25° (mostly one touching
// the fixed ring), and 0.87–0.91 of interior edges with ρ in [0.9, 1.1].
class DiskRing1000 : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(DiskRing1000, ReproducesTheThesisFindings) {
  Mesh2 mesh = sceneMesh2("disk-ring", 1000, GetParam());
  const Quality2 before = evaluate2(mesh);
  Optimizer2 opt(std::move(mesh), {});
  for (int k = 0; k < 3000 && !opt.converged(); ++k)
    opt.iterate();
  ASSERT_TRUE(opt.converged()) << "no convergence in " << opt.iterations() << " iterations";
  const Quality2 after = evaluate2(opt.mesh());
  ASSERT_TRUE(validate2(opt.mesh()).ok);
  EXPECT_TRUE(after.delaunay);
  EXPECT_EQ(after.inverted, 0u);
  EXPECT_GT(after.energy, before.energy);
  EXPECT_GT(after.angleMinDeg, 20.0);
  EXPECT_LE(after.fracMinAngleLt30 * double(after.simplices), 20.0)
      << "few triangles keep an angle below 30°";
  EXPECT_GT(after.fracAngles50to70, before.fracAngles50to70 + 0.25);
  // At the optimum most, not all, interior edges have ρ near 1 (SPEC §1.2).
  EXPECT_GT(after.crossRatioFrac09to11, 0.8);
  std::printf("disk-ring 1000 seed %llu: %d iterations, min angle %.2f -> %.2f, [50,70] %.3f -> %.3f, "
              "rho in [0.9,1.1] %.3f\n",
              static_cast<unsigned long long>(GetParam()), opt.iterations(), before.angleMinDeg,
              after.angleMinDeg, before.fracAngles50to70, after.fracAngles50to70, after.crossRatioFrac09to11);
}

INSTANTIATE_TEST_SUITE_P(Seeds, DiskRing1000, ::testing::Values(1, 2, 3, 4));

TEST(FastScheme, StopsAtAStationaryPointNotAtASmallStep) {
  // Convergence means the gradient vanishes, measured scale-free as
  // |∇_v E|·h_v with h_v the vertex's mean edge length.
  Optimizer2 opt(sceneMesh2("disk-ring", 1000, 2), {});
  for (int k = 0; k < 3000 && !opt.converged(); ++k)
    opt.iterate();
  ASSERT_TRUE(opt.converged());
  const TriangleSoup soup = TriangleSoup::fromMesh(opt.mesh());
  EnergyWorkspace2 ws;
  std::vector<glm::dvec2> grad;
  MeshEnergy2::energyGradient(soup, soup.pos, ws, grad);
  double worst = 0.0;
  for (auto v : opt.mesh().vertices()) {
    if (opt.mesh().is_boundary(v))
      continue;
    double h = 0.0;
    int n = 0;
    for (auto u : opt.mesh().vv_range(v)) {
      h += glm::length(pos2(opt.mesh(), u) - pos2(opt.mesh(), v));
      ++n;
    }
    worst = std::max(worst, glm::length(grad[std::size_t(v.idx())]) * h / n);
  }
  std::printf("max |grad|*h at convergence: %.3g\n", worst);
  EXPECT_LT(worst, 1e-3);
}

TEST(FastScheme, ResultDoesNotDependOnThreadCount) {
  Optimizer2Options one, two;
  one.threads = 1;
  two.threads = 2;
  Optimizer2 a(sceneMesh2("disk", 20000, 5), one), b(sceneMesh2("disk", 20000, 5), two);
  for (int k = 0; k < 5; ++k) {
    a.iterate();
    b.iterate();
  }
  EXPECT_EQ(a.energy(), b.energy());
  EXPECT_EQ(positions(a.mesh()), positions(b.mesh()));
}

TEST(ThesisScheme, RaisesTheEnergyOn100Points) {
  Optimizer2Options o;
  o.scheme = Scheme::Thesis;
  o.step = 1e-3;
  Optimizer2 opt(sceneMesh2("disk", 100, 2), o);
  const double e0 = opt.energy();
  for (int k = 0; k < 20; ++k) {
    const IterationRecord2 r = opt.iterate();
    const Validation v = validate2(opt.mesh());
    ASSERT_TRUE(v.ok) << "after iteration " << r.iteration << ": " << v.firstProblem();
  }
  EXPECT_GT(opt.energy(), e0);
}

TEST(ThesisScheme, VertexStepsAddUpToIterationsExactly) {
  Optimizer2Options o;
  o.scheme = Scheme::Thesis;
  o.step = 2e-3;
  Optimizer2 byIteration(sceneMesh2("disk", 150, 4), o), byVertex(sceneMesh2("disk", 150, 4), o);
  std::size_t interior = 0;
  for (auto v : byVertex.mesh().vertices())
    interior += byVertex.mesh().is_boundary(v) ? 0 : 1;
  for (int k = 0; k < 3; ++k)
    byIteration.iterate();
  std::size_t steps = 0, moved = 0;
  int completed = 0;
  // One and a half iterations by vertex, then whole iterations: the mix must
  // visit vertices in the same order.
  for (; steps < interior + interior / 2; ++steps) {
    const double before = byVertex.energy();
    const VertexStep2 s = byVertex.stepVertex();
    ASSERT_NE(s.vertex, VertexStep2::kNone);
    moved += s.moved ? 1 : 0;
    // Each step shows its effect: the energy is the mesh's now, not the
    // sweep's start.
    EXPECT_EQ(s.energy, byVertex.energy());
    EXPECT_EQ(s.energyChange, s.energy - before);
    const double fresh = evaluate2(byVertex.mesh()).energy;
    EXPECT_NEAR(s.energy, fresh, 1e-12 * std::abs(fresh)) << "step " << steps;
    if (s.moved) {
      EXPECT_NEAR(glm::length(s.to - s.from), o.step, 1e-12);
    }
    completed += s.iterationDone ? 1 : 0;
    ASSERT_TRUE(validate2(byVertex.mesh()).ok);
  }
  EXPECT_EQ(completed, 1);
  EXPECT_EQ(byVertex.verticesDoneThisIteration(), interior / 2);
  EXPECT_GT(moved, interior);
  byVertex.iterate(); // finishes the second iteration
  byVertex.iterate();
  EXPECT_EQ(byVertex.iterations(), 3);
  EXPECT_EQ(positions(byVertex.mesh()), positions(byIteration.mesh()));
  EXPECT_EQ(byVertex.energy(), byIteration.energy());
}

// With a fixed ε the thesis scheme oscillates around a maximum; its stall
// rule stops it (it ran 6490 iterations before). The ε schedule halves ε
// on each sweep without a new best and stops on the floor or the tolerance.
TEST(ThesisScheme, StopsByItsStallRuleOrItsStepSchedule) {
  Optimizer2Options o;
  o.scheme = Scheme::Thesis;
  o.step = 0.01;
  Optimizer2 fixed(sceneMesh2("disk", 200, 1), o);
  double best = fixed.energy();
  int sinceBest = 0;
  while (!fixed.converged() && fixed.iterations() < 2000) {
    const double e = fixed.iterate().energy;
    sinceBest = e > best ? 0 : sinceBest + 1;
    best = std::max(best, e);
  }
  ASSERT_TRUE(fixed.converged());
  EXPECT_EQ(fixed.stopReason(), StopReason::Stalled);
  EXPECT_EQ(sinceBest, kThesisStallSweeps);
  EXPECT_EQ(fixed.thesisStep(), o.step);

  o.stepSchedule = true;
  Optimizer2 scheduled(sceneMesh2("disk", 200, 1), o);
  const double start = scheduled.energy();
  while (!scheduled.converged() && scheduled.iterations() < 2000)
    scheduled.iterate();
  ASSERT_TRUE(scheduled.converged());
  EXPECT_TRUE(scheduled.stopReason() == StopReason::StepFloor ||
              scheduled.stopReason() == StopReason::Tolerance);
  EXPECT_LT(scheduled.thesisStep(), o.step);
  EXPECT_GT(scheduled.energy(), start);
}

TEST(FastScheme, RefusesVertexSteps) {
  Optimizer2 opt(sceneMesh2("disk", 50, 1), {});
  EXPECT_ANY_THROW(opt.stepVertex());
}

TEST(Optimizer2, ParseScheme) {
  EXPECT_EQ(parseScheme("fast"), Scheme::Fast);
  EXPECT_EQ(parseScheme("thesis"), Scheme::Thesis);
  EXPECT_ANY_THROW(parseScheme("newton"));
}

} // namespace
} // namespace vdt
