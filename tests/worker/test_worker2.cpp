// The optimisation worker: stepping gives the headless run bit for bit, reset
// and destruction do not wait for a long iteration, pause leaves a whole
// iteration on show, and errors inside the worker become a status.
#include "core/base/errors.h"
#include "core/points/scenes.h"
#include "core/tri/delaunay2.h"
#include "optim/report/evaluate2.h"
#include "optim/scheme/optimizer2.h"
#include "optim/worker/snapshot2.h"
#include "optim/worker/worker2.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <gtest/gtest.h>
#include <limits>
#include <thread>

namespace vdt {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Sanitizers slow everything down many times; their runs look for races, so
// there the large scene is smaller and the waits longer, rather than the runs
// failing on time.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
constexpr double kSlowdown = kSanitized ? 10.0 : 1.0;
constexpr std::size_t kBigScene = kSanitized ? 20000 : 100000;

Mesh2 sceneMesh(const std::string& domain, std::size_t n, std::uint64_t seed) {
  std::vector<glm::dvec2> pts;
  for (const auto& p : makeScene({domain, n, seed}))
    pts.push_back({p.x, p.y});
  return delaunay2(pts).mesh;
}

// Built once: the Delaunay mesh of 10^5 points takes a while on its own.
const Mesh2& bigMesh() {
  static const Mesh2 mesh = sceneMesh("disk", kBigScene, 1);
  return mesh;
}

std::vector<glm::dvec2> positions(const Mesh2& m) {
  std::vector<glm::dvec2> p;
  for (auto v : m.vertices())
    p.push_back(pos2(m, v));
  return p;
}

::testing::AssertionResult bitwiseEqual(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << a.size() << " positions against " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i].x) != std::bit_cast<std::uint64_t>(b[i].x) ||
        std::bit_cast<std::uint64_t>(a[i].y) != std::bit_cast<std::uint64_t>(b[i].y))
      return ::testing::AssertionFailure() << "vertex " << i << ": (" << a[i].x << ", " << a[i].y
                                           << ") against (" << b[i].x << ", " << b[i].y << ")";
  return ::testing::AssertionSuccess();
}

std::vector<std::array<std::uint32_t, 3>> triangles(const Mesh2& m) {
  return Snapshot2::of(m, 0, 0.0).triangles;
}

template <class Predicate> bool waitUntil(Predicate done, std::chrono::duration<double> timeout = 120s) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout * kSlowdown);
  while (!done()) {
    if (Clock::now() > end)
      return false;
    std::this_thread::sleep_for(200us);
  }
  return true;
}

bool waitIdleAt(const OptimizationWorker2& w, int iteration) {
  return waitUntil([&] {
    const WorkerStatus s = w.status();
    return s.idle && s.iteration == iteration && w.latest() && w.latest()->iteration == iteration;
  });
}

class WorkerStepping : public ::testing::TestWithParam<Scheme> {};

TEST_P(WorkerStepping, StepOneAtATimeEqualsHeadlessIterations) {
  const Mesh2 mesh = sceneMesh("disk-ring", 600, 5);
  Optimizer2Options options;
  options.scheme = GetParam();
  OptimizationWorker2 worker(mesh, options);
  Optimizer2 headless(mesh, options);
  ASSERT_TRUE(waitIdleAt(worker, 0));
  SnapshotPtr2 previous = worker.latest();
  EXPECT_TRUE(bitwiseEqual(previous->positions, positions(headless.mesh())));
  EXPECT_EQ(previous->energy, headless.energy());
  EXPECT_EQ(worker.status().initial.energy, headless.energy());

  constexpr int K = 12;
  for (int k = 1; k <= K; ++k) {
    worker.step(1);
    ASSERT_TRUE(waitIdleAt(worker, k)) << "step " << k;
    const IterationRecord2 r = headless.iterate();
    const SnapshotPtr2 s = worker.latest();
    ASSERT_TRUE(bitwiseEqual(s->positions, positions(headless.mesh()))) << "after step " << k;
    EXPECT_EQ(s->triangles, triangles(headless.mesh())) << "after step " << k;
    EXPECT_EQ(s->energy, headless.energy());
    // The versions say what changed since the previous snapshot.
    EXPECT_EQ(s->positionsVersion, previous->positionsVersion + (r.maxDisplacement > 0.0 ? 1u : 0u));
    EXPECT_EQ(s->connectivityVersion, previous->connectivityVersion + (r.flips > 0 ? 1u : 0u));
    previous = s;
  }
  const auto history = worker.history();
  ASSERT_EQ(history.size(), std::size_t(K));
  EXPECT_EQ(history.back().iteration, K);
  EXPECT_EQ(history.back().energy, headless.energy());
  EXPECT_FALSE(worker.status().playing);
}

