// Each flip the Delaunay repair makes is shown with the energy it gained:
// a Delaunay flip of a convex quadrilateral raises the Lobachevsky energy of
// its two triangles (the local form of Rivin's theorem), so every gain
// shown is positive. In 3D every snapshot carries the marks of its
// iteration's flips (up to the cap), none at iteration 0.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"
#include "optim/worker/worker2.h"
#include "optim/worker/worker3.h"
#include "worker_wait.h"

#include <cmath>
#include <gtest/gtest.h>

namespace vdt {
namespace {

TEST(FlipGain, EveryFlipShownGainedEnergy) {
  std::vector<glm::dvec2> pts;
  for (const auto& p : makeScene({"disk", 800, 3}))
    pts.push_back({p.x, p.y});
  OptimizationWorker2 worker(delaunay2(pts).mesh);
  std::size_t shown = 0, positive = 0;
  for (int k = 1; k <= 6; ++k) {
    worker.step(1);
    ASSERT_TRUE(waitFor([&] { return worker.status().idle && worker.latest()->iteration == k; }));
    const SnapshotPtr2 s = worker.latest();
    ASSERT_EQ(s->flipGain.size(), s->flippedEdges.size());
    for (float g : s->flipGain) {
      if (std::isnan(g))
        continue; // a later flip of the same iteration changed its quadrilateral
      ++shown;
      EXPECT_GE(g, 0.0f);
      positive += g > 0.0f ? 1 : 0;
    }
  }
  EXPECT_GT(shown, 10u);
  EXPECT_GT(positive, shown / 2);
}

TEST(FlipGain, A3DSnapshotCarriesItsIterationsFlipMarks) {
  OptimizationWorker3 worker(delaunay3(makeScene({"cube", 800, 2})).mesh);
  ASSERT_TRUE(waitFor([&] { return worker.latest() != nullptr; }));
  EXPECT_TRUE(worker.latest()->flips.empty()) << "iteration 0 made no flips";
  std::size_t marked = 0;
  for (int k = 1; k <= 4; ++k) {
    worker.step(1);
    ASSERT_TRUE(waitFor([&] { return worker.status().idle && worker.latest()->iteration == k; }));
    const SnapshotPtr3 s = worker.latest();
    EXPECT_EQ(s->flips.size(), std::min(s->last.flips, kFlipMarksKept3)) << "iteration " << k;
    for (const FlipMark3& f : s->flips) {
      EXPECT_LT(f.edge[0], s->mesh->points.size());
      EXPECT_LT(f.edge[1], s->mesh->points.size());
      EXPECT_TRUE(std::isfinite(f.gain));
    }
    marked += s->flips.size();
  }
  EXPECT_GT(marked, 0u);
}

} // namespace
} // namespace vdt
