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
// Slots. Tet ids index the tet arrays; a freed slot has tetVertices(t)[0] ==
// kNoVertex and is reused by allocateTet. Vertex ids index points(); a vertex
// that is not in the triangulation (not inserted yet, removed, a duplicate)
// has vertexTet(v) == kNoTet.
//
// Vertex facts. "On the hull" (a vertex of a ghost tet) follows from the
// tets: markHullVertices and insertion keep it current. "Fixed" (the
// optimiser does not move the vertex) is the caller's choice; by default the
// hull vertices are the fixed ones, but nothing here assumes so.
//
// The arrays are private: reading goes through the inline accessors below,
// writing through the named operations, each of which keeps the arrays of
// one size and vertexTet pointing at a tet containing its vertex.
#include "core/tet/tet_mesh.h"
#include "core/tet/tet_numbering.h" // kFaceVertex

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace vdt {

class BackgroundPrefault;

using VertexId = std::uint32_t;
using TetId = std::uint32_t;

inline constexpr TetId kNoTet = 0xffffffffu;
inline constexpr VertexId kNoVertex = 0xffffffffu;
inline constexpr VertexId kInfinite = 0xfffffffeu; // the symbolic vertex at infinity

class TetComplex {
public:
  TetComplex() = default;
  // A complex over the points with no tets yet: every vertex is outside the
  // triangulation, none on the hull, none fixed.
  explicit TetComplex(std::vector<glm::dvec3> points);

  // --- Vertices -----------------------------------------------------------
  std::size_t vertexCount() const { return points_.size(); }
  const std::vector<glm::dvec3>& points() const { return points_; }
  const glm::dvec3& point(VertexId v) const { return points_[v]; }
  // One live tet (finite or ghost) containing v, or kNoTet.
  TetId vertexTet(VertexId v) const { return vertexTet_[v]; }
  bool isOnHull(VertexId v) const { return (vertexFlags_[v] & kOnHull) != 0; }
  bool isFixed(VertexId v) const { return (vertexFlags_[v] & kFixed) != 0; }

  // Appends a vertex that is not yet in the triangulation (not on the hull,
  // not fixed); returns its id.
  VertexId addPoint(const glm::dvec3& p);
  // Moves vertex v. The tets stay as they are: keeping them positive and
  // Delaunay is the caller's (flips, relocation, a rebuild).
  void setPoint(VertexId v, const glm::dvec3& p) { points_[v] = p; }
  void setFixed(VertexId v, bool fixed) {
    vertexFlags_[v] =
        static_cast<std::uint8_t>(fixed ? (vertexFlags_[v] | kFixed) : (vertexFlags_[v] & ~kFixed));
  }
  // A domain's complex (a mesh read from a file and taken as it is): its
  // boundary, the faces of the ghost tets, is the domain's surface and need
  // not be convex. It is a constraint rather than a convex hull: its faces
  // are never tested for Delaunay (isLocallyDelaunay says they are), so
  // Lawson repair never counts them as stuck. Flips never touch ghost tets
  // in either case, so the boundary is kept.
  bool isDomain() const { return domain_; }
  void setDomain(bool domain) { domain_ = domain; }

  // A domain's regions (Gmsh physical volumes, Medit references, TetGen
  // region attributes): one tag per tet slot, or none at all (hasRegions
  // false, region 0 everywhere). A face between tets of two regions is an
  // interface, a constraint like the boundary: flips never remove it (they
  // refuse rings of more than one region, and new tets take the region of
  // the tets they replace) and it is never tested for Delaunay.
  bool hasRegions() const { return !tetRegion_.empty(); }
  std::int32_t region(TetId t) const { return tetRegion_.empty() ? 0 : tetRegion_[t]; }
  void setRegion(TetId t, std::int32_t region) { tetRegion_[t] = region; } // needs hasRegions()
  // Face i of t lies between two regions (both sides finite).
  bool isInterface(TetId t, int i) const {
    return hasRegions() && tetRegion_[t] != tetRegion_[tetNeighbors_[t][i]];
  }

  // Recomputes the on-hull flags from the ghost tets; with fixHull, the hull
  // vertices become the fixed ones (and only they), else the fixed flags
  // stay as they are.
  void markHullVertices(bool fixHull = true);
  // Recomputes the on-hull flag of each of these vertices from its star (for
  // an insertion, which changes the hull only around the new vertex); the
  // fixed flags stay.
  void refreshHullFlags(std::span<const VertexId> vertices);
  // Vertex v has left the triangulation (no live tet holds it any more):
  // vertexTet(v) becomes kNoTet; its point and flags stay.
  void detachVertex(VertexId v) { vertexTet_[v] = kNoTet; }
  // Renames vertex v to newId[v] (one entry per vertex, distinct ids) in a
  // complex over `points`, where points[newId[v]] must equal point(v); ids
  // that no vertex takes are vertices outside the triangulation. A vertex in
  // no tet may be dropped (newId kNoVertex: a duplicate the construction
  // skipped). Flags go with their vertex (none for the new ones). For
  // constructions that build on the points in another order and give the
  // vertices back their ids.
  void renumberVertices(std::span<const VertexId> newId, std::vector<glm::dvec3> points);
  // Takes the tets of `rebuilt`, a complex over the same points with the same
  // vertex ids (a Delaunay rebuild), with its vertexTet and on-hull flags,
  // and keeps this complex's fixed flags.
  void adoptTets(TetComplex&& rebuilt);

  // --- Tets ---------------------------------------------------------------
  std::size_t tetSlots() const { return tetVertices_.size(); }
  // The vertices of tet t (kNoVertex in a freed slot) and the neighbour
  // across the face opposite each.
  const std::array<VertexId, 4>& tetVertices(TetId t) const { return tetVertices_[t]; }
  const std::array<TetId, 4>& tetNeighbors(TetId t) const { return tetNeighbors_[t]; }
  bool isLive(TetId t) const { return tetVertices_[t][0] != kNoVertex; }
  bool isGhost(TetId t) const;
  bool isFinite(TetId t) const { return isLive(t) && !isGhost(t); }
  std::size_t liveTetCount() const { return tetVertices_.size() - freeSlots_.size(); }
  std::size_t finiteTetCount() const; // O(slots)
  // Index (0..3) of vertex v in tet t, or -1.
  int indexOf(TetId t, VertexId v) const;
  // Index (0..3) of the face of t shared with neighbour n, or -1.
  int neighborIndex(TetId t, TetId n) const;
  // Index, inside neighbour tetNeighbors(t)[i], of the face it shares with t.
  int mirrorIndex(TetId t, int i) const { return neighborIndex(tetNeighbors_[t][i], t); }
  // The vertex of neighbour tetNeighbors(t)[i] that is not on their common face.
  VertexId mirrorVertex(TetId t, int i) const;
  // Local index of kInfinite in t, or -1 for a finite tet.
  int infiniteIndex(TetId t) const { return indexOf(t, kInfinite); }

  // Room for `slots` tets without reallocating, and how many there is.
  void reserveTets(std::size_t slots);
  std::size_t tetCapacity() const { return tetVertices_.capacity(); }
  // Has the reserved room past the slots in use mapped on another thread
  // (background_prefault.h), for a construction about to fill it.
  void prefaultReservedTets(BackgroundPrefault& prefault) const;
  // A new slot (reused from freed ones first) with the given vertices and
  // neighbours; updates vertexTet of its finite vertices.
  TetId allocateTet(const std::array<VertexId, 4>& v,
                    const std::array<TetId, 4>& n = {kNoTet, kNoTet, kNoTet, kNoTet});
  void freeTet(TetId t);
  // Makes a and b neighbours across face ia of a and face ib of b.
  void link(TetId a, int ia, TetId b, int ib) {
    tetNeighbors_[a][ia] = b;
    tetNeighbors_[b][ib] = a;
  }
  // Ids of live tets, in slot order.
  std::vector<TetId> liveTets() const;
  // Drops freed slots by moving live tets down; tet ids change, vertex ids
  // do not. Call only when no tet ids are held elsewhere.
  void compact();

  // --- Stars ----------------------------------------------------------------
  // All live tets (ghosts included) containing vertex v, found by walking
  // across faces through v from vertexTet(v). `out` is cleared first.
  void incidentTets(VertexId v, std::vector<TetId>& out) const;
  // The vertices adjacent to v by an edge (kInfinite included when v is on
  // the hull). `out` is cleared first.
  void adjacentVertices(VertexId v, std::vector<VertexId>& out) const;

  // --- Building ---------------------------------------------------------------
  // A complex over `points` whose finite tets are `tets`: each tet is
  // reoriented to be positive, faces are matched, and every face used once
  // gets a ghost tet. Throws InputError when a tet refers to a vertex out of
  // range, repeats a vertex or is exactly flat, when a face is shared by more
  // than two tets, or when the boundary faces do not form a closed manifold
  // surface (each boundary edge in exactly two boundary faces). Vertices in
  // no tet get vertexTet = kNoTet. Marks the hull vertices, fixed, and (with
  // regions) fixes the vertices of the interfaces between regions too.
  // `regions`, when not empty, has one tag per tet (see hasRegions).
  static TetComplex fromTets(std::vector<glm::dvec3> points, std::span<const std::array<VertexId, 4>> tets,
                             std::span<const std::int32_t> regions = {});

  // The finite tets as vertex quadruples (positively oriented), slot order.
  std::vector<std::array<VertexId, 4>> finiteTets() const;
  // The face neighbours of finiteTets(), indexed like it: read off the
  // complex, so a mesh handed on needs no face matching. Ghosts are -1.
  TetNeighbours finiteNeighbours() const;
  // Points, finite tets, on-hull flags and (hasRegions) the tets' regions as
  // a plain mesh (for files, quality measures and pictures).
  TetMesh toTetMesh() const;

  // The full invariant check of validate3.h (adjacency, exact orientation,
  // convex hull, volumes, Euler characteristic, Delaunay), for tests and
  // debug runs; validate3() gives the problems found.
  bool isValid(bool requireDelaunay = true) const;

  // Bytes held per live tet by the tet arrays (capacity included), for the
  // memory figure the issue asks for.
  double bytesPerTet() const;
  // Everything but the points as one flat array of words (counts, vertex
  // stars and flags, tet vertices, neighbours, free slots and regions), for
  // keeping many states of one run compactly (core/tet/mesh3_state.h);
  // setConnectivityArrays takes it back on a complex of the same points.
  std::vector<std::uint32_t> connectivityArrays() const;
  // Throws std::invalid_argument for arrays of another vertex count or
  // malformed ones.
  void setConnectivityArrays(const std::vector<std::uint32_t>& arrays);

private:
  // Bits of vertexFlags_.
  static constexpr std::uint8_t kOnHull = 1;
  static constexpr std::uint8_t kFixed = 2;

  std::vector<glm::dvec3> points_;
  std::vector<TetId> vertexTet_;
  std::vector<std::uint8_t> vertexFlags_;
  std::vector<std::array<VertexId, 4>> tetVertices_;
  std::vector<std::array<TetId, 4>> tetNeighbors_;
  std::vector<TetId> freeSlots_;
  std::vector<std::int32_t> tetRegion_; // per slot, or empty
  bool domain_ = false;

  // Tests that damage a complex on purpose, to see validate3 catch it, reach
  // the arrays through this (tests/core/tet_test_util.h).
  friend struct TetComplexDamage;
};

} // namespace vdt
