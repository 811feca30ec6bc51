#pragma once
// A convex polyhedron as its faces' vertex loops, cut by half-spaces one at
// a time: the 3D CVT's Voronoi cell clipped to the domain (relaxation.cpp)
// is a box cut by bisector planes and boundary-facet planes. Faces are kept
// as unoriented loops and the volume is summed from an interior point, so
// no orientation or adjacency has to be maintained through the cuts. Plain
// floating point: the cell gives a target, not a decision.
#include <glm/vec3.hpp>

#include <vector>

namespace vdt {

class ConvexPolyhedron {
public:
  // The axis-aligned box [lo, hi].
  static ConvexPolyhedron box(const glm::dvec3& lo, const glm::dvec3& hi);

  // Keeps the part where dot(normal, x) <= offset.
  void clip(const glm::dvec3& normal, double offset);

  bool empty() const { return faces_.empty(); }
  double volume() const;
  // The volume centroid, or `fallback` when nothing of positive volume is left.
  glm::dvec3 centroid(const glm::dvec3& fallback) const;

  const std::vector<std::vector<glm::dvec3>>& faces() const { return faces_; }

private:
  std::vector<std::vector<glm::dvec3>> faces_; // each a convex loop, either direction
};

} // namespace vdt
