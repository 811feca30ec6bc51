#pragma once
// Input generators for the predicate tests: random, nearly degenerate and
// exactly degenerate cases.
#include "predicate_test_util.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <type_traits>
#include <vector>

namespace vdt::predicates::testing {

// ---------------------------------------------------------------------------
// Input generators.

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// x moved by `ulps` representable doubles (zero stays zero, so that the
// magnitude range of a case is not blown up by a subnormal).
inline double nudge(double x, int ulps) {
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

inline void perturb(Rng& rng, double& x, int max_ulps) {
  if (uniform_int(rng, 0, 1) == 1) {
    x = nudge(x, uniform_int(rng, -max_ulps, max_ulps));
  }
}
inline void perturb(Rng& rng, dvec2& p, int max_ulps) {
  perturb(rng, p.x, max_ulps);
  perturb(rng, p.y, max_ulps);
}
inline void perturb(Rng& rng, dvec3& p, int max_ulps) {
  perturb(rng, p.x, max_ulps);
  perturb(rng, p.y, max_ulps);
  perturb(rng, p.z, max_ulps);
}

inline dvec2 random_point2(Rng& rng, double mag) {
  return {uniform(rng, -mag, mag), uniform(rng, -mag, mag)};
}
inline dvec3 random_point3(Rng& rng, double mag) {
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
inline constexpr std::array<double, 9> kMagnitudes = {1.0, 1e-300, 1e-150, 1e-40, 1e-8,
                                                      1e8, 1e40,   1e150,  1e300};

// Three points near a line: either on y = k x or on a line through two random
// points, rounded, then perturbed by a few ulps.
inline std::vector<Case<dvec2, 3>> near_collinear_cases(std::uint64_t seed, std::size_t n) {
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
inline std::vector<Case<dvec2, 4>> near_cocircular_cases(std::uint64_t seed, std::size_t n) {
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
inline std::vector<Case<dvec3, 4>> near_coplanar_cases(std::uint64_t seed, std::size_t n) {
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
inline std::vector<Case<dvec3, 5>> near_cospherical_cases(std::uint64_t seed, std::size_t n) {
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
inline std::vector<dvec2> circle_lattice_points(int r2) {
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
inline std::vector<dvec3> sphere_lattice_points(int r2) {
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
inline double dyadic(Rng& rng) {
  return std::ldexp(static_cast<double>(uniform_int(rng, -(2 << 20), 3 << 20)), -20);
}

inline dvec2 lattice2(Rng& rng, int r) {
  return {uniform_int(rng, -r, r), uniform_int(rng, -r, r)};
}
inline dvec3 lattice3(Rng& rng, int r) {
  return {uniform_int(rng, -r, r), uniform_int(rng, -r, r), uniform_int(rng, -r, r)};
}

// Exactly degenerate configurations, in random order. All coordinates are
// multiples of 2^-20 below 2^14 in magnitude, so scaling them by 2^e is exact
// for e in [-1000, 1000].

// c = a + t (b - a) with small integer a, b and dyadic t: exact.
inline Case<dvec2, 3> collinear_dyadic(Rng& rng) {
  const dvec2 a = lattice2(rng, 1000);
  const dvec2 b = lattice2(rng, 1000);
  Case<dvec2, 3> c = {a, b, a + dyadic(rng) * (b - a)};
  std::shuffle(c.begin(), c.end(), rng);
  return c;
}

// Four distinct lattice points on a circle of radius 5, 25 or 65 around an
// integer center.
inline Case<dvec2, 4> cocircular_lattice(Rng& rng) {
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
inline Case<dvec3, 4> coplanar_dyadic(Rng& rng) {
  const dvec3 a = lattice3(rng, 1000);
  const dvec3 b = lattice3(rng, 1000);
  const dvec3 c = lattice3(rng, 1000);
  Case<dvec3, 4> k = {a, b, c, a + dyadic(rng) * (b - a) + dyadic(rng) * (c - a)};
  std::shuffle(k.begin(), k.end(), rng);
  return k;
}

// Five distinct lattice points on a sphere of radius 3 ((1,2,2), (3,0,0), ...),
// 7 or 9 around an integer center.
inline Case<dvec3, 5> cospherical_lattice(Rng& rng) {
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

} // namespace vdt::predicates::testing
