// Restarts (restarts.h) in both dimensions: the kept mesh has at least the
// plain run's energy, is valid and Delaunay, keeps the never-worse rule
// (2D, where it covers the flips), and the same seed gives the same run.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "core/tri/delaunay2.h"
#include "core/tri/validate2.h"
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"
#include "optim/scheme/restarts.h"

#include "scene_mesh_test_util.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vdt {
namespace {

using vdt_test::sceneMesh2;
using vdt_test::sceneMesh3;

template <class Optimizer> void ascend(Optimizer& opt) {
  for (int k = 0; k < 400 && !opt.converged(); ++k)
    opt.iterate();
}

template <class Optimizer> RestartsReport restarted(Optimizer& opt, int count, std::uint64_t seed) {
  ascend(opt);
  return runRestarts(opt, RestartOptions{count, kRestartFraction, seed}, [](Optimizer& o) { ascend(o); });
}

TEST(Restarts, KeepAtLeastThePlainMaximumIn2D) {
  for (const char* domain : {"disk", "square"}) {
    Optimizer2 plain(sceneMesh2(domain, 500, 3), {}), opt(sceneMesh2(domain, 500, 3), {});
    const Quality2 before = evaluate2(opt.mesh());
    ascend(plain);
    const RestartsReport r = restarted(opt, 3, 7);
    EXPECT_EQ(r.tried, 3);
    ASSERT_EQ(r.energies.size(), 4u);
    EXPECT_EQ(r.energies[0], plain.energy()) << domain; // the first run is the plain one
    EXPECT_GE(opt.energy(), plain.energy()) << domain;
    EXPECT_EQ(opt.energy(), r.energies[static_cast<std::size_t>(r.bestRun)]);
    const Quality2 after = evaluate2(opt.mesh());
    EXPECT_NEAR(after.energy, opt.energy(), 1e-9 * opt.energy());
    EXPECT_GE(after.angleMinDeg, before.angleMinDeg) << domain; // never worse
    const Validation v = validate2(opt.mesh());
    EXPECT_TRUE(v.ok) << v.firstProblem();
    EXPECT_TRUE(after.delaunay);
  }
}

TEST(Restarts, FindAHigherMaximumOnARandomDisk) {
  // issue 12: maxima 0.5 % apart on one scene; three restarts find a
  // higher one here.
  Optimizer2 opt(sceneMesh2("disk", 1000, 1), {});
  const RestartsReport r = restarted(opt, 3, 1);
  EXPECT_GE(r.improved, 1);
  EXPECT_GT(opt.energy(), r.energies[0]);
}

TEST(Restarts, KeepAtLeastThePlainMaximumIn3D) {
  Optimizer3 plain(sceneMesh3("cube-shell", 400, 2), {}), opt(sceneMesh3("cube-shell", 400, 2), {});
  ascend(plain);
  const RestartsReport r = restarted(opt, 2, 5);
  EXPECT_EQ(r.tried, 2);
  EXPECT_EQ(r.energies[0], plain.energy());
  EXPECT_GE(opt.energy(), plain.energy());
  const Validation v = validate3(opt.mesh());
  EXPECT_TRUE(v.ok) << v.firstProblem();
  EXPECT_NEAR(evaluate3(opt.mesh()).energy, opt.energy(), 1e-9 * opt.energy());
}

TEST(Restarts, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  Optimizer2 a(sceneMesh2("disk", 400, 4), {}), b(sceneMesh2("disk", 400, 4), {}),
      c(sceneMesh2("disk", 400, 4), {});
  const RestartsReport ra = restarted(a, 2, 11), rb = restarted(b, 2, 11), rc = restarted(c, 2, 12);
  EXPECT_EQ(ra.energies, rb.energies);
  for (auto v : a.mesh().vertices())
    EXPECT_EQ(a.mesh().point(v), b.mesh().point(v));
  EXPECT_NE(ra.energies[1], rc.energies[1]);

  Optimizer3 d(sceneMesh3("cube", 300, 4), {}), e(sceneMesh3("cube", 300, 4), {});
  const RestartsReport rd = restarted(d, 1, 11), re = restarted(e, 1, 11);
  EXPECT_EQ(rd.energies, re.energies);
  EXPECT_EQ(d.mesh().points(), e.mesh().points());
}

TEST(Restarts, TheThesisSchemesStoppingRuleStartsAgain) {
  // A restart ascends for more than one sweep: the stall count and ε of
  // the first run do not stop it at once.
  Optimizer2Options thesis;
  thesis.scheme = Scheme::Thesis;
  thesis.step = 0.01;
  Optimizer2 opt(sceneMesh2("disk", 200, 1), thesis);
  ascend(opt);
  const int first = opt.iterations();
  const RestartsReport r =
      runRestarts(opt, RestartOptions{1, kRestartFraction, 3}, [](Optimizer2& o) { ascend(o); });
  EXPECT_EQ(r.tried, 1);
  EXPECT_GT(opt.iterations(), first + kThesisStallSweeps);
  EXPECT_GE(opt.energy(), r.energies[0]);
  EXPECT_TRUE(validate2(opt.mesh()).ok);
}

TEST(Restarts, NoRestartsLeaveTheRunAsItIs) {
  Optimizer2 opt(sceneMesh2("disk", 300, 1), {});
  ascend(opt);
  const double e = opt.energy();
  const RestartsReport r = runRestarts(opt, RestartOptions{0, kRestartFraction, 1}, [](Optimizer2&) {});
  EXPECT_EQ(r.tried, 0);
  EXPECT_EQ(opt.energy(), e);
}

} // namespace
} // namespace vdt
