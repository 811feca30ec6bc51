#include "core/tri/quality2.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace vdt {

namespace {
double cross(const glm::dvec2& u, const glm::dvec2& v) {
  return u.x * v.y - u.y * v.x;
}
} // namespace

std::array<double, 3> angles2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  auto angle = [](const glm::dvec2& u, const glm::dvec2& v) {
    return std::atan2(std::abs(cross(u, v)), glm::dot(u, v));
  };
  return {angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)};
}

double radiusRatio2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double la = glm::length(b - c), lb = glm::length(c - a), lc = glm::length(a - b);
  const double area2 = std::abs(cross(b - a, c - a)); // twice the area
  const double s = 0.5 * (la + lb + lc);
  if (area2 == 0.0 || s == 0.0)
    return 0.0;
  // r = A/s, R = abc/(4A): 2r/R = 8A²/(s·abc) = 2·area2²/(s·abc)
  return 2.0 * area2 * area2 / (s * la * lb * lc);
}

double crossRatio(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  return glm::length(c - a) * glm::length(d - b) / (glm::length(c - b) * glm::length(d - a));
}

std::vector<double> interiorCrossRatios(const Mesh2& mesh) {
  std::vector<double> rho;
  rho.reserve(mesh.n_edges());
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e))
      continue;
    const EdgeQuad q = edgeQuad(mesh, e);
    rho.push_back(crossRatio(q.a, q.b, q.c, q.d));
  }
  return rho;
}

std::vector<std::size_t> histogramDegrees(const std::vector<double>& degrees, double binDeg) {
  const auto bins = static_cast<std::size_t>(std::ceil(180.0 / binDeg));
  std::vector<std::size_t> counts(bins, 0);
  for (double d : degrees) {
    if (!(d >= 0.0))
      continue;
    auto k = static_cast<std::size_t>(d / binDeg);
    counts[std::min(k, bins - 1)]++;
  }
  return counts;
}

} // namespace vdt
