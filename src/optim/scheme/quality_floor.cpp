#include "optim/scheme/quality_floor.h"

#include "core/tet/tet_numbering.h"
#include "optim/energy/mesh_energy2.h"
#include "optim/energy/mesh_energy3.h"
#include "optim/energy/parallel_blocks.h"

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>

namespace vdt {
namespace {

constexpr std::size_t kGrain = 4096;

// The sine of a triangle's smallest angle, the one opposite its shortest
// side (at most 60°, where the sine grows with the angle). A cosine would
// round to 1 for angles below about 1e-8 rad and see no difference between
// a thin triangle and a flat one; the sine keeps its relative precision.
double smallestAngleSine(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double ab = glm::dot(b - a, b - a), bc = glm::dot(c - b, c - b), ca = glm::dot(a - c, a - c);
  // The vertex opposite the shortest side, and its two sides.
  const glm::dvec2& p = bc <= ab && bc <= ca ? a : (ca <= ab ? b : c);
  const glm::dvec2& q = &p == &a ? b : (&p == &b ? c : a);
  const glm::dvec2& r = &p == &a ? c : (&p == &b ? a : b);
  const glm::dvec2 u = q - p, v = r - p;
  return std::abs(u.x * v.y - u.y * v.x) / std::sqrt(glm::dot(u, u) * glm::dot(v, v));
}

constexpr double kPi = 3.14159265358979323846;
// The cosine of about 2e-4 rad: closer to ±1, a dihedral angle's cosine no
// longer resolves it well (below about 1e-8 rad it rounds to ±1).
constexpr double kNearOne = 1.0 - 2e-8;

// f(cos θ, n_i, n_j) for each of a tet's six dihedral angles. The angle at
// edge k lies between the faces kEdgeFace[k], whose outward normals n make
// cos θ = -n_i·n_j / (|n_i| |n_j|).
template <class F> void forEachDihedral(const std::array<glm::dvec3, 4>& p, F&& f) {
  std::array<glm::dvec3, 4> n;
  for (int i = 0; i < 4; ++i) {
    const auto& fv = kFaceVertex[i];
    n[static_cast<std::size_t>(i)] =
        glm::cross(p[static_cast<std::size_t>(fv[1])] - p[static_cast<std::size_t>(fv[0])],
                   p[static_cast<std::size_t>(fv[2])] - p[static_cast<std::size_t>(fv[0])]);
  }
  for (const auto& e : kEdgeFace) {
    const glm::dvec3 &u = n[static_cast<std::size_t>(e[0])], &v = n[static_cast<std::size_t>(e[1])];
    f(-glm::dot(u, v) / std::sqrt(glm::dot(u, u) * glm::dot(v, v)), u, v);
  }
}

// The cosines of a tet's dihedral angles, smallest and largest.
std::array<double, 2> dihedralCosineRange(const std::array<glm::dvec3, 4>& p) {
  double lo = 1.0, hi = -1.0;
  forEachDihedral(p, [&](double c, const glm::dvec3&, const glm::dvec3&) {
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  });
  return {lo, hi};
}

double sineOf(const glm::dvec3& u, const glm::dvec3& v) {
  return glm::length(glm::cross(u, v)) / std::sqrt(glm::dot(u, u) * glm::dot(v, v));
}

std::array<glm::dvec3, 4> corners(const std::array<std::uint32_t, 4>& t, std::span<const glm::dvec3> pos) {
  return {pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]};
}

// Reduces f(element) over [0, n) with `combine`, in parallel.
template <class T, class F, class Combine> T reduce(std::size_t n, T init, F&& f, Combine&& combine) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, kGrain), init,
      [&](const tbb::blocked_range<std::size_t>& r, T acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
          acc = combine(acc, f(i));
        return acc;
      },
      combine);
}

