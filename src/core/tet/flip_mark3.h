#pragma once
// One flip of the 3D Delaunay repair as the window shows it: the edge that
// says where it was and the energy it gained. Plain data, shared by the
// optimiser's iteration record and the mesh state the renderer reads.
#include <array>
#include <cstddef>
#include <cstdint>

namespace vdt {

struct FlipMark3 {
  // The edge a 2-3 or 4-4 made, or the one a 3-2 removed (removed = true),
  // by its two vertices.
  std::array<std::uint32_t, 2> edge{};
  bool removed = false;
  // The energy of the tets the flip made less that of the tets it replaced,
  // at the positions of the moment it was made.
  float gain = 0.0f;
};

// The flips an iteration or a vertex step keeps marks of: the first this
// many (its flip counters count them all). A sweep of 10^5 vertices flips
// tens of thousands of times; more marks would not be readable anyway.
inline constexpr std::size_t kFlipMarksKept3 = 2000;

} // namespace vdt
