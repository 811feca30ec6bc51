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

template <class Point>
InsertionNumbering<Point> number(std::span<const Point> input, std::span<const std::uint32_t> order,
                                 std::span<const std::array<std::uint32_t, 2>> duplicates) {
  constexpr std::uint32_t kNone = InsertionNumbering<Point>::kNone;
  InsertionNumbering<Point> out;
  MergedPoints<Point>& merged = out.merged;
  merged.duplicates = duplicates.size();
  merged.indexOf.resize(input.size());
  merged.points.reserve(input.size() - duplicates.size());
  // Each input point's inserted equal (itself when it was inserted), as an
  // input index; then the inserted ones numbered by first occurrence.
  std::vector<std::uint32_t> inserted(input.size());
  std::iota(inserted.begin(), inserted.end(), 0u);
  for (const auto& [rank, equal] : duplicates)
    inserted[order[rank]] = order[equal];
  std::vector<std::uint32_t> vertex(input.size(), kNone);
  for (std::size_t i = 0; i < input.size(); ++i) {
    std::uint32_t& v = vertex[inserted[i]];
    if (v == kNone) {
      v = static_cast<std::uint32_t>(merged.points.size());
      merged.points.push_back(input[i]); // the first occurrence's coordinates (-0.0 and 0.0 are one point)
    }
    merged.indexOf[i] = v;
  }
  out.vertexOfRank.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    out.vertexOfRank[k] = inserted[order[k]] == order[k] ? vertex[order[k]] : kNone;
  return out;
}

} // namespace

InsertionNumbering<glm::dvec2> numberInserted(std::span<const glm::dvec2> input,
                                              std::span<const std::uint32_t> order,
                                              std::span<const std::array<std::uint32_t, 2>> duplicates) {
  return number(input, order, duplicates);
}

InsertionNumbering<glm::dvec3> numberInserted(std::span<const glm::dvec3> input,
                                              std::span<const std::uint32_t> order,
                                              std::span<const std::array<std::uint32_t, 2>> duplicates) {
  return number(input, order, duplicates);
}

MergedPoints<glm::dvec2> mergeDuplicates(std::span<const glm::dvec2> input) {
  return merge(input);
}

MergedPoints<glm::dvec3> mergeDuplicates(std::span<const glm::dvec3> input) {
  return merge(input);
}

} // namespace vdt
