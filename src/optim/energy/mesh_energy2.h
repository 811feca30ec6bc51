#pragma once
// The 2D mesh energy E = Σ E_tri and its gradient (SPEC §1.2): MeshEnergy
// (mesh_energy.h) over the triangles of a TriangleSoup.
#include "core/exact/predicates.h"
#include "optim/energy/energy_cache.h"
#include "optim/energy/mesh_energy.h"
#include "optim/energy/triangle_energy.h"
#include "optim/energy/triangle_soup.h"

#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>

namespace vdt {

struct TriangleKernel : SimplexKernel<TriangleSoup, glm::dvec2, 3> {
  static constexpr std::size_t kElementGrain = 2048, kVertexGrain = 2048;

  static const std::vector<Element>& elements(const TriangleSoup& soup) { return soup.tris; }
  // A triangle's face index: flips keep it (EnergyGradientCache).
  static constexpr bool kKeyIsIndex = true; // key(soup, e) == e
  static std::uint32_t key(const TriangleSoup&, std::size_t e) { return static_cast<std::uint32_t>(e); }
  static double energy(std::span<const Vec> p, const Element& t) {
    return triangleEnergy(p[t[0]], p[t[1]], p[t[2]]);
  }
  static TriangleEnergyGradient energyGradient(std::span<const Vec> p, const Element& t) {
    return triangleEnergyGradient(p[t[0]], p[t[1]], p[t[2]]);
  }
  // Exact orient2d: a flattened triangle is not positive.
  static bool positive(std::span<const Vec> p, const Element& t) {
    return predicates::orient2d(p[t[0]], p[t[1]], p[t[2]]) > 0;
  }
};

using MeshEnergy2 = MeshEnergy<TriangleKernel>;
using EnergyWorkspace2 = MeshEnergy2::Workspace;
using EnergyCache2 = EnergyGradientCache<TriangleKernel>;

} // namespace vdt
