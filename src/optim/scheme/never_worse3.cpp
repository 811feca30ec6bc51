// The never-worse rule for the flips of a 3D fast step (issue 12). The line
// search holds every vertex whose move alone would leave a tet outside the
// input's dihedral extremes, but the Delaunay repair after the step can make
// such a tet from vertices that all moved acceptably: a vertex leaving a
// circumsphere turns four good tets into a sliver. The flips cannot simply
// be refused (the mesh must stay Delaunay after every iteration), so the
// moves that caused the sliver are taken back instead:
//
//   1. Write the step, repair, look for tets outside the floor.
//   2. None: done. Otherwise find the moved vertices nearest each such tet
//      (its own, else those one ring of tets further out, and so on) and
//      send them back to where they were.
//   3. Restore the complex of before the step (a copy: about 1 % of an
//      iteration's time), check that its tets stay positive with the
//      remaining moves (any inverted tet sends its moved vertices back too),
//      and go to 1.
//
// Each round sends back at least one vertex, so it ends; with every vertex
// back the complex is the one before the step, which met the floor. On a
// convex scene the Delaunay tetrahedralisation is unique, so the result is
// exactly the Delaunay complex of the positions kept. On a domain the flips
// are vetted instead (a flip making a tet outside the floor is undone and
// its face left, stuck, as constrained faces are).
#include "optim/scheme/optimizer3.h"

#include "core/exact/predicates.h"
#include "optim/energy/parallel_blocks.h"

#include <algorithm>

namespace vdt {
namespace {

// How many fast moves a vertex sent back rests: the L-BFGS direction would
// push it the same way at once, and the step it may not take would shorten
// everyone else's. Cube 1000, seed 1 (iterations, energy at the end): 0 and
// 4 ran to the 1000-iteration limit (1262.4, 1260.3, 5-6 s), 8 converged
// after 262 (1259.1, 1.3 s), 16 after 554 (1261.6); on cube-shell 10^4 all
// converged after 77-90 iterations within 0.08 % of each other's energy.
constexpr std::uint8_t kRestMoves = 8;

// The moved vertices nearest the tets `bad` of soup: the bad tets' own,
// else the ring of tets around those vertices, widening until one moved
// vertex is found or the whole mesh was searched.
std::vector<VertexId> movedNear(const TetSoup& soup, std::span<const std::uint32_t> bad,
                                const std::vector<char>& moved) {
  std::vector<char> seen(soup.numVertices(), 0);
  std::vector<VertexId> frontier, next, found;
  for (std::uint32_t t : bad)
    for (VertexId v : soup.tets[t])
      if (!seen[v]) {
        seen[v] = 1;
        frontier.push_back(v);
      }
  while (!frontier.empty()) {
    for (VertexId v : frontier)
      if (moved[v])
        found.push_back(v);
    if (!found.empty())
      return found;
    next.clear();
    for (VertexId v : frontier)
      for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i)
        for (VertexId w : soup.tets[soup.incCorner[i] / 4])
          if (!seen[w]) {
            seen[w] = 1;
            next.push_back(w);
          }
    frontier.swap(next);
  }
  return found;
}

} // namespace

void Optimizer3::createdViolators(std::vector<std::uint32_t>& bad) const {
  // The created slots marked, then one parallel pass over the soup (its
  // tets in slot order, so the marks are read in sequence) that measures
  // only the marked tets. Slots a later flip freed or gave to a ghost are
  // not in the soup.
  std::vector<char> created(mesh_.tetSlots(), 0);
  for (TetId slot : createdSlots_)
    if (slot < created.size())
      created[slot] = 1;
  const std::vector<std::uint32_t> found =
      collectInOrder(soup_.tets.size(), 4096, [&](std::size_t t, std::vector<std::uint32_t>& acc) {
        if (!created[soup_.slots[t]])
          return;
        const auto& v = soup_.tets[t];
        if (!floor_.meets({pos_[v[0]], pos_[v[1]], pos_[v[2]], pos_[v[3]]}))
          acc.push_back(static_cast<std::uint32_t>(t));
      });
  bad.insert(bad.end(), found.begin(), found.end());
}

