// What the window's timeline costs (issue 11: "say what a 10^5-element run
// costs per iteration"): bytes per state, for the key states (their whole
// connectivity) and the others (positions and the connectivity words their
// flips changed), the time to record
// a state beside the iteration's own time, and how long showing a past
// state takes in the worker. Prints figures; asserts nothing.
// Usage: bench_timeline [N2D] [N3D] [ITERATIONS]   (default 50000 16000 20:
// about 10^5 triangles and 10^5 tets)
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tet/mesh3_state.h"
#include "core/tri/delaunay2.h"
#include "core/tri/mesh2_state.h"
#include "optim/scheme/optimizer2.h"
#include "optim/scheme/optimizer3.h"
#include "optim/worker/worker2.h"
#include "optim/worker/worker3.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
double mb(std::size_t bytes) {
  return double(bytes) / (1024.0 * 1024.0);
}

// Records `iterations` iterations of a fresh optimiser into a timeline,
// timing each iteration and each record.
template <class Optimizer, class Mesh, class Vec, class Record, class Step>
void recordRun(const char* what, const Mesh& mesh, std::size_t elements, int iterations) {
  Optimizer optimizer(mesh, {});
  vdt::Timeline<Mesh, Vec, Record, Step, typename Optimizer::SchemeState, typename Optimizer::Options> line(
      std::size_t(1) << 40);
  line.record(optimizer.mesh(), {});
  double iterateMs = 0.0, recordMs = 0.0;
  std::size_t keys = 1, keyBytes = 0, plainBytes = 0;
  for (int k = 0; k < iterations; ++k) {
    auto t = Clock::now();
    optimizer.iterate();
    iterateMs += msSince(t);
    t = Clock::now();
    line.record(optimizer.mesh(), {});
    recordMs += msSince(t);
    const vdt::TimelineInfo info = line.info();
    if (info.keys > keys) {
      keys = info.keys;
      keyBytes += info.lastFrameBytes;
    } else {
      plainBytes += info.lastFrameBytes;
    }
  }
  const vdt::TimelineInfo info = line.info();
  std::printf("%s, %zu elements, %d iterations: %.2f MB in all, %.3f MB a state on average\n", what, elements,
              iterations, mb(info.bytes), mb(info.bytes) / double(iterations + 1));
  const std::size_t later = std::size_t(iterations) - (keys - 1);
  std::printf("  new key states (their whole connectivity): %zu, %.3f MB each\n", keys - 1,
              keys > 1 ? mb(keyBytes) / double(keys - 1) : 0.0);
  std::printf(
      "  other states (positions and the connectivity words their flips changed): %zu, %.3f MB each\n", later,
      later ? mb(plainBytes) / double(later) : 0.0);
  std::printf("  recording: %.2f ms a state against %.1f ms an iteration (%.1f %%)\n", recordMs / iterations,
              iterateMs / iterations, 100.0 * recordMs / iterateMs);
  std::printf("  512 MB budget: about %.0f states before thinning\n",
              512.0 / (mb(info.bytes) / double(iterations + 1)));
}

// The time from showFrame() to the past state on show, in the worker.
template <class Worker, class Mesh> void showLatency(const char* what, const Mesh& mesh, int iterations) {
  Worker worker(mesh);
  worker.step(iterations);
  while (!(worker.status().idle && worker.latest() && worker.latest()->iteration == iterations))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const vdt::TimelineInfo info = worker.timeline();
  double total = 0.0;
  int shown = 0;
  for (std::size_t i = 0; i + 1 < info.frames.size(); i += 3) {
    const auto t = Clock::now();
    worker.showFrame(info.frames[i].id);
    while (!(worker.status().idle && worker.latest()->iteration == info.frames[i].iteration))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    total += msSince(t);
    ++shown;
  }
  std::printf("%s: a past state on show %.1f ms after showFrame (mean of %d)\n", what, total / shown, shown);
}

} // namespace

int main(int argc, char** argv) {
  const std::size_t n2 = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 50000;
  const std::size_t n3 = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 16000;
  const int iterations = argc > 3 ? std::atoi(argv[3]) : 20;

  std::vector<glm::dvec2> pts;
  for (const auto& p : vdt::makeScene({"disk", n2, 1}))
    pts.push_back({p.x, p.y});
  const vdt::Mesh2 mesh2 = vdt::delaunay2(pts).mesh;
  recordRun<vdt::Optimizer2, vdt::Mesh2, glm::dvec2, vdt::IterationRecord2, vdt::VertexStep2>(
      "2D disk", mesh2, mesh2.n_faces(), iterations);
  showLatency<vdt::OptimizationWorker2>("2D disk", mesh2, iterations);

  const vdt::TetComplex mesh3 = vdt::delaunay3(vdt::makeScene({"cube", n3, 1})).mesh;
  recordRun<vdt::Optimizer3, vdt::TetComplex, glm::dvec3, vdt::IterationRecord3, vdt::VertexStep3>(
      "3D cube", mesh3, mesh3.finiteTets().size(), iterations);
  showLatency<vdt::OptimizationWorker3>("3D cube", mesh3, iterations);
  return 0;
}
