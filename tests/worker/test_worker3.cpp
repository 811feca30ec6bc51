// The 3D optimisation worker: stepping gives exactly the headless run, every
// published snapshot is a valid Delaunay complex, pause leaves a whole
// iteration on show, reset and destruction do not wait for a long iteration.
#include "core/base/errors.h"
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/validate3.h"
#include "optim/scheme/optimizer3.h"
#include "optim/worker/worker3.h"
#include "worker_wait.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace vdt {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

TetComplex cubeMesh(std::size_t n, std::uint64_t seed, const std::string& domain = "cube") {
  return delaunay3(makeScene({domain, n, seed})).mesh;
}

// Built once: the big scene for the latency tests.
const TetComplex& bigMesh() {
  static const TetComplex mesh = cubeMesh(10000, 3);
  return mesh;
}

// Single-threaded, so the headless reference is the same computation.
Optimizer3Options oneThread() {
  Optimizer3Options o;
  o.threads = 1;
  return o;
}

bool idle(const OptimizationWorker3& w) {
  return w.status().idle;
}

// The snapshot's mesh, rebuilt as a complex, passes the full check.
::testing::AssertionResult validSnapshot(const Snapshot3& s) {
  if (!s.mesh || !s.values)
    return ::testing::AssertionFailure() << "snapshot without mesh or values";
  const TetMesh& m = *s.mesh;
  if (s.values->minDihedralDeg.size() != m.tets.size() || s.values->energyRatio.size() != m.tets.size() ||
      s.values->radiusRatio.size() != m.tets.size())
    return ::testing::AssertionFailure() << "per-tet arrays do not match the " << m.tets.size() << " tets";
  if (s.quality.simplices != m.tets.size())
    return ::testing::AssertionFailure() << "quality counts " << s.quality.simplices << " tets";
  try {
    const TetComplex c = TetComplex::fromTets(m.points, m.tets);
    const Validation v = validate3(c);
    if (!v.ok)
      return ::testing::AssertionFailure()
             << "iteration " << s.iteration << ": " << (v.problems.empty() ? "invalid" : v.problems.front());
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "iteration " << s.iteration << ": " << e.what();
  }
  return ::testing::AssertionSuccess();
}

TEST(Worker3, FirstSnapshotIsIterationZeroOfTheScene) {
  const TetComplex mesh = cubeMesh(400, 1);
  OptimizationWorker3 w(mesh, oneThread());
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest(); }));
  const SnapshotPtr3 s = w.latest();
  EXPECT_EQ(s->iteration, 0);
  EXPECT_EQ(s->mesh->points, mesh.points());
  EXPECT_EQ(s->mesh->tets.size(), mesh.finiteTetCount());
  EXPECT_TRUE(validSnapshot(*s));
  EXPECT_TRUE(s->quality.delaunay);
  EXPECT_EQ(s->quality.inverted, 0u);
  EXPECT_EQ(s->initial, nullptr) << "iteration 0 is its own starting state";
  const Optimizer3 reference(mesh, oneThread());
  EXPECT_DOUBLE_EQ(s->energy, reference.energy());
  const WorkerStatus st = w.status();
  EXPECT_TRUE(st.hasScene);
  EXPECT_EQ(st.iteration, 0);
  EXPECT_DOUBLE_EQ(st.initial.energy, reference.energy());
  EXPECT_DOUBLE_EQ(st.initial.minAngleDeg, s->quality.dihedralMinDeg);
  EXPECT_DOUBLE_EQ(st.initial.fracMinAngleLt10, s->quality.fracMinDihedralLt10);
  // Per-tet values are the tets' own: the smallest one is the mesh's minimum.
  double lo = 180.0;
  for (double d : s->values->minDihedralDeg)
    lo = std::min(lo, d);
  EXPECT_DOUBLE_EQ(lo, s->quality.dihedralMinDeg);
  for (double r : s->values->energyRatio) {
    EXPECT_GE(r, 0.0);
    EXPECT_LE(r, 1.0 + 1e-12);
  }
}

