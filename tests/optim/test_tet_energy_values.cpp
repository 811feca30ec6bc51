// Tet energy and angles (SPEC §1.3): the SPEC reference vectors, the regular
// and the corner tet, flat and degenerate tets, and the invariances of the
// energy and its gradient under scaling, similarities and vertex permutations.
#include "tet_energy_test_util.h"

#include "core/tet/tet_numbering.h"
#include "optim/energy/tet_energy.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace vdt::tet_energy_testing;

nlohmann::json referenceValues() {
  std::ifstream in(VDT_TEST_DATA "/reference_values.json");
  EXPECT_TRUE(in.good()) << "cannot open " << VDT_TEST_DATA "/reference_values.json";
  return nlohmann::json::parse(in);
}

V3 point(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

// ---------------------------------------------------------------------------------------------------

TEST(TetEnergy, ReferenceVectorsFromJson) {
  const auto ref = referenceValues();
  double maxErr = 0;
  for (const auto& j : ref.at("tets")) {
    Tet t;
    for (std::size_t k = 0; k < 4; ++k)
      t[k] = point(j.at("points")[k]);
    const double e = j.at("energy").get<double>();
    EXPECT_NEAR(energy(t), e, 1e-10);
    const auto g = grad(t);
    EXPECT_NEAR(g.energy, e, 1e-10);
    maxErr = std::max(maxErr, std::abs(g.energy - e));
    for (std::size_t k = 0; k < 4; ++k) {
      const V3 gr = point(j.at("gradient")[k]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(g.grad[k][c], gr[c], 1e-10) << "vertex " << k << " coord " << c;
        maxErr = std::max(maxErr, std::abs(g.grad[k][c] - gr[c]));
      }
    }
  }
  RecordProperty("max_abs_error", sci(maxErr));
}

TEST(TetEnergy, RegularTetIsTheStrictMaximumWithZeroGradient) {
  const Tet reg = {V3(1, 1, 1), V3(1, -1, -1), V3(-1, 1, -1), V3(-1, -1, 1)};
  const auto ref = referenceValues();
  EXPECT_NEAR(vdt::kTetEnergyMax, ref.at("regular_tet_energy").get<double>(), 1e-16);
  EXPECT_NEAR(energy(reg), vdt::kTetEnergyMax, 1e-15);
  EXPECT_NEAR(4 * kPi * kPi / 3 - 10 * kPi / 3 * std::acos(1.0 / 3), vdt::kTetEnergyMax, 1e-14);
  for (double a : vdt::idealSimplexAngles(reg[0], reg[1], reg[2], reg[3]))
    EXPECT_NEAR(a, std::acos(1.0 / 3), 1e-15);
  const auto g = grad(reg);
  EXPECT_LT(maxNorm(g.grad), 1e-15);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    Tet t = reg;
    for (auto& p : t)
      p += 0.1 * randomUnit(rng) * std::uniform_real_distribution<double>(0, 1)(rng);
    EXPECT_LT(energy(t), vdt::kTetEnergyMax);
  }
}

TEST(TetEnergy, AnglesOfTheCornerTet) {
  // (0,0,0), e_x, e_y, e_z: right dihedral angles at the three edges through the origin, arccos(1/√3) at
  // the others; the circumcentre (½,½,½) lies beyond the slanted face 0, so φ_0 = π − arccos(1/3) > π/2.
  const auto a = vdt::idealSimplexAngles(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1));
  const double c = std::acos(1 / std::sqrt(3.0));
  const double expected[10] = {kPi / 2, kPi / 2, kPi / 2, c, c, c, kPi - std::acos(1.0 / 3), c, c, c};
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(a[static_cast<std::size_t>(k)], expected[k], 1e-15) << k;
  double sum = 0;
  for (double x : a)
    sum += x;
  EXPECT_NEAR(4 * kPi * kPi / 3 - kPi / 3 * sum, 0.22142854930192, 1e-13);
}

