// Each flip of the 3D repair is recorded with the energy it made: checked
// against the whole complex's hyperbolic energy before and after the flip,
// computed independently of the flip's own tets; the optimiser keeps one
// mark per flip up to the cap (its counters count them all), the 3-2 marks
// are its 3-2 flips, and a vertex step keeps the marks of its own repair.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/tet_flips.h"
#include "optim/energy/flip_energy3.h"
#include "optim/energy/tet_energy.h"
#include "optim/scheme/optimizer3.h"

#include "../core/tet_test_util.h"
#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vdt {
namespace {

double complexEnergy(const TetComplex& mesh) {
  double e = 0.0;
  for (const auto& t : mesh.finiteTets())
    e += tetEnergy(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3]));
  return e;
}

TEST(FlipEnergy3, EachGainIsTheComplexsEnergyChange) {
  std::size_t heard = 0, raised = 0;
  for (std::uint64_t trial = 0; trial < 2; ++trial) {
    TetComplex mesh = trial == 0 ? delaunay3(vdt::testing::randomPoints(300, 11)).mesh
                                 : delaunay3(vdt::testing::grid(5)).mesh;
    ASSERT_GT(vdt::testing::jitter(mesh, trial == 0 ? 0.03 : 0.15, 50 + trial), 0u);
    double before = complexEnergy(mesh);
    const double start = before;
    double total = 0.0;
    lawsonRepair3(mesh, {}, nullptr, {}, [&](const FaceFlip& f, const std::vector<TetId>& created) {
      const double after = complexEnergy(mesh);
      const double gain = flipEnergyGain(mesh, f, created);
      EXPECT_NEAR(gain, after - before, 1e-12 * (1.0 + std::abs(after)));
      const FlipMark3 mark = flipMark3(mesh, f, created);
      EXPECT_EQ(mark.gain, static_cast<float>(gain));
      total += gain;
      raised += gain > 0.0 ? 1 : 0;
      ++heard;
      before = after;
    });
    // The gains add up to the repair's change of energy.
    EXPECT_NEAR(total, complexEnergy(mesh) - start, 1e-10);
  }
  EXPECT_GT(heard, 20u);
  EXPECT_GT(raised, 0u);
}

TEST(FlipEnergy3, FastIterationKeepsAMarkPerFlipUpToTheCap) {
  Optimizer3Options o;
  o.threads = 1;
  Optimizer3 opt(vdt_test::sceneMesh3("cube", 1500, 4), o);
  std::size_t flips = 0;
  for (int k = 0; k < 6; ++k) {
    const IterationRecord3 r = opt.iterate();
    flips += r.flips;
    ASSERT_EQ(r.flipMarks.size(), std::min(r.flips, kFlipMarksKept3)) << "iteration " << r.iteration;
    if (r.flips <= kFlipMarksKept3) {
      const auto removed =
          std::count_if(r.flipMarks.begin(), r.flipMarks.end(), [](const FlipMark3& m) { return m.removed; });
      EXPECT_EQ(std::size_t(removed), r.flips32);
    }
    for (const FlipMark3& m : r.flipMarks) {
      EXPECT_TRUE(std::isfinite(m.gain));
      EXPECT_LT(m.edge[0], opt.mesh().vertexCount());
      EXPECT_LT(m.edge[1], opt.mesh().vertexCount());
      EXPECT_NE(m.edge[0], m.edge[1]);
    }
    EXPECT_EQ(recordBytes(r), r.flipMarks.capacity() * sizeof(FlipMark3));
  }
  EXPECT_GT(flips, 0u);
}

TEST(FlipEnergy3, ThesisSweepCapsItsMarksAndEachStepKeepsItsOwn) {
  Optimizer3Options o;
  o.scheme = Scheme::Thesis;
  o.step = 0.02;
  o.threads = 1;
  Optimizer3 opt(vdt_test::sceneMesh3("cube", 2000, 6), o);
  const IterationRecord3 sweep = opt.iterate();
  // A large step flips more often than the cap: the marks stop there, the
  // counters do not.
  EXPECT_GT(sweep.flips, kFlipMarksKept3);
  EXPECT_EQ(sweep.flipMarks.size(), kFlipMarksKept3);
  std::size_t withFlips = 0;
  for (int k = 0; k < 200; ++k) {
    const VertexStep3 s = opt.stepVertex();
    EXPECT_EQ(s.repair.flipMarks.size(), s.repair.flips);
    withFlips += s.repair.flips > 0 ? 1 : 0;
  }
  EXPECT_GT(withFlips, 0u);
}

} // namespace
} // namespace vdt
