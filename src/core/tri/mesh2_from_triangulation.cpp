#include "core/tri/mesh2_from_triangulation.h"

#include <cstdint>
#include <vector>

namespace vdt {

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

  mesh.resize(points.size(), edges, faces);
  for (std::size_t v = 0; v < points.size(); ++v)
    mesh.set_point(Mesh2::VertexHandle(static_cast<int>(v)), {points[v].x, points[v].y, 0.0});

  using HH = Mesh2::HalfedgeHandle;
  // he[3f + i]: face f's half-edge along the side opposite corner i,
  // v[i+1] → v[i+2] (counter-clockwise inside the face).
  std::vector<Id> he(3 * std::size_t{faces});
  std::vector<Id> boundary;                          // the hull's half-edges, outside the faces
  std::vector<Id> boundaryOut(points.size(), kNone); // per hull vertex, its outgoing one
  boundary.reserve(hullEdges);
  Id nextEdge = 0;
  // The neighbours are read in the order of their creation, scattered over
  // the 50 MB of triangles at 10^6 points: fetching them a few triangles
  // ahead hides most of the misses that took half of this function's time.
  constexpr std::size_t kAhead = 12;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (t + kAhead < triangles.size())
      for (Id u : triangles[t + kAhead].n) {
        __builtin_prefetch(&triangles[u]);
        __builtin_prefetch(&faceOf[u]);
      }
    const Id f = faceOf[t];
    if (f == kNone)
      continue;
    const auto& T = triangles[t];
    for (std::size_t i = 0; i < 3; ++i) {
      const Id u = T.n[i];
      const Id from = T.v[(i + 1) % 3], to = T.v[(i + 2) % 3];
      if (faceOf[u] == kNone || faceOf[u] > f) { // the edge is new here
        const Id h = 2 * nextEdge++;
        mesh.set_vertex_handle(HH(static_cast<int>(h)), Mesh2::VertexHandle(static_cast<int>(to)));
        mesh.set_vertex_handle(HH(static_cast<int>(h + 1)), Mesh2::VertexHandle(static_cast<int>(from)));
        he[3 * f + i] = h;
        if (faceOf[u] == kNone) {
          boundary.push_back(h + 1);
          boundaryOut[to] = h + 1;
        }
      } else { // the neighbour made it: its half-edge's twin
        const auto& U = triangles[u];
        const std::size_t j = U.n[0] == t ? 0 : U.n[1] == t ? 1 : 2;
        he[3 * f + i] = he[3 * faceOf[u] + j] ^ 1u;
      }
    }
    const Mesh2::FaceHandle fh(static_cast<int>(f));
    mesh.set_halfedge_handle(fh, HH(static_cast<int>(he[3 * f])));
    for (std::size_t i = 0; i < 3; ++i) {
      const HH h(static_cast<int>(he[3 * f + i]));
      mesh.set_face_handle(h, fh);
      mesh.set_next_halfedge_handle(h, HH(static_cast<int>(he[3 * f + (i + 1) % 3])));
      mesh.set_halfedge_handle(Mesh2::VertexHandle(static_cast<int>(T.v[(i + 1) % 3])), h);
    }
  }
  // Around the hull: a boundary half-edge into w goes on with w's own.
  for (Id b : boundary) {
    const HH h(static_cast<int>(b));
    const Id w = static_cast<Id>(mesh.to_vertex_handle(h).idx());
    mesh.set_next_halfedge_handle(h, HH(static_cast<int>(boundaryOut[w])));
    mesh.set_halfedge_handle(mesh.from_vertex_handle(h), h);
  }
}

} // namespace vdt
