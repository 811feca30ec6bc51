#pragma once
// Gradient ascent of the hyperbolic energy over the interior vertices of a 3D
// Delaunay tetrahedralisation (SPEC §1.5), with a repair that always ends
// with a valid Delaunay complex: Lawson flips first (2-3, 3-2, 4-4), and when
// they get stuck (the thesis' failure case in 3D) a rebuild of the Delaunay
// tetrahedralisation of the moved points. The perturbed Delaunay
// tetrahedralisation is unique, so the fallback gives exactly the complex a
// perfect flip sequence would have reached; it only costs more.
#include "core/tet/tet_complex.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/tet_soup.h"
#include "optim/scheme/fast_ascent.h"
#include "optim/scheme/optimizer2.h" // Scheme, parseScheme

#include <atomic>
#include <memory>
#include <tbb/task_arena.h>
#include <vector>

namespace vdt {

struct Optimizer3Options {
  Scheme scheme = Scheme::Fast;
  // Thesis: the step ε in mesh units. Fast: the first trial step as a
  // fraction of each vertex's mean edge length. <= 0 picks the default
  // (1e-3 for the thesis scheme, 0.1 for fast).
  double step = 0.0;
  double tol = 1e-10;
  int threads = 0; // 0: all hardware threads
  // Skip the flips and always rebuild: the reference the flip repair is
  // tested against (both must give the same complex), and a comparison.
  bool alwaysRebuild = false;
};

struct IterationRecord3 {
  int iteration = 0;
  double energy = 0.0;
  double maxDisplacement = 0.0;
  std::size_t flips = 0; // 2-3 + 3-2 + 4-4
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0;
  double seconds = 0.0;
  double secondsEnergy = 0.0; // energy + gradient evaluations
  double secondsMove = 0.0;   // direction, line search, inversion checks
  double secondsRepair = 0.0; // flips, fallback, soup rebuild
  int lineSearchTrials = 0;
  std::size_t rejectedMoves = 0; // thesis: moves that would invert a tet, skipped
  std::size_t stuckRepairs = 0;  // Lawson repairs that got stuck (then rebuilt)
  std::size_t stuckFaces = 0;    // illegal faces no flip could remove, over those repairs
  bool cancelled = false;
};

// One vertex of the thesis scheme, for stepping through an iteration (the
// 3D VertexStep2).
struct VertexStep3 {
  VertexId vertex = kNoVertex;   // the vertex visited (kNoVertex: none)
  glm::dvec3 from{0.0}, to{0.0}; // its position before and after
  bool moved = false;            // false: zero gradient, or the move would invert a tet
  std::size_t flips = 0;         // the repair's flips after this move
  bool rebuilt = false;          // the flips got stuck and the complex was rebuilt
  bool iterationDone = false;    // this vertex was the last of an iteration
  IterationRecord3 iteration;    // that iteration's record, when iterationDone
};

// Totals over the optimiser's life, for reports.
struct RepairCounts3 {
  std::size_t flipRepairs = 0; // repairs finished by flips alone
  std::size_t rebuilds = 0;    // repairs that needed the fallback
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0;
  std::size_t rejectedMoves = 0;
};

class Optimizer3 {
public:
  Optimizer3(TetComplex mesh, Optimizer3Options options);
  ~Optimizer3();
  Optimizer3(const Optimizer3&) = delete;
  Optimizer3& operator=(const Optimizer3&) = delete;

  IterationRecord3 iterate();

  // Thesis scheme only (throws InputError otherwise): moves the next interior
  // vertex and repairs around it, as iterate() does for each vertex in turn.
  // Finishing the last vertex completes an iteration, so n·(interior
  // vertices) steps equal n iterations exactly; iterate() after some steps
  // finishes the iteration they began.
  VertexStep3 stepVertex();
  // Interior vertices already visited in the current thesis iteration.
  std::size_t verticesDoneThisIteration() const { return cursor_; }

  // As Optimizer2::setCancelFlag: abandon the iteration in progress, leaving
  // a partial state that the caller must discard.
  void setCancelFlag(const std::atomic<bool>* cancel) {
    cancel_ = cancel;
    ws_.cancel = cancel;
  }

  const TetComplex& mesh() const { return mesh_; }
  double energy() const { return energy_; }
  int iterations() const { return iteration_; }
  bool converged() const { return converged_; }
  const RepairCounts3& repairCounts() const { return counts_; }
  const Optimizer3Options& options() const { return options_; }
  std::size_t interiorVertexCount() const { return interior_.size(); }

private:
  IterationRecord3 iterateFast();
  IterationRecord3 iterateThesis();
  // Moves one vertex of the thesis scheme and repairs; fills `step` if given.
  void moveVertexThesis(VertexId v, IterationRecord3& rec, VertexStep3* step);
  IterationRecord3 finishThesisIteration();
  // Restores the Delaunay property after moves (flips, else rebuild) and
  // refreshes the soup. `seeds`: tets to start from (empty: all).
  void repair(const std::vector<TetId>& seeds, IterationRecord3& rec);
  void rebuild();
  void localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const;
  bool cancelRequested() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

  TetComplex mesh_;
  Optimizer3Options options_;
  const std::atomic<bool>* cancel_ = nullptr;
  std::unique_ptr<tbb::task_arena> arena_;
  TetSoup soup_;
  std::vector<glm::dvec3> pos_; // the complex's points, mirrored for the line search's trial copies
  EnergyWorkspace3 ws_;
  std::vector<VertexId> interior_;
  double energy_ = 0.0;
  int iteration_ = 0;
  bool converged_ = false;
  RepairCounts3 counts_;

  FastAscent<glm::dvec3> ascent_; // fast scheme: L-BFGS memory and convergence count
  std::size_t cursor_ = 0;        // thesis: next interior vertex of the current iteration
  IterationRecord3 pending_;      // thesis: the current iteration's record so far
  std::vector<TetId> thesisStar_; // thesis: scratch for a vertex's star
};

} // namespace vdt
