// Exact predicates: cross-checked against CGAL's exact predicates (Epick)
// on random, nearly degenerate, exactly degenerate and "classroom" inputs,
// plus permutation symmetries and power-of-two rescaling.
#include "core/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

namespace pred = vdt::predicates;
using glm::dvec2;
using glm::dvec3;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Rng = std::mt19937_64;

// ---------------------------------------------------------------------------
// The four predicates behind one interface: ours, CGAL's (mapped to our sign
// conventions) and the naive double-precision determinant.

template <class Point, std::size_t N> using Case = std::array<Point, N>;

struct Orient2d {
  using Point = dvec2;
  static constexpr std::size_t kArity = 3;
  static constexpr const char* kName = "orient2d";
  static int ours(const Case<dvec2, 3>& p) { return pred::orient2d(p[0], p[1], p[2]); }
  // CGAL::orientation is POSITIVE for a left turn (counter-clockwise): same.
  static int ref(const Case<dvec2, 3>& p) {
    return static_cast<int>(CGAL::orientation(
        Kernel::Point_2(p[0].x, p[0].y), Kernel::Point_2(p[1].x, p[1].y), Kernel::Point_2(p[2].x, p[2].y)));
  }
  static double naive(const Case<dvec2, 3>& p) {
    const dvec2 a = p[0] - p[2];
    const dvec2 b = p[1] - p[2];
    return a.x * b.y - a.y * b.x;
  }
};

struct Incircle {
  using Point = dvec2;
  static constexpr std::size_t kArity = 4;
  static constexpr const char* kName = "incircle";
  static int ours(const Case<dvec2, 4>& p) { return pred::incircle(p[0], p[1], p[2], p[3]); }
  // CGAL::side_of_oriented_circle is ON_POSITIVE_SIDE inside a counter-clockwise
  // circle, i.e. the sign of the same lifted determinant: same.
  static int ref(const Case<dvec2, 4>& p) {
    return static_cast<int>(
        CGAL::side_of_oriented_circle(Kernel::Point_2(p[0].x, p[0].y), Kernel::Point_2(p[1].x, p[1].y),
                                      Kernel::Point_2(p[2].x, p[2].y), Kernel::Point_2(p[3].x, p[3].y)));
  }
  static double naive(const Case<dvec2, 4>& p) {
    const dvec2 a = p[0] - p[3];
    const dvec2 b = p[1] - p[3];
    const dvec2 c = p[2] - p[3];
    return (a.x * a.x + a.y * a.y) * (b.x * c.y - c.x * b.y) +
           (b.x * b.x + b.y * b.y) * (c.x * a.y - a.x * c.y) +
           (c.x * c.x + c.y * c.y) * (a.x * b.y - b.x * a.y);
  }
};

struct Orient3d {
  using Point = dvec3;
  static constexpr std::size_t kArity = 4;
  static constexpr const char* kName = "orient3d";
  static int ours(const Case<dvec3, 4>& p) { return pred::orient3d(p[0], p[1], p[2], p[3]); }
  // CGAL::orientation(p, q, r, s) is the sign of det[q-p, r-p, s-p], which is
  // minus Shewchuk's det[p-s, q-s, r-s].
  static int ref(const Case<dvec3, 4>& p) {
    return -static_cast<int>(CGAL::orientation(point(p[0]), point(p[1]), point(p[2]), point(p[3])));
  }
  static double naive(const Case<dvec3, 4>& p) {
    const dvec3 a = p[0] - p[3];
    const dvec3 b = p[1] - p[3];
    const dvec3 c = p[2] - p[3];
    return a.z * (b.x * c.y - c.x * b.y) + b.z * (c.x * a.y - a.x * c.y) + c.z * (a.x * b.y - b.x * a.y);
  }
  static Kernel::Point_3 point(const dvec3& v) { return {v.x, v.y, v.z}; }
};

