#pragma once
// Flat arrays of a 2D mesh for the optimiser's inner loops: positions,
// triangles, their neighbours and vertex→triangle incidence (CSR). Updated
// after flips; the half-edge mesh stays the source of truth for
// connectivity.
#include "core/tri/mesh2.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <glm/vec2.hpp>
#include <span>
#include <vector>

namespace vdt {

struct TriangleSoup {
  static constexpr std::uint32_t kNoVertex = 0xffffffffu;

  std::vector<glm::dvec2> pos;
  // Triangle t is mesh face t, counter-clockwise: corner k is the source of
  // the face's k-th half-edge from its halfedge_handle, so side k (corners k
  // and k+1) is that half-edge.
  std::vector<std::array<std::uint32_t, 3>> tris;
  // For the Delaunay scan (illegalEdges below): the vertex across each side
  // (the apex of the triangle beyond it; kNoVertex on the boundary), and a
  // bit per side (1 << k) for the sides the scan tests from this triangle:
  // interior, not constrained (constraints2.h), and t the smaller of the
  // side's two triangles, so that each edge is tested once.
  std::vector<std::array<std::uint32_t, 3>> apexAcross;
  std::vector<std::uint8_t> scanSides;
  std::vector<char> fixed; // 1 for isFixedVertex (constraints2.h)
  // Incidence (corner_incidence.h): for vertex v, entries
  // incStart[v]..incStart[v+1] of incCorner hold 3·t + k for each triangle t
  // whose corner k is v, in increasing order.
  std::vector<std::uint32_t> incStart;
  std::vector<std::uint32_t> incCorner;
  // New each time tris and the incidence are built (fromMesh,
  // updateConnectivity), kept by copies: the energy cache's sign of an
  // unchanged soup. The connectivity changes only through those functions.
  std::uint64_t connectivityStamp = 0;

  static TriangleSoup fromMesh(const Mesh2& mesh);
  void updateConnectivity(const Mesh2& mesh); // after any change of it; keeps pos/fixed
  // After flips of the mesh's edges `flipped` (edge indices, repeats
  // allowed) and nothing else since the soup last matched the mesh: only
  // the triangles beside those edges and their neighbours are read again
  // (or, after many flips, all of them, as updateConnectivity does).
  void updateAfterFlips(const Mesh2& mesh, std::span<const int> flipped);
  std::size_t numVertices() const { return pos.size(); }

private:
  void readTriangle(const Mesh2& mesh, std::size_t t);
  void finishConnectivity();
  void patchIncidence(std::span<const std::uint32_t> changed, std::span<const std::uint32_t> affected);
};

// The mesh's edges that fail the Delaunay test at the soup's positions
// (interior, not constrained, the opposite apex strictly inside the
// circumcircle: flips2.h's isIllegalEdge), in the order of the triangles
// and sides that see them first. The soup matches the mesh's connectivity;
// its positions are those the mesh will have. Parallel; empty when cancelled.
std::vector<Mesh2::EdgeHandle> illegalEdges(const TriangleSoup& soup, const Mesh2& mesh,
                                            const std::atomic<bool>* cancel = nullptr);

} // namespace vdt
