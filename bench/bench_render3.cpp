// What a new 3D snapshot costs the visualiser (issue 4: 10^5 tets stay
// interactive while the optimiser plays): for each iteration of the fast
// scheme on the cube scene, the worker's snapshot (Snapshot3::of) and, on
// the thread that draws, handing the snapshot to MeshRenderer3 and drawing a
// frame through OSMesa (llvmpipe), against a frame with nothing new: with
// the faces matched here or read off the snapshot, and the triangles built at
// draw or in the background (as the window does).
// Prints figures; asserts nothing.
// Usage: bench_render3 [N] [ITERATIONS] [SHRINK]   (default 15000 points: ~10^5 tets; 5; 0.9)
#include "core/points/scenes.h"
#include "core/tet/delaunay3.h"
#include "optim/scheme/optimizer3.h"
#include "optim/worker/worker3.h"
#include "render/draw/mesh_renderer3.h"
#include "render/gl/framebuffer.h"
#include "render/gl/gl_loader.h"
#include "render/gl/offscreen_context.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
} // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 15000;
  const int iters = argc > 2 ? std::atoi(argv[2]) : 5;
  const int w = 1000, h = 740; // about the mesh area of the default window
  vdt::Optimizer3 opt(vdt::delaunay3(vdt::makeScene({"cube", n, 1})).mesh, {});
  vdt::render::OffscreenContext context(16, 16);
  {
    vdt::render::Framebuffer target(w, h);
    vdt::render::MeshRenderer3 here, behind; // triangles built at draw / in the background
    behind.buildInBackground(true);
    vdt::render::Style3 style;
    if (argc > 3)
      style.geometry.shrink = std::atof(argv[3]);
    vdt::render::View3 view;
    auto draw = [&](vdt::render::MeshRenderer3& r) {
      const auto t = Clock::now();
      target.bind();
      r.draw(view, style, w, h);
      glFinish();
      return msSince(t);
    };
    std::printf("cube, %zu vertices, %zu tets, %dx%d, shrink %.2f, slice at x = %.2f\n", n,
                opt.mesh().finiteTetCount(), w, h, style.geometry.shrink, style.geometry.slice.position);
    std::printf("milliseconds on the drawing thread per new state, except the worker's snapshot:\n");
    std::printf("%5s %9s | %11s %11s | %11s %11s | %9s\n", "iter", "snapshot", "match faces", "neighbours",
                "build here", "background", "unchanged");
    constexpr int kColumns = 6;
    double sum[kColumns] = {};
    for (int k = 0; k <= iters; ++k) {
      if (k > 0)
        opt.iterate();
      auto t = Clock::now();
      const vdt::Snapshot3 s = vdt::Snapshot3::of(opt.mesh(), k, 0.0);
      double ms[kColumns] = {msSince(t)};
      t = Clock::now();
      here.setMesh(*s.mesh, s.values->minDihedralDeg); // copies the mesh, matches faces
      ms[1] = msSince(t);
      t = Clock::now();
      behind.setMesh(s.mesh, s.neighbours, s.values->minDihedralDeg); // what the window does
      ms[2] = msSince(t);
      if (k == 0) {
        view = vdt::render::fitView3(here.bounds(), style, w, h);
        draw(behind); // the first draw waits for its triangles
      }
      ms[3] = draw(here);
      ms[4] = draw(behind); // asks for the triangles, draws the last ones
      behind.finishGeometry(style.geometry);
      ms[5] = draw(here);
      std::printf("%5d %9.1f | %11.1f %11.1f | %11.1f %11.1f | %9.1f\n", k, ms[0], ms[1], ms[2], ms[3], ms[4],
                  ms[5]);
      for (int c = 0; k > 0 && c < kColumns; ++c)
        sum[c] += ms[c] / iters;
    }
    std::printf("mean  %9.1f | %11.1f %11.1f | %11.1f %11.1f | %9.1f   (%zu triangles drawn)\n", sum[0],
                sum[1], sum[2], sum[3], sum[4], sum[5], here.drawnTriangles());
  }
  return 0;
}