struct Insphere {
  using Point = dvec3;
  static constexpr std::size_t kArity = 5;
  static constexpr const char* kName = "insphere";
  static int ours(const Case<dvec3, 5>& p) { return pred::insphere(p[0], p[1], p[2], p[3], p[4]); }
  // CGAL::side_of_oriented_sphere is positive inside when CGAL's orientation
  // of (p, q, r, s) is positive, i.e. when our orient3d is negative.
  static int ref(const Case<dvec3, 5>& p) {
    return -static_cast<int>(CGAL::side_of_oriented_sphere(Orient3d::point(p[0]), Orient3d::point(p[1]),
                                                           Orient3d::point(p[2]), Orient3d::point(p[3]),
                                                           Orient3d::point(p[4])));
  }
  // det[[p-e, |p-e|^2]] for p = a, b, c, d, expanded along the lift column.
  static double naive(const Case<dvec3, 5>& p) {
    std::array<dvec3, 4> d;
    std::array<double, 4> lift;
    for (std::size_t i = 0; i < 4; ++i) {
      d[i] = p[i] - p[4];
      lift[i] = d[i].x * d[i].x + d[i].y * d[i].y + d[i].z * d[i].z;
    }
    const auto det3 = [&](std::size_t i, std::size_t j, std::size_t k) {
      return d[i].z * (d[j].x * d[k].y - d[k].x * d[j].y) + d[j].z * (d[k].x * d[i].y - d[i].x * d[k].y) +
             d[k].z * (d[i].x * d[j].y - d[j].x * d[i].y);
    };
    return (lift[3] * det3(0, 1, 2) - lift[2] * det3(0, 1, 3)) +
           (lift[1] * det3(0, 2, 3) - lift[0] * det3(1, 2, 3));
  }
};

int sign_of(double v) {
  return (v > 0.0) - (v < 0.0);
}

std::string describe(const dvec2& p) {
  std::ostringstream out;
  out << std::hexfloat << "(" << p.x << ", " << p.y << ")";
  return out.str();
}
std::string describe(const dvec3& p) {
  std::ostringstream out;
  out << std::hexfloat << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}
template <class Point, std::size_t N> std::string describe(const Case<Point, N>& c) {
  std::string s;
  for (const Point& p : c) {
    s += describe(p) + " ";
  }
  return s;
}

// Expects ours == CGAL on every case; reports the first few mismatches.
template <class P>
void expect_matches_reference(const std::vector<Case<typename P::Point, P::kArity>>& cases) {
  std::size_t mismatches = 0;
  for (const auto& c : cases) {
    const int ours = P::ours(c);
    const int ref = P::ref(c);
    if (ours != ref && ++mismatches <= 5) {
      ADD_FAILURE() << P::kName << " = " << ours << ", CGAL says " << ref << " for " << describe(c);
    }
  }
  EXPECT_EQ(mismatches, 0u) << "out of " << cases.size() << " cases";
}

template <class P> void expect_all_zero(const std::vector<Case<typename P::Point, P::kArity>>& cases) {
  std::size_t nonzero = 0;
  for (const auto& c : cases) {
    const int ours = P::ours(c);
    if (ours != 0 && ++nonzero <= 5) {
      ADD_FAILURE() << P::kName << " = " << ours << " for the degenerate " << describe(c)
                    << " (CGAL: " << P::ref(c) << ")";
    }
  }
  EXPECT_EQ(nonzero, 0u) << "out of " << cases.size() << " cases";
}

