#pragma once
// Edge flips on a finite 2D triangulation (no vertex at infinity): the local
// Delaunay test and Lawson's flip algorithm that restores the Delaunay
// property after vertices moved. Boundary edges and constrained edges
// (constraints2.h: the segments of a PSLG) are never flipped, so the repair
// restores the constrained Delaunay property of a CDT (cdt2.h).
#include "core/tri/mesh2.h"

#include <atomic>
#include <span>
#include <vector>

namespace vdt {

// True when edge e is interior, not constrained, and the vertex across it
// lies strictly inside the circumcircle of one of its triangles (exact
// incircle). A constrained edge is never illegal: in a constrained Delaunay
// triangulation a segment may cut circles, as long as it hides the vertices
// inside them, and flipping it would lose the segment.
bool isIllegalEdge(const Mesh2& mesh, Mesh2::EdgeHandle e);

// True when the two triangles of interior edge e form a strictly convex
// quadrilateral, so the flip gives two positively oriented triangles.
bool isFlipConvex(const Mesh2& mesh, Mesh2::EdgeHandle e);

// Flips interior edge e of a triangle mesh in place: the edge of triangles
// (a, b, c) and (b, a, d) becomes c–d. No checks: the caller guarantees a
// strictly convex quadrilateral. (OpenMesh's own flip re-checks is_flip_ok
// through assertions left on in Debian's build, a third of the flip cost.)
void flipEdge(Mesh2& mesh, Mesh2::EdgeHandle e);

struct Repair2Stats {
  std::size_t flips = 0;
  std::vector<int> flippedEdges; // edge indices flipped (an edge flipped twice appears twice)
};

// Lawson's algorithm seeded with `seeds`: flip illegal edges until none is
// left, testing the four edges around each flip again. In 2D this always
// terminates at a Delaunay triangulation of the same vertex set and hull,
// from any valid triangulation; with constrained edges, at a constrained
// Delaunay triangulation of the same vertices, constraints and domain. Each
// flip also raises the hyperbolic energy (the Delaunay pair maximises it), so
// repair never lowers it.
Repair2Stats lawsonRepair2(Mesh2& mesh, std::span<const Mesh2::EdgeHandle> seeds);

// The illegal edges of the mesh, found in parallel (read-only). A raised
// `cancel` skips the remaining work (the result is then incomplete).
std::vector<Mesh2::EdgeHandle> illegalEdges(const Mesh2& mesh, const std::atomic<bool>* cancel = nullptr);

// Lawson's algorithm over the whole mesh: seeded with illegalEdges(mesh).
Repair2Stats lawsonRepairAll2(Mesh2& mesh);

} // namespace vdt
