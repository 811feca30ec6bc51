#pragma once
// The OpenMesh half-edge mesh of a Triangulation2's finite triangles, its
// arrays sized once and filled directly (no add_face: its checks and its
// growing arrays were half of the construction's time). Vertex v is point
// v; faces follow the triangles' order; the convex hull's vertices are the
// mesh's boundary vertices, each with its boundary half-edge as its
// outgoing one (OpenMesh's convention for boundary tests).
#include "core/tri/mesh2.h"
#include "core/tri/triangulation2.h"

#include <glm/vec2.hpp>
#include <span>

namespace vdt {

// Fills `mesh` in place: OpenMesh 9's meshes have no move (a "move" copies
// every array), so a mesh returned and assigned would be built twice. The
// mesh must be empty, or only sized (resize) to at least the counts needed,
// its elements untouched since (delaunay2Into sizes it in advance).
void meshFromTriangulation(const Triangulation2& tri, std::span<const glm::dvec2> points, Mesh2& mesh);

} // namespace vdt
