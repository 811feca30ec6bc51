#pragma once
// The quality report Q of SPEC §3 for a 2D mesh as it is: energy, energy
// ratio, exact Delaunay and orientation checks, angle statistics, cross ratios.
#include "core/tri/mesh2.h"

#include <vector>

namespace vdt {

struct Quality2 {
  std::size_t simplices = 0;
  double energy = 0.0;
  double energyRatio = 0.0; // energy / (simplices · 3Λ(π/3))
  bool delaunay =
      false; // every interior unconstrained edge locally Delaunay (exact), no triangle flat or inverted
  std::size_t inverted = 0; // triangles with orient2d <= 0
  double angleMinDeg = 0.0, angleMaxDeg = 0.0;
  double fracMinAngleLt30 = 0.0;     // triangles whose smallest angle is below 30°
  double fracAngles50to70 = 0.0;     // angles in [50°, 70°]
  double crossRatioFrac09to11 = 0.0; // interior edges with ρ in [0.9, 1.1]
  double radiusRatioMin = 0.0;
  std::vector<std::size_t> angleHistogram; // 180 bins of 1°
};

Quality2 evaluate2(const Mesh2& mesh);

} // namespace vdt
