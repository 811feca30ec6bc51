// The fast scheme's never-worse rule (quality_floor.h) in 2D: on every scene
// and seed, the smallest angle after a default run is no smaller than
// before, where the pure ascent (keepWorst off) can make it far worse. (In
// 3D the rule covers the moves but not yet the flips, so no such guarantee
// is tested there.)
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "optim/report/evaluate2.h"
#include "optim/scheme/optimizer2.h"

#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vdt {
namespace {

using vdt_test::sceneMesh2;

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

} // namespace
} // namespace vdt