TEST(Worker3, StepNGivesExactlyNHeadlessIterations) {
  const TetComplex mesh = cubeMesh(500, 2);
  OptimizationWorker3 w(mesh, oneThread());
  w.step(3);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest() && w.latest()->iteration == 3; }));
  // Nothing more comes: step(3) is three iterations, not "at least three".
  std::this_thread::sleep_for(50ms);
  const SnapshotPtr3 s = w.latest();
  EXPECT_EQ(s->iteration, 3);
  EXPECT_EQ(w.status().iteration, 3);
  EXPECT_FALSE(w.status().playing);
  ASSERT_EQ(w.history().size(), 3u);
  EXPECT_EQ(w.history().back().iteration, 3);

  Optimizer3 reference(mesh, oneThread());
  IterationRecord3 last;
  for (int k = 0; k < 3; ++k)
    last = reference.iterate();
  EXPECT_EQ(s->mesh->points, reference.mesh().points()) << "bit for bit the headless positions";
  EXPECT_EQ(s->mesh->tets, reference.mesh().toTetMesh().tets);
  EXPECT_DOUBLE_EQ(s->energy, reference.energy());
  EXPECT_EQ(s->last.flips, last.flips);
  EXPECT_TRUE(validSnapshot(*s));
  // Later states carry the run's iteration 0, for the histogram overlay.
  ASSERT_NE(s->initial, nullptr);
  EXPECT_EQ(s->initial->iteration, 0);
  EXPECT_EQ(s->initial->mesh->points, mesh.points());

  w.step(2);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest()->iteration == 5; }));
  reference.iterate();
  reference.iterate();
  EXPECT_EQ(w.latest()->mesh->points, reference.mesh().points());
}

TEST(Worker3, VertexStepsShowEachVertexAndAddUpToAnIteration) {
  Optimizer3Options o = oneThread();
  o.scheme = Scheme::Thesis;
  o.step = 0.01;
  const TetComplex mesh = cubeMesh(120, 6);
  Optimizer3 headless(mesh, o);
  const std::size_t interior = headless.interiorVertexCount();
  headless.iterate();

  OptimizationWorker3 w(mesh, o);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest(); }));
  for (std::size_t k = 0; k < interior; ++k) {
    w.stepVertex();
    ASSERT_TRUE(waitFor([&] {
      return idle(w) && w.latest()->vertexStep.vertex != VertexStep3::kNone &&
             (w.latest()->verticesDone == k + 1 || w.latest()->iteration == 1);
    }));
    const SnapshotPtr3 s = w.latest();
    EXPECT_FALSE(s->mesh->boundary[s->vertexStep.vertex]);
    EXPECT_EQ(s->mesh->points[s->vertexStep.vertex], s->vertexStep.to);
    if (k + 1 < interior) {
      EXPECT_EQ(s->iteration, 0);
      EXPECT_EQ(s->verticesDone, k + 1);
    }
  }
  const SnapshotPtr3 done = w.latest();
  EXPECT_EQ(done->iteration, 1);
  EXPECT_EQ(done->verticesDone, 0u);
  ASSERT_EQ(w.history().size(), 1u);
  EXPECT_EQ(done->mesh->points, headless.mesh().points());
  EXPECT_EQ(done->mesh->tets, headless.mesh().toTetMesh().tets);
  EXPECT_TRUE(validSnapshot(*done));
  // A whole iteration afterwards is the headless second one.
  w.step(1);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest()->iteration == 2; }));
  headless.iterate();
  EXPECT_EQ(w.latest()->mesh->points, headless.mesh().points());
  EXPECT_EQ(w.latest()->vertexStep.vertex, VertexStep3::kNone);
}

