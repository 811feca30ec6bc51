// Segment recovery by flips (Sloan 1993; Triangle's constrainededge() works
// the same way): walk from one end of the segment to the other collecting the
// edges it crosses, then flip them away. Exact orient2d decides every step.
#include "core/base/errors.h"
#include "core/exact/predicates.h"
#include "core/tri/cdt2_detail.h"
#include "core/tri/constraints2.h"
#include "core/tri/flips2.h"

#include <deque>
#include <stdexcept>
#include <string>

namespace vdt::cdt2 {
namespace {

using VH = Mesh2::VertexHandle;
using HH = Mesh2::HalfedgeHandle;
using EH = Mesh2::EdgeHandle;
using predicates::orient2d;

// For collinear a, b, p: is p strictly inside the segment ab? Coordinate
// comparisons, exact.
bool strictlyBetween(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  if (a.x != b.x)
    return (a.x < p.x && p.x < b.x) || (b.x < p.x && p.x < a.x);
  return (a.y < p.y && p.y < b.y) || (b.y < p.y && p.y < a.y);
}

// What lies first along a→b: a vertex exactly on the segment (where it is
// split), or b itself, with the edges crossed on the way there.
struct Walk {
  VH stop;
  std::vector<EH> crossed;
};

class Recovery {
public:
  Recovery(Mesh2& mesh, const Pslg& pslg) : mesh_(mesh), pslg_(pslg), inputOf_(mesh.n_edges(), 0) {}

  void recover(const VertexSegment& s) {
    VH a(static_cast<int>(s.ends[0]));
    const VH b(static_cast<int>(s.ends[1]));
    while (a != b) {
      Walk w = walk(a, b, s.input);
      if (!w.crossed.empty())
        flipAway(a, w.stop, w.crossed);
      const HH h = mesh_.find_halfedge(a, w.stop);
      if (!h.is_valid())
        throw std::logic_error("cdt2: a recovered segment is not an edge");
      const EH e = mesh_.edge_handle(h);
      if (!isConstrained(mesh_, e)) {
        setConstrained(mesh_, e);
        inputOf_[static_cast<std::size_t>(e.idx())] = s.input;
      }
      a = w.stop;
    }
  }

  std::size_t flips() const { return flips_; }

private:
  glm::dvec2 p(VH v) const { return pos2(mesh_, v); }

  Walk walk(VH a, VH b, std::size_t input) {
    Walk w;
    const glm::dvec2 pa = p(a), pb = p(b);
    // The first step: an edge from a along the segment, or the triangle at a
    // whose corner the segment leaves through.
    HH g;
    for (auto h : mesh_.voh_range(a)) {
      const VH u = mesh_.to_vertex_handle(h);
      if (u == b) {
        w.stop = b;
        return w;
      }
      const int ou = orient2d(pa, pb, p(u));
      // A collinear neighbour on a's side of b: it is between a and b, since
      // an edge a-u beyond b would pass through the vertex b.
      if (ou == 0 && strictlyBetween(pa, pb, p(u))) {
        w.stop = u;
        return w;
      }
      if (mesh_.is_boundary(h))
        continue;
      const HH n = mesh_.next_halfedge_handle(h);
      const VH x = mesh_.to_vertex_handle(n);
      if (ou < 0 && orient2d(pa, pb, p(x)) > 0)
        g = n; // u right of a→b, x left: the segment leaves through u–x
    }
    if (!g.is_valid())
      throw std::logic_error("cdt2: no triangle at a segment's end contains its direction");
    // Invariant: g = r→l is crossed, r strictly right of a→b, l strictly
    // left, and g's face is on a's side.
    for (;;) {
      const EH e = mesh_.edge_handle(g);
      if (isConstrained(mesh_, e))
        crossing(input, inputOf_[static_cast<std::size_t>(e.idx())]);
      w.crossed.push_back(e);
      const HH o = mesh_.opposite_halfedge_handle(g);
      const HH n = mesh_.next_halfedge_handle(o);
      const VH x = mesh_.to_vertex_handle(n);
      if (x == b) {
        w.stop = b;
        return w;
      }
      const int ox = orient2d(pa, pb, p(x));
      if (ox == 0) { // beyond the crossed edge and before b: on the segment
        w.stop = x;
        return w;
      }
      g = ox > 0 ? n : mesh_.next_halfedge_handle(n);
    }
  }

  // Flips the crossed edges until none crosses a–b: an edge whose
  // quadrilateral is strictly convex is flipped, one that still crosses goes
  // back in the queue. In 2D some crossed edge is always flippable, so this
  // ends; the bound only turns a bug into an error instead of a hang.
  void flipAway(VH a, VH b, const std::vector<EH>& crossed) {
    const glm::dvec2 pa = p(a), pb = p(b);
    std::deque<EH> queue(crossed.begin(), crossed.end());
    std::size_t budget = 16 * crossed.size() * crossed.size() + 64;
    while (!queue.empty()) {
      if (budget-- == 0)
        throw std::logic_error("cdt2: segment recovery does not terminate");
      const EH e = queue.front();
      queue.pop_front();
      if (!isFlipConvex(mesh_, e)) {
        queue.push_back(e);
        continue;
      }
      flipEdge(mesh_, e);
      ++flips_;
      const HH h = mesh_.halfedge_handle(e, 0);
      const VH c = mesh_.from_vertex_handle(h), d = mesh_.to_vertex_handle(h);
      if (c == a || c == b || d == a || d == b)
        continue;
      const glm::dvec2 pc = p(c), pd = p(d);
      // No vertex lies on the open segment (the walk stopped at the first),
      // so the new edge crosses it exactly when each pair of ends is strictly
      // on both sides of the other's line.
      if (orient2d(pa, pb, pc) * orient2d(pa, pb, pd) < 0 && orient2d(pc, pd, pa) * orient2d(pc, pd, pb) < 0)
        queue.push_back(e);
    }
  }

  [[noreturn]] void crossing(std::size_t later, std::size_t earlier) const {
    const std::string message = describeSegment(pslg_, later) + " crosses " +
                                describeSegment(pslg_, earlier) +
                                " at a point that is not one of the points; vdt adds no points: add the "
                                "crossing as a point and split both segments there";
    if (!pslg_.source.empty() && later < pslg_.segmentLine.size())
      throw InputError(pslg_.source, pslg_.segmentLine[later], message);
    throw InputError((pslg_.source.empty() ? "" : pslg_.source + ": ") + message);
  }

  Mesh2& mesh_;
  const Pslg& pslg_;
  std::vector<std::size_t> inputOf_; // input segment of each constrained edge (flips keep edge indices)
  std::size_t flips_ = 0;
};

} // namespace

std::size_t recoverSegments(Mesh2& mesh, std::span<const VertexSegment> segments, const Pslg& pslg) {
  Recovery recovery(mesh, pslg);
  for (const VertexSegment& s : segments)
    recovery.recover(s);
  return recovery.flips();
}

} // namespace vdt::cdt2
