#pragma once
// Exact duplicates among input points, merged into their first occurrence:
// the Delaunay constructions need distinct points, and a caller keeps its
// input's numbering (per-point data, ids in files) through indexOf.
#include <array>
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

// The same numbering for a construction that found the duplicates itself:
// it inserted input point order[k] as vertex k (its rank) and met each
// duplicate at an equal vertex inserted before it, listed as (rank, rank of
// that vertex). The vertices are renumbered as mergeDuplicates numbers the
// points: the distinct points in the order of their first occurrence.
// Cheaper than sorting the input first: the walk of an incremental
// construction ends on the equal vertex anyway.
template <class Point> struct InsertionNumbering {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> vertexOfRank; // kNone for a duplicate, which is no vertex
  MergedPoints<Point> merged;              // what mergeDuplicates(input) returns
};
InsertionNumbering<glm::dvec2> numberInserted(std::span<const glm::dvec2> input,
                                              std::span<const std::uint32_t> order,
                                              std::span<const std::array<std::uint32_t, 2>> duplicates);
InsertionNumbering<glm::dvec3> numberInserted(std::span<const glm::dvec3> input,
                                              std::span<const std::uint32_t> order,
                                              std::span<const std::array<std::uint32_t, 2>> duplicates);

} // namespace vdt
