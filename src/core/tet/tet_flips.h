#pragma once
// Bistellar flips on the tetrahedral complex and the Lawson repair that
// restores the Delaunay property after vertices moved.
//
// Every flip checks that it is possible (the right vertex configuration, the
// new tets strictly positive by exact orient3d) and returns false, changing
// nothing, when it is not. Flips involving ghost tets are refused: the
// optimiser never moves hull vertices, so the hull never needs flipping.
// On success the complex is valid again and vertexTet / neighbours are
// current. New tets are appended to `created` when it is given, for callers
// that queue their faces.
#include "core/tet/tet_complex.h"

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <glm/vec3.hpp>
#include <vector>

namespace vdt {

// 1-4: splits tet t by vertex v (a point of the mesh, not yet in the complex),
// which must lie strictly inside t.
bool flip14(TetComplex& mesh, TetId t, VertexId v, std::vector<TetId>* created = nullptr);

// 2-3: the face i of tet t and the neighbour across it become three tets
// around the edge joining the two apexes. Needs that edge to cross the
// face's interior.
bool flip23(TetComplex& mesh, TetId t, int i, std::vector<TetId>* created = nullptr);

// 3-2: the edge (a, b) of tet t, when exactly three tets surround it, is
// removed: they become two tets sharing the face of the three link vertices.
// Needs the edge to cross that face's interior.
bool flip32(TetComplex& mesh, TetId t, VertexId a, VertexId b, std::vector<TetId>* created = nullptr);

// 4-4: the edge (a, b) of tet t, surrounded by exactly four tets, is swapped
// for the diagonal (c, c') of the planar quadrilateral a-c-b-c', where c is a
// link vertex of the edge and c' the link vertex opposite it, coplanar with
// a and b. Naming c matters: both pairs of opposite link vertices can be
// coplanar with the edge (an octahedron; cubes of a grid).
bool flip44(TetComplex& mesh, TetId t, VertexId a, VertexId b, VertexId c,
            std::vector<TetId>* created = nullptr);

// A flip of one face by whichever flip its configuration allows: with (a, b,
// c) the face, d the apex of t and e the neighbour's apex, a 2-3 when
// segment de crosses the face, a 3-2 when it passes beyond an edge of degree
// 3, a 4-4 when it meets an edge of degree 4. What undoFaceFlip needs to take
// it back is kept with it.
enum class FlipKind { None, F23, F32, F44 };
struct FaceFlip {
  FlipKind kind = FlipKind::None;
  std::array<VertexId, 2> apexes{}; // d and e
  std::array<VertexId, 2> edge{};   // the edge a 3-2 or 4-4 removed
};
// kind None (nothing changed) when no flip is possible. `created`: the new
// tets (cleared first).
FaceFlip flipFace(TetComplex& mesh, TetId t, int i, std::vector<TetId>& created);
// Takes back the flip that made `created` (its inverse, always possible);
// `restored` receives the tets it makes again.
void undoFaceFlip(TetComplex& mesh, const FaceFlip& flip, const std::vector<TetId>& created,
                  std::vector<TetId>& restored);

struct Repair3Stats {
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0;
  std::size_t stuckFaces = 0; // illegal faces that no flip could remove
  bool delaunay = false;      // the repair ended with every face locally Delaunay
};

// Lawson's flip algorithm from a valid complex (every finite tet positive) in
// which some faces may be non-Delaunay. `seeds` are tets whose faces to check
// (empty: scan all faces, in parallel). A face is illegal when insphereSoS
// says the neighbour's apex is inside the tet's circumsphere; an illegal face
// (a, b, c) between apexes d and e is removed by a 2-3 flip when segment de
// crosses the face, by a 3-2 flip when it passes beyond one edge of degree 3,
// by a 4-4 flip when it meets an edge of degree 4. Any other illegal face is
// deferred and retried once the queue is empty, as long as a retry pass
// still flips something. In 3D Lawson flipping can get stuck (an illegal face
// that no flip removes: typically de beyond an edge of degree 4 to 6); the
// repair then stops with delaunay = false, stuckFaces > 0 and the complex
// still valid, and the caller falls back (vertex_relocation3.h, or a
// rebuild). Faces of ghost tets are never flipped (the hull vertices are
// fixed, so the hull stays Delaunay). A cap of 50 flips per tet guards
// termination (never reached in exact arithmetic with the perturbation).
// `cancel`, when raised, stops the repair early (delaunay = false).
//
// `guard`, when given, vets every tet a flip creates (by its corners); a flip
// that makes one the guard refuses is undone by the inverse flip, and its
// face counts as stuck like any other. The optimiser's never-worse floor on
// a domain, whose stuck faces are kept.
//
// `observe`, when given, hears of every flip the repair keeps (after the
// guard), with the tets it made, before the next flip changes them: what
// the window's flip marks are made of (flip_region3.h names the tets the
// flip replaced). It must not change the complex.
using FlipGuard = std::function<bool(const std::array<glm::dvec3, 4>& corners)>;
using FlipObserver = std::function<void(const FaceFlip& flip, const std::vector<TetId>& created)>;
Repair3Stats lawsonRepair3(TetComplex& mesh, const std::vector<TetId>& seeds = {},
                           const std::atomic<bool>* cancel = nullptr, const FlipGuard& guard = {},
                           const FlipObserver& observe = {});

// True when the face i of tet t is locally Delaunay (insphereSoS < 0 for the
// neighbour's apex; ghost faces by ghostConflictSoS, or always for a domain's
// complex, whose boundary is a constraint: TetComplex::isDomain).
bool isLocallyDelaunay(const TetComplex& mesh, TetId t, int i);

} // namespace vdt
