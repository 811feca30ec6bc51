#pragma once
// Insertion order for incremental Delaunay construction: a biased randomized
// insertion order (BRIO, Amenta–Choi–Rote) whose rounds are each sorted along a
// Hilbert curve. Randomness between rounds keeps the expected work optimal;
// Hilbert order inside a round keeps consecutive points close, so walking
// point location from the previous insertion takes few steps.
#include <algorithm>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

// Hilbert index of (x, y) in [0, 2^order)^2 (order <= 31).
std::uint64_t hilbertIndex2(std::uint32_t x, std::uint32_t y, int order);

// A permutation of 0..points.size()-1 in BRIO + Hilbert order, reproducible
// for a given seed.
std::vector<std::uint32_t> brioHilbertOrder2(std::span<const glm::dvec2> points, std::uint64_t seed);

// Hilbert index of (x, y, z) in [0, 2^order)^3 (order <= 21): consecutive
// indices are face-adjacent cells.
std::uint64_t hilbertIndex3(std::uint32_t x, std::uint32_t y, std::uint32_t z, int order);

// The 3D counterpart of brioHilbertOrder2.
std::vector<std::uint32_t> brioHilbertOrder3(std::span<const glm::dvec3> points, std::uint64_t seed);

// Moves the first entry of order[from..] for which fits(entry) holds to
// position `from`, the others keeping their order; false when none fits.
// How an incremental construction picks its first simplex from the
// insertion order: vertex `from` is the next point not degenerate with those
// before it, and the points skipped are inserted later like any other.
template <class Fits> bool bringForward(std::vector<std::uint32_t>& order, std::size_t from, Fits fits) {
  const auto first = order.begin() + static_cast<std::ptrdiff_t>(from);
  const auto found = std::find_if(first, order.end(), fits);
  if (found == order.end())
    return false;
  std::rotate(first, found, found + 1);
  return true;
}

} // namespace vdt
