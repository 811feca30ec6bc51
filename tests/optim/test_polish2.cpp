// --polish in 2D (polish2.h): on an optimised mesh it raises the smallest
// angle, never lowers it, keeps the mesh valid and Delaunay, moves no fixed
// vertex and keeps the area.
#include "core/tri/constraints2.h"
#include "core/tri/delaunay2.h"
#include "core/tri/validate2.h"
#include "optim/polish/polish2.h"
#include "optim/report/evaluate2.h"
#include "optim/scheme/hull_refine2.h"
#include "optim/scheme/optimizer2.h"

#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

namespace vdt {
namespace {

using vdt_test::meshArea;
using vdt_test::sceneMesh2;

Mesh2 optimised(const std::string& domain, std::size_t n, std::uint64_t seed) {
  Optimizer2 opt(sceneMesh2(domain, n, seed), {});
  for (int k = 0; k < 300 && !opt.converged(); ++k)
    opt.iterate();
  return opt.mesh();
}

TEST(Polish2, RaisesTheSmallestAngleAndStaysDelaunay) {
  for (const char* domain : {"disk", "disk-ring", "square"})
    for (std::uint64_t seed : {1u, 2u}) {
      const std::string what = std::string(domain) + " seed " + std::to_string(seed);
      const Mesh2 before = optimised(domain, 1500, seed);
      Mesh2 after = before;
      const PolishReport2 r = polish2(after);
      const Quality2 qb = evaluate2(before), qa = evaluate2(after);
      const Validation v = validate2(after, {.requireDelaunay = true, .requireConvexHull = true});
      EXPECT_TRUE(v.ok) << what << ": " << v.firstProblem();
      EXPECT_GE(qa.angleMinDeg, qb.angleMinDeg) << what;
      EXPECT_LE(r.belowTargetAfter, r.belowTargetBefore) << what;
      EXPECT_GT(r.moves, 0u) << what;
      EXPECT_NEAR(r.minAngleAfter, qa.angleMinDeg, 1e-9) << what;
      ASSERT_EQ(after.n_vertices(), before.n_vertices());
      for (auto w : before.vertices())
        if (isFixedVertex(before, w)) {
          ASSERT_EQ(pos2(after, w), pos2(before, w)) << what << ": fixed vertex " << w.idx() << " moved";
        }
      EXPECT_NEAR(meshArea(after), meshArea(before), 1e-12 * meshArea(before)) << what;
    }
}

TEST(Polish2, ItHasWorkToDoOnTheDisk) {
  // The default run leaves a 3.95° triangle among 10^4 points; here, at
  // 1500, the polish lifts the smallest angle by more than a degree.
  const Mesh2 before = optimised("disk", 1500, 1);
  Mesh2 after = before;
  const PolishReport2 r = polish2(after);
  EXPECT_GT(r.minAngleAfter, r.minAngleBefore + 1.0);
}

// What each part of the polish adds, on the disk with its hull refined as
// --best does it (hull_refine2.h): the ladder of targets and the moves
// through flips (a vertex of degree 3 next to the hull sits at 120° in each
// of its triangles wherever its star alone can put it) each raise the
// smallest angle on some seeds and lower it on none (2026-12-25: the ladder
// 30.5° → 35.2° on seed 4, the moves 20.8° → 27.8° on seed 2).
TEST(Polish2, TheLadderAndTheMovesThroughFlipsEachRaiseTheSmallestAngle) {
  int ladderHelped = 0, flipsHelped = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    Mesh2 mesh = sceneMesh2("disk", 2000, seed);
    refineHull2(mesh);
    Optimizer2 opt(std::move(mesh), {});
    for (int k = 0; k < 600 && !opt.converged(); ++k)
      opt.iterate();
    auto polished = [&](PolishOptions2 o) {
      Mesh2 m = opt.mesh();
      const double angle = polish2(m, o).minAngleAfter;
      const Validation v = validate2(m, {.requireDelaunay = true, .requireConvexHull = true});
      EXPECT_TRUE(v.ok) << "seed " << seed << ": " << v.firstProblem();
      return angle;
    };
    const double all = polished({});
    const double noLadder = polished({.raiseToDeg = 30.0});
    const double noFlips = polished({.throughFlips = false});
    const double neither = polished({.raiseToDeg = 30.0, .throughFlips = false});
    EXPECT_GE(all, noLadder) << "seed " << seed;
    EXPECT_GE(noFlips, neither) << "seed " << seed;
    ladderHelped += noFlips > neither ? 1 : 0;
    flipsHelped += noLadder > neither ? 1 : 0;
  }
  EXPECT_GE(ladderHelped, 1);
  EXPECT_GE(flipsHelped, 1);
}

} // namespace
} // namespace vdt