// Every permutation of the arguments multiplies the sign by its parity.
template <class P>
void expect_permutation_symmetry(const std::vector<Case<typename P::Point, P::kArity>>& cases) {
  std::array<std::size_t, P::kArity> perm;
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  std::vector<std::pair<std::array<std::size_t, P::kArity>, int>> perms;
  do {
    int parity = 1;
    for (std::size_t i = 0; i < P::kArity; ++i) {
      for (std::size_t j = i + 1; j < P::kArity; ++j) {
        if (perm[i] > perm[j]) {
          parity = -parity;
        }
      }
    }
    perms.emplace_back(perm, parity);
  } while (std::next_permutation(perm.begin(), perm.end()));

  std::size_t failures = 0;
  for (const auto& c : cases) {
    const int base = P::ours(c);
    for (const auto& [indices, parity] : perms) {
      Case<typename P::Point, P::kArity> permuted;
      for (std::size_t i = 0; i < P::kArity; ++i) {
        permuted[i] = c[indices[i]];
      }
      if (P::ours(permuted) != parity * base && ++failures <= 5) {
        ADD_FAILURE() << P::kName << " changes by other than the permutation parity on " << describe(c);
      }
    }
  }
  EXPECT_EQ(failures, 0u);
}

// ---------------------------------------------------------------------------
// Input generators.

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// x moved by `ulps` representable doubles (zero stays zero, so that the
// magnitude range of a case is not blown up by a subnormal).
double nudge(double x, int ulps) {
  if (x == 0.0) {
    return x;
  }
  const double toward =
      ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i) {
    x = std::nextafter(x, toward);
  }
  return x;
}

void perturb(Rng& rng, double& x, int max_ulps) {
  if (uniform_int(rng, 0, 1) == 1) {
    x = nudge(x, uniform_int(rng, -max_ulps, max_ulps));
  }
}
void perturb(Rng& rng, dvec2& p, int max_ulps) {
  perturb(rng, p.x, max_ulps);
  perturb(rng, p.y, max_ulps);
}
void perturb(Rng& rng, dvec3& p, int max_ulps) {
  perturb(rng, p.x, max_ulps);
  perturb(rng, p.y, max_ulps);
  perturb(rng, p.z, max_ulps);
}

dvec2 random_point2(Rng& rng, double mag) {
  return {uniform(rng, -mag, mag), uniform(rng, -mag, mag)};
}
dvec3 random_point3(Rng& rng, double mag) {
  return {uniform(rng, -mag, mag), uniform(rng, -mag, mag), uniform(rng, -mag, mag)};
}

template <class P>
std::vector<Case<typename P::Point, P::kArity>> random_cases(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  std::vector<Case<typename P::Point, P::kArity>> cases(n);
  for (auto& c : cases) {
    for (auto& p : c) {
      if constexpr (std::is_same_v<typename P::Point, dvec2>) {
        p = random_point2(rng, 1.0);
      } else {
        p = random_point3(rng, 1.0);
      }
    }
  }
  return cases;
}

template <class Point, std::size_t N> void shuffle_and_perturb(Rng& rng, Case<Point, N>& c, int max_ulps) {
  std::shuffle(c.begin(), c.end(), rng);
  for (auto& p : c) {
    perturb(rng, p, max_ulps);
  }
}

// Magnitudes at which near-degenerate families are generated; products of
// coordinates overflow or underflow at the extremes, the predicates must not.
constexpr std::array<double, 9> kMagnitudes = {1.0, 1e-300, 1e-150, 1e-40, 1e-8, 1e8, 1e40, 1e150, 1e300};

// Three points near a line: either on y = k x or on a line through two random
// points, rounded, then perturbed by a few ulps.
std::vector<Case<dvec2, 3>> near_collinear_cases(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  std::vector<Case<dvec2, 3>> cases(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double mag = kMagnitudes[i % kMagnitudes.size()];
    auto& c = cases[i];
    if (uniform_int(rng, 0, 1) == 0) {
      const double k = uniform(rng, -4.0, 4.0);
      for (auto& p : c) {
        const double x = uniform(rng, -mag, mag);
        p = {x, k * x};
      }
    } else {
      const dvec2 a = random_point2(rng, mag);
      const dvec2 b = random_point2(rng, mag);
      const double t = uniform(rng, -1.5, 2.5);
      c = {a, b, a + t * (b - a)};
    }
    shuffle_and_perturb(rng, c, 3);
  }
  return cases;
}