TEST(Worker3, ASnapshotStopsWhenCancelledAndIsWholeOtherwise) {
  const TetComplex mesh = cubeMesh(300, 9);
  const Snapshot3 plain = Snapshot3::of(mesh, 4, 1.5);
  std::atomic<bool> flag{false};
  const Snapshot3 calm =
      Snapshot3::of(mesh, 4, 1.5, {}, &flag); // a flag that is never raised changes nothing
  ASSERT_TRUE(calm.mesh && calm.values && calm.neighbours);
  EXPECT_EQ(calm.mesh->tets, plain.mesh->tets);
  EXPECT_EQ(calm.values->minDihedralDeg, plain.values->minDihedralDeg);
  EXPECT_EQ(calm.quality.energy, plain.quality.energy);
  EXPECT_EQ(calm.quality.delaunay, plain.quality.delaunay);
  flag = true;
  const Snapshot3 cut = Snapshot3::of(mesh, 4, 1.5, {}, &flag);
  EXPECT_FALSE(cut.mesh); // nothing to publish by mistake
  EXPECT_FALSE(cut.values);
}

TEST(Worker3, VertexStepsNeedTheThesisScheme) {
  OptimizationWorker3 w(cubeMesh(80, 1), oneThread());
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest(); }));
  w.stepVertex();
  ASSERT_TRUE(waitFor([&] { return !w.status().error.empty(); }));
  EXPECT_NE(w.status().error.find("thesis"), std::string::npos);
  EXPECT_EQ(w.latest()->iteration, 0);
}

TEST(Worker3, EveryPublishedSnapshotIsValid) {
  OptimizationWorker3 w(cubeMesh(600, 4, "cube-shell"));
  w.step(6);
  int seen = -1, checked = 0, bumps = 0;
  std::uint64_t lastPositions = 0;
  ASSERT_TRUE(waitFor(
      [&] {
        const SnapshotPtr3 s = w.latest();
        if (s && s->iteration != seen) {
          EXPECT_GT(s->iteration, seen) << "iterations only go forward without a reset";
          EXPECT_TRUE(validSnapshot(*s));
          // Moved vertices bump the version; an iteration the never-worse
          // rule undid moved none.
          if (s->iteration > 0) {
            EXPECT_GE(s->positionsVersion, lastPositions);
            bumps += s->positionsVersion > lastPositions ? 1 : 0;
          }
          lastPositions = s->positionsVersion;
          seen = s->iteration;
          ++checked;
        }
        return idle(w) && seen == 6;
      },
      60s));
  EXPECT_GE(checked, 2);
  EXPECT_GT(bumps, 0) << "moved vertices bump the version";
  EXPECT_GT(w.latest()->energy, w.status().initial.energy) << "the optimiser raises the energy";
}

TEST(Worker3, PlayThenPauseStops) {
  OptimizationWorker3 w(cubeMesh(800, 5));
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.status().iteration >= 2; }));
  w.pause();
  // The iteration in flight completes and is published; then nothing moves.
  ASSERT_TRUE(waitFor([&] { return idle(w); }));
  const int stoppedAt = w.status().iteration;
  const SnapshotPtr3 s = w.latest();
  EXPECT_FALSE(w.status().playing);
  EXPECT_EQ(s->iteration, stoppedAt) << "the snapshot shows where the worker stopped";
  EXPECT_EQ(int(w.history().size()), stoppedAt);
  EXPECT_DOUBLE_EQ(s->energy, w.status().energy);
  EXPECT_TRUE(validSnapshot(*s));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(w.status().iteration, stoppedAt);
  EXPECT_EQ(w.latest(), s);
}

