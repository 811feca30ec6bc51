#pragma once
// Axis-aligned boxes: Box2 and Box3 in mesh units (the views frame them, the
// renderers report them), PixelRect in picture pixels. Pure math, no GL.
#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace vdt::render {

// An axis-aligned box in N dimensions, empty until a point is added.
template <glm::length_t N> struct Box {
  using Vec = glm::vec<N, double>;
  Vec lo{1.0};
  Vec hi{-1.0};

  bool empty() const {
    for (glm::length_t i = 0; i < N; ++i)
      if (lo[i] > hi[i])
        return true;
    return false;
  }
  void add(const Vec& p) {
    if (empty()) {
      lo = hi = p;
      return;
    }
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  Vec center() const { return (lo + hi) * 0.5; }
  Vec size() const { return empty() ? Vec(0.0) : hi - lo; }
  // Corner k: bit i chooses coordinate i from hi.
  Vec corner(int k) const {
    Vec c = lo;
    for (glm::length_t i = 0; i < N; ++i)
      if (k & (1 << i))
        c[i] = hi[i];
    return c;
  }
  static Box of(std::span<const Vec> points) {
    Box box;
    for (const auto& p : points)
      box.add(p);
    return box;
  }
};

using Box2 = Box<2>;
using Box3 = Box<3>;

// A region of the picture in pixels (x, y of its top-left corner).
struct PixelRect {
  double x = 0, y = 0, width = 0, height = 0;
  glm::dvec2 center() const { return {x + width * 0.5, y + height * 0.5}; }
  // The whole width x height picture.
  static PixelRect whole(int width, int height) {
    return {0.0, 0.0, static_cast<double>(width), static_cast<double>(height)};
  }
};

} // namespace vdt::render
