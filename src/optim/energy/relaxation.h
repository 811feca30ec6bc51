#pragma once
// The two classical mesh relaxations the thesis' Chapter 2 compares with the
// hyperbolic energy, as the position each moves an interior vertex to:
//  - ODT (optimal Delaunay triangulation; Chen & Xu 2004, Alliez et al.
//    2005): the average of the circumcentres of the vertex's incident
//    simplices, weighted by their areas (volumes): the minimiser of the ODT
//    energy for fixed connectivity;
//  - CVT (centroidal Voronoi tessellation; Du, Faber & Gunzburger 1999): the
//    centroid of the vertex's Voronoi cell (Lloyd's step).
// The Voronoi cell is summed from its chambers: in each incident simplex,
// for each chain vertex ⊂ edge (⊂ face) ⊂ simplex, the simplex spanned by
// the vertex, the edge's midpoint, (the face's circumcentre,) and the
// simplex's circumcentre, signed by the chain's orientation, so that an
// obtuse simplex whose circumcentre lies outside it still adds up to the
// cell of a Delaunay mesh. In 2D a cell near the boundary is clipped to the
// domain (Du et al.'s constrained CVT): the cell polygon cut by the
// boundary edges it can reach past, which would otherwise pull the vertex
// onto the boundary and flatten its triangles; in 3D likewise, the cell as a
// polyhedron cut by the planes of the boundary facets near the vertex
// (clippedCellCentroid3). A cell that reaches past no boundary keeps the
// chamber sum, in both.
// Plain floating point: these are targets, not decisions.
#include "optim/energy/boundary_facets3.h"
#include "optim/energy/tet_soup.h"
#include "optim/energy/triangle_soup.h"

#include <array>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

enum class Relaxation { Odt, Cvt };

// Where `relaxation` moves interior vertex v of the soup, from positions `pos`.
glm::dvec2 relaxationTarget2(Relaxation relaxation, const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                             std::uint32_t v);
// In 3D `onBoundary`, when given, holds hasBoundaryFace3 for every vertex
// (known once for all targets, e.g. a complex's hull flags; else computed
// per neighbour of v, for CVT).
glm::dvec3 relaxationTarget3(Relaxation relaxation, const TetSoup& soup, std::span<const glm::dvec3> pos,
                             std::uint32_t v, std::span<const char> onBoundary = {});

// The centroid of v's Voronoi cell clipped to the domain near `boundary`: a
// box around v's tets' circumcentres cut by the bisector of v and each
// neighbour, then by the inner half-space of each facet's plane (one with v
// outside it is skipped). With no facets, the cell the chamber sum adds up
// (in a Delaunay mesh). relaxationTarget3's CVT where a circumcentre of v's
// tets (a vertex of the cell) lies past one of nearbyBoundary3's facets.
glm::dvec3 clippedCellCentroid3(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v,
                                std::span<const BoundaryFacet> boundary);

// Moves each vertex interior[i] from pos towards target[i] by a fraction of
// its own, 1 at first: every simplex the move leaves flat or inverted (exact
// orient2d/orient3d), or that `acceptable` (when given) refuses, halves the
// fractions of its moving vertices, until no simplex is (after 20 halvings
// such a vertex stays). One vertex near the boundary cannot so hold back the
// whole mesh. The optimiser's never-worse floor is its `acceptable`.
// Returns the largest move.
using Acceptable2 = std::function<bool(const std::array<glm::dvec2, 3>&)>;
using Acceptable3 = std::function<bool(const std::array<glm::dvec3, 4>&)>;
double dampedMove2(const TriangleSoup& soup, std::vector<glm::dvec2>& pos,
                   std::span<const std::uint32_t> interior, std::span<const glm::dvec2> target,
                   const Acceptable2& acceptable = {});
double dampedMove3(const TetSoup& soup, std::vector<glm::dvec3>& pos, std::span<const std::uint32_t> interior,
                   std::span<const glm::dvec3> target, const Acceptable3& acceptable = {});

// Circumcentres, in floating point (for the targets above and their tests).
glm::dvec2 circumcentre(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
glm::dvec3 circumcentre(const glm::dvec3& a, const glm::dvec3& b,
                        const glm::dvec3& c); // of a triangle in space
glm::dvec3 circumcentre(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

} // namespace vdt
