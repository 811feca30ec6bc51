#include "core/points/merge_duplicates.h"

#include <algorithm>
#include <numeric>

namespace vdt {
namespace {

template <class Point> MergedPoints<Point> merge(std::span<const Point> input) {
  // Sorting by (coordinates, index) puts equal points next to each other,
  // their first occurrence first.
  std::vector<std::uint32_t> byCoord(input.size());
  std::iota(byCoord.begin(), byCoord.end(), 0u);
  std::sort(byCoord.begin(), byCoord.end(), [&](std::uint32_t a, std::uint32_t b) {
    for (int c = 0; c < Point::length(); ++c)
      if (input[a][c] != input[b][c])
        return input[a][c] < input[b][c];
    return a < b;
  });
  std::vector<std::uint32_t> representative(input.size());
  for (std::size_t k = 0; k < byCoord.size(); ++k) {
    const bool same = k > 0 && input[byCoord[k]] == input[byCoord[k - 1]];
    representative[byCoord[k]] = same ? representative[byCoord[k - 1]] : byCoord[k];
  }
  MergedPoints<Point> out;
  out.points.reserve(input.size());
  out.indexOf.resize(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (representative[i] == i) {
      out.indexOf[i] = static_cast<std::uint32_t>(out.points.size());
      out.points.push_back(input[i]);
    } else {
      out.indexOf[i] = out.indexOf[representative[i]];
      ++out.duplicates;
    }
  }
  return out;
}

} // namespace

MergedPoints<glm::dvec2> mergeDuplicates(std::span<const glm::dvec2> input) {
  return merge(input);
}

MergedPoints<glm::dvec3> mergeDuplicates(std::span<const glm::dvec3> input) {
  return merge(input);
}

} // namespace vdt
