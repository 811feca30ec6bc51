#pragma once
// Vertex→corner incidence in CSR form, built the same way for triangles and
// tets: for vertex v, entries start[v]..start[v+1] of corner hold K·e + k for
// each element e whose corner k is v, in increasing order. The energy's
// gradient is gathered per vertex in this order (mesh_energy.h), so the order
// is part of the result, not only of the speed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt {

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

} // namespace vdt
