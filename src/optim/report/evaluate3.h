#pragma once
// The quality report Q of SPEC §3 for a tetrahedral mesh as it is: energy,
// energy ratio, exact Delaunay and orientation checks, dihedral statistics.
// Never throws on bad shapes (inverted or flat tets are counted, not
// rejected); only a vertex id out of range is an InputError.
#include "core/tet/quality3.h"
#include "core/tet/tet_complex.h"
#include "core/tet/tet_mesh.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

struct Quality3 {
  std::size_t simplices = 0;
  double energy = 0.0;      // Σ tetEnergy, compensated, in tet order
  double energyRatio = 0.0; // energy / (simplices · E_reg)
  // Every interior face locally Delaunay (exact insphere): neither tet's
  // apex lies strictly inside the other tet's circumsphere (cospherical is
  // Delaunay). False when a tet is inverted or exactly flat (orient3d <= 0:
  // the mesh is not a valid triangulation then) or a face is shared by more
  // than two tets.
  bool delaunay = false;
  // Interior faces (between two tets) that fail the local Delaunay test: a
  // domain's mesh may keep some where flips got stuck, counted, not hidden.
  std::size_t notDelaunayFaces = 0;
  std::size_t inverted = 0;                          // tets with orient3d <= 0
  double dihedralMinDeg = 0.0, dihedralMaxDeg = 0.0; // over all six angles of all tets
  double fracMinDihedralLt10 = 0.0;                  // tets whose smallest dihedral angle is below 10°
  double fracMinDihedralLt20 = 0.0;                  // ... below 20°
  double fracMaxDihedralGt160 = 0.0;                 // tets whose largest dihedral angle is above 160°
  double minSineMin = 0.0;
  double volumeLengthMin = 0.0; // negative when a tet is inverted
  double radiusRatioMin = 0.0;
  std::vector<std::size_t> dihedralHistogram; // 180 bins of 1° over all 6·simplices angles; 180° in the last
  // Tets whose four vertices are all interior (not boundary) with smallest
  // dihedral angle below 10°: the slivers the optimiser could have removed
  // (a tet with a fixed hull vertex may be forced flat by the hull).
  std::size_t interiorSlivers = 0;
};

// The dihedral angles of these tets as Quality3 reports them: the extremes
// (0 for no tet) and the 180 bins of 1°. What `vdt figures` reads after every
// iteration without the rest of evaluate3 (its exact Delaunay test).
struct DihedralSummary {
  double minDeg = 0.0, maxDeg = 0.0;
  std::vector<std::size_t> histogram;
};
DihedralSummary dihedralSummary(std::span<const TetQuality> tets);

// Boundary vertices (for interiorSlivers): mesh.boundary when it has one
// flag per point, else the vertices of faces that belong to a single tet.
Quality3 evaluate3(const TetMesh& mesh);

// The per-tet values evaluate3 computes on the way, for callers that also
// colour by them (the visualiser's snapshots), in the order of
// TetComplex::finiteTets().
struct TetResults3 {
  std::vector<TetQuality> quality;
  std::vector<double> energy; // E_tet
};

// The complex's finite tets, its adjacency for the Delaunay test and its
// on-hull flags (no face matching). perTet, when given, receives the
// per-tet values, so a caller never computes them twice. Once *cancel is
// raised (it may be null) the remaining work is skipped and the result
// means nothing (the visualiser's worker abandons a snapshot so).
Quality3 evaluate3(const TetComplex& complex, TetResults3* perTet = nullptr,
                   const std::atomic<bool>* cancel = nullptr);

// E / E_reg of every tet, in order, in parallel (a quality in [0, 1] for
// colouring). Vertex ids must index `points` (not checked).
std::vector<double> tetEnergyRatios(std::span<const glm::dvec3> points,
                                    std::span<const std::array<std::uint32_t, 4>> tets);

} // namespace vdt
