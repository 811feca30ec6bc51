#pragma once
// Local topology of a TetComplex shared by the operations that rewrite a few
// tets at a time (flips, vertex removal): faces named by their sorted vertex
// triple, and the step of a walk around an edge.
#include "core/tet/tet_complex.h"

#include <array>
#include <utility>

namespace vdt {

// A face by its vertices in increasing order: equal for the two tets that
// share it, whatever their orientation.
using FaceKey = std::array<VertexId, 3>;

inline FaceKey sortedFaceKey(VertexId a, VertexId b, VertexId c) {
  if (a > b)
    std::swap(a, b);
  if (b > c)
    std::swap(b, c);
  if (a > b)
    std::swap(a, b);
  return {a, b, c};
}

// A vertex of tet t other than a and b, where the walk around edge (a, b)
// starts.
inline VertexId firstLinkVertex(const TetComplex& mesh, TetId t, VertexId a, VertexId b) {
  int ic = 0;
  while (mesh.tetVertices(t)[ic] == a || mesh.tetVertices(t)[ic] == b)
    ++ic;
  return mesh.tetVertices(t)[ic];
}

// One step around edge (a, b): from tet cur across its face opposite the
// link vertex `back` (the one shared with the previous tet). The tet entered
// shares (a, b, front) with cur; front is the next step's back.
struct EdgeStep {
  TetId next;
  VertexId front;
};
inline EdgeStep stepAroundEdge(const TetComplex& mesh, TetId cur, VertexId a, VertexId b, VertexId back) {
  const auto& cv = mesh.tetVertices(cur);
  int iback = 0;
  VertexId front = kNoVertex;
  for (int m = 0; m < 4; ++m) {
    if (cv[m] == back)
      iback = m;
    else if (cv[m] != a && cv[m] != b)
      front = cv[m];
  }
  return {mesh.tetNeighbors(cur)[iback], front};
}

} // namespace vdt
