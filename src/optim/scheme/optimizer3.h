#pragma once
// Gradient ascent of the hyperbolic energy over the interior vertices of a 3D
// Delaunay tetrahedralisation (SPEC §1.5), with a repair that always ends
// with a valid Delaunay complex: Lawson flips first (2-3, 3-2, 4-4), and when
// they get stuck (the thesis' failure case in 3D) a rebuild of the Delaunay
// tetrahedralisation of the moved points. The perturbed Delaunay
// tetrahedralisation is unique, so the fallback gives exactly the complex a
// perfect flip sequence would have reached; it only costs more.
#include "core/tet/tet_complex.h"
#include "core/tet/tet_flips.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/tet_soup.h"

#include "optim/scheme/boundary_surface3.h"
#include "optim/scheme/optimizer_base.h"
#include "optim/scheme/quality_floor.h"
#include <array>

#include <array>
#include <atomic>
#include <memory>
#include <span>
#include <tbb/task_arena.h>
#include <utility>
#include <vector>

namespace vdt {

struct Optimizer3Options : OptimizerOptions {
  // Skip the flips and always rebuild: the reference the flip repair is
  // tested against (both must give the same complex), and a comparison.
  bool alwaysRebuild = false;
  bool operator==(const Optimizer3Options&) const = default;
};

// Totals over the optimiser's life, for reports.
struct RepairCounts3 {
  std::size_t flipRepairs = 0; // repairs finished by flips alone
  std::size_t rebuilds = 0;    // repairs that needed the fallback
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0;
  std::size_t rejectedMoves = 0;
  std::size_t heldBack = 0; // steps the never-worse floor took back after the flips
};

// Sliver escape (issue 12; SPEC §1.3: slivers can sit at stationary points
// of the total energy, where the ascent stops with them). For each vertex
// of a tet whose smallest dihedral angle is below thresholdDeg and that has
// a vertex free to move, a few trial positions (along the axes, the star's
// gradient and random directions, at a few fractions of the mean edge
// length), each through relocateVertex, which keeps the complex exactly
// Delaunay; the best trial is kept when it raises the total energy, leaves
// fewer such tets around the vertex, and no dihedral angle there worse than
// both the input's worst and what was there. Rounds until no such tet is
// left, a round keeps nothing, or the budget of trials is spent. Not on a
// domain (a constrained complex need not stay Delaunay when a vertex is
// removed and inserted again).
struct EscapeOptions3 {
  double thresholdDeg = 10.0;
  int rounds = 4;
  std::size_t maxTrials = 200000;
};

struct EscapeReport3 {
  // Tets below the threshold with all four vertices interior (evaluate3's
  // interior slivers), and those with at least one vertex free to move
  // (what the escape can reach).
  std::size_t interiorSliversBefore = 0, interiorSliversAfter = 0;
  std::size_t movableSliversBefore = 0, movableSliversAfter = 0;
  std::size_t movesTried = 0, movesAccepted = 0;
  double energyBefore = 0.0, energyAfter = 0.0;
  double seconds = 0.0;
  bool ran = false; // false on a domain
};

class Optimizer3
    : public OptimizerBase<Optimizer3, TetComplex, glm::dvec3, Optimizer3Options, IterationRecord3> {
public:
  Optimizer3(TetComplex mesh, Optimizer3Options options);
  ~Optimizer3();

  // Throws InputError for a complex with no finite tet or with a coordinate that is
  // not finite: the meshes no optimiser can start from.
  static void checkMesh(const TetComplex& mesh);
  const RepairCounts3& repairCounts() const { return counts_; }

  // The sliver escape above, from the current mesh; the run may go on after.
  EscapeReport3 escapeSlivers(const EscapeOptions3& options = {});

private:
  friend OptimizerBase;
  struct FastHooks;
  FastHooks fastHooks();
  // One thesis move of v and the repair around it, added to rec.
  void moveVertexThesis(VertexId v, IterationRecord3& rec, Step* step);
  // Vertex v to `to` if its tets stay positive, then the flips around it.
  bool moveVertexTo(VertexId v, const glm::dvec3& to, IterationRecord3& rec, Step& step);
  bool isInterior(std::uint32_t v) const;
  glm::dvec3 vertexPosition(std::uint32_t v) const;
  double sweepEnergy();
  void relaxationTargets(Relaxation relaxation, std::vector<glm::dvec3>& target) const;
  // ODT and CVT keep the never-worse floor too (unless --allow-worse).
  void dampedMove(const std::vector<glm::dvec3>& target) {
    dampedMove3(soup_, pos_, interior_, target,
                options_.keepWorst ? Acceptable3([this](const auto& c) { return floor_.meets(c); })
                                   : Acceptable3());
  }
  // Restores the Delaunay property after moves (flips, else rebuild) and
  // refreshes the soup. `seeds`: tets to start from (empty: all); `guard`:
  // flips that may be made (tet_flips.h).
  void repair(const std::vector<TetId>& seeds, IterationRecord3& rec, const FlipGuard& guard = {});
  void rebuild();
  // The repair after a fast step from `before` under the never-worse rule
  // (never_worse3.cpp): true when the connectivity or the positions changed.
  // The soup indices of the tets the last repair's flips made that are
  // outside the floor, in slot order (never_worse3.cpp).
  void createdViolators(std::vector<std::uint32_t>& bad) const;
  bool repairKeepingFloor(const std::vector<glm::dvec3>& before, IterationRecord3& rec);
  // Whether the repair that took rec from these counts changed the connectivity.
  bool repairChanged(std::size_t flipsBefore, std::size_t stuckBefore, const IterationRecord3& rec) const;
  void localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const;
  // localScales' per-corner edge sums and altitudes (scratch, reused).
  mutable std::vector<std::array<double, 2>> scaleScratch_;

  // The escape's pieces (sliver_escape3.cpp).
  struct SliverCount {
    std::size_t interior = 0, movable = 0;
  };
  struct Neighbourhood {
    double energy = 0.0;
    double minDihedralDeg = 180.0, maxDihedralDeg = 0.0;
    std::size_t slivers = 0;
  };
  glm::dvec3 starGradient(VertexId v) const; // ∇_v of the energy of v's tets
  SliverCount countSlivers(double thresholdDeg, std::vector<VertexId>* vertices) const;
  Neighbourhood neighbourhood(std::span<const VertexId> around, double thresholdDeg) const;
  bool escapeVertex(VertexId v, const EscapeOptions3& options, std::uint64_t seed, EscapeReport3& report);

  TetSoup soup_;
  // The fast scheme's E and ∇E: the accepted trial's values, brought up to
  // date after the repair by the tets it changed alone.
  EnergyCache3 cache_;
  std::vector<glm::dvec3> trialGrad_;
  std::vector<std::uint32_t> around_; // the line search's recheck: tets around held vertices
  QualityFloor3 floor_;               // the input's worst element (options().keepWorst)
  std::vector<glm::dvec3> pos_;       // the complex's points, mirrored for the line search's trial copies
  RepairCounts3 counts_;
  std::vector<TetId> thesisStar_;    // thesis: scratch for a vertex's star
  std::vector<FlipMark3> flipMarks_; // the last repair's (at most kFlipMarksKept3)
  std::vector<TetId> createdSlots_;  // the slots of the tets the last repair's flips made
  // The complex before the step, copied by repairKeepingFloor for its take-
  // back. A member, so that each iteration's copy lands in the arrays of the
  // last instead of 25 MB of fresh pages (10^5 vertices: 6-8 ms an
  // iteration -> 3-4 ms). The peak memory is the same; between iterations
  // the copy stays.
  TetComplex floorSaved_;
  bool rebuiltLast_ = false; // the last repair rebuilt the complex (every tet is new)
  // --boundary slide on curved parts of the boundary: the smooth surface the
  // vertices in curved_ are lifted onto (boundary_surface3.h).
  BoundarySurface3 surface_;
  std::vector<VertexId> curved_;
  void settleCurved(); // after a step: each curved slider's place and tangent plane
  // The surface approximated no worse than the input's, near every vertex:
  // the boundary faces with a curved slider (and the slider each is lifted
  // from), and per vertex the input's largest distance from the centroid of
  // one of its faces to the surface. A trial may leave no face further than
  // the largest of its vertices' bounds (its vertices are held).
  std::vector<std::array<VertexId, 3>> curvedFaces_;
  std::vector<VertexId> curvedFaceSlider_;
  std::vector<double> faceBound_; // per vertex; 0 for those on no curved face
  double faceDeviation(std::size_t k, const std::vector<glm::dvec3>& q) const;
  void facesTooFar(const std::vector<glm::dvec3>& q, std::vector<std::uint32_t>& out) const;
  // Per vertex, the fast moves it still rests after the floor took its step
  // back (never_worse3.cpp); empty when none does.
  std::vector<std::uint8_t> floorHold_;
};

} // namespace vdt
