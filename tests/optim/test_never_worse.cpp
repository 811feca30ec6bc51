// The fast scheme's never-worse rule (quality_floor.h): on every scene and
// seed, the smallest angle (2D) or the dihedral extremes (3D) after each
// iteration of a default run are no worse than before, where the pure ascent
// (keepWorst off) can make them far worse. In 3D the flips after a step are
// held to it too (never_worse3.cpp): on a convex scene by taking moves back,
// on a domain by undoing the flips.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"

#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vdt {
namespace {

using vdt_test::sceneMesh2;
using vdt_test::sceneMesh3;

// The 3D floor compares cosines; evaluate3 reports degrees through acos. A tet
// whose cosine equals the floor's may read a rounding lower in degrees.
constexpr double kDegreesRounding = 1e-9;

// Every iteration of a default fast run on `mesh`: dihedral extremes within
// the input's, valid, Delaunay (convex scenes) or with its stuck faces
// counted (domains); the energy rises overall.
void expectNeverWorse3(TetComplex mesh, const std::string& what, int iterations) {
  const bool domain = mesh.isDomain();
  const Quality3 before = evaluate3(mesh);
  Optimizer3 opt(std::move(mesh), {});
  for (int k = 0; k < iterations && !opt.converged(); ++k) {
    opt.iterate();
    const Quality3 q = evaluate3(opt.mesh());
    ASSERT_GE(q.dihedralMinDeg, before.dihedralMinDeg - kDegreesRounding) << what << ", iteration " << k + 1;
    ASSERT_LE(q.dihedralMaxDeg, before.dihedralMaxDeg + kDegreesRounding) << what << ", iteration " << k + 1;
    ASSERT_EQ(q.inverted, 0u) << what;
    if (!domain) {
      ASSERT_TRUE(q.delaunay) << what << ", iteration " << k + 1;
    }
  }
  EXPECT_GT(evaluate3(opt.mesh()).energy, before.energy) << what;
}

template <class Optimizer> void run(Optimizer& opt, int iterations) {
  for (int k = 0; k < iterations && !opt.converged(); ++k)
    opt.iterate();
}

TEST(NeverWorse, TheSmallestAngleNeverDropsIn2D) {
  for (const char* domain : {"disk", "disk-ring", "square"})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      Optimizer2 opt(sceneMesh2(domain, 400, seed), {});
      const Quality2 before = evaluate2(opt.mesh());
      run(opt, 300);
      const Quality2 after = evaluate2(opt.mesh());
      EXPECT_GE(after.angleMinDeg, before.angleMinDeg) << domain << " seed " << seed;
      EXPECT_GT(after.energy, before.energy) << domain << " seed " << seed;
      EXPECT_TRUE(after.delaunay);
    }
}

// Input whose worst angle is below what a cosine resolves (about 1e-8 rad,
// where cos rounds to 1): 300 points within 1e-9 of the x axis under 300
// random ones, worst angle 1.9e-10°. The floor compares sines, which
// still tell such a triangle from a flatter one; with cosines the run ended
// at 5e-21°.
TEST(NeverWorse, TheFloorHoldsForAnglesACosineCannotResolve) {
  std::vector<glm::dvec2> points;
  std::uint64_t state = 12345;
  auto uniform = [&state] { // splitmix64: the same points on every library
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < 300; ++k) {
    const double x = uniform();
    points.emplace_back(x, 1e-9 * uniform());
  }
  for (int k = 0; k < 300; ++k) {
    const double x = uniform();
    points.emplace_back(x, uniform());
  }
  Optimizer2 opt(delaunay2(points).mesh, {});
  const Quality2 before = evaluate2(opt.mesh());
  ASSERT_LT(before.angleMinDeg, 1e-9); // below what a cosine resolves
  run(opt, 300);
  const Quality2 after = evaluate2(opt.mesh());
  EXPECT_GE(after.angleMinDeg, before.angleMinDeg);
  EXPECT_TRUE(after.delaunay);
}

// The same in 3D: 150 points within 1e-9 of the plane z = 0 under 150
// random ones make tets whose smallest dihedral angle (3.1e-10°) a cosine
// rounds to 1; the floor measures such extremes by atan2 of sine and cosine
// (with cosines the run ended at 7.9e-25°).
TEST(NeverWorse, TheDihedralFloorHoldsForAnglesACosineCannotResolve) {
  std::vector<glm::dvec3> points;
  std::uint64_t state = 777;
  auto uniform = [&state] {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < 300; ++k) {
    const double x = uniform(), y = uniform(), z = uniform();
    points.emplace_back(x, y, k < 150 ? 1e-9 * z : z);
  }
  const TetComplex mesh = delaunay3(points).mesh;
  const Quality3 before = evaluate3(mesh);
  ASSERT_LT(before.dihedralMinDeg, 1e-6); // below what a cosine resolves
  Optimizer3 opt(mesh, {});
  run(opt, 200);
  const Quality3 after = evaluate3(opt.mesh());
  EXPECT_GE(after.dihedralMinDeg, before.dihedralMinDeg);
  EXPECT_LE(after.dihedralMaxDeg, before.dihedralMaxDeg);
  EXPECT_EQ(after.inverted, 0u);
}