TEST_P(WorkerStepping, StepManyAtOnceEqualsHeadlessIterations) {
  const Mesh2 mesh = sceneMesh("disk-ring", 600, 5);
  Optimizer2Options options;
  options.scheme = GetParam();
  OptimizationWorker2 worker(mesh, options);
  Optimizer2 headless(mesh, options);
  constexpr int K = 12;
  worker.step(K); // queued behind the scene's preparation
  ASSERT_TRUE(waitIdleAt(worker, K));
  for (int k = 0; k < K; ++k)
    headless.iterate();
  EXPECT_TRUE(bitwiseEqual(worker.latest()->positions, positions(headless.mesh())));
  EXPECT_EQ(worker.latest()->triangles, triangles(headless.mesh()));
  EXPECT_EQ(worker.latest()->energy, headless.energy());
  EXPECT_EQ(worker.history().size(), std::size_t(K));
}

INSTANTIATE_TEST_SUITE_P(Schemes, WorkerStepping, ::testing::Values(Scheme::Fast, Scheme::Thesis),
                         [](const auto& p) { return p.param == Scheme::Fast ? "fast" : "thesis"; });

TEST(Worker2, VertexStepsShowEachMoveAndAddUpToAnIteration) {
  Optimizer2Options o;
  o.scheme = Scheme::Thesis;
  o.step = 2e-3;
  const Mesh2 mesh = sceneMesh("disk", 120, 3);
  std::size_t interior = 0;
  for (auto v : mesh.vertices())
    interior += mesh.is_boundary(v) ? 0 : 1;
  Optimizer2 headless(mesh, o);
  headless.iterate();

  OptimizationWorker2 worker(mesh, o);
  ASSERT_TRUE(waitIdleAt(worker, 0));
  std::size_t energyChanges = 0;
  for (std::size_t k = 0; k < interior; ++k) {
    worker.stepVertex();
    ASSERT_TRUE(waitUntil([&] { return worker.status().idle; }));
    const SnapshotPtr2 s = worker.latest();
    ASSERT_TRUE(s);
    EXPECT_NE(s->vertexStep.vertex, VertexStep2::kNone);
    EXPECT_FALSE(s->vertexStep.dragged);
    // The energy shown is the mesh's after this step (it was the sweep's
    // start until the sweep ended).
    EXPECT_EQ(s->energy, s->vertexStep.energy);
    energyChanges += s->vertexStep.energyChange != 0.0 ? 1 : 0;
    if (k + 1 < interior) {
      EXPECT_EQ(s->iteration, 0);
      EXPECT_EQ(s->verticesDone, k + 1);
    }
  }
  EXPECT_GT(energyChanges, interior / 2);
  const SnapshotPtr2 done = worker.latest();
  EXPECT_EQ(done->iteration, 1);
  EXPECT_EQ(worker.history().size(), 1u);
  EXPECT_EQ(done->positions, positions(headless.mesh()));
}

TEST(Worker2, VertexStepsNeedTheThesisScheme) {
  OptimizationWorker2 worker(sceneMesh("disk", 60, 1), Optimizer2Options{});
  ASSERT_TRUE(waitIdleAt(worker, 0));
  worker.stepVertex();
  ASSERT_TRUE(waitUntil([&] { return !worker.status().error.empty(); }));
  EXPECT_NE(worker.status().error.find("thesis"), std::string::npos);
}

TEST(Worker2, SchemeChangeRebuildsFromTheCurrentMesh) {
  const Mesh2 mesh = sceneMesh("disk", 500, 2);
  OptimizationWorker2 worker(mesh);
  worker.step(3);
  ASSERT_TRUE(waitIdleAt(worker, 3));
  Optimizer2Options thesis;
  thesis.scheme = Scheme::Thesis;
  worker.setOptions(thesis);
  worker.step(2);
  ASSERT_TRUE(waitIdleAt(worker, 5));

  Optimizer2 fast(mesh, {});
  for (int k = 0; k < 3; ++k)
    fast.iterate();
  Optimizer2 then(fast.mesh(), thesis);
  for (int k = 0; k < 2; ++k)
    then.iterate();
  EXPECT_TRUE(bitwiseEqual(worker.latest()->positions, positions(then.mesh())));
  EXPECT_EQ(worker.latest()->energy, then.energy());
  EXPECT_EQ(worker.options().scheme, Scheme::Thesis);
}

