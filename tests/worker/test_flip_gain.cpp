// Each flip the Delaunay repair makes is shown with the energy it gained:
// a Delaunay flip of a convex quadrilateral raises the Lobachevsky energy of
// its two triangles (the local form of Rivin's theorem), so every gain
// shown is positive.
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "optim/worker/worker2.h"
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

} // namespace
} // namespace vdt
