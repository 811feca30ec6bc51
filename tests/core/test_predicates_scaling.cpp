// Exact predicates on inputs that exercise all four at once: coincident and
// all-zero points, power-of-two rescaling, and mixed and extreme magnitudes,
// cross-checked against CGAL's exact predicates (Epick).
#include "predicate_test_generators.h"
#include "predicate_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace {

using namespace vdt::predicates::testing;

// ---------------------------------------------------------------------------
// Coincident and all-zero points.

TEST(PredicatesConventions, CoincidentAndZeroPoints) {
  const dvec2 p(0.1, 0.7);
  EXPECT_EQ(pred::orient2d(p, p, p), 0);
  EXPECT_EQ(pred::orient2d({0, 0}, {0, 0}, {0, 0}), 0);
  EXPECT_EQ(pred::incircle(p, p, {0.3, 0.2}, {0.9, 0.1}), 0);
  const dvec3 q(0.1, 0.7, 0.3);
  EXPECT_EQ(pred::orient3d(q, q, {1, 2, 3}, {3, 1, 2}), 0);
  EXPECT_EQ(pred::insphere(q, {1, 2, 3}, q, {3, 1, 2}, {2, 2, 2}), 0);
  EXPECT_EQ(pred::insphere({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}), 0);
}

// ---------------------------------------------------------------------------
// Magnitudes: power-of-two rescaling never changes a sign, from the subnormal
// boundary to the overflow boundary, and each rescaled input still agrees
// with CGAL. This sweeps the filter's overflow and underflow guards and the
// exact stage's rescaling.

template <class P>
void expect_scale_invariance(const std::vector<Case<typename P::Point, P::kArity>>& base, int min_e,
                             int max_e) {
  std::size_t failures = 0;
  for (const auto& c : base) {
    const int expected = P::ref(c);
    for (int e = min_e; e <= max_e; e += 13) {
      const auto s = scaled(c, e);
      const int ours = P::ours(s);
      if ((ours != expected || P::ref(s) != expected) && ++failures <= 5) {
        ADD_FAILURE() << P::kName << " = " << ours << ", expected " << expected << " after scaling by 2^" << e
                      << ": " << describe(s);
      }
    }
  }
  EXPECT_EQ(failures, 0u);
}

// Exactly degenerate configurations moved off degeneracy by a few ulps:
// coordinates stay multiples of 2^-73 below 2^14, so scaling by 2^e is exact
// for e in [-949, 1009].
template <class P>
std::vector<Case<typename P::Point, P::kArity>> nudged_degenerate_cases(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  std::vector<Case<typename P::Point, P::kArity>> cases(n);
  for (auto& c : cases) {
    c = degenerate_case<P>(rng);
    for (auto& p : c) {
      perturb(rng, p, 2);
    }
  }
  return cases;
}

TEST(PredicatesScaling, Orient2dSignIsScaleInvariant) {
  expect_scale_invariance<Orient2d>(nudged_degenerate_cases<Orient2d>(41, 300), -949, 1009);
}
TEST(PredicatesScaling, IncircleSignIsScaleInvariant) {
  expect_scale_invariance<Incircle>(nudged_degenerate_cases<Incircle>(42, 300), -949, 1009);
}
TEST(PredicatesScaling, Orient3dSignIsScaleInvariant) {
  expect_scale_invariance<Orient3d>(nudged_degenerate_cases<Orient3d>(43, 300), -949, 1009);
}
TEST(PredicatesScaling, InsphereSignIsScaleInvariant) {
  expect_scale_invariance<Insphere>(nudged_degenerate_cases<Insphere>(44, 100), -949, 1009);
}

// True if every nonzero |coordinate| lies in [2^lo, 2^hi]: guarantee (a) of
// predicates.h.
template <class Point, std::size_t N> bool within(const Case<Point, N>& c, int lo, int hi) {
  for (const Point& p : c) {
    for (glm::length_t d = 0; d < p.length(); ++d) {
      const double v = std::fabs(p[d]);
      if (v != 0.0 && (v < std::ldexp(1.0, lo) || v > std::ldexp(1.0, hi))) {
        return false;
      }
    }
  }
  return true;
}

