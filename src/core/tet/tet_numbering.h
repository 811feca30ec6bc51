#pragma once
// How one tet numbers its parts: vertices 0..3, face i opposite vertex i,
// edges 0..5 in the order 01, 02, 03, 12, 13, 23. The complex, the quality
// measures, the energy, the files and the pictures index by these tables, so
// a per-edge or per-face array means the same thing in every layer.

namespace vdt {

// kFaceVertex[i]: the local indices of face i (opposite vertex i), ordered so
// that (face, vertex i) is an even permutation of (0, 1, 2, 3): for a
// positive tet, orient3d(face, p_i) > 0, i.e. the face seen from outside is
// counter-clockwise in Shewchuk's convention.
inline constexpr int kFaceVertex[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

// The same faces wound the other way (the last two vertices swapped): seen
// from outside, counter-clockwise for a tet with orient3d < 0. The pictures
// turn every face outwards themselves; they start from this winding.
inline constexpr int kFaceVertexReversed[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// Edge k joins kEdgeVertex[k][0] < kEdgeVertex[k][1].
inline constexpr int kEdgeVertex[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// kEdgeIndex[a][b] = kEdgeIndex[b][a]: the edge joining vertices a != b; -1
// on the diagonal.
inline constexpr int kEdgeIndex[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};

// The two faces that meet at edge k: those opposite the two vertices not on
// it, which are the ends of the opposite edge 5 - k.
inline constexpr int kEdgeFace[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};

// The three edges of face i (those not at vertex i), in increasing order.
inline constexpr int kFaceEdge[4][3] = {{3, 4, 5}, {1, 2, 5}, {0, 2, 4}, {0, 1, 3}};

} // namespace vdt
