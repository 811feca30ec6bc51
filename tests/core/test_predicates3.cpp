// Exact orient3d and insphere: sign conventions, and cross-checks against
// CGAL's exact predicates (Epick) on random, nearly degenerate, exactly
// degenerate and "classroom" inputs, plus permutation symmetries.
#include "predicate_test_generators.h"
#include "predicate_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstddef>
#include <vector>

namespace {

using namespace vdt::predicates::testing;

// ---------------------------------------------------------------------------
// Sign conventions on hand-checked configurations.

TEST(PredicatesConventions, Orient3dFollowsShewchuk) {
  // a, b, c counter-clockwise seen from +z; d above the plane gives -1.
  const dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(pred::orient3d(a, b, c, {0, 0, 1}), -1);
  EXPECT_EQ(pred::orient3d(a, b, c, {0, 0, -1}), 1);
  EXPECT_EQ(pred::orient3d(a, b, c, {5, -3, 0}), 0);
}

TEST(PredicatesConventions, InspherePositiveInsideWhenPositivelyOriented) {
  const dvec3 a(1, 0, 0), b(0, 1, 0), c(-1, 0, 0), d(0, 0, -1);
  ASSERT_EQ(pred::orient3d(a, b, c, d), 1);
  EXPECT_EQ(pred::insphere(a, b, c, d, {0, 0, 0}), 1);
  EXPECT_EQ(pred::insphere(a, b, c, d, {0, 0, 2}), -1);
  EXPECT_EQ(pred::insphere(a, b, c, d, {0, 0, 1}), 0);
  EXPECT_EQ(pred::insphere(b, a, c, d, {0, 0, 0}), -1); // negative orientation flips it
}

// ---------------------------------------------------------------------------
// orient3d

TEST(PredicatesOrient3d, RandomMatchesCgal) {
  expect_matches_reference<Orient3d>(random_cases<Orient3d>(21, 100000));
}

TEST(PredicatesOrient3d, NearCoplanarMatchesCgal) {
  expect_matches_reference<Orient3d>(near_coplanar_cases(22, 100000));
}

// d on an ulp grid around (0.5, 0.5, 0.5), a, b, c on the plane
// x + y + z = 1.5 through it.
TEST(PredicatesOrient3d, ClassroomExampleNaiveFailsExactDoesNot) {
  const double u = 0x1p-53;
  std::vector<Case<dvec3, 4>> cases;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      cases.push_back({dvec3(12, 12, -22.5), dvec3(24, -0.5, -22), dvec3(-7.25, 3.75, 5),
                       dvec3(0.5 + i * u, 0.5 + j * u, 0.5)});
    }
  }
  std::size_t naive_wrong = 0;
  for (const auto& c : cases) {
    naive_wrong += signOf(Orient3d::naive(c)) != Orient3d::ref(c);
  }
  EXPECT_GT(naive_wrong, 0u) << "the naive formula was expected to fail somewhere";
  expect_matches_reference<Orient3d>(cases);
}

TEST(PredicatesOrient3d, ExactlyCoplanarIsZero) {
  Rng rng(23);
  std::vector<Case<dvec3, 4>> cases;
  // Coplanar 4-subsets of the unit cube's corners (faces and diagonal planes),
  // in every order.
  std::vector<dvec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  std::vector<Case<dvec3, 4>> cube_cases;
  for (int mask = 0; mask < 256; ++mask) {
    if (std::popcount(static_cast<unsigned>(mask)) != 4) {
      continue;
    }
    Case<dvec3, 4> c;
    std::size_t m = 0;
    for (std::size_t i = 0; i < 8; ++i) {
      if ((mask >> i) & 1) {
        c[m++] = corners[i];
      }
    }
    cube_cases.push_back(c);
    if (Orient3d::ref(c) == 0) {
      cases.push_back(c);
    }
  }
  EXPECT_EQ(cases.size(), 12u); // 6 faces + 6 diagonal planes
  expect_matches_reference<Orient3d>(cube_cases);
  for (int i = 0; i < 50000; ++i) {
    cases.push_back(scaled(coplanar_dyadic(rng), uniform_int(rng, -1000, 1000)));
  }
  expect_all_zero<Orient3d>(cases);
  expect_matches_reference<Orient3d>(std::vector<Case<dvec3, 4>>(cases.begin(), cases.begin() + 2000));
}

TEST(PredicatesOrient3d, PermutationSymmetry) {
  expect_permutation_symmetry<Orient3d>(near_coplanar_cases(24, 5000));
}

// ---------------------------------------------------------------------------
// insphere

TEST(PredicatesInsphere, RandomMatchesCgal) {
  expect_matches_reference<Insphere>(random_cases<Insphere>(31, 100000));
}

TEST(PredicatesInsphere, NearCosphericalMatchesCgal) {
  expect_matches_reference<Insphere>(near_cospherical_cases(32, 30000));
}

// e on an ulp grid around the corner (0.5, 0.5, 0.5) of the cube
// [0.5, 24.5]^3; a, b, c, d are four other (non-coplanar) corners.
TEST(PredicatesInsphere, ClassroomExampleNaiveFailsExactDoesNot) {
  const double u = 0x1p-53;
  std::vector<Case<dvec3, 5>> cases;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      cases.push_back({dvec3(24.5, 0.5, 0.5), dvec3(0.5, 24.5, 0.5), dvec3(0.5, 0.5, 24.5),
                       dvec3(24.5, 24.5, 24.5), dvec3(0.5 + i * u, 0.5 + j * u, 0.5)});
    }
  }
  std::size_t naive_wrong = 0;
  for (const auto& c : cases) {
    naive_wrong += signOf(Insphere::naive(c)) != Insphere::ref(c);
  }
  EXPECT_GT(naive_wrong, 0u) << "the naive formula was expected to fail somewhere";
  expect_matches_reference<Insphere>(cases);
}

TEST(PredicatesInsphere, ExactlyCosphericalIsZero) {
  Rng rng(33);
  std::vector<Case<dvec3, 5>> cases;
  // Every 5-subset of the cube's corners, in a few orders each.
  std::vector<dvec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  for (int mask = 0; mask < 256; ++mask) {
    if (std::popcount(static_cast<unsigned>(mask)) != 5) {
      continue;
    }
    Case<dvec3, 5> c;
    std::size_t m = 0;
    for (std::size_t i = 0; i < 8; ++i) {
      if ((mask >> i) & 1) {
        c[m++] = corners[i];
      }
    }
    for (int k = 0; k < 10; ++k) {
      std::shuffle(c.begin(), c.end(), rng);
      cases.push_back(c);
    }
  }
  EXPECT_EQ(cases.size(), 560u);
  EXPECT_EQ(sphere_lattice_points(9).size(), 30u);
  // Lattice points on spheres of radius 3, 7 and 9, translated by integers
  // and scaled by powers of two.
  for (int i = 0; i < 30000; ++i) {
    cases.push_back(scaled(cospherical_lattice(rng), uniform_int(rng, -1000, 1000)));
  }
  expect_all_zero<Insphere>(cases);
  expect_matches_reference<Insphere>(std::vector<Case<dvec3, 5>>(cases.begin(), cases.begin() + 2000));
}

TEST(PredicatesInsphere, PermutationSymmetry) {
  expect_permutation_symmetry<Insphere>(near_cospherical_cases(34, 500));
}

} // namespace