// Nearly degenerate inputs whose coordinates mix magnitudes across the whole
// range of guarantee (a) in predicates.h: points on lines / planes through the
// origin, each point at its own scale; and random points with a random
// exponent per coordinate.
TEST(PredicatesScaling, MixedMagnitudesMatchCgal) {
  Rng rng(45);
  const auto random_magnitude = [&](int lo, int hi) {
    return std::ldexp(uniform(rng, 1.0, 2.0), uniform_int(rng, lo, hi)) *
           (uniform_int(rng, 0, 1) ? 1.0 : -1.0);
  };
  std::vector<Case<dvec2, 3>> lines;
  for (int i = 0; i < 20000; ++i) {
    const double k = random_magnitude(-20, 20);
    Case<dvec2, 3> c;
    for (auto& p : c) {
      const double x = random_magnitude(-420, 470);
      p = {x, k * x};
    }
    shuffle_and_perturb(rng, c, 2);
    ASSERT_TRUE(within(c, -450, 500));
    lines.push_back(c);
  }
  expect_matches_reference<Orient2d>(lines);

  std::vector<Case<dvec3, 4>> planes;
  while (planes.size() < 20000) {
    const double alpha = random_magnitude(-10, 10);
    const double beta = random_magnitude(-10, 10);
    Case<dvec3, 4> c;
    for (auto& p : c) {
      const int e = uniform_int(rng, -260, 318);
      const double x = random_magnitude(e - 5, e);
      const double y = random_magnitude(e - 5, e);
      p = {x, y, alpha * x + beta * y};
    }
    shuffle_and_perturb(rng, c, 2);
    if (within(c, -280, 335)) { // z = alpha x + beta y may cancel below the range
      planes.push_back(c);
    }
  }
  expect_matches_reference<Orient3d>(planes);

  // Random (not degenerate) points with a random exponent per coordinate.
  std::vector<Case<dvec2, 4>> circles;
  for (int i = 0; i < 20000; ++i) {
    Case<dvec2, 4> c;
    for (auto& p : c) {
      p = {random_magnitude(-200, 249), random_magnitude(-200, 249)};
    }
    ASSERT_TRUE(within(c, -200, 250));
    circles.push_back(c);
  }
  expect_matches_reference<Incircle>(circles);
  std::vector<Case<dvec3, 5>> spheres;
  for (int i = 0; i < 20000; ++i) {
    Case<dvec3, 5> c;
    for (auto& p : c) {
      p = {random_magnitude(-150, 199), random_magnitude(-150, 199), random_magnitude(-150, 199)};
    }
    ASSERT_TRUE(within(c, -150, 200));
    spheres.push_back(c);
  }
  expect_matches_reference<Insphere>(spheres);
}

