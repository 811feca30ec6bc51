#pragma once
// Builds a TetGeometry3 (tet_geometry3.h) on a thread of its own, so that the
// thread that draws never waits for it: at 10^5 tets a build takes tens of
// milliseconds, and while the optimiser plays every snapshot needs one. The
// window draws the last finished triangles meanwhile, a frame or two behind.
//
// Latest wins: a request made while another is being built replaces any that
// is still waiting, so the builder never falls behind a fast producer. The
// inputs are shared pointers to const data, never copied and never changed
// while a build reads them. No GL here.
#include "core/tet/tet_mesh.h"
#include "render/view/tet_geometry3.h"

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace vdt::render {

struct TetGeometryInput {
  std::shared_ptr<const TetMesh> mesh;
  std::shared_ptr<const TetNeighbours> neighbours;   // of mesh->tets
  std::shared_ptr<const std::vector<double>> values; // per tet; may be shorter (missing: no value)
  TetGeometryOptions options;
  Box3 bounds; // of mesh->points
};

class TetGeometryBuilder3 {
public:
  TetGeometryBuilder3();
  // Waits for a build under way (it cannot be interrupted) and joins.
  ~TetGeometryBuilder3();

  // Queues a build of these inputs, replacing one that has not started.
  void request(TetGeometryInput input);
  // The newest geometry finished since the last take, if any. Rethrows
  // what a build threw (std::invalid_argument for inconsistent inputs).
  std::optional<TetGeometry3> take();
  // Blocks until the last request is built (take() then returns it).
  void wait();
  // Whether a request has not been taken yet: waiting, being built, or
  // built.
  bool pending() const;

private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<TetGeometryInput> waiting_;
  bool building_ = false;
  bool stop_ = false;
  std::optional<TetGeometry3> done_;
  std::exception_ptr error_;
  std::thread thread_; // last: starts after everything it reads exists
};

} // namespace vdt::render
