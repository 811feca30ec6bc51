// The window's timeline: every state of a run is kept, any of them can be
// shown again exactly, and the run branches from it; a thesis run resumed
// from a past state (a vertex step into a sweep too) repeats itself bit for
// bit, and the memory budget thins the frames but keeps the first and the
// newest.
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/mesh3_state.h"
#include "core/tri/delaunay2.h"
#include "core/tri/mesh2_state.h"
#include "optim/scheme/optimizer2.h"
#include "optim/worker/worker2.h"
#include "optim/worker/worker3.h"
#include "worker_wait.h"

#include <gtest/gtest.h>
#include <map>

namespace vdt {
namespace {

Mesh2 diskMesh(std::size_t n, std::uint64_t seed) {
  std::vector<glm::dvec2> pts;
  for (const auto& p : makeScene({"disk", n, seed}))
    pts.push_back({p.x, p.y});
  return delaunay2(pts).mesh;
}

TetComplex cubeMesh(std::size_t n, std::uint64_t seed) {
  return delaunay3(makeScene({"cube", n, seed})).mesh;
}

template <class Worker> bool idleAt(const Worker& w, int iteration) {
  return waitFor([&] {
    const WorkerStatus s = w.status();
    return s.idle && w.latest() && w.latest()->iteration == iteration;
  });
}

template <class Worker> bool idle(const Worker& w) {
  return waitFor([&] { return w.status().idle; });
}

// The frame of the timeline that holds `iteration` as a whole iteration.
std::uint64_t frameOf(const TimelineInfo& t, int iteration, std::size_t verticesDone = 0) {
  for (const auto& m : t.frames)
    if (m.iteration == iteration && m.verticesDone == verticesDone && !m.drag)
      return m.id;
  ADD_FAILURE() << "no frame for iteration " << iteration << " + " << verticesDone << " vertex steps";
  return 0;
}

Optimizer2Options thesis2() {
  Optimizer2Options o;
  o.scheme = Scheme::Thesis;
  o.step = 2e-3;
  return o;
}

TEST(Timeline2, EveryIterationIsAFrameAndAPastOneIsShownExactly) {
  OptimizationWorker2 worker(diskMesh(300, 4));
  ASSERT_TRUE(idleAt(worker, 0));
  std::map<int, std::vector<glm::dvec2>> seen;
  seen[0] = worker.latest()->positions;
  for (int k = 1; k <= 5; ++k) {
    worker.step(1);
    ASSERT_TRUE(idleAt(worker, k));
    seen[k] = worker.latest()->positions;
  }
  const TimelineInfo t = worker.timeline();
  ASSERT_EQ(t.frames.size(), 6u);
  for (int k = 0; k <= 5; ++k)
    EXPECT_EQ(t.frames[static_cast<std::size_t>(k)].iteration, k);
  EXPECT_GT(t.bytes, 0u);

  for (int k : {2, 0, 4}) {
    worker.showFrame(frameOf(t, k));
    ASSERT_TRUE(idleAt(worker, k));
    EXPECT_EQ(worker.latest()->positions, seen[k]) << "iteration " << k;
    EXPECT_TRUE(worker.status().viewingPast);
    EXPECT_EQ(worker.status().iteration, 5); // the run itself is still at 5
  }
  worker.showFrame(t.frames.back().id); // the newest is the run's own state
  ASSERT_TRUE(idleAt(worker, 5));
  EXPECT_FALSE(worker.status().viewingPast);
  EXPECT_EQ(worker.latest()->positions, seen[5]);
}

TEST(Timeline2, AThesisRunResumedFromAPastIterationRepeatsItself) {
  const Mesh2 mesh = diskMesh(200, 7);
  OptimizationWorker2 worker(mesh, thesis2());
  worker.step(4);
  ASSERT_TRUE(idleAt(worker, 4));
  const std::vector<glm::dvec2> original = worker.latest()->positions;
  const double energy = worker.latest()->energy;

  worker.showFrame(frameOf(worker.timeline(), 1));
  ASSERT_TRUE(idleAt(worker, 1));
  worker.step(3); // branches from iteration 1
  ASSERT_TRUE(idleAt(worker, 4));
  EXPECT_FALSE(worker.status().viewingPast);
  EXPECT_EQ(worker.latest()->positions, original);
  EXPECT_EQ(worker.latest()->energy, energy);
  EXPECT_EQ(worker.history().size(), 4u);
  EXPECT_EQ(worker.timeline().frames.size(), 5u);
}

TEST(Timeline2, AThesisSweepResumesAtTheVertexStepShown) {
  const Mesh2 mesh = diskMesh(120, 3);
  OptimizationWorker2 worker(mesh, thesis2());
  ASSERT_TRUE(idleAt(worker, 0));
  for (int k = 0; k < 5; ++k) {
    worker.stepVertex();
    ASSERT_TRUE(idle(worker));
  }
  worker.step(2); // the rest of sweep 1, then sweep 2
  ASSERT_TRUE(idleAt(worker, 2));
  const std::vector<glm::dvec2> original = worker.latest()->positions;

  worker.showFrame(frameOf(worker.timeline(), 0, 3));
  ASSERT_TRUE(idleAt(worker, 0));
  EXPECT_EQ(worker.latest()->verticesDone, 3u);
  EXPECT_NE(worker.latest()->vertexStep.vertex, VertexStep2::kNone);
  worker.step(2);
  ASSERT_TRUE(idleAt(worker, 2));
  EXPECT_EQ(worker.latest()->positions, original);
}

TEST(Timeline2, ResumeHereDropsTheFramesAfterIt) {
  OptimizationWorker2 worker(diskMesh(300, 2));
  worker.step(6);
  ASSERT_TRUE(idleAt(worker, 6));
  worker.showFrame(frameOf(worker.timeline(), 2));
  ASSERT_TRUE(idleAt(worker, 2));
  worker.resumeHere();
  ASSERT_TRUE(waitFor([&] { return worker.status().idle && worker.status().iteration == 2; }));
  EXPECT_FALSE(worker.status().viewingPast);
  EXPECT_EQ(worker.history().size(), 2u);
  EXPECT_EQ(worker.timeline().frames.size(), 3u);
  worker.step(1);
  ASSERT_TRUE(idleAt(worker, 3));
  EXPECT_EQ(worker.history().size(), 3u);
  EXPECT_EQ(worker.history().back().iteration, 3);
}

TEST(Timeline2, PlayFromAPastStateOfAConvergedRunBranches) {
  OptimizationWorker2 worker(diskMesh(100, 9));
  worker.play();
  ASSERT_TRUE(waitFor([&] { return worker.status().converged && worker.status().idle; }));
  const int end = worker.status().iteration;
  ASSERT_GT(end, 2);
  worker.showFrame(frameOf(worker.timeline(), 1));
  ASSERT_TRUE(idleAt(worker, 1));
  worker.play();
  ASSERT_TRUE(waitFor([&] { return worker.status().converged && worker.status().idle; }));
  EXPECT_GE(worker.status().iteration, 2);
  EXPECT_EQ(worker.history().size(), static_cast<std::size_t>(worker.status().iteration));
}

TEST(Timeline2, ADragIsAFrameAndTheStateBeforeItCanBeShown) {
  const Mesh2 mesh = diskMesh(200, 5);
  OptimizationWorker2 worker(mesh);
  ASSERT_TRUE(idleAt(worker, 0));
  const auto before = worker.latest()->positions;
  std::uint32_t v = 0;
  while (worker.latest()->fixed[v])
    ++v;
  worker.dragVertex(v, before[v] + glm::dvec2(0.01, 0.0));
  ASSERT_TRUE(waitFor([&] { return worker.status().idle && worker.latest()->positions[v] != before[v]; }));
  const TimelineInfo t = worker.timeline();
  ASSERT_EQ(t.frames.size(), 2u);
  EXPECT_TRUE(t.frames.back().drag);
  worker.showFrame(t.frames.front().id);
  ASSERT_TRUE(waitFor([&] { return worker.status().idle && worker.latest()->positions == before; }));
}

TEST(Timeline2, TheBudgetThinsFramesButKeepsTheFirstAndTheNewest) {
  OptimizationWorker2 worker(diskMesh(400, 1));
  ASSERT_TRUE(idleAt(worker, 0));
  const std::size_t first = worker.timeline().lastFrameBytes; // its whole connectivity
  const std::size_t positions = worker.latest()->positions.size() * sizeof(glm::dvec2);
  ASSERT_GT(first, positions);
  worker.setTimelineBudget(first + 6 * positions);
  worker.step(30);
  ASSERT_TRUE(idleAt(worker, 30));
  const TimelineInfo t = worker.timeline();
  EXPECT_LE(t.bytes, t.budget);
  EXPECT_GT(t.thinned, 0u);
  EXPECT_LT(t.frames.size(), 31u);
  EXPECT_EQ(t.frames.front().iteration, 0);
  EXPECT_EQ(t.frames.back().iteration, 30);
  // A frame that survived shows the state it had.
  worker.showFrame(t.frames[1].id);
  ASSERT_TRUE(idleAt(worker, t.frames[1].iteration));
  EXPECT_EQ(worker.latest()->energy, t.frames[1].energy);
}

// A state costs its positions and the words its flips changed; restoring
// it gives the mesh it was, halfedge for halfedge.
TEST(Timeline2, AStateStoresOnlyTheConnectivityItsFlipsChanged) {
  Mesh2 mesh = diskMesh(400, 6);
  using Line =
      Timeline<Mesh2, glm::dvec2, IterationRecord2, VertexStep2, Optimizer2::SchemeState, Optimizer2Options>;
  Line line;
  line.record(mesh, {});
  const std::size_t key = line.info().keyBytes;
  EXPECT_EQ(key, connectivityArrays(mesh).size() * sizeof(std::uint32_t));
  const Mesh2 first = mesh;

  auto p = meshPositions(mesh);
  p[0].x += 1e-9; // moved, same connectivity
  setMeshPositions(mesh, p);
  line.record(mesh, {});
  EXPECT_LT(line.info().lastFrameBytes, p.size() * sizeof(glm::dvec2) + 1024);

  // Two flips: a few words differ.
  int flipped = 0;
  for (auto e : mesh.edges())
    if (flipped < 2 && !mesh.is_boundary(e) && mesh.is_flip_ok(e)) {
      mesh.flip(e);
      ++flipped;
    }
  ASSERT_EQ(flipped, 2);
  line.record(mesh, {});
  const TimelineInfo t = line.info();
  EXPECT_EQ(t.keys, 1u);
  EXPECT_LT(t.lastFrameBytes, p.size() * sizeof(glm::dvec2) + 2048);

  const auto again = line.restore(*line.find(t.frames[2].id));
  EXPECT_EQ(connectivityArrays(*again), connectivityArrays(mesh));
  EXPECT_EQ(meshPositions(*again), meshPositions(mesh));
  const auto back = line.restore(*line.find(t.frames[0].id));
  EXPECT_EQ(connectivityArrays(*back), connectivityArrays(first));
  EXPECT_EQ(meshPositions(*back), meshPositions(first));
  EXPECT_NE(connectivityArrays(*back), connectivityArrays(mesh));
}

TEST(Timeline3, TheConnectivityArraysGiveTheComplexBack) {
  TetComplex a = cubeMesh(300, 4);
  TetComplex b = cubeMesh(300, 5); // other tets over other points
  TetComplex c = a;
  c.setConnectivityArrays(b.connectivityArrays()); // same vertex count: taken
  EXPECT_EQ(c.finiteTets(), b.finiteTets());
  c.setConnectivityArrays(a.connectivityArrays());
  EXPECT_EQ(c.finiteTets(), a.finiteTets());
  EXPECT_TRUE(c.isValid());
  EXPECT_THROW(c.setConnectivityArrays(cubeMesh(200, 1).connectivityArrays()), std::invalid_argument);
}

TEST(Timeline3, AThesisRunResumedFromAPastIterationRepeatsItselfIn3D) {
  Optimizer3Options o;
  o.scheme = Scheme::Thesis;
  o.threads = 1;
  OptimizationWorker3 worker(cubeMesh(300, 2), o);
  worker.step(3);
  ASSERT_TRUE(idleAt(worker, 3));
  const std::vector<glm::dvec3> original = worker.latest()->mesh->points;
  const auto tets = worker.latest()->mesh->tets;

  worker.showFrame(frameOf(worker.timeline(), 1));
  ASSERT_TRUE(idleAt(worker, 1));
  EXPECT_TRUE(worker.status().viewingPast);
  EXPECT_NE(worker.latest()->mesh->points, original);
  worker.step(2);
  ASSERT_TRUE(idleAt(worker, 3));
  EXPECT_EQ(worker.latest()->mesh->points, original);
  EXPECT_EQ(worker.latest()->mesh->tets, tets);
}

TEST(Timeline3, APastStateOfAFastRunIsShownWithItsQuality) {
  OptimizationWorker3 worker(cubeMesh(400, 5));
  ASSERT_TRUE(idleAt(worker, 0));
  const double minDihedral0 = worker.latest()->quality.dihedralMinDeg;
  worker.step(4);
  ASSERT_TRUE(idleAt(worker, 4));
  worker.showFrame(frameOf(worker.timeline(), 0));
  ASSERT_TRUE(idleAt(worker, 0));
  EXPECT_EQ(worker.latest()->quality.dihedralMinDeg, minDihedral0);
  EXPECT_EQ(worker.timeline().frames.size(), 5u);
}

} // namespace
} // namespace vdt
