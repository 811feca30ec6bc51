#pragma once
// What the 2D and the 3D optimiser (optimizer2.h, optimizer3.h) do the same
// way around their own mesh: the options and their defaults, the thread
// arena, the cancel flag, the energy, iteration count and convergence, and
// the loops of both schemes (SPEC §1.5):
//  - fast: one fastIteration (fast_ascent.h) over all interior vertices;
//  - thesis: a sweep over the interior vertices in a fixed order, which
//    iterate() finishes and stepVertex() advances by one vertex, so any mix
//    of the two visits the vertices in the same order and n·(interior
//    vertices) steps are exactly n iterations.
// The optimiser (Derived) supplies
//   auto fastHooks()            the mesh side of fastIteration
//   void moveVertexThesis(std::uint32_t v, Record& rec, Step* step)
//                               one thesis move of v and its repair, added to rec
//   double sweepEnergy()        the energy after a sweep (arrays rebuilt from the mesh)
//   bool isInterior(std::uint32_t v)  v moves (not fixed, in the mesh)
//   void moveVertexTo(std::uint32_t v, const Vec& to, Record& rec, Step& step)
//                               v to `to` if its simplices stay positive, and the repair
//   void relaxationTargets(Relaxation r, std::vector<Vec>& target)
//                               ODT or CVT positions of interior_, in its order
//   void dampedMove(const std::vector<Vec>& target)
//                               the positions moved towards them (relaxation.h)
// and fills interior_ and energy_ in its constructor; the base holds the mesh
// and the energy evaluations' workspace. The loops are defined
// in optimizer_base_impl.h, instantiated by each optimiser's .cpp.
#include "core/base/errors.h"
#include "optim/energy/mesh_energy.h"
#include "optim/energy/relaxation.h"
#include "optim/scheme/boundary_slide.h"
#include "optim/scheme/fast_ascent.h"
#include "optim/scheme/iteration_record.h"
#include "optim/scheme/scheme.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <tbb/task_arena.h>
#include <utility>
#include <vector>

