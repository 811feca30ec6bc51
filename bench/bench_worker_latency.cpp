// How quickly the visualiser's optimisation threads answer (issue 4: stop and
// reset within 100 ms even on 10^5 vertices), measured during a long
// iteration: reset() until iteration 0 is shown, destruction (cancel + join)
// at several points of an iteration, and the CPU an idle worker uses.
// Prints figures; asserts nothing.
// Usage: bench_worker_latency [N2D] [N3D]   (default 100000 10000)
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "core/tri/delaunay2.h"
#include "optim/worker/worker2.h"
#include "optim/worker/worker3.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

const char* phaseName(vdt::WorkerPhase p) {
  switch (p) {
  case vdt::WorkerPhase::Idle:
    return "idle";
  case vdt::WorkerPhase::Preparing:
    return "preparing";
  case vdt::WorkerPhase::Iterating:
    return "iterating";
  case vdt::WorkerPhase::Publishing:
    return "publishing";
  }
  return "?";
}

template <class F> void waitUntil(F done) {
  while (!done())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

// reset() during an iteration, then destruction at 0, 30, 60, 90 % of one.
template <class Worker, class Mesh, class Phase>
void measure(const char* what, const Mesh& mesh, Phase iterating) {
  {
    Worker w(mesh);
    w.play();
    waitUntil([&] { return w.status().iteration >= 1 && w.status().phase == iterating; });
    const auto t = Clock::now();
    w.reset();
    waitUntil([&] { return w.latest()->iteration == 0; });
    std::printf("%s: reset during an iteration, iteration 0 shown after %.2f ms\n", what, msSince(t));
  }
  for (const double fraction : {0.0, 0.3, 0.6, 0.9}) {
    auto w = std::make_unique<Worker>(mesh);
    w->play();
    waitUntil([&] { return w->status().iteration >= 1 && w->status().phase == iterating; });
    const double iterationMs = 1000.0 * w->history().front().seconds;
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(fraction * iterationMs));
    const vdt::WorkerPhase phase = w->status().phase;
    const auto t = Clock::now();
    w.reset();
    std::printf("%s: destruction %2.0f %% into a %.0f ms iteration (%s): %.2f ms\n", what, 100.0 * fraction,
                iterationMs, phaseName(phase), msSince(t));
  }
  {
    Worker w(mesh);
    waitUntil([&] { return w.status().idle && w.latest(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::clock_t c0 = std::clock();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::printf("%s: idle worker, %.1f ms of CPU in 300 ms\n", what,
                1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
  }
}

} // namespace

int main(int argc, char** argv) {
  const std::size_t n2 = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const std::size_t n3 = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 10000;
  std::vector<glm::dvec2> pts;
  for (const auto& p : vdt::makeScene({"disk", n2, 1}))
    pts.push_back({p.x, p.y});
  const vdt::Mesh2 mesh2 = vdt::delaunay2(pts).mesh;
  char what[64];
  std::snprintf(what, sizeof what, "2D, %zu vertices", n2);
  measure<vdt::OptimizationWorker2>(what, mesh2, vdt::WorkerPhase::Iterating);
  const vdt::TetComplex mesh3 = vdt::delaunay3(vdt::makeScene({"cube", n3, 1})).mesh;
  std::snprintf(what, sizeof what, "3D, %zu vertices", n3);
  measure<vdt::OptimizationWorker3>(what, mesh3, vdt::WorkerPhase::Iterating);
  return 0;
}
