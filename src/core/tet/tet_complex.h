#pragma once
// The tetrahedral complex: the project's own 3D mesh.
//
// Flat arrays, 32 bytes per tet: 4 vertex ids and 4 neighbour ids, neighbour
// i across the face opposite vertex i. The complex is closed by "ghost" tets:
// every convex-hull face abc is also a face of exactly one ghost tet whose
// fourth vertex is the symbolic vertex at infinity, kInfinite (as in CGAL's
// Triangulation_3). So every live tet has four live neighbours, and walking,
// insertion outside the hull and flips need no boundary special cases.
//
// Orientation. A finite tet (v0, v1, v2, v3) is positive when
// orient3d(p0, p1, p2, p3) > 0 (predicates.h). A ghost tet obeys the same
// rule with kInfinite read as a point far outside the hull, beyond its finite
// face: if kInfinite is vertex i, then orient3d(face i, q) > 0 for points q
// strictly beyond that hull face, with face i ordered by kFaceVertex[i].
// Any even permutation of a tet's vertices (with its neighbours permuted the
// same way) describes the same tet; code must not assume where kInfinite is.
//
// Slots. Tet ids index the arrays; a freed slot has tetVertex[t][0] ==
// kNoVertex and is reused by allocateTet. Vertex ids index `points`; a vertex
// that is not in the triangulation (not inserted yet, removed, a duplicate)
// has vertexTet[v] == kNoTet.
#include "core/tet/tet_mesh.h"
#include "core/tet/tet_numbering.h" // kFaceVertex

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

using VertexId = std::uint32_t;
using TetId = std::uint32_t;

inline constexpr TetId kNoTet = 0xffffffffu;
inline constexpr VertexId kNoVertex = 0xffffffffu;
inline constexpr VertexId kInfinite = 0xfffffffeu; // the symbolic vertex at infinity

// Vertex bits in TetComplex::vertexFlags.
inline constexpr std::uint8_t kVertexBoundary = 1; // on the convex hull: fixed by the optimiser

class TetComplex {
public:
  // Vertices.
  std::vector<glm::dvec3> points;
  std::vector<TetId> vertexTet;          // one live tet (finite or ghost) containing the vertex
  std::vector<std::uint8_t> vertexFlags; // kVertexBoundary, ...

  // Tets.
  std::vector<std::array<VertexId, 4>> tetVertex;
  std::vector<std::array<TetId, 4>> tetNeighbor;

  // --- Vertices -----------------------------------------------------------
  std::size_t vertexCount() const { return points.size(); }
  // Appends a vertex that is not yet in the triangulation; returns its id.
  VertexId addPoint(const glm::dvec3& p);
  bool isBoundary(VertexId v) const { return (vertexFlags[v] & kVertexBoundary) != 0; }
  // Recomputes kVertexBoundary from the ghost tets (hull vertices).
  void markHullVertices();

  // --- Tets ---------------------------------------------------------------
  std::size_t tetSlots() const { return tetVertex.size(); }
  bool isLive(TetId t) const { return tetVertex[t][0] != kNoVertex; }
  bool isGhost(TetId t) const;
  bool isFinite(TetId t) const { return isLive(t) && !isGhost(t); }
  std::size_t liveTetCount() const { return tetVertex.size() - freeSlots_.size(); }
  std::size_t finiteTetCount() const; // O(slots)
  // Index (0..3) of vertex v in tet t, or -1.
  int indexOf(TetId t, VertexId v) const;
  // Index (0..3) of the face of t shared with neighbour n, or -1.
  int neighborIndex(TetId t, TetId n) const;
  // Index, inside neighbour tetNeighbor[t][i], of the face it shares with t.
  int mirrorIndex(TetId t, int i) const { return neighborIndex(tetNeighbor[t][i], t); }
  // The vertex of neighbour tetNeighbor[t][i] that is not on their common face.
  VertexId mirrorVertex(TetId t, int i) const;
  // Local index of kInfinite in t, or -1 for a finite tet.
  int infiniteIndex(TetId t) const { return indexOf(t, kInfinite); }

  // A new slot (reused from freed ones first) with the given vertices and
  // neighbours; updates vertexTet of its finite vertices.
  TetId allocateTet(const std::array<VertexId, 4>& v,
                    const std::array<TetId, 4>& n = {kNoTet, kNoTet, kNoTet, kNoTet});
  void freeTet(TetId t);
  // Makes a and b neighbours across face ia of a and face ib of b.
  void link(TetId a, int ia, TetId b, int ib) {
    tetNeighbor[a][ia] = b;
    tetNeighbor[b][ib] = a;
  }
  // Ids of live tets, in slot order.
  std::vector<TetId> liveTets() const;
  // Drops freed slots by moving live tets down; tet ids change, vertex ids
  // do not. Call only when no tet ids are held elsewhere.
  void compact();

  // --- Stars ----------------------------------------------------------------
  // All live tets (ghosts included) containing vertex v, found by walking
  // across faces through v from vertexTet[v]. `out` is cleared first.
  void incidentTets(VertexId v, std::vector<TetId>& out) const;
  // The vertices adjacent to v by an edge (kInfinite included when v is on
  // the hull). `out` is cleared first.
  void adjacentVertices(VertexId v, std::vector<VertexId>& out) const;

  // --- Building ---------------------------------------------------------------
  // A complex over `points` whose finite tets are `tets`: each tet is
  // reoriented to be positive (an exactly flat tet throws InputError), faces
  // are matched, and every face used once gets a ghost tet. Throws InputError
  // when a face is shared by more than two tets or when the boundary faces do
  // not form a closed manifold surface (each boundary edge in exactly two
  // boundary faces). Vertices in no tet get vertexTet = kNoTet. Marks hull
  // vertices as boundary.
  static TetComplex fromTets(std::vector<glm::dvec3> points, std::span<const std::array<VertexId, 4>> tets);

  // The finite tets as vertex quadruples (positively oriented), slot order.
  std::vector<std::array<VertexId, 4>> finiteTets() const;
  // The face neighbours of finiteTets(), indexed like it: read off the
  // complex, so a mesh handed on needs no face matching. Ghosts are -1.
  TetNeighbours finiteNeighbours() const;
  // Points, finite tets and boundary flags as a plain mesh (for files,
  // quality measures and pictures).
  TetMesh toTetMesh() const;

  // The full invariant check of validate3.h (adjacency, exact orientation,
  // convex hull, volumes, Euler characteristic, Delaunay), for tests and
  // debug runs; validate3() gives the problems found.
  bool isValid(bool requireDelaunay = true) const;

  // Bytes held per live tet by the tet arrays (capacity included), for the
  // memory figure the issue asks for.
  double bytesPerTet() const;

private:
  std::vector<TetId> freeSlots_;
};

} // namespace vdt
