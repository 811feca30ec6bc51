// The 3D tet inspector's numbers: they agree with the quality measures and
// the snapshot's own per-tet values, and its gradient with a finite
// difference of the tet energy. How the inspector draws is checked for both
// dimensions in test_panel_inspector.cpp.
#include "ui/panels/panel_inspector3.h"

#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/quality3.h"
#include "optim/energy/tet_energy.h"
#include "optim/worker/worker3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vdt::ui {
namespace {

SnapshotPtr3 cubeSnapshot() {
  const TetComplex mesh = delaunay3(makeScene({"cube", 300, 1})).mesh;
  return std::make_shared<Snapshot3>(Snapshot3::of(mesh, 0, 1.0));
}

TEST(Inspector3, NumbersAgreeWithTheSnapshotAndTheQualityMeasures) {
  const SnapshotPtr3 s = cubeSnapshot();
  const TetMesh& m = *s->mesh;
  ASSERT_GT(m.tets.size(), 100u);
  EXPECT_FALSE(inspectTet(*s, -1).valid);
  EXPECT_FALSE(inspectTet(*s, int(m.tets.size())).valid);
  bool sawHull = false;
  for (std::size_t t = 0; t < m.tets.size(); t += 29) {
    const TetInspection r = inspectTet(*s, int(t));
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.tet, int(t));
    const auto& p = r.positions;
    const TetQuality q = tetQuality(p[0], p[1], p[2], p[3]);
    double sum = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_NEAR(r.dihedralDeg[k], q.dihedralDeg[k], 1e-9) << "tet " << t << " edge " << k;
      sum += r.dihedralDeg[k];
    }
    for (double phi : r.phiDeg)
      sum += phi;
    // E = 4π²/3 − (π/3)·Σ of the 10 angles (SPEC §1.3).
    const double fromAngles = 4.0 * std::numbers::pi * std::numbers::pi / 3.0 -
                              std::numbers::pi / 3.0 * sum * std::numbers::pi / 180.0;
    EXPECT_NEAR(r.energy, fromAngles, 1e-9) << "tet " << t;
    EXPECT_NEAR(r.energyRatio, s->values->energyRatio[t], 1e-9);
    EXPECT_NEAR(r.radiusRatio, s->values->radiusRatio[t], 1e-12);
    EXPECT_NEAR(r.minSine, q.minSine, 1e-15);
    // The angles' pulls add up to the whole gradient (their central
    // differences against the analytic gradient), the strongest marked.
    double pulls = 0.0;
    for (double share : r.pull)
      pulls += share;
    EXPECT_NEAR(pulls, 1.0, 1e-5) << "tet " << t;
    ASSERT_GE(r.strongestPull, 0);
    for (double share : r.pull)
      EXPECT_LE(share, r.pull[std::size_t(r.strongestPull)]);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(r.vertices[i], m.tets[t][i]);
      EXPECT_EQ(r.boundary[i], m.boundary[m.tets[t][i]] != 0);
      sawHull = sawHull || r.boundary[i];
      // The gradient against a central difference of the energy.
      for (int axis = 0; axis < 3; ++axis) {
        const double h = 1e-6;
        auto at = [&](double d) {
          auto q2 = p;
          q2[i][axis] += d;
          return tetEnergy(q2[0], q2[1], q2[2], q2[3]);
        };
        EXPECT_NEAR(r.gradient[i][axis], (at(h) - at(-h)) / (2.0 * h),
                    1e-5 * (1.0 + std::abs(r.gradient[i][axis])));
      }
    }
  }
  EXPECT_TRUE(sawHull) << "the sample reaches the hull";
}

} // namespace
} // namespace vdt::ui