TEST(NeverWorse, ThePureAscentCanMakeTheWorstTriangleWorse) {
  // The rule has work to do: on this scene the pure ascent drives an
  // interior vertex onto a hull edge (0.0185° -> about 1e-6°).
  Optimizer2Options pure;
  pure.keepWorst = false;
  Optimizer2 plain(sceneMesh2("disk", 100, 2), pure), kept(sceneMesh2("disk", 100, 2), {});
  const double before = evaluate2(plain.mesh()).angleMinDeg;
  run(plain, 300);
  run(kept, 300);
  EXPECT_LT(evaluate2(plain.mesh()).angleMinDeg, 0.5 * before);
  EXPECT_GE(evaluate2(kept.mesh()).angleMinDeg, before);
}

// ODT and CVT keep the floor too: their damped move halves the step of a
// vertex whose move leaves an element below it, as it does for an inverted
// one. Without the rule ODT drives a vertex onto the disk's hull
// (0.508° -> 0°). CVT made slivers of a cube-shell without it too
// (0.186° -> 1e-4°) while its cells were not clipped to the domain; clipped,
// it raises the worst tet even without the rule (0.186° -> 2.2°).
TEST(NeverWorse, OdtAndCvtKeepTheFloorToo) {
  for (bool keep : {true, false}) {
    Optimizer2Options o;
    o.energy = Energy::Odt;
    o.keepWorst = keep;
    Optimizer2 opt(sceneMesh2("disk", 300, 1), o);
    const double before = evaluate2(opt.mesh()).angleMinDeg;
    run(opt, 30);
    const Quality2 after = evaluate2(opt.mesh());
    if (keep) {
      EXPECT_GE(after.angleMinDeg, before);
      EXPECT_TRUE(after.delaunay);
    } else {
      EXPECT_LT(after.angleMinDeg, 0.1 * before);
    }
  }
  for (bool keep : {true, false}) {
    Optimizer3Options o;
    o.energy = Energy::Cvt;
    o.keepWorst = keep;
    Optimizer3 opt(sceneMesh3("cube-shell", 800, 1), o);
    const Quality3 before = evaluate3(opt.mesh());
    for (int k = 0; k < 60; ++k) {
      opt.iterate();
      if (!keep)
        continue;
      const Quality3 q = evaluate3(opt.mesh());
      ASSERT_GE(q.dihedralMinDeg, before.dihedralMinDeg - kDegreesRounding) << "iteration " << k + 1;
      ASSERT_LE(q.dihedralMaxDeg, before.dihedralMaxDeg + kDegreesRounding) << "iteration " << k + 1;
    }
    if (!keep) {
      EXPECT_GT(evaluate3(opt.mesh()).dihedralMinDeg, before.dihedralMinDeg);
    }
  }
}

TEST(NeverWorse, TheDihedralExtremesNeverWorsenIn3D) {
  for (const char* domain : {"cube", "cube-shell"})
    for (std::uint64_t seed : {1u, 2u, 3u})
      expectNeverWorse3(sceneMesh3(domain, 800, seed), std::string(domain) + " seed " + std::to_string(seed),
                        120);
}

TEST(NeverWorse, OnADomainTheFlipsKeepTheFloorThemselves) {
  // A domain's complex is not rebuilt and may keep faces not Delaunay: there
  // the repair undoes each flip that would make a tet outside the floor.
  for (std::uint64_t seed : {1u, 2u}) {
    TetComplex mesh = sceneMesh3("cube-shell", 800, seed);
    mesh.setDomain(true);
    expectNeverWorse3(std::move(mesh), "cube-shell as a domain, seed " + std::to_string(seed), 120);
  }
}

TEST(NeverWorse, ThePureAscentCanMakeTheWorstTetWorse) {
  // On this scene the pure ascent drives the smallest dihedral angle from
  // 0.005° to about 1e-16°.
  Optimizer3Options pure;
  pure.keepWorst = false;
  Optimizer3 plain(sceneMesh3("cube", 1000, 1), pure), kept(sceneMesh3("cube", 1000, 1), {});
  const double before = evaluate3(plain.mesh()).dihedralMinDeg;
  run(plain, 300);
  run(kept, 300);
  EXPECT_LT(evaluate3(plain.mesh()).dihedralMinDeg, 0.5 * before);
  EXPECT_GE(evaluate3(kept.mesh()).dihedralMinDeg, before - kDegreesRounding);
}

TEST(NeverWorse, AComplexRebuiltEveryIterationIsHeldToTheFloorToo) {
  // The same scene with the complex rebuilt after every step instead of
  // flipped: every tet is new then, and all of them are checked.
  Optimizer3Options rebuild;
  rebuild.alwaysRebuild = true;
  Optimizer3 kept(sceneMesh3("cube-shell", 3000, 1), rebuild);
  const double before = evaluate3(kept.mesh()).dihedralMinDeg;
  run(kept, 100);
  EXPECT_GT(kept.repairCounts().heldBack, 0u);
  EXPECT_GE(evaluate3(kept.mesh()).dihedralMinDeg, before - kDegreesRounding);
}

TEST(NeverWorse, TheFlipsAfterAStepAreHeldToTheFloorToo) {
  // Here the line search lets every move through, yet the Delaunay repair
  // after one step makes a tet flatter than the input's worst (0.088° ->
  // 0.063° before the flips were held): the repair takes those moves back.
  Optimizer3 kept(sceneMesh3("cube-shell", 3000, 1), {});
  const double before = evaluate3(kept.mesh()).dihedralMinDeg;
  run(kept, 100);
  EXPECT_GT(kept.repairCounts().heldBack, 0u);
  EXPECT_GE(evaluate3(kept.mesh()).dihedralMinDeg, before - kDegreesRounding);
}

} // namespace
} // namespace vdt
