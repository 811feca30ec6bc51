#pragma once
// The curved parts of a 2D domain's boundary for --boundary slide
// (boundary_slide.h, issue 12), the counterpart of boundary_surface3.h: a
// vertex that slides on a curved part moves along its tangent and is then
// lifted onto a smooth curve through the input's boundary polygon, one cubic
// Hermite segment per input boundary edge, with each vertex's tangent that
// of the circle through it and its two neighbours (exact for points on a
// circle). The segments join with one tangent, pass through the input's
// vertices, and follow its curvature instead of its chords.
#include "core/tri/mesh2.h"

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

namespace vdt {

class BoundaryCurve2 {
public:
  BoundaryCurve2() = default;
  // The boundary loops of `mesh` (outer boundary and holes) as they are now.
  explicit BoundaryCurve2(const Mesh2& mesh);

  // v (a boundary vertex) lies on a smooth part: its two boundary edges
  // turn by less than featureDeg (an interior angle above 180° − featureDeg)
  // and are not collinear (a straight side slides as a line).
  bool smoothAt(std::uint32_t v, double featureDeg) const;

  void track(std::uint32_t v);
  glm::dvec2 lift(std::uint32_t v, const glm::dvec2& q) const; // q on the curve near v's settled place
  void settle(std::uint32_t v, const glm::dvec2& p);
  glm::dvec2 tangent(std::uint32_t v) const; // unit, at v's settled place

private:
  struct Place {
    std::uint32_t edge = 0;
    double t = 0.0; // along the edge, 0 at its start
  };
  Place closest(std::uint32_t from, const glm::dvec2& q) const;
  glm::dvec2 curvePoint(const Place& at) const;
  glm::dvec2 curveTangent(const Place& at) const;

  std::vector<glm::dvec2> point_;                  // the input's points
  std::vector<glm::dvec2> tangent_;                // per boundary vertex, unit, along the loop
  std::vector<std::array<std::uint32_t, 2>> edge_; // boundary edges, along their loop
  std::vector<std::int32_t> next_, prev_;          // per edge: the loop's next and previous edge
  std::vector<std::int32_t> edgeFrom_;             // per vertex: the boundary edge leaving it, -1 none
  std::vector<std::int32_t> placeIndex_;
  std::vector<Place> place_;
};

} // namespace vdt