// Appends the vertices of the elements failing ok(e) (or, with
// elementIds, the elements' indices), in element order; in parallel (a line
// search asks once per trial).
template <class Elements, class Ok>
void collectViolators(const Elements& elements, Ok&& ok, std::vector<std::uint32_t>& out,
                      bool elementIds = false) {
  const std::vector<std::uint32_t> found =
      collectInOrder(elements.size(), kGrain, [&](std::size_t e, std::vector<std::uint32_t>& acc) {
        if (ok(e)) {
          return;
        }
        if (elementIds)
          acc.push_back(static_cast<std::uint32_t>(e));
        else
          acc.insert(acc.end(), elements[e].begin(), elements[e].end());
      });
  out.insert(out.end(), found.begin(), found.end());
}

// collectViolators' pass that first requires every element to be positive:
// false (and nothing appended) when one is not or *cancel is raised. One
// read of each element's points serves both tests; once an element is
// found not positive the others are passed over.
template <class Elements, class Vec, class Positive, class Ok>
bool collectViolatorsIfPositive(const Elements& elements, const Vec* pos, Positive&& positive, Ok&& ok,
                                std::vector<std::uint32_t>& out, const std::atomic<bool>* cancel) {
  std::atomic<bool> allPositive{true};
  const std::vector<std::uint32_t> found =
      collectInOrder(elements.size(), kGrain, [&](std::size_t e, std::vector<std::uint32_t>& acc) {
        if (!allPositive.load(std::memory_order_relaxed))
          return;
        if (e % kGrain == 0 && cancel && cancel->load(std::memory_order_relaxed)) {
          allPositive.store(false, std::memory_order_relaxed);
          return;
        }
        if (e + kCornerPrefetch < elements.size())
          prefetchCorners(elements[e + kCornerPrefetch], pos);
        if (!positive(e))
          allPositive.store(false, std::memory_order_relaxed);
        else if (!ok(e))
          acc.insert(acc.end(), elements[e].begin(), elements[e].end());
      });
  if (!allPositive.load())
    return false;
  out.insert(out.end(), found.begin(), found.end());
  return true;
}

} // namespace

QualityFloor2 QualityFloor2::of(const TriangleSoup& soup, std::span<const glm::dvec2> pos) {
  QualityFloor2 floor;
  floor.sinMinAngle = reduce(
      soup.tris.size(), 1.0,
      [&](std::size_t t) {
        const auto& v = soup.tris[t];
        return smallestAngleSine(pos[v[0]], pos[v[1]], pos[v[2]]);
      },
      [](double a, double b) { return std::min(a, b); });
  return floor;
}

QualityFloor3 QualityFloor3::of(const TetSoup& soup, std::span<const glm::dvec3> pos) {
  const auto range = reduce(
      soup.tets.size(), std::array<double, 2>{1.0, -1.0},
      [&](std::size_t t) { return dihedralCosineRange(corners(soup.tets[t], pos)); },
      [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
        return std::array<double, 2>{std::min(a[0], b[0]), std::max(a[1], b[1])};
      });
  // The largest cosine belongs to the smallest angle.
  QualityFloor3 floor{range[1], range[0]};
  // Extremes a cosine no longer resolves: measured by atan2 of the sine and
  // cosine, the angle itself near 0 and its supplement near 180°.
  floor.preciseMin = floor.cosMinDihedral > kNearOne;
  floor.preciseMax = floor.cosMaxDihedral < -kNearOne;
  if (floor.preciseMin || floor.preciseMax) {
    const auto extremes = reduce(
        soup.tets.size(), std::array<double, 2>{kPi, kPi},
        [&](std::size_t t) {
          std::array<double, 2> e{kPi, kPi};
          forEachDihedral(corners(soup.tets[t], pos),
                          [&](double c, const glm::dvec3& u, const glm::dvec3& v) {
                            if (c > kNearOne)
                              e[0] = std::min(e[0], std::atan2(sineOf(u, v), c));
                            if (c < -kNearOne)
                              e[1] = std::min(e[1], std::atan2(sineOf(u, v), -c));
                          });
          return e;
        },
        [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
          return std::array<double, 2>{std::min(a[0], b[0]), std::min(a[1], b[1])};
        });
    floor.minRad = extremes[0];
    floor.supplementOfMaxRad = extremes[1];
  }
  return floor;
}

