#pragma once
// Gradient ascent of the hyperbolic energy over the interior vertices of a 2D
// Delaunay mesh (SPEC §1.5). One call of iterate() is one iteration; the
// optimiser owns its mesh and has no global state, so a worker thread can
// drive it and publish snapshots between iterations.
#include "core/tri/mesh2.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/triangle_soup.h"
#include "optim/scheme/fast_ascent.h"

#include <atomic>
#include <memory>
#include <string>
#include <tbb/task_arena.h>
#include <vector>

namespace vdt {

enum class Scheme {
  Fast,   // all vertices at once, preconditioned L-BFGS, line search, Lawson repair
  Thesis, // the thesis' Algorithm 2: per vertex, normalised gradient, step ε, flips
};

Scheme parseScheme(const std::string& name); // "fast" | "thesis"; throws InputError

struct Optimizer2Options {
  Scheme scheme = Scheme::Fast;
  // Thesis: the step ε in the mesh's units. Fast: the first trial step as a
  // fraction of each vertex's mean edge length. <= 0 picks the default
  // (1e-3 for the thesis scheme, 0.1 for fast).
  double step = 0.0;
  double tol = 1e-10; // stop when the relative energy change falls below it
  int threads = 0;    // 0: all hardware threads
};

struct IterationRecord2 {
  int iteration = 0;   // 1-based number of the iteration just done
  double energy = 0.0; // after the iteration
  double maxDisplacement = 0.0;
  std::size_t flips = 0;
  double seconds = 0.0;          // wall time of the whole iteration
  double secondsEnergy = 0.0;    // energy + gradient evaluations
  double secondsMove = 0.0;      // direction, line search, inversion checks
  double secondsRepair = 0.0;    // Lawson flips and array rebuild
  int lineSearchTrials = 0;      // fast scheme
  std::size_t rejectedMoves = 0; // thesis scheme: moves skipped because they would invert a triangle
  std::vector<int> flippedEdges; // edge indices flipped in this iteration
  bool cancelled = false;        // abandoned through the cancel flag (see setCancelFlag)
};

// One vertex of the thesis scheme, for stepping through an iteration.
struct VertexStep2 {
  int vertex = -1;               // the vertex visited (-1: none)
  glm::dvec2 from{0.0}, to{0.0}; // its position before and after
  bool moved = false;            // false: zero gradient, or the move would invert a triangle
  std::vector<int> flippedEdges; // edges the flips after this move changed
  bool iterationDone = false;    // this vertex was the last of an iteration
  IterationRecord2 iteration;    // that iteration's record, when iterationDone
};

class Optimizer2 {
public:
  Optimizer2(Mesh2 mesh, Optimizer2Options options);
  ~Optimizer2();
  Optimizer2(const Optimizer2&) = delete;
  Optimizer2& operator=(const Optimizer2&) = delete;

  IterationRecord2 iterate();

  // Thesis scheme only (throws InputError otherwise): moves the next interior
  // vertex and repairs around it. Finishing the last vertex completes an
  // iteration, so n·(interior vertices) steps equal n iterations exactly.
  VertexStep2 stepVertex();
  // Interior vertices already visited in the current thesis iteration.
  std::size_t verticesDoneThisIteration() const { return cursor_; }

  // A flag another thread may set to abandon the iteration in progress: the
  // evaluations skip their remaining work and the iteration returns with
  // record.cancelled at the next check (after each evaluation, between
  // line-search trials, before the repair, between thesis vertices). The
  // optimiser's state is then partial (moved but not yet repaired, say), so
  // cancel only when that state will be discarded, as the worker does.
  void setCancelFlag(const std::atomic<bool>* cancel) {
    cancel_ = cancel;
    ws_.cancel = cancel;
  }

  const Mesh2& mesh() const { return mesh_; }
  double energy() const { return energy_; }
  int iterations() const { return iteration_; }
  // The last iteration changed the energy by less than tol (relative), or
  // no ascent step exists any more.
  bool converged() const { return converged_; }
  const Optimizer2Options& options() const { return options_; }

private:
  IterationRecord2 iterateFast();
  IterationRecord2 iterateThesis();
  bool moveVertexThesis(std::uint32_t vertex, IterationRecord2& rec, VertexStep2* step);
  IterationRecord2 finishThesisIteration();
  void writeBack();
  // Per interior vertex: mean incident edge length, and how far it may move.
  void localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const;

  bool cancelRequested() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

  Mesh2 mesh_;
  Optimizer2Options options_;
  const std::atomic<bool>* cancel_ = nullptr;
  std::unique_ptr<tbb::task_arena> arena_;
  TriangleSoup soup_;
  EnergyWorkspace2 ws_;
  std::vector<std::uint32_t> interior_;
  double energy_ = 0.0;
  int iteration_ = 0;
  bool converged_ = false;
  std::size_t cursor_ = 0;   // thesis: next interior vertex of the current iteration
  IterationRecord2 pending_; // thesis: the current iteration's record so far

  FastAscent<glm::dvec2> ascent_; // fast scheme: L-BFGS memory and convergence count
};

} // namespace vdt
