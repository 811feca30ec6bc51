#pragma once
// The boundary of a tet soup near a vertex, for the 3D CVT's cell clipped
// to the domain (relaxation.h): a boundary facet is a tet face no other tet
// shares. Found from the soup alone (its vertex→tet incidence), so that it
// holds for any soup, a domain's or a point cloud's hull.
#include "optim/energy/tet_soup.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vdt {

// A boundary facet (sorted vertices) and the opposite corner of its tet, on
// the domain's side.
struct BoundaryFacet {
  std::array<std::uint32_t, 3> face;
  std::uint32_t opposite;
};

// The distinct vertices sharing a tet with v (its Delaunay neighbours).
std::vector<std::uint32_t> neighbours3(const TetSoup& soup, std::uint32_t v);
// Whether a face of a tet at vertex a is a boundary facet.
bool hasBoundaryFace3(const TetSoup& soup, std::uint32_t a);
// The boundary facets near interior vertex v, which its Voronoi cell can
// reach past: those through its neighbours. `onBoundary`, when given, holds
// hasBoundaryFace3 for every vertex (computed once for many calls; else per
// neighbour).
std::vector<BoundaryFacet> nearbyBoundary3(const TetSoup& soup, std::uint32_t v,
                                           std::span<const char> onBoundary = {});

} // namespace vdt