// Coordinates at the overflow and subnormal boundaries (guarantee (b): the
// magnitudes within each call are close together).
TEST(PredicatesScaling, ExtremeMagnitudesMatchCgal) {
  const double big = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  std::vector<Case<dvec2, 3>> orient;
  orient.push_back({dvec2(big, big / 2), dvec2(-big, -big / 2), dvec2(0, std::ldexp(1.0, 700))});
  orient.push_back({dvec2(big, big), dvec2(-big, -big), dvec2(big / 3, big / 3)});
  orient.push_back({dvec2(3 * tiny, 5 * tiny), dvec2(6 * tiny, 10 * tiny), dvec2(9 * tiny, 15 * tiny)});
  orient.push_back({dvec2(3 * tiny, 5 * tiny), dvec2(6 * tiny, 10 * tiny), dvec2(9 * tiny, 16 * tiny)});
  orient.push_back({dvec2(big, 0), dvec2(0, big), dvec2(big / 2, big / 2)});
  orient.push_back({dvec2(big, 0), dvec2(0, big), dvec2(nudge(big / 2, 1), big / 2)});
  expect_matches_reference<Orient2d>(orient);
  EXPECT_EQ(pred::orient2d(orient[1][0], orient[1][1], orient[1][2]), 0);
  EXPECT_EQ(pred::orient2d(orient[2][0], orient[2][1], orient[2][2]), 0);

  std::vector<Case<dvec2, 4>> circle;
  circle.push_back({dvec2(big, 0), dvec2(0, big), dvec2(-big, 0), dvec2(0, -big)});
  circle.push_back({dvec2(big, 0), dvec2(0, big), dvec2(-big, 0), dvec2(0, nudge(-big, 1))});
  circle.push_back(
      {dvec2(5 * tiny, 0), dvec2(3 * tiny, 4 * tiny), dvec2(0, 5 * tiny), dvec2(-4 * tiny, 3 * tiny)});
  circle.push_back(
      {dvec2(5 * tiny, 0), dvec2(3 * tiny, 4 * tiny), dvec2(0, 5 * tiny), dvec2(-4 * tiny, 4 * tiny)});
  expect_matches_reference<Incircle>(circle);
  EXPECT_EQ(pred::incircle(circle[0][0], circle[0][1], circle[0][2], circle[0][3]), 0);
  EXPECT_EQ(pred::incircle(circle[2][0], circle[2][1], circle[2][2], circle[2][3]), 0);

  std::vector<Case<dvec3, 4>> plane;
  plane.push_back({dvec3(big, 0, 0), dvec3(0, big, 0), dvec3(0, 0, big), dvec3(big / 4, big / 4, big / 2)});
  plane.push_back(
      {dvec3(big, 0, 0), dvec3(0, big, 0), dvec3(0, 0, big), dvec3(big / 4, big / 4, nudge(big / 2, -1))});
  plane.push_back({dvec3(tiny, 0, 0), dvec3(0, tiny, 0), dvec3(0, 0, tiny), dvec3(-tiny, tiny, tiny)});
  expect_matches_reference<Orient3d>(plane);
  EXPECT_EQ(pred::orient3d(plane[0][0], plane[0][1], plane[0][2], plane[0][3]), 0);
  EXPECT_EQ(pred::orient3d(plane[2][0], plane[2][1], plane[2][2], plane[2][3]), 0);

  std::vector<Case<dvec3, 5>> sphere;
  sphere.push_back(
      {dvec3(big, 0, 0), dvec3(0, big, 0), dvec3(0, 0, big), dvec3(-big, 0, 0), dvec3(0, -big, 0)});
  sphere.push_back(
      {dvec3(big, 0, 0), dvec3(0, big, 0), dvec3(0, 0, big), dvec3(-big, 0, 0), dvec3(0, nudge(-big, 1), 0)});
  sphere.push_back({dvec3(3 * tiny, 0, 0), dvec3(tiny, 2 * tiny, 2 * tiny), dvec3(2 * tiny, tiny, 2 * tiny),
                    dvec3(2 * tiny, 2 * tiny, tiny), dvec3(0, 3 * tiny, 0)});
  sphere.push_back({dvec3(3 * tiny, 0, 0), dvec3(tiny, 2 * tiny, 2 * tiny), dvec3(2 * tiny, tiny, 2 * tiny),
                    dvec3(2 * tiny, 2 * tiny, tiny), dvec3(0, 3 * tiny, tiny)});
  expect_matches_reference<Insphere>(sphere);
  EXPECT_EQ(pred::insphere(sphere[0][0], sphere[0][1], sphere[0][2], sphere[0][3], sphere[0][4]), 0);
  EXPECT_EQ(pred::insphere(sphere[2][0], sphere[2][1], sphere[2][2], sphere[2][3], sphere[2][4]), 0);
}

} // namespace