namespace vdt {

template <class Derived, class MeshT, class Vec, class OptionsT, class RecordT> class OptimizerBase {
public:
  using Mesh = MeshT;
  using Options = OptionsT;
  using Record = RecordT;
  using Step = VertexStep<Vec, Record>;

  OptimizerBase(Mesh&& mesh, const Options& options) : options_(options), mesh_(std::move(mesh)) {
    if (options_.step <= 0.0)
      options_.step = defaultStep(options_.scheme);
    thesisStep_ = options_.step;
    arena_ = options_.threads > 0 ? std::make_unique<tbb::task_arena>(options_.threads)
                                  : std::make_unique<tbb::task_arena>();
  }
  OptimizerBase(const OptimizerBase&) = delete;
  OptimizerBase& operator=(const OptimizerBase&) = delete;

  // One iteration of the scheme; with the thesis scheme, the rest of the
  // sweep that stepVertex() began.
  Record iterate();

  // Thesis scheme only (throws InputError otherwise): moves the next interior
  // vertex and repairs around it. Finishing the last vertex completes an
  // iteration.
  Step stepVertex();

  // Moves interior vertex v towards `to` by hand (the window's vertex drag):
  // as far as keeps its simplices positive (the whole way, or half, a
  // quarter, ...), then the Delaunay repair around it and the energy again.
  // The step says where it went, its flips and the energy change; moved is
  // false for a fixed vertex or one that cannot move at all. Either scheme;
  // the run goes on from the new positions.
  Step dragVertex(std::uint32_t v, const Vec& to);

  // Restarts (restarts.h). perturb: every interior vertex towards a random
  // point within `fraction` of its mean edge length (seeded: the same seed,
  // the same moves), each as far as keeps its simplices positive; with the
  // never-worse rule, vertices whose move would leave an element below the
  // input's worst go back where they were; then the Delaunay repair, the
  // energy again, and the scheme's convergence and curvature history
  // forgotten, so that iterate() ascends again from there.
  void perturb(double fraction, std::uint64_t seed);
  // The optimiser goes on from `mesh` (one of its own earlier meshes, the
  // same vertices and fixed set): the best of several runs taken back.
  void restoreMesh(const Mesh& mesh);
  // No element is below the input's worst (the never-worse floor), or the
  // rule is off.
  bool meetsFloor();

  // Interior vertices already visited in the current thesis iteration.
  std::size_t verticesDoneThisIteration() const { return cursor_; }
  std::size_t interiorVertexCount() const { return interior_.size(); }

  double energy() const { return energy_; }
  int iterations() const { return iteration_; }
  // The last iteration changed the energy by less than tol (relative), or
  // no ascent step exists any more.
  bool converged() const { return converged_; }
  // Why the run stopped (StopReason::None while it has not).
  StopReason stopReason() const { return stopReason_; }
  // Thesis: the step ε of the next sweep (options().step unless the ε
  // schedule shrank it).
  double thesisStep() const { return thesisStep_; }
  const Options& options() const { return options_; }
  const Mesh& mesh() const { return mesh_; }

  // The scheme's own state beside the mesh: the iteration count, the
  // convergence and stall counters, and the thesis sweep (its position, its
  // start energy, its record so far and ε). The window's timeline keeps it
  // with each past state, so that an optimiser built from that state's mesh
  // and given it goes on as the run did from there (a thesis sweep resumes
  // at the vertex it had reached). Not kept: the fast scheme's L-BFGS memory
  // and step history, which start empty, as after an options change.
  struct SchemeState {
    int iteration = 0;
    bool converged = false;
    StopReason stopReason = StopReason::None;
    double thesisStep = 0.0;
    std::size_t cursor = 0;
    double sweepStart = 0.0;
    Record pending;
    double bestEnergy = -1.0;
    int smallRelaxationMoves = 0;
    int stalledSweeps = 0;
  };
  SchemeState schemeState() const {
    return {iteration_,  converged_, stopReason_, thesisStep_,           cursor_,
            sweepStart_, pending_,   bestEnergy_, smallRelaxationMoves_, stalledSweeps_};
  }
  // Takes up a state schemeState() gave, on an optimiser built from the
  // mesh of that moment with the same options (its energy is then the same).
  void restoreSchemeState(const SchemeState& s) {
    iteration_ = s.iteration;
    converged_ = s.converged;
    stopReason_ = s.stopReason;
    thesisStep_ = s.thesisStep;
    cursor_ = std::min(s.cursor, interior_.size());
    sweepStart_ = s.sweepStart;
    pending_ = s.pending;
    bestEnergy_ = s.bestEnergy;
    smallRelaxationMoves_ = s.smallRelaxationMoves;
    stalledSweeps_ = s.stalledSweeps;
  }

  // A flag another thread may set to abandon the iteration in progress: the
  // evaluations skip their remaining work and the iteration returns with
  // record.cancelled at the next check (after each evaluation, between
  // line-search trials, before the repair, between thesis vertices). The
  // optimiser's state is then partial (moved but not yet repaired, say), so
  // cancel only when that state will be discarded, as the worker does.
  // --boundary slide: how many boundary vertices slide (boundary_slide.h).
  std::size_t slidingVertices() const { return slide_.size(); }

  void setCancelFlag(const std::atomic<bool>* cancel) {
    cancel_ = cancel;
    ws_.cancel = cancel;
  }

protected:
  using Clock = std::chrono::steady_clock;
  static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  bool cancelRequested() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  // After the mesh changed by other means than the scheme (a restart taken
  // back, the sliver escape): the energy and the derived arrays again, and
  // the curvature history forgotten.
  void adoptChangedMesh();

  Options options_;
  const std::atomic<bool>* cancel_ = nullptr; // see setCancelFlag
  Mesh mesh_;
  EnergyWorkspace<Vec> ws_;
  std::unique_ptr<tbb::task_arena> arena_;
  std::vector<std::uint32_t> interior_; // the vertices that move, in sweep order
  BoundarySlide<Vec> slide_;            // --boundary slide: those of interior_ on the boundary
  double energy_ = 0.0;
  int iteration_ = 0;
  bool converged_ = false;
  StopReason stopReason_ = StopReason::None;
  double thesisStep_ = 0.0; // thesis: ε of the current sweep

private:
  Derived& derived() { return static_cast<Derived&>(*this); }

  Record iterateFast();
  Record iterateThesis();
  // --energy odt|cvt: every interior vertex towards its relaxation target
  // at once, each as far as keeps its simplices positive (dampedMove),
  // then the Delaunay repair. The energy reported
  // is still the hyperbolic one, the yardstick the runs are compared by.
  Record iterateRelaxation();
  // The end of a thesis iteration: the energy of the moved mesh and the
  // convergence test on its relative change.
  Record finishSweep();

  FastAscent<Vec> ascent_;       // fast scheme: L-BFGS memory and convergence count
  std::size_t cursor_ = 0;       // thesis: next interior vertex of the current sweep
  double sweepStart_ = 0.0;      // thesis: the energy when the current sweep began (convergence test)
  Record pending_;               // thesis: the current sweep's record so far
  double bestEnergy_ = -1.0;     // thesis: the highest energy after a sweep so far (stall rule)
  int smallRelaxationMoves_ = 0; // odt/cvt: iterations in a row with a tiny move
  int stalledSweeps_ = 0;        // thesis: sweeps in a row without a new highest energy
};

} // namespace vdt
