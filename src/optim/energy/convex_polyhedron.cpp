#include "optim/energy/convex_polyhedron.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace vdt {
namespace {

bool lexLess(const glm::dvec3& a, const glm::dvec3& b) {
  return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
}

// The point where edge xy crosses the plane, from sides sx, sy of opposite
// signs. Computed from the lexicographically smaller end, so that the two
// faces sharing the edge get the same point bit for bit (the cap below
// deduplicates them exactly).
glm::dvec3 crossing(glm::dvec3 x, double sx, glm::dvec3 y, double sy) {
  if (lexLess(y, x)) {
    std::swap(x, y);
    std::swap(sx, sy);
  }
  return x + (sx / (sx - sy)) * (y - x);
}

// Summed over tets from a point inside (the mean of the face vertices) to
// each face's fan triangles, by absolute volume: faces need no orientation.
template <class Add> void forEachTet(const std::vector<std::vector<glm::dvec3>>& faces, Add&& add) {
  glm::dvec3 inner(0.0);
  double n = 0.0;
  for (const auto& f : faces)
    for (const glm::dvec3& x : f) {
      inner += x;
      n += 1.0;
    }
  if (n == 0.0)
    return;
  inner /= n;
  for (const auto& f : faces)
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
      const glm::dvec3 a = f[0] - inner, b = f[i] - inner, c = f[i + 1] - inner;
      add(std::abs(glm::dot(a, glm::cross(b, c))) / 6.0, inner + 0.25 * (a + b + c));
    }
}

} // namespace

ConvexPolyhedron ConvexPolyhedron::box(const glm::dvec3& lo, const glm::dvec3& hi) {
  auto corner = [&](int i) {
    return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  };
  ConvexPolyhedron p;
  // Per axis, the faces at lo and at hi: corners with that bit 0 or 1, in
  // loop order over the other two bits.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = 1 << ((axis + 1) % 3), w = 1 << ((axis + 2) % 3);
    for (int high : {0, 1 << axis})
      p.faces_.push_back({corner(high), corner(high | u), corner(high | u | w), corner(high | w)});
  }
  return p;
}

void ConvexPolyhedron::clip(const glm::dvec3& normal, double offset) {
  auto side = [&](const glm::dvec3& x) { return offset - glm::dot(normal, x); }; // >= 0: kept
  bool cut = false, kept = false;
  for (const auto& f : faces_)
    for (const glm::dvec3& x : f) {
      const double s = side(x);
      cut = cut || s < 0.0;
      kept = kept || s > 0.0;
    }
  if (!cut)
    return;
  if (!kept) {
    faces_.clear();
    return;
  }
  std::vector<glm::dvec3> cap; // the points on the plane: the new face's vertices
  std::vector<std::vector<glm::dvec3>> faces;
  for (const auto& f : faces_) {
    std::vector<glm::dvec3> g;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const glm::dvec3 &x = f[i], &y = f[(i + 1) % f.size()];
      const double sx = side(x), sy = side(y);
      if (sx >= 0.0)
        g.push_back(x);
      if (sx == 0.0)
        cap.push_back(x);
      if ((sx > 0.0 && sy < 0.0) || (sx < 0.0 && sy > 0.0)) {
        g.push_back(crossing(x, sx, y, sy));
        cap.push_back(g.back());
      }
    }
    if (g.size() >= 3)
      faces.push_back(std::move(g));
  }
  std::sort(cap.begin(), cap.end(), lexLess);
  cap.erase(std::unique(cap.begin(), cap.end()), cap.end());
  if (cap.size() >= 3) {
    // A convex polygon in the plane: its vertices by angle about their mean.
    glm::dvec3 mid(0.0);
    for (const glm::dvec3& x : cap)
      mid += x;
    mid /= double(cap.size());
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(n, a)), w = glm::cross(n, u);
    auto angle = [&](const glm::dvec3& x) { return std::atan2(glm::dot(x - mid, w), glm::dot(x - mid, u)); };
    std::sort(cap.begin(), cap.end(),
              [&](const glm::dvec3& x, const glm::dvec3& y) { return angle(x) < angle(y); });
    faces.push_back(std::move(cap));
  }
  faces_ = std::move(faces);
}

double ConvexPolyhedron::volume() const {
  double v = 0.0;
  forEachTet(faces_, [&](double w, const glm::dvec3&) { v += w; });
  return v;
}

glm::dvec3 ConvexPolyhedron::centroid(const glm::dvec3& fallback) const {
  double v = 0.0;
  glm::dvec3 sum(0.0);
  forEachTet(faces_, [&](double w, const glm::dvec3& c) {
    v += w;
    sum += w * c;
  });
  return v > 0.0 ? sum / v : fallback;
}

} // namespace vdt
