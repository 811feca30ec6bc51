#pragma once
// Exact duplicates among input points, merged into their first occurrence:
// the Delaunay constructions need distinct points, and a caller keeps its
// input's numbering (per-point data, ids in files) through indexOf.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

template <class Point> struct MergedPoints {
  std::vector<Point> points;          // the distinct points, in the order of their first occurrence
  std::vector<std::uint32_t> indexOf; // for each input point, the index in `points` of its equal
  std::size_t duplicates = 0;         // input points merged into an earlier equal one
};

// Points whose coordinates compare equal (==, so -0.0 and 0.0 are one point)
// are merged; points that differ in any coordinate, by one ulp or more, are
// kept. O(n log n). Coordinates must not be NaN (callers reject non-finite
// input first) and there must be fewer than 2^32 points.
MergedPoints<glm::dvec2> mergeDuplicates(std::span<const glm::dvec2> input);
MergedPoints<glm::dvec3> mergeDuplicates(std::span<const glm::dvec3> input);

} // namespace vdt