bool Optimizer3::repairKeepingFloor(const std::vector<glm::dvec3>& before, IterationRecord3& rec) {
  floorSaved_ = mesh_; // the complex before the step, at `before`
  const TetComplex& saved = floorSaved_;
  const IterationRecord3 recBefore = rec;
  const RepairCounts3 countsBefore = counts_;
  std::vector<char> moved(pos_.size(), 0);
  for (VertexId v : interior_)
    moved[v] = pos_[v] != before[v];
  std::size_t heldBack = 0;
  std::vector<std::uint32_t> bad;
  // On a domain the flips themselves keep to the floor: faces left not
  // Delaunay are a constrained complex's lot anyway (stuck faces), and the
  // input itself need not be Delaunay, so taking moves back could not undo
  // what the repair of its own faces would make.
  FlipGuard guard;
  if (mesh_.isDomain())
    guard = [this](const std::array<glm::dvec3, 4>& p) { return floor_.meets(p); };
  auto sendBack = [&](VertexId v) {
    if (!moved[v])
      return false;
    moved[v] = 0;
    pos_[v] = before[v];
    if (floorHold_.empty())
      floorHold_.assign(pos_.size(), 0);
    floorHold_[v] = kRestMoves;
    ++heldBack;
    return true;
  };
  bool flippedAny = false;
  for (;;) {
    for (VertexId v : interior_)
      mesh_.setPoint(v, pos_[v]);
    const std::size_t flipsBefore = rec.flips, stuckBefore = rec.stuckRepairs;
    repair({}, rec, guard);
    if (cancelRequested())
      return false;
    const bool flipped = repairChanged(flipsBefore, stuckBefore, rec);
    // Unflipped, the step as the line search checked it keeps the floor;
    // after moves were sent back, the mixed positions need the check too.
    if (!flipped && heldBack == 0)
      break;
    if (flipped) {
      soup_.updateConnectivity(mesh_);
      flippedAny = true;
    }
    bad.clear();
    // With every move kept and no rebuild, only the flips' tets can be new
    // below the floor: every other tet is one the line search checked at
    // these positions. After moves were sent back, or a rebuild, all are
    // checked.
    if (heldBack == 0 && !rebuiltLast_)
      createdViolators(bad);
    else
      floor_.violatingTets(soup_, pos_, bad);
    if (bad.empty())
      break;
    const std::vector<VertexId> culprits = movedNear(soup_, bad, moved);
    // Only the flips could have made them, yet no moved vertex is left: the
    // repair of faces that were not Delaunay before the step (a domain
    // mesh's input). The complex before the step stays, as it was.
    if (culprits.empty()) {
      for (VertexId v : interior_) // (another component's vertices, if any)
        sendBack(v);
      mesh_ = saved;
      soup_.updateConnectivity(mesh_);
      rec = recBefore;
      counts_ = countsBefore;
      break;
    }
    for (VertexId v : culprits)
      sendBack(v);
    // Again from the complex before the step: the moves kept must leave
    // its tets positive (every tet was positive with all or none of them).
    mesh_ = saved;
    soup_.updateConnectivity(mesh_);
    rec = recBefore;
    counts_ = countsBefore;
    for (bool again = true; again;) {
      again = false;
      for (const auto& t : soup_.tets)
        if (predicates::orient3d(pos_[t[0]], pos_[t[1]], pos_[t[2]], pos_[t[3]]) <= 0)
          for (VertexId v : t)
            again = sendBack(v) || again;
    }
  }
  rec.heldBack += heldBack;
  counts_.heldBack += heldBack;
  return flippedAny || heldBack > 0; // the connectivity or the positions differ from the trial's
}

} // namespace vdt
