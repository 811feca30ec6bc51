// Sliver escape (Optimizer3::escapeSlivers): after plain convergence slivers
// remain (SPEC §1.3); the escape removes some, never lowers the energy, and
// leaves the complex valid and Delaunay.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer3.h"

#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

namespace vdt {
namespace {

using vdt_test::sceneMesh3;

TEST(SliverEscape, RemovesSliversLeftByTheAscentAndRaisesTheEnergy) {
  Optimizer3 opt(sceneMesh3("cube", 1000, 1), {});
  for (int k = 0; k < 600 && !opt.converged(); ++k)
    opt.iterate();
  const Quality3 before = evaluate3(opt.mesh());
  ASSERT_GT(before.interiorSlivers, 0u) << "the scene no longer has slivers after the ascent";
  const double e0 = opt.energy();
  const EscapeReport3 r = opt.escapeSlivers();
  EXPECT_TRUE(r.ran);
  EXPECT_EQ(r.interiorSliversBefore, before.interiorSlivers);
  const Quality3 after = evaluate3(opt.mesh());
  EXPECT_EQ(r.interiorSliversAfter, after.interiorSlivers);
  EXPECT_LT(after.interiorSlivers, before.interiorSlivers);
  EXPECT_LT(r.movableSliversAfter, r.movableSliversBefore);
  EXPECT_GT(r.movesAccepted, 0u);
  EXPECT_GE(r.movesTried, r.movesAccepted);
  EXPECT_GT(opt.energy(), e0);
  EXPECT_EQ(r.energyBefore, e0);
  EXPECT_EQ(r.energyAfter, opt.energy());
  EXPECT_NEAR(after.energy, opt.energy(), 1e-9 * opt.energy()); // the local sums add up
  EXPECT_GE(after.dihedralMinDeg, before.dihedralMinDeg);       // the worst not made worse
  EXPECT_LE(after.dihedralMaxDeg, before.dihedralMaxDeg);
  const Validation v = validate3(opt.mesh());
  EXPECT_TRUE(v.ok) << v.firstProblem();
  EXPECT_EQ(after.inverted, 0u);
}

TEST(SliverEscape, TheRunGoesOnFromTheEscapedMesh) {
  Optimizer3 opt(sceneMesh3("cube", 400, 3), {});
  for (int k = 0; k < 600 && !opt.converged(); ++k)
    opt.iterate();
  opt.escapeSlivers();
  const double e = opt.energy();
  opt.iterate();
  EXPECT_GE(opt.energy(), e); // the fast scheme's line search from there
  EXPECT_TRUE(validate3(opt.mesh()).ok);
}

} // namespace
} // namespace vdt
