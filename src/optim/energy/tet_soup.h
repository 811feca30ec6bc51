#pragma once
// Flat arrays of a tetrahedral mesh for the optimiser's inner loops: the
// finite tets and the vertex→corner incidence (CSR). Positions stay with the
// caller (the complex's points, or a trial copy during a line search).
// Rebuilt after flips; TetComplex stays the source of truth for connectivity.
#include "core/tet/tet_complex.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt {

struct TetSoup {
  std::vector<std::array<std::uint32_t, 4>> tets; // positively oriented when built from a complex
  // The complex slot of each tet (increasing; 0, 1, ... for fromTets): the
  // key under which EnergyGradientCache (energy_cache.h) finds a tet again
  // after flips have shifted the tets after it.
  std::vector<std::uint32_t> slots;
  // Incidence (corner_incidence.h): for vertex v, entries
  // incStart[v]..incStart[v+1] of incCorner hold 4·t + k for each tet t whose corner k is v, in increasing
  // order.
  std::vector<std::uint32_t> incStart;
  std::vector<std::uint32_t> incCorner;
  // New each time the tets and the incidence are built (fromComplex,
  // fromTets, updateConnectivity), kept by copies: the energy cache's sign
  // of an unchanged soup. The connectivity changes only through those.
  std::uint64_t connectivityStamp = 0;

  // The complex's finite tets, in slot order.
  static TetSoup fromComplex(const TetComplex& complex);
  // Any tets over vertices 0..vertexCount−1. Throws InputError for a vertex
  // id out of range or more than 2^30 tets (corner ids are 32-bit).
  static TetSoup fromTets(std::size_t vertexCount, std::span<const std::array<std::uint32_t, 4>> tets);
  void updateConnectivity(const TetComplex& complex); // after flips

  std::size_t numVertices() const { return incStart.empty() ? 0 : incStart.size() - 1; }

private:
  void buildIncidence(std::size_t vertexCount);
};

} // namespace vdt
