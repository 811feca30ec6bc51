#pragma once
// Shared by the predicate tests: the four predicates behind one interface
// (ours, CGAL's reference and the naive determinant) and the checks run on
// batches of cases.
#include "core/exact/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace vdt::predicates::testing {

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

inline int signOf(double v) {
  return (v > 0.0) - (v < 0.0);
}

inline std::string describe(const dvec2& p) {
  std::ostringstream out;
  out << std::hexfloat << "(" << p.x << ", " << p.y << ")";
  return out.str();
}
inline std::string describe(const dvec3& p) {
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

} // namespace vdt::predicates::testing