TEST(Worker2, PlayThenPauseLeavesAWholeIterationOnShow) {
  const Mesh2 mesh = sceneMesh("disk-ring", 3000, 7);
  OptimizationWorker2 worker(mesh);
  ASSERT_TRUE(waitIdleAt(worker, 0));
  worker.play();
  ASSERT_TRUE(waitUntil([&] { return worker.status().iteration >= 5; }));
  worker.pause(); // the iteration in flight completes and is published
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle; }));
  const WorkerStatus status = worker.status();
  const SnapshotPtr2 s = worker.latest();
  const auto history = worker.history();
  EXPECT_FALSE(status.playing);
  ASSERT_EQ(std::size_t(s->iteration), history.size());
  EXPECT_EQ(status.iteration, s->iteration);

  Optimizer2 headless(mesh, {});
  for (int k = 0; k < s->iteration; ++k) {
    headless.iterate();
    EXPECT_EQ(history[std::size_t(k)].iteration, k + 1);
    EXPECT_EQ(history[std::size_t(k)].energy, headless.energy()) << "iteration " << k + 1;
  }
  EXPECT_TRUE(bitwiseEqual(s->positions, positions(headless.mesh())));
  EXPECT_EQ(s->energy, headless.energy());
}

TEST(Worker2, HistoryHasTheMinAngleOfEveryIterationAndSnapshotsKnowIterationZero) {
  const Mesh2 mesh = sceneMesh("disk", 150, 5);
  OptimizationWorker2 worker(mesh);
  ASSERT_TRUE(waitIdleAt(worker, 0));
  const SnapshotPtr2 first = worker.latest();
  worker.step(6);
  ASSERT_TRUE(waitIdleAt(worker, 6));
  const auto history = worker.history();
  ASSERT_EQ(history.size(), 6u);
  Optimizer2 headless(mesh, {});
  EXPECT_DOUBLE_EQ(worker.status().initial.minAngleDeg, evaluate2(headless.mesh()).angleMinDeg);
  for (const HistoryRow& row : history) {
    headless.iterate();
    EXPECT_NEAR(row.minAngleDeg, evaluate2(headless.mesh()).angleMinDeg, 1e-9)
        << "iteration " << row.iteration;
  }
  // The snapshots the worker publishes carry iteration 0, for the overlays
  // of a window that never showed it.
  const SnapshotPtr2 last = worker.latest();
  ASSERT_TRUE(last->initial);
  EXPECT_EQ(last->initial->iteration, 0);
  EXPECT_EQ(last->initial->positions, first->positions);
}

TEST(Worker2, PlayStopsByItselfAtConvergence) {
  const Mesh2 mesh = sceneMesh("disk", 200, 3);
  OptimizationWorker2 worker(mesh);
  worker.play();
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle && worker.status().converged; }));
  const WorkerStatus status = worker.status();
  EXPECT_FALSE(status.playing);

  Optimizer2 headless(mesh, {});
  while (!headless.converged())
    headless.iterate();
  EXPECT_EQ(status.iteration, headless.iterations());
  EXPECT_TRUE(bitwiseEqual(worker.latest()->positions, positions(headless.mesh())));

  // Converged: play has nothing to do, step still iterates.
  worker.play();
  std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle; }));
  EXPECT_EQ(worker.status().iteration, status.iteration);
  worker.step(1);
  ASSERT_TRUE(waitIdleAt(worker, status.iteration + 1));
}

TEST(Worker2, ResetDuringALongIterationShowsIterationZeroAtOnce) {
  OptimizationWorker2 worker(bigMesh());
  ASSERT_TRUE(waitIdleAt(worker, 0));
  const SnapshotPtr2 initial = worker.latest();
  worker.play();
  // Wait for one published iteration, then for the next to be under way.
  ASSERT_TRUE(waitUntil(
      [&] { return worker.latest()->iteration >= 1 && worker.status().phase == WorkerPhase::Iterating; }));
  std::this_thread::sleep_for(20ms);
  const SnapshotPtr2 before = worker.latest();

  // How soon is measured by bench/bench_worker_latency; here, what is shown.
  worker.reset();
  ASSERT_TRUE(waitUntil([&] { return worker.latest()->iteration == 0; }, 10s));

  // Nothing from the abandoned iteration is published afterwards.
  int worst = 0;
  ASSERT_TRUE(waitUntil([&] {
    worst = std::max(worst, worker.latest()->iteration);
    return worker.status().idle;
  }));
  EXPECT_EQ(worst, 0);
  const SnapshotPtr2 after = worker.latest();
  EXPECT_EQ(after->iteration, 0);
  EXPECT_TRUE(bitwiseEqual(after->positions, initial->positions));
  EXPECT_EQ(after->triangles, initial->triangles);
  EXPECT_EQ(after->energy, initial->energy);
  EXPECT_GT(after->positionsVersion, before->positionsVersion);
  EXPECT_GT(after->connectivityVersion, before->connectivityVersion);
  EXPECT_TRUE(worker.history().empty());
  EXPECT_EQ(worker.status().iteration, 0);
  EXPECT_FALSE(worker.status().playing);
}

