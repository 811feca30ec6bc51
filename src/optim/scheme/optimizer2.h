#pragma once
// Gradient ascent of the hyperbolic energy over the interior vertices of a 2D
// Delaunay mesh (SPEC §1.5). One call of iterate() is one iteration; the
// optimiser owns its mesh and has no global state, so a worker thread can
// drive it and publish snapshots between iterations. The loops of both
// schemes are optimizer_base.h's; this is the mesh's side of them.
#include "core/tri/mesh2.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/triangle_soup.h"
#include "optim/scheme/boundary_curve2.h"
#include "optim/scheme/optimizer_base.h"
#include "optim/scheme/quality_floor.h"

#include <array>
#include <atomic>
#include <vector>

namespace vdt {

using Optimizer2Options = OptimizerOptions;

class Optimizer2 : public OptimizerBase<Optimizer2, Mesh2, glm::dvec2, Optimizer2Options, IterationRecord2> {
public:
  Optimizer2(Mesh2 mesh, Optimizer2Options options);
  ~Optimizer2();

  // Throws InputError for a mesh with no triangles or with a coordinate that is not
  // finite: the meshes no optimiser can start from.
  static void checkMesh(const Mesh2& mesh);

private:
  friend OptimizerBase;
  struct FastHooks;
  FastHooks fastHooks();
  void moveVertexThesis(std::uint32_t vertex, IterationRecord2& rec, Step* step);
  // Vertex v to `to` if its triangles stay positive, then the flips around it.
  bool moveVertexTo(std::uint32_t v, const glm::dvec2& to, IterationRecord2& rec, Step& step);
  bool isInterior(std::uint32_t v) const;
  glm::dvec2 vertexPosition(std::uint32_t v) const;
  double sweepEnergy();
  void relaxationTargets(Relaxation relaxation, std::vector<glm::dvec2>& target) const;
  // ODT and CVT keep the never-worse floor too (unless --allow-worse).
  void dampedMove(const std::vector<glm::dvec2>& target) {
    dampedMove2(soup_, soup_.pos, interior_, target,
                options_.keepWorst ? Acceptable2([this](const auto& c) { return floor_.meets(c); })
                                   : Acceptable2());
  }
  void writeBack();
  // Per interior vertex, in interior_'s order: mean incident edge length,
  // and how far it may move.
  void localScales(std::vector<double>& meanEdge, std::vector<double>& reach) const;

  TriangleSoup soup_;
  // The fast scheme's E and ∇E: the accepted trial's values, brought up to
  // date after the repair's flips by the triangles they changed alone.
  EnergyCache2 cache_;
  std::vector<glm::dvec2> trialGrad_;
  std::vector<std::uint32_t> around_; // the line search's recheck: triangles around held vertices
  // localScales' per-triangle values: its three side lengths and its
  // smallest altitude.
  mutable std::vector<std::array<double, 4>> scaleScratch_;
  QualityFloor2 floor_; // the input's worst element (options().keepWorst)
  // --boundary slide on curved parts of the boundary: the smooth curve the
  // vertices in curved_ are lifted onto (boundary_curve2.h).
  BoundaryCurve2 curve_;
  std::vector<std::uint32_t> curved_;
  void settleCurved(); // after a step: each curved slider's place and tangent
  // The curve approximated no worse than the input's, near every vertex:
  // each curved slider's two boundary neighbours, and per vertex the input's
  // larger distance from the midpoint of one of its two chords to the curve.
  // A trial may leave no chord further than the larger of its ends' bounds
  // (its vertices are held).
  std::vector<std::array<std::uint32_t, 2>> curvedNeighbours_;
  std::vector<double> chordBound_; // per vertex; 0 for those not on a curve
  double chordDeviation(std::uint32_t v, const glm::dvec2& a, const glm::dvec2& b) const;
  void chordsTooFar(const std::vector<glm::dvec2>& q, std::vector<std::uint32_t>& out) const;
};

} // namespace vdt
