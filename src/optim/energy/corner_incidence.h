#pragma once
// Vertex→corner incidence in CSR form, built the same way for triangles and
// tets: for vertex v, entries start[v]..start[v+1] of corner hold K·e + k for
// each element e whose corner k is v, in increasing order. The energy's
// gradient is gathered per vertex in this order (mesh_energy.h), so the order
// is part of the result, not only of the speed.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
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
template <std::size_t K>
void buildCornerIncidence(std::size_t vertexCount, std::span<const std::array<std::uint32_t, K>> elements,
                          std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& corner) {
  start.assign(vertexCount + 1, 0);
  for (const auto& e : elements)
    for (std::uint32_t v : e)
      ++start[v + 1];
  for (std::size_t v = 0; v < vertexCount; ++v)
    start[v + 1] += start[v];
  corner.resize(K * elements.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (std::uint32_t k = 0; k < K; ++k)
      corner[fill[elements[e][k]]++] = static_cast<std::uint32_t>(K * e + k);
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