// At several points of an iteration, since how soon the optimiser notices
// the cancel flag depends on where it is.
TEST(Worker2, DestructionDuringALongIterationReturns) {
  for (const double fraction : {0.0, 0.3, 0.6, 0.9}) {
    auto worker = std::make_unique<OptimizationWorker2>(bigMesh());
    worker->play();
    ASSERT_TRUE(waitUntil([&] {
      const SnapshotPtr2 s = worker->latest();
      return s && s->iteration >= 1 && worker->status().phase == WorkerPhase::Iterating;
    }));
    const double iterationSeconds = worker->history().front().seconds;
    std::this_thread::sleep_for(std::chrono::duration<double>(fraction * iterationSeconds));
    worker.reset(); // joins the thread: returning at all is the property (bench_worker_latency times it)
  }
}

TEST(Worker2, ResetRightAfterLoadShowsTheNewScene) {
  const Mesh2 a = sceneMesh("disk", 400, 1), b = sceneMesh("square", 300, 2);
  OptimizationWorker2 worker(a);
  worker.step(2);
  ASSERT_TRUE(waitIdleAt(worker, 2));
  const SnapshotPtr2 old = worker.latest();
  worker.load(b);
  worker.reset(); // before the worker has prepared b: it must not show a's iteration 0
  worker.reset();
  ASSERT_TRUE(waitIdleAt(worker, 0));
  const SnapshotPtr2 s = worker.latest();
  EXPECT_TRUE(bitwiseEqual(s->positions, positions(b)));
  EXPECT_GT(s->connectivityVersion, old->connectivityVersion);
  EXPECT_GT(s->positionsVersion, old->positionsVersion);
  EXPECT_TRUE(worker.history().empty());

  worker.step(2);
  ASSERT_TRUE(waitIdleAt(worker, 2));
  Optimizer2 headless(b, {});
  headless.iterate();
  headless.iterate();
  EXPECT_TRUE(bitwiseEqual(worker.latest()->positions, positions(headless.mesh())));
}

TEST(Worker2, InvalidOptionsAreReportedAndTheWorkerGoesOn) {
  const Mesh2 mesh = sceneMesh("disk", 300, 4);
  OptimizationWorker2 worker(mesh);
  Optimizer2Options bad;
  bad.step = std::numeric_limits<double>::quiet_NaN();
  worker.setOptions(bad); // checked, and refused, inside the worker
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle && !worker.status().error.empty(); }));
  const std::string error = worker.status().error;
  std::printf("reported: %s\n", error.c_str());
  EXPECT_NE(error.find("step"), std::string::npos);

  // The options in force stay: two steps are the headless default run.
  worker.step(2);
  ASSERT_TRUE(waitIdleAt(worker, 2));
  Optimizer2 headless(mesh, {});
  headless.iterate();
  headless.iterate();
  EXPECT_TRUE(bitwiseEqual(worker.latest()->positions, positions(headless.mesh())));
  EXPECT_EQ(worker.status().error, error);
  worker.reset();
  EXPECT_TRUE(worker.status().error.empty());
}

TEST(Worker2, RefusedVertexStepIsReportedAndTheWorkerGoesOn) {
  const Mesh2 mesh = sceneMesh("disk", 300, 4);
  OptimizationWorker2 worker(mesh); // fast scheme: no vertex steps
  ASSERT_TRUE(waitIdleAt(worker, 0));
  worker.stepVertex();
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle && !worker.status().error.empty(); }));
  std::printf("reported: %s\n", worker.status().error.c_str());
  worker.step(1);
  ASSERT_TRUE(waitIdleAt(worker, 1));
  Optimizer2 headless(mesh, {});
  headless.iterate();
  EXPECT_TRUE(bitwiseEqual(worker.latest()->positions, positions(headless.mesh())));
}

TEST(Worker2, LoadRefusesAMeshWithoutTriangles) {
  EXPECT_THROW(OptimizationWorker2{Mesh2{}}, InputError);
  OptimizationWorker2 worker(sceneMesh("disk", 50, 1));
  ASSERT_TRUE(waitIdleAt(worker, 0));
  const SnapshotPtr2 s = worker.latest();
  EXPECT_THROW(worker.load(Mesh2{}), InputError);
  EXPECT_THROW(worker.load(std::unique_ptr<Mesh2>{}), InputError);
  EXPECT_EQ(worker.latest(), s);
  EXPECT_TRUE(worker.status().idle);
}

