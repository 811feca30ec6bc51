#pragma once
// The 3D mesh energy E = Σ E_tet and its gradient (SPEC §1.3): MeshEnergy
// (mesh_energy.h) over the tets of a TetSoup, and the energy of one vertex's
// star for the thesis scheme.
#include "core/exact/predicates.h"
#include "optim/energy/energy_cache.h"
#include "optim/energy/mesh_energy.h"
#include "optim/energy/tet_energy.h"
#include "optim/energy/tet_soup.h"

#include <cstdint>
#include <glm/vec3.hpp>
#include <span>

namespace vdt {

struct TetKernel : SimplexKernel<TetSoup, glm::dvec3, 4> {
  // A tet gradient costs about a microsecond: blocks of this many tets keep
  // the scheduling overhead negligible and still balance well.
  static constexpr std::size_t kElementGrain = 1024;
  static constexpr std::size_t kVertexGrain = 4096;

  static const std::vector<Element>& elements(const TetSoup& soup) { return soup.tets; }
  // A tet's complex slot: flips free and fill a few (EnergyGradientCache).
  static constexpr bool kKeyIsIndex = false; // key(soup, e) is the complex's slot
  static std::uint32_t key(const TetSoup& soup, std::size_t e) { return soup.slots[e]; }
  static double energy(std::span<const Vec> p, const Element& t) {
    return tetEnergy(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  }
  static TetEnergyGradient energyGradient(std::span<const Vec> p, const Element& t) {
    return tetEnergyGradient(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  }
  // Exact orient3d: a flattened tet is not positive.
  static bool positive(std::span<const Vec> p, const Element& t) {
    return predicates::orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) > 0;
  }
};

using MeshEnergy3 = MeshEnergy<TetKernel>;
using EnergyWorkspace3 = MeshEnergy3::Workspace;
using EnergyCache3 = EnergyGradientCache<TetKernel>;

// The energy of the tets around vertex v and its gradient at v (the thesis
// scheme moves one vertex at a time). Serial; same incidence order as
// MeshEnergy3::energyGradient, so the value equals its grad[v] bit for bit.
struct StarEnergy3 {
  double energy = 0.0;
  glm::dvec3 grad{0.0};
};
StarEnergy3 vertexStarEnergy3(const TetSoup& soup, std::span<const glm::dvec3> pos, std::uint32_t v);

} // namespace vdt