// E → 0 for every flat tet, at most linearly in the relative thickness ε. It tracks the volume–length
// measure VL (SPEC §1.3) for slivers, caps, wedges and tets with short edges, E ≈ 0.3–0.6·VL, but not for
// needles (three vertices within ε of each other, the fourth far away): there VL ~ ε² while E ~ ε.
TEST(TetEnergy, FlatTetsHaveEnergyTendingToZero) {
  std::mt19937_64 rng(16);
  for (int kind = 0; kind < static_cast<int>(Thin::Count); ++kind) {
    const Thin thin = static_cast<Thin>(kind);
    for (int it = 0; it < 20; ++it) {
      const std::uint64_t seed = rng();
      double previous = vdt::kTetEnergyMax;
      for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10, 1e-12}) {
        std::mt19937_64 same(seed); // the same shape, thinner
        const Tet t = thinTet(same, thin, eps);
        const double e = energy(t), vl = volumeLength(t);
        const std::string what = std::string(thinName(thin)) + " eps " + sci(eps);
        EXPECT_GE(e, 0.0) << what;
        EXPECT_LT(e, eps + 1e-14) << what;
        EXPECT_LE(e, previous + 1e-15) << what;
        previous = e;
        if (vl > 1e-8 && eps < 0.1) {
          if (thin == Thin::Needle) {
            if (eps <= 1e-3) {
              EXPECT_GT(e, 20 * vl) << what;
            }
          } else {
            EXPECT_GT(e, 0.2 * vl) << what;
            EXPECT_LT(e, 0.7 * vl) << what;
          }
        }
      }
      EXPECT_LT(previous, 1e-11);
    }
  }
  // Very thin needles: E stays proportional to ε (the product of the ten (C, S) pairs, ~ε^28, must not
  // underflow).
  std::mt19937_64 seeds(20);
  for (int it = 0; it < 20; ++it) {
    const std::uint64_t seed = seeds();
    std::mt19937_64 a(seed), b(seed);
    const double e6 = energy(thinTet(a, Thin::Needle, 1e-6)), e11 = energy(thinTet(b, Thin::Needle, 1e-11));
    EXPECT_NEAR(e11 / 1e-11, e6 / 1e-6, 1e-3 * e6 / 1e-6);
  }
}

TEST(TetEnergy, DegenerateTetsGiveZeroEnergyAndFiniteGradient) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> grid(-1000, 1000);
  std::vector<Tet> cases = {
      {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.3, 0.4, 0)}, // coplanar, z = 0
      {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(1, 1, 0)},     // coplanar and cocircular
      {V3(0, 0, 0), V3(1, 1, 1), V3(2, 2, 2), V3(3, 3, 3)},     // collinear
      {V3(0, 0, 0), V3(0, 0, 0), V3(0, 1, 0), V3(0, 0, 1)},     // two coincident points
      {V3(1, 2, 3), V3(1, 2, 3), V3(1, 2, 3), V3(1, 2, 3)},     // all coincident
      {V3(0, 0, 0), V3(1, 0, 0), V3(1, 0, 0), V3(0, 1, 1)},     // coincident, distinct indices
  };
  // Exactly coplanar points on a tilted plane: dyadic coordinates with z = (3x + 5y)/8 exactly.
  for (int i = 0; i < 50; ++i) {
    Tet t;
    for (auto& p : t) {
      const double x = grid(rng) / 1024.0, y = grid(rng) / 1024.0;
      p = V3(x, y, (3 * x + 5 * y) / 8);
    }
    cases.push_back(t);
  }
  for (const Tet& t : cases) {
    const auto g = grad(t);
    EXPECT_EQ(g.energy, 0.0);
    EXPECT_EQ(energy(t), 0.0);
    for (const auto& v : g.grad) {
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
      EXPECT_EQ(glm::length(v), 0.0);
    }
    for (double a : vdt::idealSimplexAngles(t[0], t[1], t[2], t[3])) {
      EXPECT_TRUE(std::isfinite(a));
      EXPECT_GE(a, 0.0);
      EXPECT_LE(a, kPi);
    }
  }
  // Coplanar up to the rounding of the coordinates (a general plane, full-precision coordinates): the
  // volume is rounding noise; the energy must be negligible and everything finite.
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const V3 o(u(rng), u(rng), u(rng)), a = randomUnit(rng), b0 = randomUnit(rng);
    const V3 b = glm::normalize(b0 - glm::dot(a, b0) * a);
    Tet t;
    for (auto& p : t)
      p = o + u(rng) * a + u(rng) * b;
    const auto g = grad(t);
    EXPECT_TRUE(std::isfinite(g.energy));
    EXPECT_LT(g.energy, 1e-12);
    for (const auto& v : g.grad)
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  }
}

// The scale of a gradient for comparisons: a thin tet's own gradient can be far smaller than 1/L, the
// gradient of a well-shaped tet of its size, but its rounding errors are relative to 1/L.
double gradientScale(const Tet& t, const std::array<V3, 4>& g) {
  return std::max(maxNorm(g), 1 / maxEdge(t));
}