TEST(Worker2, WithoutASceneCommandsDoNothing) {
  OptimizationWorker2 worker;
  worker.play();
  worker.step(3);
  worker.reset();
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle; }));
  EXPECT_EQ(worker.latest(), nullptr);
  EXPECT_FALSE(worker.status().hasScene);
}

TEST(Worker2, PublishIntervalSkipsSnapshotsButNotTheLastState) {
  const Mesh2 mesh = sceneMesh("disk", 500, 6);
  OptimizationWorker2 worker(mesh);
  ASSERT_TRUE(waitIdleAt(worker, 0));
  const SnapshotPtr2 first = worker.latest();
  worker.setPublishInterval(std::chrono::hours(1));
  worker.step(6);
  ASSERT_TRUE(waitIdleAt(worker, 6));
  const SnapshotPtr2 s = worker.latest();
  EXPECT_EQ(s->positionsVersion, first->positionsVersion + 1); // one publication for the six iterations
  EXPECT_EQ(worker.history().size(), 6u);
  Optimizer2 headless(mesh, {});
  for (int k = 0; k < 6; ++k)
    headless.iterate();
  EXPECT_TRUE(bitwiseEqual(s->positions, positions(headless.mesh())));
}

TEST(Worker2, AnIdleWorkerSleeps) {
  OptimizationWorker2 worker(sceneMesh("disk", 500, 1));
  ASSERT_TRUE(waitIdleAt(worker, 0));
  // Asleep: nothing published, nothing running (its CPU use is measured by
  // bench/bench_worker_latency).
  const SnapshotPtr2 s = worker.latest();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(worker.latest(), s);
  EXPECT_EQ(worker.status().phase, WorkerPhase::Idle);
  EXPECT_TRUE(worker.status().idle);
}

} // namespace
} // namespace vdt

namespace vdt {
namespace {

// A vertex dragged by hand (the window's Shift+drag): it goes where it was
// dragged when its triangles allow, the flips around it are published with
// the step, the energy shown is the new mesh's, and the mesh stays valid
// and Delaunay; a drag past its neighbours stops short of them.
TEST(Worker2, ADraggedVertexMovesFlipsAndUpdatesTheEnergy) {
  const Mesh2 mesh = sceneMesh("disk", 300, 2);
  OptimizationWorker2 worker(mesh);
  ASSERT_TRUE(waitIdleAt(worker, 0));
  std::uint32_t v = 0;
  while (mesh.is_boundary(Mesh2::VertexHandle(static_cast<int>(v))))
    ++v;
  const glm::dvec2 from = pos2(mesh, Mesh2::VertexHandle(static_cast<int>(v)));
  const double e0 = worker.latest()->energy;
  // A small drag: all the way.
  worker.dragVertex(v, from + glm::dvec2(0.004, -0.003));
  ASSERT_TRUE(waitUntil([&] { return worker.status().idle && worker.latest()->vertexStep.vertex == v; }));
  SnapshotPtr2 s = worker.latest();
  EXPECT_TRUE(s->vertexStep.moved);
  EXPECT_TRUE(s->vertexStep.dragged) << "the window labels it as a drag, not a scheme's step";
  EXPECT_EQ(s->positions[v], from + glm::dvec2(0.004, -0.003));
  EXPECT_NE(s->energy, e0);
  EXPECT_EQ(s->energy, s->vertexStep.energy);
  EXPECT_EQ(s->iteration, 0) << "a drag is no iteration";
  // A long drag, across the disk: stopped short, never inverted.
  worker.dragVertex(v, -from * 3.0);
  ASSERT_TRUE(
      waitUntil([&] { return worker.status().idle && worker.latest()->positions[v] != s->positions[v]; }));
  s = worker.latest();
  EXPECT_TRUE(s->vertexStep.moved);
  EXPECT_NE(s->positions[v], -from * 3.0);
  EXPECT_GT(s->vertexStep.repair.flips, 0u) << "a long drag flips edges on its way";
  Mesh2 shown; // the published state as a mesh, to check it
  std::vector<Mesh2::VertexHandle> h;
  for (const glm::dvec2& p : s->positions)
    h.push_back(shown.add_vertex({p.x, p.y, 0.0}));
  for (const auto& t : s->triangles)
    shown.add_face(h[t[0]], h[t[1]], h[t[2]]);
  const Quality2 q = evaluate2(shown);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_TRUE(q.delaunay);
}

} // namespace
} // namespace vdt
