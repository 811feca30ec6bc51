#pragma once
// The fast scheme's never-worse rule: no iteration may leave the worst
// element worse than the input's. In 2D the worst element is the smallest
// angle; in 3D the smallest and the largest dihedral angle. The floor is
// read off the mesh the optimiser starts from. No acos in the line search:
// in 2D the sines of the smallest angles are compared (at most 60°, where
// the sine grows with the angle, and unlike a cosine it still tells a
// 1e-13° triangle from a flatter one); in 3D the dihedral angles' cosines
// (an angle θ is at least the floor φ when cos θ <= cos φ).
//
// In the line search an element a trial step would leave below the floor
// holds its vertices where they are (fast_ascent.h). That is the whole rule
// in 2D: a Lawson flip never lowers the smaller of the two triangles'
// minimum angles (the Delaunay diagonal of four points maximises it), so the
// flips after a step keep it. In 3D a flip can make a sliver the moves never
// did: there the repair after a step checks the floor again and takes back
// the moves that led to it (Optimizer3::repairKeepingFloor).
#include "optim/energy/tet_soup.h"
#include "optim/energy/triangle_soup.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

struct QualityFloor2 {
  double sinMinAngle = 0.0; // the input's smallest angle, as its sine
  static QualityFloor2 of(const TriangleSoup& soup, std::span<const glm::dvec2> pos);
  // Appends the vertices of the triangles with an angle below it at
  // positions pos (in triangle order).
  void violators(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                 std::vector<std::uint32_t>& out) const;
  // The line search's screen of a trial, in one pass: false when a triangle
  // is not strictly positive (exact orient2d) or *cancel is raised, else
  // true with the violators appended as above.
  bool positiveWithViolators(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                             std::vector<std::uint32_t>& out, const std::atomic<bool>* cancel) const;
  // The same among the listed triangles only (indices into soup.tris).
  void violatorsAmong(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                      std::span<const std::uint32_t> tris, std::vector<std::uint32_t>& out) const;
  bool meets(const std::array<glm::dvec2, 3>& corners) const; // every angle at least the smallest
};

struct QualityFloor3 {
  double cosMinDihedral = 1.0;  // the input's smallest dihedral angle, as its cosine
  double cosMaxDihedral = -1.0; // and its largest
  // Where an extreme is within about 2e-4 rad of 0° or 180° (a cosine rounds
  // to ±1 below 1e-8 rad), it is compared as an angle instead: the smallest
  // one, and the supplement of the largest, from atan2 of sine and cosine.
  bool preciseMin = false, preciseMax = false;
  double minRad = 0.0, supplementOfMaxRad = 0.0;
  static QualityFloor3 of(const TetSoup& soup, std::span<const glm::dvec3> pos);
  // Appends the vertices of the tets with a dihedral angle outside
  // [min, max] at positions pos (in tet order).
  void violators(const TetSoup& soup, std::span<const glm::dvec3> pos, std::vector<std::uint32_t>& out) const;
  // The line search's screen of a trial, in one pass: false when a tet is
  // not strictly positive (exact orient3d) or *cancel is raised, else true
  // with the violators appended as above.
  bool positiveWithViolators(const TetSoup& soup, std::span<const glm::dvec3> pos,
                             std::vector<std::uint32_t>& out, const std::atomic<bool>* cancel) const;
  // The same among the listed tets only (indices into soup.tets).
  void violatorsAmong(const TetSoup& soup, std::span<const glm::dvec3> pos,
                      std::span<const std::uint32_t> tets, std::vector<std::uint32_t>& out) const;
  // Appends the indices (into soup.tets) of those tets.
  void violatingTets(const TetSoup& soup, std::span<const glm::dvec3> pos,
                     std::vector<std::uint32_t>& out) const;
  bool meets(const std::array<glm::dvec3, 4>& corners) const; // every dihedral angle within [min, max]
};

} // namespace vdt
