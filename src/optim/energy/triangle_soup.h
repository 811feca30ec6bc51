#pragma once
// Flat arrays of a 2D mesh for the optimiser's inner loops: positions,
// triangles and vertex→triangle incidence (CSR). Rebuilt after flips; the
// half-edge mesh stays the source of truth for connectivity.
#include "core/tri/mesh2.h"

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

namespace vdt {

struct TriangleSoup {
  std::vector<glm::dvec2> pos;
  std::vector<std::array<std::uint32_t, 3>> tris; // counter-clockwise
  std::vector<char> fixed;                        // 1 for isFixedVertex (constraints2.h)
  // Incidence (corner_incidence.h): for vertex v, entries
  // incStart[v]..incStart[v+1] of incCorner hold 3·t + k for each triangle t
  // whose corner k is v, in increasing order.
  std::vector<std::uint32_t> incStart;
  std::vector<std::uint32_t> incCorner;

  static TriangleSoup fromMesh(const Mesh2& mesh);
  void updateConnectivity(const Mesh2& mesh); // after flips; keeps pos/fixed
  std::size_t numVertices() const { return pos.size(); }
};

} // namespace vdt