TEST(TetEnergy, GradientSumsToZeroAndScalesAsOneOverS) {
  std::mt19937_64 rng(18);
  for (int it = 0; it < 1000; ++it) {
    const bool thin = it % 2 == 0;
    const Tet t = thin ? thinTet(rng, static_cast<Thin>(it / 2 % 6), 1e-3) : randomTet(rng);
    const auto g = grad(t);
    // Thin (ε = 1e-3) tets: errors ~1e-16/ε relative, see ThinTetsAreFiniteAndAccurate.
    const double tol = (thin ? 1e-10 : 1e-13) * gradientScale(t, g.grad);
    EXPECT_LT(glm::length(g.grad[0] + g.grad[1] + g.grad[2] + g.grad[3]), tol) << it;
    for (double s : {0.001, 3.7, 1000.0}) {
      Tet ts = t;
      for (auto& p : ts)
        p *= s;
      const auto gs = grad(ts);
      EXPECT_NEAR(gs.energy, g.energy, thin ? 1e-13 : 1e-14) << it;
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_LT(glm::length(s * gs.grad[k] - g.grad[k]), 10 * tol) << it;
    }
    // Powers of two scale exactly, for any size the exponent range allows.
    for (double s : {0x1p-500, 0x1p-20, 0x1p30, 0x1p500}) {
      Tet ts = t;
      for (auto& p : ts)
        p *= s;
      const auto gs = grad(ts);
      EXPECT_EQ(gs.energy, g.energy) << it;
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_EQ(s * gs.grad[k], g.grad[k]) << it;
    }
  }
}

TEST(TetEnergy, InvariantUnderSimilaritiesAndPermutations) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<std::size_t, 4> perm = {0, 1, 2, 3};
  std::vector<std::array<std::size_t, 4>> perms;
  do
    perms.push_back(perm);
  while (std::next_permutation(perm.begin(), perm.end()));
  ASSERT_EQ(perms.size(), 24u);

  for (int it = 0; it < 300; ++it) {
    const bool thin = it % 2 == 0;
    const Tet t = thin ? thinTet(rng, static_cast<Thin>(it / 2 % 6), 1e-3) : randomTet(rng);
    const auto g = grad(t);
    const double G = gradientScale(t, g.grad), L = maxEdge(t);
    const auto ang = vdt::idealSimplexAngles(t[0], t[1], t[2], t[3]);
    double coord = 0;
    for (const auto& p : t)
      coord = std::max(coord, glm::length(p));
    // Moving the tet rounds its coordinates: a shape change of ~1e-16·(|p| + |shift|)/L relative, to which a
    // tet 1e-3 thin is up to 1e3 times more sensitive.
    auto tol = [&](double moved) { return (thin ? 1e-12 : 1e-14) * (1 + (coord + moved) / L); };

    const V3 shift(u(rng), u(rng), u(rng));
    Tet tt = t;
    for (auto& p : tt)
      p += shift;
    const auto gt = grad(tt);
    EXPECT_NEAR(gt.energy, g.energy, tol(glm::length(shift))) << it;
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_LT(glm::length(gt.grad[k] - g.grad[k]), 10 * tol(glm::length(shift)) * G) << it;

    const Rotation rot = randomRotation(rng);
    Tet tr = t;
    for (auto& p : tr)
      p = rot(p);
    const auto gr = grad(tr);
    EXPECT_NEAR(gr.energy, g.energy, tol(0)) << it;
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_LT(glm::length(gr.grad[k] - rot(g.grad[k])), 10 * tol(0) * G) << it;

    // Vertex order (both orientations): energy, gradient and angles are permuted, not changed, up to
    // rounding (the same edge vectors enter in another order).
    for (const auto& p : perms) {
      const Tet tp = {t[p[0]], t[p[1]], t[p[2]], t[p[3]]};
      const auto gp = grad(tp);
      EXPECT_NEAR(gp.energy, g.energy, 2e-15) << it;
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_LT(glm::length(gp.grad[k] - g.grad[p[k]]), (thin ? 1e-10 : 1e-13) * G) << it;
      const auto ap = vdt::idealSimplexAngles(tp[0], tp[1], tp[2], tp[3]);
      for (std::size_t e = 0; e < 6; ++e) {
        const auto& [a, b] = vdt::kEdgeVertex[e];
        const int orig = vdt::kEdgeIndex[p[std::size_t(a)]][p[std::size_t(b)]];
        EXPECT_NEAR(ap[e], ang[std::size_t(orig)], 1e-14) << it;
      }
      for (std::size_t i = 0; i < 4; ++i) // the face angles of a thin tet are ill-conditioned, ~1e-16/ε
        EXPECT_NEAR(ap[6 + i], ang[6 + p[i]], thin ? 1e-11 : 1e-14) << it;
    }
  }
}

} // namespace
