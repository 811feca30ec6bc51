#pragma once
// --boundary slide (issue 12): boundary vertices that move along the
// boundary with the tangential part of the gradient. Each sliding vertex has
// the directions it may move in, an orthonormal basis of one vector (a
// straight side in 2D, a feature line in 3D) or two (a flat facet in 3D);
// a gradient, a step or a perturbation is projected onto them. A vertex is
// given a basis only where the boundary around it is exactly straight or
// flat (exact orient2d / orient3d of its boundary neighbours), so a slide
// keeps the domain: the vertex stays on its side or facet (up to rounding
// in the projection, none for axis-aligned ones: the projection onto a unit
// axis is exact), and it cannot pass the corners and feature edges around
// it, where a triangle or tet would flatten first (the line search's exact
// positivity test). On a curved part of a 3D boundary (boundary_surface3.h)
// a vertex moves in its tangent plane, is lifted back onto a smooth surface
// through the input's boundary after each trial, and its plane follows it.
#include <array>
#include <cstdint>
#include <glm/geometric.hpp>
#include <vector>

namespace vdt {

template <class Vec> struct SlideDirections {
  int count = 0; // 1: along a line; 2: within a plane
  std::array<Vec, 2> basis{};
  Vec project(const Vec& d) const {
    Vec r(0.0);
    for (int k = 0; k < count; ++k)
      r += glm::dot(d, basis[static_cast<std::size_t>(k)]) * basis[static_cast<std::size_t>(k)];
    return r;
  }
};

template <class Vec> class BoundarySlide {
public:
  void add(std::uint32_t v, const SlideDirections<Vec>& directions, std::size_t vertexCount) {
    if (index_.size() < vertexCount)
      index_.resize(vertexCount, -1);
    index_[v] = static_cast<std::int32_t>(sliders_.size());
    sliders_.push_back(directions);
    vertices_.push_back(v);
  }
  // New directions for v (a curved boundary's tangent plane where v is now).
  void setDirections(std::uint32_t v, const SlideDirections<Vec>& directions) {
    sliders_[static_cast<std::size_t>(index_[v])] = directions;
  }
  std::size_t size() const { return vertices_.size(); }
  const std::vector<std::uint32_t>& vertices() const { return vertices_; }
  bool slides(std::uint32_t v) const { return v < index_.size() && index_[v] >= 0; }
  // d projected onto v's directions; d itself for a vertex that does not slide.
  Vec project(std::uint32_t v, const Vec& d) const {
    return slides(v) ? sliders_[static_cast<std::size_t>(index_[v])].project(d) : d;
  }
  // Every sliding vertex's entry of a per-vertex field (a gradient).
  void projectAll(std::vector<Vec>& perVertex) const {
    for (std::size_t k = 0; k < vertices_.size(); ++k)
      perVertex[vertices_[k]] = sliders_[k].project(perVertex[vertices_[k]]);
  }

private:
  std::vector<std::int32_t> index_;
  std::vector<SlideDirections<Vec>> sliders_;
  std::vector<std::uint32_t> vertices_;
};

} // namespace vdt
