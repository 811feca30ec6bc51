// Exact orient2d and incircle: sign conventions, and cross-checks against
// CGAL's exact predicates (Epick) on random, nearly degenerate, exactly
// degenerate and "classroom" inputs, plus permutation symmetries.
#include "predicate_test_generators.h"
#include "predicate_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace {

using namespace vdt::predicates::testing;

// ---------------------------------------------------------------------------
// Sign conventions on hand-checked configurations.

TEST(PredicatesConventions, Orient2dCounterClockwiseIsPositive) {
  EXPECT_EQ(pred::orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(pred::orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(pred::orient2d({0, 0}, {1, 1}, {2, 2}), 0);
}

TEST(PredicatesConventions, IncirclePositiveInsideCounterClockwiseCircle) {
  const dvec2 a(1, 0), b(0, 1), c(-1, 0);
  EXPECT_EQ(pred::incircle(a, b, c, {0, 0}), 1);
  EXPECT_EQ(pred::incircle(a, b, c, {2, 2}), -1);
  EXPECT_EQ(pred::incircle(a, b, c, {0, -1}), 0);
  EXPECT_EQ(pred::incircle(c, b, a, {0, 0}), -1); // clockwise flips the sign
}

// ---------------------------------------------------------------------------
// orient2d

TEST(PredicatesOrient2d, RandomMatchesCgal) {
  expect_matches_reference<Orient2d>(random_cases<Orient2d>(1, 100000));
}

TEST(PredicatesOrient2d, NearCollinearMatchesCgal) {
  expect_matches_reference<Orient2d>(near_collinear_cases(2, 100000));
}

// Kettner, Mehlhorn, Pion, Schirra, Yap, "Classroom examples of robustness
// problems in geometric computations": p on a 256 x 256 grid of doubles
// around (0.5, 0.5), q and r far away on (nearly) the same line.
TEST(PredicatesOrient2d, ClassroomExampleNaiveFailsExactDoesNot) {
  const double u = 0x1p-53;
  struct Config {
    dvec2 p, q, r;
  };
  const std::array<Config, 3> configs = {
      Config{{0.5, 0.5}, {12.0, 12.0}, {24.0, 24.0}},
      Config{{0.50000000000002531, 0.5000000000000171},
             {17.300000000000001, 17.300000000000001},
             {24.00000000000005, 24.0000000000000053}},
      Config{{0.5, 0.5}, {8.8000000000000007, 7.7000000000000002}, {12.1, 12.1}},
  };
  std::vector<Case<dvec2, 3>> cases;
  for (const Config& cfg : configs) {
    for (int i = 0; i < 256; ++i) {
      for (int j = 0; j < 256; ++j) {
        cases.push_back({dvec2(cfg.p.x + i * u, cfg.p.y + j * u), cfg.q, cfg.r});
      }
    }
  }
  std::size_t naive_wrong = 0;
  for (const auto& c : cases) {
    naive_wrong += signOf(Orient2d::naive(c)) != Orient2d::ref(c);
  }
  EXPECT_GT(naive_wrong, 0u) << "the naive formula was expected to fail somewhere";
  expect_matches_reference<Orient2d>(cases);
}

TEST(PredicatesOrient2d, ExactlyCollinearIsZero) {
  Rng rng(3);
  std::vector<Case<dvec2, 3>> cases;
  cases.push_back({dvec2(0, 0), dvec2(1, 1), dvec2(2, 2)});
  cases.push_back({dvec2(0.1, 0.1), dvec2(0.2, 0.2), dvec2(0.7, 0.7)}); // y = x holds exactly
  for (int i = 0; i < 50000; ++i) {
    cases.push_back(scaled(collinear_dyadic(rng), uniform_int(rng, -1000, 1000)));
  }
  for (int i = 0; i < 50000; ++i) {
    // Points on y = 2^k x: doubling is exact, so any doubles x qualify.
    const double slope = std::ldexp(uniform_int(rng, 0, 1) == 0 ? 1.0 : -1.0, uniform_int(rng, -3, 3));
    Case<dvec2, 3> c;
    for (auto& p : c) {
      const double x = uniform(rng, -1.0, 1.0);
      p = {x, slope * x};
    }
    cases.push_back(scaled(c, uniform_int(rng, -900, 900)));
  }
  expect_all_zero<Orient2d>(cases);
  expect_matches_reference<Orient2d>(std::vector<Case<dvec2, 3>>(cases.begin(), cases.begin() + 2000));
}

TEST(PredicatesOrient2d, PermutationSymmetry) {
  expect_permutation_symmetry<Orient2d>(near_collinear_cases(4, 20000));
}

// ---------------------------------------------------------------------------
// incircle

TEST(PredicatesIncircle, RandomMatchesCgal) {
  expect_matches_reference<Incircle>(random_cases<Incircle>(11, 100000));
}

TEST(PredicatesIncircle, NearCocircularMatchesCgal) {
  expect_matches_reference<Incircle>(near_cocircular_cases(12, 50000));
}

// d on an ulp grid around the corner (0.5, 0.5) of the square
// [0.5, 24.5]^2 whose other three corners are a, b, c.
TEST(PredicatesIncircle, ClassroomExampleNaiveFailsExactDoesNot) {
  const double u = 0x1p-53;
  std::vector<Case<dvec2, 4>> cases;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      cases.push_back(
          {dvec2(24.5, 0.5), dvec2(24.5, 24.5), dvec2(0.5, 24.5), dvec2(0.5 + i * u, 0.5 + j * u)});
    }
  }
  std::size_t naive_wrong = 0;
  for (const auto& c : cases) {
    naive_wrong += signOf(Incircle::naive(c)) != Incircle::ref(c);
  }
  EXPECT_GT(naive_wrong, 0u) << "the naive formula was expected to fail somewhere";
  expect_matches_reference<Incircle>(cases);
}

TEST(PredicatesIncircle, ExactlyCocircularIsZero) {
  Rng rng(13);
  std::vector<Case<dvec2, 4>> cases;
  // Every ordering of the corners of a square and of a 3 x 4 rectangle.
  for (const Case<dvec2, 4>& base : {Case<dvec2, 4>{dvec2(0, 0), dvec2(1, 0), dvec2(1, 1), dvec2(0, 1)},
                                     Case<dvec2, 4>{dvec2(0, 0), dvec2(3, 0), dvec2(3, 4), dvec2(0, 4)}}) {
    std::array<std::size_t, 4> perm = {0, 1, 2, 3};
    do {
      cases.push_back({base[perm[0]], base[perm[1]], base[perm[2]], base[perm[3]]});
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  EXPECT_EQ(circle_lattice_points(25).size(), 12u);
  // Lattice points on circles of radius 5, 25 and 65, translated by integers
  // and scaled by powers of two.
  for (int i = 0; i < 60000; ++i) {
    cases.push_back(scaled(cocircular_lattice(rng), uniform_int(rng, -1000, 1000)));
  }
  expect_all_zero<Incircle>(cases);
  expect_matches_reference<Incircle>(std::vector<Case<dvec2, 4>>(cases.begin(), cases.begin() + 2000));
}

TEST(PredicatesIncircle, PermutationSymmetry) {
  expect_permutation_symmetry<Incircle>(near_cocircular_cases(14, 5000));
}

} // namespace