// Four points near a circle: center + r (cos, sin), rounded and perturbed.
std::vector<Case<dvec2, 4>> near_cocircular_cases(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  std::vector<Case<dvec2, 4>> cases(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double mag = kMagnitudes[i % kMagnitudes.size()];
    const dvec2 center = random_point2(rng, mag);
    const double r = uniform(rng, 0.1, 1.0) * mag;
    for (auto& p : cases[i]) {
      const double theta = uniform(rng, 0.0, 2.0 * std::numbers::pi);
      p = center + r * dvec2(std::cos(theta), std::sin(theta));
    }
    shuffle_and_perturb(rng, cases[i], 3);
  }
  return cases;
}

// Four points near a plane: d = a + s (b - a) + t (c - a), or all on
// z = alpha x + beta y; rounded and perturbed.
std::vector<Case<dvec3, 4>> near_coplanar_cases(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  std::vector<Case<dvec3, 4>> cases(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double mag = kMagnitudes[i % kMagnitudes.size()];
    auto& c = cases[i];
    if (uniform_int(rng, 0, 1) == 0) {
      const double alpha = uniform(rng, -2.0, 2.0);
      const double beta = uniform(rng, -2.0, 2.0);
      for (auto& p : c) {
        const double x = uniform(rng, -mag, mag);
        const double y = uniform(rng, -mag, mag);
        p = {x, y, alpha * x + beta * y};
      }
    } else {
      const dvec3 a = random_point3(rng, mag);
      const dvec3 b = random_point3(rng, mag);
      const dvec3 cc = random_point3(rng, mag);
      const double s = uniform(rng, -1.0, 2.0);
      const double t = uniform(rng, -1.0, 2.0);
      c = {a, b, cc, a + s * (b - a) + t * (cc - a)};
    }
    shuffle_and_perturb(rng, c, 3);
  }
  return cases;
}

