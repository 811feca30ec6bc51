#pragma once
// The 2D mesh: an OpenMesh half-edge triangle mesh with double-precision
// points (z = 0). Boundary (convex-hull) vertices are OpenMesh boundary
// vertices; they stay fixed during optimisation.
#include <OpenMesh/Core/IO/MeshIO.hh> // must precede the mesh header (STACK.md)
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/vec2.hpp>

namespace vdt {

struct Mesh2Traits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};

using Mesh2 = OpenMesh::TriMesh_ArrayKernelT<Mesh2Traits>;

inline glm::dvec2 pos2(const Mesh2& mesh, Mesh2::VertexHandle v) {
  const auto& p = mesh.point(v);
  return {p[0], p[1]};
}

// The quadrilateral around interior edge e: a→b is the edge's first
// halfedge, c the apex of the triangle on its left, d the apex on its right.
struct EdgeQuad {
  glm::dvec2 a, b, c, d;
};

inline EdgeQuad edgeQuad(const Mesh2& mesh, Mesh2::EdgeHandle e) {
  const auto h = mesh.halfedge_handle(e, 0);
  const auto o = mesh.opposite_halfedge_handle(h);
  return {pos2(mesh, mesh.from_vertex_handle(h)), pos2(mesh, mesh.to_vertex_handle(h)),
          pos2(mesh, mesh.to_vertex_handle(mesh.next_halfedge_handle(h))),
          pos2(mesh, mesh.to_vertex_handle(mesh.next_halfedge_handle(o)))};
}

} // namespace vdt
