#include "core/tri/mesh2_from_triangulation.h"

#include "core/base/thread_limit.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace vdt {

// The mesh is the one a sequential fill makes, in every handle: edge e is
// the e-th edge met going through the faces in order (each face's sides in
// corner order), its half-edge 2e inside the face that met it first; a
// vertex's outgoing half-edge is its one in the last face that has it, or
// on the hull its boundary half-edge. Each face's edges are numbered from
// a prefix sum of how many it meets first, so the faces can be linked in
// parallel; the sides a face shares with an earlier one find their number
// in that face's count and sides, not in its links.
void meshFromTriangulation(const Triangulation2& tri, std::span<const glm::dvec2> points, Mesh2& mesh) {
  using Id = Triangulation2::Id;
  constexpr Id kNone = 0xffffffffu;
  const auto& triangles = tri.triangles;
  // Face of each finite triangle, in order.
  std::vector<Id> faceOf(triangles.size(), kNone);
  Id faces = 0;
  std::size_t hullEdges = 0; // one per ghost triangle
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!tri.isGhost(triangles[t]))
      faceOf[t] = faces++;
    else
      ++hullEdges;
  }
  const std::size_t edges = (3 * std::size_t{faces} + hullEdges) / 2;
  std::vector<Id> triangleOf(faces);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    if (faceOf[t] != kNone)
      triangleOf[faceOf[t]] = static_cast<Id>(t);

  // firstNew[f]: bit i set when face f meets side i (opposite corner i)
  // first; firstEdge[f]: the number of the first edge it meets first.
  std::vector<std::uint8_t> firstNew(faces);
  std::vector<Id> firstEdge(std::size_t{faces} + 1);
  tbb::parallel_for(tbb::blocked_range<Id>(0, faces, 4096), [&](const auto& range) {
    for (Id f = range.begin(); f != range.end(); ++f) {
      const auto& T = triangles[triangleOf[f]];
      std::uint8_t bits = 0;
      for (std::size_t i = 0; i < 3; ++i)
        if (const Id g = faceOf[T.n[i]]; g == kNone || g > f)
          bits = static_cast<std::uint8_t>(bits | (1u << i));
      firstNew[f] = bits;
    }
  });
  // Bits set in 3 bits (std::popcount is a library call without -mpopcnt).
  constexpr Id kBits[8] = {0, 1, 1, 2, 1, 2, 2, 3};
  for (Id f = 0; f < faces; ++f)
    firstEdge[f + 1] = firstEdge[f] + kBits[firstNew[f]];

  mesh.resize(points.size(), edges, faces);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& range) {
    for (std::size_t v = range.begin(); v != range.end(); ++v)
      mesh.set_point(Mesh2::VertexHandle(static_cast<int>(v)), {points[v].x, points[v].y, 0.0});
  });

  using HH = Mesh2::HalfedgeHandle;
  // The half-edge of face f's side i: 2e in the face that met edge e first,
  // 2e + 1 in the other.
  auto ownHalfedge = [&](Id f, std::size_t i) {
    return 2 * (firstEdge[f] + kBits[firstNew[f] & ((1u << i) - 1u)]);
  };
  // Each vertex's outgoing half-edge in the last face of each block that has
  // it: the blocks are consecutive runs of faces, so the last block's wins.
  const std::size_t blocks = std::clamp<std::size_t>(usableThreads(), 1, 4);
  std::vector<std::vector<Id>> outgoing(blocks, std::vector<Id>(points.size(), kNone));
  std::vector<Id> boundaryOut(points.size(), kNone); // per hull vertex, its outgoing boundary half-edge
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const auto& blockRange) {
    for (std::size_t b = blockRange.begin(); b != blockRange.end(); ++b) {
      std::vector<Id>& out = outgoing[b];
      const Id begin = static_cast<Id>(std::size_t{faces} * b / blocks);
      const Id end = static_cast<Id>(std::size_t{faces} * (b + 1) / blocks);
      // The neighbours are scattered over the 50 MB of triangles at 10^6
      // points: fetching them a few faces ahead hides most of the misses.
      constexpr Id kAhead = 12;
      for (Id f = begin; f != end; ++f) {
        if (f + kAhead < end)
          for (Id u : triangles[triangleOf[f + kAhead]].n) {
            __builtin_prefetch(&triangles[u]);
            __builtin_prefetch(&faceOf[u]);
          }
        const Id t = triangleOf[f];
        const auto& T = triangles[t];
        Id he[3];
        for (std::size_t i = 0; i < 3; ++i) {
          const Id u = T.n[i];
          const Id from = T.v[(i + 1) % 3], to = T.v[(i + 2) % 3];
          if (firstNew[f] & (1u << i)) { // the edge is new here
            const Id h = ownHalfedge(f, i);
            mesh.set_vertex_handle(HH(static_cast<int>(h)), Mesh2::VertexHandle(static_cast<int>(to)));
            mesh.set_vertex_handle(HH(static_cast<int>(h + 1)), Mesh2::VertexHandle(static_cast<int>(from)));
            he[i] = h;
            if (faceOf[u] == kNone)
              boundaryOut[to] = h + 1; // one boundary half-edge leaves each hull vertex
          } else {                     // an earlier face met it: the twin of its half-edge there
            const auto& U = triangles[u];
            const std::size_t j = U.n[0] == t ? 0 : U.n[1] == t ? 1 : 2;
            he[i] = ownHalfedge(faceOf[u], j) ^ 1u;
          }
        }
        const Mesh2::FaceHandle fh(static_cast<int>(f));
        mesh.set_halfedge_handle(fh, HH(static_cast<int>(he[0])));
        for (std::size_t i = 0; i < 3; ++i) {
          const HH h(static_cast<int>(he[i]));
          mesh.set_face_handle(h, fh);
          mesh.set_next_halfedge_handle(h, HH(static_cast<int>(he[(i + 1) % 3])));
          out[T.v[(i + 1) % 3]] = he[i];
        }
      }
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16384), [&](const auto& range) {
    for (std::size_t v = range.begin(); v != range.end(); ++v) {
      Id h = boundaryOut[v];
      if (h != kNone) {
        // Around the hull: the boundary half-edge out of v goes on with the
        // one out of its end.
        const Id w = static_cast<Id>(mesh.to_vertex_handle(HH(static_cast<int>(h))).idx());
        mesh.set_next_halfedge_handle(HH(static_cast<int>(h)), HH(static_cast<int>(boundaryOut[w])));
      } else {
        for (std::size_t b = blocks; b-- > 0 && h == kNone;)
          h = outgoing[b][v];
      }
      if (h != kNone)
        mesh.set_halfedge_handle(Mesh2::VertexHandle(static_cast<int>(v)), HH(static_cast<int>(h)));
    }
  });
}

} // namespace vdt
