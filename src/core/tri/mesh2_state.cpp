#include "core/tri/mesh2_state.h"

#include <stdexcept>

namespace vdt {

std::vector<glm::dvec2> meshPositions(const Mesh2& mesh) {
  std::vector<glm::dvec2> p(mesh.n_vertices());
  for (auto v : mesh.all_vertices())
    p[static_cast<std::size_t>(v.idx())] = pos2(mesh, v);
  return p;
}

void setMeshPositions(Mesh2& mesh, const std::vector<glm::dvec2>& positions) {
  for (auto v : mesh.all_vertices()) {
    const glm::dvec2& p = positions[static_cast<std::size_t>(v.idx())];
    mesh.set_point(v, Mesh2::Point(p.x, p.y, 0.0));
  }
}

namespace {

// Handles as words: an invalid handle (-1) becomes 0xffffffff and back.
std::uint32_t word(int idx) {
  return static_cast<std::uint32_t>(idx);
}
int index(std::uint32_t w) {
  return static_cast<int>(w);
}

constexpr std::size_t kHeader = 4; // vertex, halfedge, edge and face counts

} // namespace

std::vector<std::uint32_t> connectivityArrays(const Mesh2& mesh) {
  std::vector<std::uint32_t> a;
  a.reserve(kHeader + 2 * mesh.n_vertices() + 4 * mesh.n_halfedges() + mesh.n_edges() + 2 * mesh.n_faces());
  a.push_back(word(static_cast<int>(mesh.n_vertices())));
  a.push_back(word(static_cast<int>(mesh.n_halfedges())));
  a.push_back(word(static_cast<int>(mesh.n_edges())));
  a.push_back(word(static_cast<int>(mesh.n_faces())));
  for (auto v : mesh.all_vertices()) {
    a.push_back(word(mesh.halfedge_handle(v).idx()));
    a.push_back(mesh.status(v).bits());
  }
  for (auto h : mesh.all_halfedges()) {
    a.push_back(word(mesh.to_vertex_handle(h).idx()));
    a.push_back(word(mesh.next_halfedge_handle(h).idx()));
    a.push_back(word(mesh.face_handle(h).idx()));
    a.push_back(mesh.status(h).bits());
  }
  for (auto e : mesh.all_edges())
    a.push_back(mesh.status(e).bits());
  for (auto f : mesh.all_faces()) {
    a.push_back(word(mesh.halfedge_handle(f).idx()));
    a.push_back(mesh.status(f).bits());
  }
  return a;
}

void setConnectivityArrays(Mesh2& mesh, const std::vector<std::uint32_t>& a) {
  if (a.size() < kHeader || a[0] != mesh.n_vertices() || a[1] != mesh.n_halfedges() ||
      a[2] != mesh.n_edges() || a[3] != mesh.n_faces() ||
      a.size() !=
          kHeader + 2 * mesh.n_vertices() + 4 * mesh.n_halfedges() + mesh.n_edges() + 2 * mesh.n_faces())
    throw std::invalid_argument("setConnectivityArrays: the arrays are of a mesh with other element counts");
  std::size_t i = kHeader;
  for (auto v : mesh.all_vertices()) {
    mesh.set_halfedge_handle(v, Mesh2::HalfedgeHandle(index(a[i])));
    mesh.status(v).set_bits(a[i + 1]);
    i += 2;
  }
  for (auto h : mesh.all_halfedges()) {
    mesh.set_vertex_handle(h, Mesh2::VertexHandle(index(a[i])));
    const Mesh2::HalfedgeHandle next(index(a[i + 1]));
    if (next.is_valid())
      mesh.set_next_halfedge_handle(h, next); // sets next's prev too
    mesh.set_face_handle(h, Mesh2::FaceHandle(index(a[i + 2])));
    mesh.status(h).set_bits(a[i + 3]);
    i += 4;
  }
  for (auto e : mesh.all_edges())
    mesh.status(e).set_bits(a[i++]);
  for (auto f : mesh.all_faces()) {
    mesh.set_halfedge_handle(f, Mesh2::HalfedgeHandle(index(a[i])));
    mesh.status(f).set_bits(a[i + 1]);
    i += 2;
  }
}

} // namespace vdt