void QualityFloor2::violators(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                              std::vector<std::uint32_t>& out) const {
  collectViolators(
      soup.tris,
      [&](std::size_t t) {
        const auto& v = soup.tris[t];
        return smallestAngleSine(pos[v[0]], pos[v[1]], pos[v[2]]) >= sinMinAngle;
      },
      out);
}

void QualityFloor2::violatorsAmong(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                                   std::span<const std::uint32_t> tris,
                                   std::vector<std::uint32_t>& out) const {
  for (std::uint32_t t : tris)
    if (const auto& v = soup.tris[t]; !meets({pos[v[0]], pos[v[1]], pos[v[2]]}))
      out.insert(out.end(), v.begin(), v.end());
}

bool QualityFloor2::positiveWithViolators(const TriangleSoup& soup, std::span<const glm::dvec2> pos,
                                          std::vector<std::uint32_t>& out,
                                          const std::atomic<bool>* cancel) const {
  // Positive as the energy's kernel tests it (MeshEnergy2::allPositive).
  return collectViolatorsIfPositive(
      soup.tris, pos.data(), [&](std::size_t t) { return TriangleKernel::positive(pos, soup.tris[t]); },
      [&](std::size_t t) {
        const auto& v = soup.tris[t];
        return meets({pos[v[0]], pos[v[1]], pos[v[2]]});
      },
      out, cancel);
}

bool QualityFloor2::meets(const std::array<glm::dvec2, 3>& p) const {
  return smallestAngleSine(p[0], p[1], p[2]) >= sinMinAngle;
}

bool QualityFloor3::meets(const std::array<glm::dvec3, 4>& p) const {
  if (!preciseMin && !preciseMax) {
    const auto c = dihedralCosineRange(p);
    return c[1] <= cosMinDihedral && c[0] >= cosMaxDihedral;
  }
  bool ok = true;
  forEachDihedral(p, [&](double c, const glm::dvec3& u, const glm::dvec3& v) {
    if (preciseMin ? c > kNearOne && std::atan2(sineOf(u, v), c) < minRad : c > cosMinDihedral)
      ok = false;
    if (preciseMax ? c < -kNearOne && std::atan2(sineOf(u, v), -c) < supplementOfMaxRad : c < cosMaxDihedral)
      ok = false;
  });
  return ok;
}

void QualityFloor3::violators(const TetSoup& soup, std::span<const glm::dvec3> pos,
                              std::vector<std::uint32_t>& out) const {
  collectViolators(
      soup.tets, [&](std::size_t t) { return meets(corners(soup.tets[t], pos)); }, out);
}

void QualityFloor3::violatorsAmong(const TetSoup& soup, std::span<const glm::dvec3> pos,
                                   std::span<const std::uint32_t> tets,
                                   std::vector<std::uint32_t>& out) const {
  for (std::uint32_t t : tets)
    if (!meets(corners(soup.tets[t], pos)))
      out.insert(out.end(), soup.tets[t].begin(), soup.tets[t].end());
}

bool QualityFloor3::positiveWithViolators(const TetSoup& soup, std::span<const glm::dvec3> pos,
                                          std::vector<std::uint32_t>& out,
                                          const std::atomic<bool>* cancel) const {
  // Positive as the energy's kernel tests it (MeshEnergy3::allPositive).
  return collectViolatorsIfPositive(
      soup.tets, pos.data(), [&](std::size_t t) { return TetKernel::positive(pos, soup.tets[t]); },
      [&](std::size_t t) { return meets(corners(soup.tets[t], pos)); }, out, cancel);
}

void QualityFloor3::violatingTets(const TetSoup& soup, std::span<const glm::dvec3> pos,
                                  std::vector<std::uint32_t>& out) const {
  collectViolators(
      soup.tets, [&](std::size_t t) { return meets(corners(soup.tets[t], pos)); }, out, true);
}

} // namespace vdt