// Five points near a sphere: center + r * (random unit vector).
std::vector<Case<dvec3, 5>> near_cospherical_cases(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  std::normal_distribution<double> gauss;
  std::vector<Case<dvec3, 5>> cases(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double mag = kMagnitudes[i % kMagnitudes.size()];
    const dvec3 center = random_point3(rng, mag);
    const double r = uniform(rng, 0.1, 1.0) * mag;
    for (auto& p : cases[i]) {
      dvec3 dir(gauss(rng), gauss(rng), gauss(rng));
      dir /= std::sqrt(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
      p = center + r * dir;
    }
    shuffle_and_perturb(rng, cases[i], 3);
  }
  return cases;
}

// Integer lattice points with x^2 + y^2 = r2 (2D) or x^2 + y^2 + z^2 = r2.
std::vector<dvec2> circle_lattice_points(int r2) {
  std::vector<dvec2> points;
  for (int x = -r2; x <= r2; ++x) {
    for (int y = -r2; y <= r2; ++y) {
      if (x * x + y * y == r2) {
        points.emplace_back(x, y);
      }
    }
  }
  return points;
}
std::vector<dvec3> sphere_lattice_points(int r2) {
  std::vector<dvec3> points;
  for (int x = -r2; x <= r2; ++x) {
    for (int y = -r2; y <= r2; ++y) {
      for (int z = -r2; z <= r2; ++z) {
        if (x * x + y * y + z * z == r2) {
          points.emplace_back(x, y, z);
        }
      }
    }
  }
  return points;
}

// k distinct random elements of `pool`.
template <class Point, std::size_t N> Case<Point, N> pick_distinct(Rng& rng, const std::vector<Point>& pool) {
  std::vector<std::size_t> indices(pool.size());
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  std::shuffle(indices.begin(), indices.end(), rng);
  Case<Point, N> c;
  for (std::size_t i = 0; i < N; ++i) {
    c[i] = pool[indices[i]];
  }
  return c;
}

// Multiplies every coordinate by 2^e (exact for the magnitudes used here).
template <class Point, std::size_t N> Case<Point, N> scaled(Case<Point, N> c, int e) {
  for (auto& p : c) {
    p = std::ldexp(1.0, e) * p;
  }
  return c;
}

// A dyadic rational k / 2^20 in [-2, 3].
double dyadic(Rng& rng) {
  return std::ldexp(static_cast<double>(uniform_int(rng, -(2 << 20), 3 << 20)), -20);
}

dvec2 lattice2(Rng& rng, int r) {
  return {uniform_int(rng, -r, r), uniform_int(rng, -r, r)};
}
dvec3 lattice3(Rng& rng, int r) {
  return {uniform_int(rng, -r, r), uniform_int(rng, -r, r), uniform_int(rng, -r, r)};
}

// Exactly degenerate configurations, in random order. All coordinates are
// multiples of 2^-20 below 2^14 in magnitude, so scaling them by 2^e is exact
// for e in [-1000, 1000].

// c = a + t (b - a) with small integer a, b and dyadic t: exact.
Case<dvec2, 3> collinear_dyadic(Rng& rng) {
  const dvec2 a = lattice2(rng, 1000);
  const dvec2 b = lattice2(rng, 1000);
  Case<dvec2, 3> c = {a, b, a + dyadic(rng) * (b - a)};
  std::shuffle(c.begin(), c.end(), rng);
  return c;
}

// Four distinct lattice points on a circle of radius 5, 25 or 65 around an
// integer center.
Case<dvec2, 4> cocircular_lattice(Rng& rng) {
  static const std::array<std::vector<dvec2>, 3> circles = {
      circle_lattice_points(25), circle_lattice_points(625), circle_lattice_points(4225)};
  Case<dvec2, 4> c = pick_distinct<dvec2, 4>(rng, circles[static_cast<std::size_t>(uniform_int(rng, 0, 2))]);
  const dvec2 shift = lattice2(rng, 1000);
  for (auto& p : c) {
    p += shift;
  }
  return c;
}

// d = a + s (b - a) + t (c - a) with small integer a, b, c and dyadic s, t.
Case<dvec3, 4> coplanar_dyadic(Rng& rng) {
  const dvec3 a = lattice3(rng, 1000);
  const dvec3 b = lattice3(rng, 1000);
  const dvec3 c = lattice3(rng, 1000);
  Case<dvec3, 4> k = {a, b, c, a + dyadic(rng) * (b - a) + dyadic(rng) * (c - a)};
  std::shuffle(k.begin(), k.end(), rng);
  return k;
}

// Five distinct lattice points on a sphere of radius 3 ((1,2,2), (3,0,0), ...),
// 7 or 9 around an integer center.
Case<dvec3, 5> cospherical_lattice(Rng& rng) {
  static const std::array<std::vector<dvec3>, 3> spheres = {
      sphere_lattice_points(9), sphere_lattice_points(49), sphere_lattice_points(81)};
  Case<dvec3, 5> c = pick_distinct<dvec3, 5>(rng, spheres[static_cast<std::size_t>(uniform_int(rng, 0, 2))]);
  const dvec3 shift = lattice3(rng, 1000);
  for (auto& p : c) {
    p += shift;
  }
  return c;
}

template <class P> Case<typename P::Point, P::kArity> degenerate_case(Rng& rng) {
  if constexpr (std::is_same_v<P, Orient2d>) {
    return collinear_dyadic(rng);
  } else if constexpr (std::is_same_v<P, Incircle>) {
    return cocircular_lattice(rng);
  } else if constexpr (std::is_same_v<P, Orient3d>) {
    return coplanar_dyadic(rng);
  } else {
    return cospherical_lattice(rng);
  }
}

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
    naive_wrong += sign_of(Orient2d::naive(c)) != Orient2d::ref(c);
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
    naive_wrong += sign_of(Incircle::naive(c)) != Incircle::ref(c);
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
    naive_wrong += sign_of(Orient3d::naive(c)) != Orient3d::ref(c);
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
    naive_wrong += sign_of(Insphere::naive(c)) != Insphere::ref(c);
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