TEST(Worker3, ResetDuringALongIterationGoesBackToIterationZeroAtOnce) {
  OptimizationWorker3 w(bigMesh());
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest(); }, 60s));
  const SnapshotPtr3 initial = w.latest();
  const double e0 = w.status().initial.energy;
  w.play();
  ASSERT_TRUE(waitFor([&] { return w.status().iteration >= 1; }, 60s));
  ASSERT_TRUE(waitFor([&] { return w.status().phase == WorkerPhase::Iterating; }, 60s));
  w.reset();
  // reset() itself published iteration 0: no wait for the worker.
  const SnapshotPtr3 s = w.latest();
  EXPECT_EQ(s->iteration, 0);
  EXPECT_EQ(s->mesh, initial->mesh) << "the iteration-0 state, shared rather than copied";
  EXPECT_DOUBLE_EQ(s->energy, e0);
  EXPECT_NE(s->positionsVersion, initial->positionsVersion) << "a renderer sees the change";
  const WorkerStatus st = w.status();
  EXPECT_EQ(st.iteration, 0);
  EXPECT_FALSE(st.playing);
  EXPECT_DOUBLE_EQ(st.energy, e0);
  // The abandoned iteration never shows up.
  ASSERT_TRUE(waitFor([&] { return idle(w); }, 60s));
  EXPECT_EQ(w.latest()->iteration, 0);
  EXPECT_TRUE(w.history().empty());
  EXPECT_EQ(w.latest()->mesh->points, bigMesh().points());

  // And the run goes on from iteration 0 afterwards.
  w.step(1);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest()->iteration == 1; }, 60s));
  EXPECT_EQ(w.history().size(), 1u);
}

TEST(Worker3, DestructionWhilePlayingReturns) {
  auto w = std::make_unique<OptimizationWorker3>(bigMesh());
  w->play();
  ASSERT_TRUE(waitFor([&] { return w->status().phase == WorkerPhase::Iterating; }, 60s));
  w.reset(); // joins the thread: returning at all is the property (bench_worker_latency times it)
}

TEST(Worker3, LoadReplacesTheScene) {
  OptimizationWorker3 w(cubeMesh(300, 6));
  w.step(2);
  const TetComplex other = cubeMesh(450, 7);
  w.load(other);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest() && w.latest()->mesh->points == other.points(); }));
  EXPECT_EQ(w.latest()->iteration, 0);
  EXPECT_EQ(w.status().iteration, 0);
  EXPECT_TRUE(w.history().empty());
  EXPECT_TRUE(validSnapshot(*w.latest()));
}

TEST(Worker3, ResetBeforeAnyIterationAndNoScene) {
  OptimizationWorker3 empty;
  empty.reset(); // nothing to reset: no effect, no hang
  empty.play();
  empty.step(3);
  EXPECT_EQ(empty.latest(), nullptr);
  EXPECT_FALSE(empty.status().hasScene);

  OptimizationWorker3 w(cubeMesh(300, 8));
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest(); }));
  const SnapshotPtr3 first = w.latest();
  w.reset();
  w.reset();
  ASSERT_TRUE(waitFor([&] { return idle(w); }));
  EXPECT_EQ(w.latest()->iteration, 0);
  EXPECT_EQ(w.latest()->mesh, first->mesh);
}

TEST(Worker3, OptionsChangeKeepsTheRunGoing) {
  const TetComplex mesh = cubeMesh(400, 9);
  OptimizationWorker3 w(mesh, oneThread());
  w.step(1);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest()->iteration == 1; }));
  Optimizer3Options o = oneThread();
  o.scheme = Scheme::Thesis;
  w.setOptions(o);
  w.step(1);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest()->iteration == 2; }));
  EXPECT_TRUE(validSnapshot(*w.latest()));
  EXPECT_EQ(w.options().scheme, Scheme::Thesis);

  Optimizer3Options bad = o;
  bad.tol = -1.0;
  w.setOptions(bad);
  ASSERT_TRUE(waitFor([&] { return idle(w) && !w.status().error.empty(); }));
  w.step(1);
  ASSERT_TRUE(waitFor([&] { return idle(w) && w.latest()->iteration == 3; }))
      << "the old options stay in force";
}

TEST(Worker3, BadMeshesAreRefusedAtTheCall) {
  OptimizationWorker3 w;
  EXPECT_THROW(w.load(TetComplex{}), InputError);
  TetComplex m = cubeMesh(50, 1);
  m.setPoint(3, {std::nan(""), m.point(3).y, m.point(3).z});
  EXPECT_THROW(w.load(m), InputError);
  EXPECT_FALSE(w.status().hasScene);
}

} // namespace
} // namespace vdt
