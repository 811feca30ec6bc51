#include "optim/energy/ideal_tetrahedron.h"

#include "optim/energy/lobachevsky.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace vdt {

namespace {

// The point of the hemisphere above p (|p| <= 1).
glm::dvec3 lift(const glm::dvec2& p) {
  return {p.x, p.y, std::sqrt(std::max(0.0, 1.0 - glm::dot(p, p)))};
}

} // namespace

IdealTetrahedron idealTetrahedron(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                                  int samples) {
  IdealTetrahedron t;
  // The circumcentre, from the perpendicular bisectors, relative to a:
  // the differences of nearby far-off points are exact, their sum is not.
  const glm::dvec2 ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x * ac.y - ab.y * ac.x);
  const glm::dvec2 oa(ac.y * glm::dot(ab, ab) - ab.y * glm::dot(ac, ac),
                      ab.x * glm::dot(ac, ac) - ac.x * glm::dot(ab, ab));
  const glm::dvec2 o = oa / d; // the circumcentre minus a
  const double r = glm::length(o);
  const std::array<glm::dvec2, 3> p{-o / r, (ab - o) / r, (ac - o) / r};
  t.vertices = p;

  const double pi = std::numbers::pi;
  samples = std::max(samples, 4);
  for (int i = 0; i < 3; ++i) {
    // The wall over edge (p_i, p_j) is a vertical plane; it meets the unit
    // hemisphere in the half circle over the edge as diameter: centre the
    // edge's midpoint m (which the circle's centre projects to), radius
    // half the edge, since |m|² + |p_i − m|² = |p_i|² = 1.
    const glm::dvec2 pi2 = p[std::size_t(i)], pj = p[std::size_t((i + 1) % 3)];
    const glm::dvec2 m = 0.5 * (pi2 + pj);
    const double half = 0.5 * glm::length(pj - pi2);
    auto& arc = t.arcs[std::size_t(i)];
    for (int k = 0; k <= samples; ++k) {
      const double s = pi * double(k) / double(samples); // 0 at p_i, π at p_j
      const glm::dvec2 xy = m + std::cos(s) * (pi2 - m);
      arc.push_back({xy.x, xy.y, std::sin(s) * half});
    }
  }
  // The dihedral angle at the vertical edge over p_i: between the walls over
  // its two edges, whose horizontal directions along the edges span it (the
  // walls are vertical, so their angle is that of their traces).
  for (int i = 0; i < 3; ++i) {
    const glm::dvec2 v = p[std::size_t(i)];
    const glm::dvec2 e1 = glm::normalize(p[std::size_t((i + 1) % 3)] - v);
    const glm::dvec2 e2 = glm::normalize(p[std::size_t((i + 2) % 3)] - v);
    const double angle = std::atan2(std::abs(e1.x * e2.y - e1.y * e2.x), glm::dot(e1, e2));
    t.angles[std::size_t(i)] = angle;
    t.lambda[std::size_t(i)] = lobachevsky(angle);
    t.volume += t.lambda[std::size_t(i)];
  }
  // The floor: a subdivision of the triangle lifted to the hemisphere.
  const int n = std::max(2, samples / 4);
  auto at = [&](int u, int w) {
    return lift(p[0] + (double(u) / n) * (p[1] - p[0]) + (double(w) / n) * (p[2] - p[0]));
  };
  for (int u = 0; u < n; ++u)
    for (int w = 0; u + w < n; ++w) {
      t.floor.push_back({at(u, w), at(u + 1, w), at(u, w + 1)});
      if (u + w + 1 < n)
        t.floor.push_back({at(u + 1, w), at(u + 1, w + 1), at(u, w + 1)});
    }
  const int around = 4 * samples;
  for (int k = 0; k <= around; ++k) {
    const double s = 2.0 * pi * double(k) / double(around);
    t.circumcircle.push_back({std::cos(s), std::sin(s), 0.0});
  }
  // Meridians every 30°, parallels at 30° and 60° of height.
  for (int m = 0; m < 6; ++m) {
    std::vector<glm::dvec3> line;
    const double phi = pi * double(m) / 6.0;
    for (int k = 0; k <= samples; ++k) {
      const double s = pi * double(k) / double(samples);
      line.push_back({std::cos(s) * std::cos(phi), std::cos(s) * std::sin(phi), std::sin(s)});
    }
    t.hemisphere.push_back(std::move(line));
  }
  for (const double height : {pi / 6.0, pi / 3.0}) {
    std::vector<glm::dvec3> line;
    for (int k = 0; k <= around; ++k) {
      const double s = 2.0 * pi * double(k) / double(around);
      line.push_back({std::cos(height) * std::cos(s), std::cos(height) * std::sin(s), std::sin(height)});
    }
    t.hemisphere.push_back(std::move(line));
  }
  return t;
}

} // namespace vdt
