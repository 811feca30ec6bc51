// The tet's numbering tables agree with their definitions and with each
// other: every layer indexes per-edge and per-face arrays by them.
#include "core/exact/predicates.h"
#include "core/tet/tet_numbering.h"

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace vdt {
namespace {

// Sign of the permutation p of (0, 1, 2, 3): +1 even, -1 odd.
int parity(std::array<int, 4> p) {
  int sign = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (p[std::size_t(i)] > p[std::size_t(j)])
        sign = -sign;
  return sign;
}

bool has(const int (&list)[3], int x) {
  return std::find(std::begin(list), std::end(list), x) != std::end(list);
}

TEST(TetNumbering, FaceIIsOppositeVertexIAndEvenWithIt) {
  for (int i = 0; i < 4; ++i) {
    const auto& f = kFaceVertex[i];
    for (int v = 0; v < 4; ++v)
      EXPECT_EQ(has(f, v), v != i) << i << " " << v;
    EXPECT_EQ(parity({f[0], f[1], f[2], i}), 1) << i;
  }
}

TEST(TetNumbering, ReversedFacesAreTheSameFacesWoundTheOtherWay) {
  for (int i = 0; i < 4; ++i) {
    const auto& f = kFaceVertex[i];
    const auto& r = kFaceVertexReversed[i];
    EXPECT_EQ(r[0], f[0]) << i;
    EXPECT_EQ(r[1], f[2]) << i;
    EXPECT_EQ(r[2], f[1]) << i;
    EXPECT_EQ(parity({r[0], r[1], r[2], i}), -1) << i;
  }
}

TEST(TetNumbering, FacesOfAPositiveTetAreCounterClockwiseFromOutside) {
  const std::array<glm::dvec3, 4> p{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0),
                                    glm::dvec3(0, 0, 1)};
  // Either orientation of the same four points: orient3d(face, p_i) has the
  // tet's sign for kFaceVertex, the other sign for kFaceVertexReversed.
  for (const std::array<int, 4> order : {std::array{0, 1, 2, 3}, std::array{1, 0, 2, 3}}) {
    std::array<glm::dvec3, 4> q;
    for (std::size_t k = 0; k < 4; ++k)
      q[k] = p[std::size_t(order[k])];
    const int tet = predicates::orient3d(q[0], q[1], q[2], q[3]);
    ASSERT_NE(tet, 0);
    for (int i = 0; i < 4; ++i) {
      const auto& f = kFaceVertex[i];
      const auto& r = kFaceVertexReversed[i];
      const auto at = [&](int v) { return q[std::size_t(v)]; };
      EXPECT_EQ(predicates::orient3d(at(f[0]), at(f[1]), at(f[2]), at(i)), tet) << i;
      EXPECT_EQ(predicates::orient3d(at(r[0]), at(r[1]), at(r[2]), at(i)), -tet) << i;
    }
  }
}

TEST(TetNumbering, EdgesAreTheSixPairsInOrderAndIndexedBothWays) {
  int k = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b, ++k) {
      EXPECT_EQ(kEdgeVertex[k][0], a) << k;
      EXPECT_EQ(kEdgeVertex[k][1], b) << k;
      EXPECT_EQ(kEdgeIndex[a][b], k);
      EXPECT_EQ(kEdgeIndex[b][a], k);
    }
  EXPECT_EQ(k, 6);
  for (int a = 0; a < 4; ++a)
    EXPECT_EQ(kEdgeIndex[a][a], -1);
}

TEST(TetNumbering, EdgeFacesAreTheFacesThroughTheEdge) {
  for (int k = 0; k < 6; ++k) {
    const int a = kEdgeVertex[k][0], b = kEdgeVertex[k][1];
    for (int m = 0; m < 2; ++m) {
      const int f = kEdgeFace[k][m];
      EXPECT_TRUE(has(kFaceVertex[f], a) && has(kFaceVertex[f], b)) << k << " " << f;
    }
    EXPECT_LT(kEdgeFace[k][0], kEdgeFace[k][1]) << k;
    // The faces are named by the vertices off the edge: the opposite edge.
    EXPECT_EQ(kEdgeFace[k][0], kEdgeVertex[5 - k][0]) << k;
    EXPECT_EQ(kEdgeFace[k][1], kEdgeVertex[5 - k][1]) << k;
  }
}

TEST(TetNumbering, FaceEdgesAreTheEdgesOfTheFaceInIncreasingOrder) {
  for (int i = 0; i < 4; ++i) {
    std::array<int, 3> expected{};
    std::size_t n = 0;
    for (int k = 0; k < 6; ++k)
      if (kEdgeVertex[k][0] != i && kEdgeVertex[k][1] != i)
        expected[n++] = k;
    ASSERT_EQ(n, 3u);
    for (std::size_t m = 0; m < 3; ++m) {
      EXPECT_EQ(kFaceEdge[i][m], expected[m]) << i << " " << m;
      const int e = kFaceEdge[i][m];
      EXPECT_TRUE(has(kFaceVertex[i], kEdgeVertex[e][0]) && has(kFaceVertex[i], kEdgeVertex[e][1]));
    }
  }
}

} // namespace
} // namespace vdt
