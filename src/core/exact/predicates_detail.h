#pragma once
// Private to the exact predicates (predicates2.cpp, predicates3.cpp): the
// scheme they share, its constants and the helpers of its stages.
//
// Exact geometric predicates after J. R. Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates" (1997).
//
// Each predicate has three stages:
//
//  A. A floating-point filter. The determinant is evaluated in plain double
//     arithmetic on coordinate differences, together with its "permanent"
//     (the same expression with every product replaced by its absolute
//     value). Shewchuk proves that, barring overflow and underflow,
//     |computed - exact| <= bound * permanent with the constants below; when
//     the computed value is larger than that, its sign is the exact sign.
//     This path does no allocation and no branching beyond the final test.
//
//  B. Shewchuk's second stage: the determinant of the *rounded* differences,
//     computed exactly with floating-point expansions. If no difference was
//     rounded (lattices, dyadic or nearby coordinates) it is the exact
//     determinant; otherwise its estimate decides when it clears Shewchuk's
//     stage-B bound.
//
//  C. Otherwise, a fully exact evaluation from the input coordinates. They
//     are first rescaled by a power of two, which is exact and leaves the sign
//     of every determinant unchanged (they are homogeneous), so that nothing
//     can overflow; then, if all coordinate differences to the last point are
//     exact, the points are translated so that the last one sits at the origin
//     (cheaper: most terms vanish). The determinant is expanded as a
//     polynomial in those coordinates and summed exactly.
//
// The expansion arithmetic is in expansion.h. (Shewchuk's third adaptive
// stage, a first-order correction evaluated in floating point, is not
// implemented: undecided calls go straight to the exact stage.)
//
// Overflow in the filter only produces inf or NaN, which fail its test and
// send the call to the exact stage. Underflow is kept out of the filter and of
// stage B by a lower bound on the permanent (kMinPermanent*): below it the
// call goes to the rescaled exact stage. The ranges within which all of this is proven exact
// are documented in predicates.h.
//
// The files that include this header must be compiled with strict IEEE
// double semantics (-fno-fast-math -ffp-contract=off, see CMakeLists.txt) and
// run in the default round-to-nearest-even mode. On x86-64, double arithmetic
// is SSE2, so there is no x87 extended precision to worry about. As in
// expansion.h, everything here has internal linkage, so each of those files
// compiles its own copy with its own flags.
#include "core/exact/expansion.h"
#include "core/exact/predicates_filters.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace vdt::predicates {
namespace {

// ---------------------------------------------------------------------------
// Filter constants.

// Stage A's constants, shared with the inline filters (predicates_filters.h).
using filter::kEpsilon;
using filter::kIncircleBound;
using filter::kInsphereBound;
using filter::kOrient2dBound;
using filter::kOrient3dBound;

// Shewchuk's stage-B bounds: the error, relative to the same permanent, of the
// exact determinant of the rounded differences (and of its estimate) with
// respect to the true determinant.
constexpr double kOrient2dBoundB = (2.0 + 12.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBoundB = (3.0 + 28.0 * kEpsilon) * kEpsilon;
constexpr double kIncircleBoundB = (4.0 + 48.0 * kEpsilon) * kEpsilon;
constexpr double kInsphereBoundB = (5.0 + 72.0 * kEpsilon) * kEpsilon;

// Underflow guard. Shewchuk's bound assumes that no operation underflows. If
// all coordinates are multiples of 2^g, every nonzero degree-k intermediate of
// the filter is at least 2^(g k) in magnitude, so nothing is subnormal when
// 2^(g d) >= 2^-1022 (d the degree of the determinant). That holds
//  (a) when every nonzero |coordinate| is at least 2^-L, for
//      d (L + 52) <= 1022 (L = 450, 280, 200, 150 for d = 2, 3, 4, 5), or
//  (b) when the filter is trusted only for permanents above F = 2^(-64 d) and
//      the nonzero |coordinates| of the call lie within a factor 2^S of each
//      other, for S <= (1022 - log2 C) / d - 118, C being the number of terms
//      of the permanent in units of (2 max|coordinate|)^d (2, 6, 12, 72 for
//      orient2d, orient3d, incircle, insphere): S = 390, 220, 135, 85.
// Below F (coordinate differences below ~5e-20) the call goes to the exact
// stage, which rescales first; that is rare and costs only speed.
//
// Stage B works on the same rounded differences with exact arithmetic, so the
// same argument keeps it clear of underflow; an upper limit on the permanent
// keeps its exact intermediates (all bounded by a few times the permanent)
// clear of overflow.
using filter::kMinPermanent2;
using filter::kMinPermanent3;
using filter::kMinPermanent4;
using filter::kMinPermanent5;
constexpr double kMaxPermanent = 0x1p1020;

// Exact stage: the largest |coordinate| is scaled into [2^(t-1), 2^t). With
// translated coordinates bounded by B = 2^(t+1), every exact intermediate is
// bounded by (number of monomials) * B^d, which these choices keep below
// 2^1015 (orient2d: 6 B^2; incircle: 48 B^4; orient3d: 24 B^3;
// insphere: 360 B^5), leaving room for the transient values inside Two-Sum.
//
// At the other end, all scaled coordinates are multiples of some 2^g, so every
// component of a degree-k expansion is a multiple of 2^(g k). As long as
// 2^(g d) >= 2^-1022, no component is subnormal and every Two-Product error
// term is representable, so the whole stage is exact. With the smallest
// nonzero |coordinate| a factor 2^S below the largest, g >= t - 53 - S, which
// gives S <= t - 53 + 1022 / d: 958 (orient2d), 452 (incircle), 617
// (orient3d), 351 (insphere). predicates.h states the resulting guarantees.
constexpr int kScaleOrient2d = 500;
constexpr int kScaleIncircle = 250;
constexpr int kScaleOrient3d = 330;
constexpr int kScaleInsphere = 200;

// ---------------------------------------------------------------------------
// Determinants as polynomials in (scaled, possibly translated) coordinates.
//
// cross(p, q) = px qy - qx py. The 2D orientation
//   O(p, q, r) = det[[px py 1], [qx qy 1], [rx ry 1]]
//              = cross(p, q) + cross(q, r) - cross(p, r)
// equals Shewchuk's orient2d, and every larger determinant is expanded along
// one column down to these.

struct Point2 {
  double x, y;
};
struct Point3 {
  double x, y, z;
};

template <class P> Expansion<4> cross(const P& p, const P& q) {
  return product(p.x, q.y) - product(q.x, p.y);
}

// O(p, q, r) from precomputed crosses pq = cross(p, q), qr, pr.
inline Expansion<12> orientFromCrosses(const Expansion<4>& pq, const Expansion<4>& qr,
                                       const Expansion<4>& pr) {
  return compressed((pq + qr) - pr);
}

// The magnitude of the largest coordinate, its binary exponent and a
// power-of-two scaling: all helpers for normalize() below.
inline double pow2(int k) {
  // 2^k for k in [-1022, 1023], built from its bit pattern.
  k = std::clamp(k, -1022, 1023);
  return std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}

// Multiplies x by 2^k exactly (unless the result is subnormal, which only
// happens when the inputs of one call span more than the guaranteed range).
inline double scaleByPow2(double x, int k) {
  if (k > 1023) {
    return (x * pow2(1023)) * pow2(k - 1023);
  }
  return x * pow2(k);
}

// Rescales the K points (D coordinates each, stored contiguously) so that the
// largest |coordinate| lies in [2^(t-1), 2^t), then, if every difference to
// the last point is exact, translates the last point to the origin. Returns
// false if all coordinates are zero (all determinants vanish).
template <std::size_t K, std::size_t D> bool normalize(double (&p)[K][D], int t) {
  double max_abs = 0.0;
  for (auto& point : p) {
    for (double v : point) {
      max_abs = std::max(max_abs, std::fabs(v));
    }
  }
  if (!(max_abs > 0.0)) {
    return false;
  }
  int exponent = 0;
  static_cast<void>(std::frexp(max_abs, &exponent)); // max_abs in [2^(e-1), 2^e)
  exponent = std::clamp(exponent, -1100, 1100);      // only non-finite input gets clamped
  const int shift = t - exponent;
  if (shift != 0) {
    for (auto& point : p) {
      for (double& v : point) {
        v = scaleByPow2(v, shift);
      }
    }
  }

  double diff[K - 1][D];
  for (std::size_t i = 0; i + 1 < K; ++i) {
    for (std::size_t d = 0; d < D; ++d) {
      double tail = 0.0;
      twoDiff(p[i][d], p[K - 1][d], diff[i][d], tail);
      if (tail != 0.0) {
        return true; // keep the scaled original coordinates
      }
    }
  }
  for (std::size_t i = 0; i + 1 < K; ++i) {
    for (std::size_t d = 0; d < D; ++d) {
      p[i][d] = diff[i][d];
    }
  }
  for (std::size_t d = 0; d < D; ++d) {
    p[K - 1][d] = 0.0;
  }
  return true;
}

// ---------------------------------------------------------------------------
// Stage B (Shewchuk): the determinant of the rounded differences, computed
// exactly. It is the exact result when no difference was rounded (lattices,
// nearby points); otherwise its estimate decides when it clears the stage-B
// bound. Everything else goes to the exact stage.

// x - y as a rounded difference and its rounding error.
struct Difference {
  double value = 0.0;
  double tail = 0.0;
};
inline Difference difference(double x, double y) {
  Difference d;
  twoDiff(x, y, d.value, d.tail);
  return d;
}

template <std::size_t N> bool tailsVanish(const Difference (&d)[N]) {
  bool vanish = true;
  for (const Difference& x : d) {
    vanish &= x.tail == 0.0;
  }
  return vanish;
}

// Returns the sign, or 2 when stage B cannot decide.
template <std::size_t N, std::size_t M>
int stageBSign(const Expansion<N>& det, const Difference (&d)[M], double bound) {
  if (tailsVanish(d)) {
    return det.sign();
  }
  const double estimate = det.estimate();
  if (estimate > bound || -estimate > bound) {
    return signOf(estimate);
  }
  return 2;
}

inline bool stageBApplies(double permanent, double min_permanent) {
  return permanent > min_permanent && permanent < kMaxPermanent;
}

} // namespace
} // namespace vdt::predicates
