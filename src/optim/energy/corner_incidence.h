#pragma once
// Vertex→corner incidence in CSR form, built the same way for triangles and
// tets: for vertex v, entries start[v]..start[v+1] of corner hold K·e + k for
// each element e whose corner k is v, in increasing order. The energy's
// gradient is gathered per vertex in this order (mesh_energy.h), so the order
// is part of the result, not only of the speed.
#include "optim/energy/parallel_blocks.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace vdt {

// A number no soup's connectivity had before (TriangleSoup, TetSoup: their
// connectivityStamp), for telling an unchanged soup from a rebuilt one
// without comparing its elements.
inline std::uint64_t freshConnectivityStamp() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// Every vertex id is below vertexCount and K · elements.size() ≤ 2^32 (the
// callers check what their input can break).
//
// Built in parallel blocks of consecutive elements, each counted and filled
// by one task: a vertex's row holds block 0's corners, then block 1's, and
// so on, each block's in element order, which is the order one pass makes.
// (The 3D soup is rebuilt after every iteration's flips: 10^5 vertices,
// 2.7 million corners.)
template <std::size_t K>
void buildCornerIncidence(std::size_t vertexCount, std::span<const std::array<std::uint32_t, K>> elements,
                          std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& corner) {
  const std::size_t n = elements.size();
  // At least 32768 elements a block: smaller ones cost more than they save.
  const IndexBlocks blocks(n, 32768, 4);
  // count[b][v]: how many corners block b has at v; then where its next one goes.
  std::vector<std::vector<std::uint32_t>> count(blocks.count);
  blocks.forEach([&](std::size_t b) {
    count[b].assign(vertexCount, 0);
    for (std::size_t e = blocks.begin(b); e < blocks.end(b); ++e)
      for (std::uint32_t v : elements[e])
        ++count[b][v];
  });
  start.resize(vertexCount + 1);
  std::uint32_t at = 0;
  for (std::size_t v = 0; v < vertexCount; ++v) {
    start[v] = at;
    for (std::size_t b = 0; b < blocks.count; ++b)
      at += std::exchange(count[b][v], at);
  }
  start[vertexCount] = at;
  corner.resize(K * n);
  blocks.forEach([&](std::size_t b) {
    std::vector<std::uint32_t>& next = count[b];
    for (std::size_t e = blocks.begin(b); e < blocks.end(b); ++e)
      for (std::uint32_t k = 0; k < K; ++k)
        corner[next[elements[e][k]]++] = static_cast<std::uint32_t>(K * e + k);
  });
}

// The elements with a corner at any of `vertices`, each once, in increasing
// order, into `out` (the soup's incStart and incCorner as above).
template <std::size_t K, class Soup>
void elementsAround(const Soup& soup, std::span<const std::uint32_t> vertices,
                    std::vector<std::uint32_t>& out) {
  out.clear();
  for (std::uint32_t v : vertices)
    for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i)
      out.push_back(static_cast<std::uint32_t>(soup.incCorner[i] / K));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

} // namespace vdt
