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
// Expansions (sums of non-overlapping doubles, Shewchuk's representation) use
// Two-Product (std::fma gives the exact error term) and Two-Sum, drop zero
// components as they appear and are renormalised by Compress, so structured
// inputs give very short expansions. Storage is fixed-size on the stack, sized
// for the worst case. The sign of an expansion is the sign of its largest
// component. (Shewchuk's third adaptive stage, a first-order correction
// evaluated in floating point, is not implemented: undecided calls go
// straight to the exact stage.)
//
// Overflow in the filter only produces inf or NaN, which fail its test and
// send the call to the exact stage. Underflow is kept out of the filter and of
// stage B by a lower bound on the permanent (kMinPermanent*): below it the
// call goes to the rescaled exact stage. The ranges within which all of this is proven exact
// are documented in predicates.h.
//
// The file must be compiled with strict IEEE double semantics
// (-fno-fast-math -ffp-contract=off, see CMakeLists.txt) and run in the
// default round-to-nearest-even mode. On x86-64, double arithmetic is SSE2,
// so there is no x87 extended precision to worry about.
#include "predicates.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace vdt::predicates {
namespace {

// ---------------------------------------------------------------------------
// Filter constants.

// Half an ulp of 1: the relative rounding error of one operation.
constexpr double kEpsilon = 0x1p-53;

// Shewchuk's stage-A error bounds (relative to the permanent).
constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kIncircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;
constexpr double kInsphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon;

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
constexpr double kMinPermanent2 = 0x1p-128; // orient2d, degree 2
constexpr double kMinPermanent3 = 0x1p-192; // orient3d, degree 3
constexpr double kMinPermanent4 = 0x1p-256; // incircle, degree 4
constexpr double kMinPermanent5 = 0x1p-320; // insphere, degree 5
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

inline int sign_of(double value) {
  return (value > 0.0) - (value < 0.0);
}

// ---------------------------------------------------------------------------
// Error-free transformations. Each returns the rounded result x and the exact
// rounding error y: x + y equals the exact result (barring overflow).

// Knuth's Two-Sum: a + b = x + y for any a, b.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  const double b_round = b - b_virtual;
  const double a_round = a - a_virtual;
  y = a_round + b_round;
}

// Dekker's Fast-Two-Sum: a + b = x + y, provided |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  y = b - b_virtual;
}

// Two-Diff: a - b = x + y for any a, b.
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  const double b_round = b_virtual - b;
  const double a_round = a - a_virtual;
  y = a_round + b_round;
}

// Two-Product: a * b = x + y. The fused multiply-add computes a * b - x with
// a single rounding, and that difference is representable, so it is exact.
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

// ---------------------------------------------------------------------------
// Expansions: c[0..n) are nonzero, non-overlapping, strongly non-overlapping
// (Shewchuk's sense) and sorted by increasing magnitude; their exact sum is
// the value. N is the worst-case number of components, so expansion types
// carry their own (compile-time) storage bound and live on the stack.

template <std::size_t N> struct Expansion {
  double c[N];
  std::size_t n = 0;

  int sign() const { return n == 0 ? 0 : sign_of(c[n - 1]); }

  // Shewchuk's approximation of the value: the components summed in
  // floating point, smallest first.
  double estimate() const {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sum += c[i];
    }
    return sum;
  }
};

// h = e + f (or e - f when Negate), Shewchuk's fast expansion sum with zero
// elimination: merge the components by magnitude, then sweep them from the
// smallest up, carrying the running sum Q and emitting its rounding errors.
// Returns the number of components written to h (at most en + fn). h must not
// alias e or f.
template <bool Negate>
std::size_t sum_kernel(const double* e, std::size_t en, const double* f, std::size_t fn, double* h) {
  std::size_t i = 0;
  std::size_t j = 0;
  const auto next = [&]() -> double {
    if (j == fn || (i < en && std::fabs(e[i]) < std::fabs(f[j]))) {
      return e[i++];
    }
    return Negate ? -f[j++] : f[j++];
  };
  const std::size_t total = en + fn;
  if (total == 0) {
    return 0;
  }
  double q = next();
  if (total == 1) {
    h[0] = q;
    return 1;
  }
  std::size_t k = 0;
  double err = 0.0;
  fast_two_sum(next(), q, q, err); // the second component dominates the first
  if (err != 0.0) {
    h[k++] = err;
  }
  for (std::size_t m = 2; m < total; ++m) {
    two_sum(q, next(), q, err);
    if (err != 0.0) {
      h[k++] = err;
    }
  }
  if (q != 0.0) {
    h[k++] = q;
  }
  return k;
}

// h = b * e, Shewchuk's scale-expansion with zero elimination. Returns the
// number of components (at most 2 en). h must not alias e.
std::size_t scale_kernel(const double* e, std::size_t en, double b, double* h) {
  if (en == 0 || b == 0.0) {
    return 0;
  }
  std::size_t k = 0;
  double q = 0.0;
  double err = 0.0;
  two_product(e[0], b, q, err);
  h[k] = err;
  k += err != 0.0;
  for (std::size_t i = 1; i < en; ++i) {
    double product_hi = 0.0;
    double product_lo = 0.0;
    two_product(e[i], b, product_hi, product_lo);
    double partial = 0.0;
    two_sum(q, product_lo, partial, err);
    h[k] = err;
    k += err != 0.0;
    fast_two_sum(product_hi, partial, q, err);
    h[k] = err;
    k += err != 0.0;
  }
  h[k] = q;
  k += q != 0.0;
  return k;
}

// Shewchuk's Compress, in place: renormalises e into a nonadjacent (hence
// strongly non-overlapping) expansion of the same value, typically much
// shorter than what zero elimination leaves. A downward sweep accumulates
// from the top, an upward sweep pushes the rounding errors back down.
template <std::size_t N> Expansion<N>& compress(Expansion<N>& e) {
  if (e.n < 2) {
    return e;
  }
  double* g = e.c;
  std::size_t bottom = e.n - 1;
  double q = g[bottom];
  for (std::size_t i = e.n - 1; i-- > 0;) {
    double big = 0.0;
    double small = 0.0;
    fast_two_sum(q, g[i], big, small);
    if (small != 0.0) {
      g[bottom--] = big;
      q = small;
    } else {
      q = big;
    }
  }
  g[bottom] = q;
  std::size_t top = 0;
  for (std::size_t i = bottom + 1; i < e.n; ++i) {
    double big = 0.0;
    double small = 0.0;
    fast_two_sum(g[i], q, big, small);
    g[top] = small;
    top += small != 0.0;
    q = big;
  }
  g[top] = q;
  e.n = top + 1;
  return e;
}

template <std::size_t N> Expansion<N> compressed(Expansion<N> e) {
  return compress(e);
}

// Exact product of two doubles.
inline Expansion<2> product(double a, double b) {
  double hi = 0.0;
  double lo = 0.0;
  two_product(a, b, hi, lo);
  Expansion<2> h;
  if (lo != 0.0) {
    h.c[h.n++] = lo;
  }
  if (hi != 0.0) {
    h.c[h.n++] = hi;
  }
  return h;
}

template <std::size_t A, std::size_t B>
Expansion<A + B> operator+(const Expansion<A>& e, const Expansion<B>& f) {
  Expansion<A + B> h;
  h.n = sum_kernel<false>(e.c, e.n, f.c, f.n, h.c);
  return h;
}

template <std::size_t A, std::size_t B>
Expansion<A + B> operator-(const Expansion<A>& e, const Expansion<B>& f) {
  Expansion<A + B> h;
  h.n = sum_kernel<true>(e.c, e.n, f.c, f.n, h.c);
  return h;
}

template <std::size_t A> Expansion<2 * A> operator*(const Expansion<A>& e, double b) {
  Expansion<2 * A> h;
  h.n = scale_kernel(e.c, e.n, b, h.c);
  return h;
}

// Exact product of two expansions: the longer one is scaled by each
// component of the shorter one and the partial products are summed.
template <std::size_t A, std::size_t B>
Expansion<2 * A * B> operator*(const Expansion<A>& e, const Expansion<B>& f) {
  Expansion<2 * A * B> h;
  if (e.n == 0 || f.n == 0) {
    return h;
  }
  const bool e_longer = e.n >= f.n;
  const double* longer = e_longer ? e.c : f.c;
  const std::size_t longer_n = e_longer ? e.n : f.n;
  const double* shorter = e_longer ? f.c : e.c;
  const std::size_t shorter_n = e_longer ? f.n : e.n;

  double scaled[2 * std::max(A, B)];
  double sum[2 * A * B];
  h.n = scale_kernel(longer, longer_n, shorter[0], h.c);
  for (std::size_t j = 1; j < shorter_n; ++j) {
    const std::size_t scaled_n = scale_kernel(longer, longer_n, shorter[j], scaled);
    const std::size_t sum_n = sum_kernel<false>(h.c, h.n, scaled, scaled_n, sum);
    std::copy(sum, sum + sum_n, h.c);
    h.n = sum_n;
  }
  return h;
}

// acc += t (or acc -= t), in place; used for the long final sums so that
// only two accumulator-sized buffers are live at a time.
template <bool Negate, std::size_t C, std::size_t B>
void accumulate(Expansion<C>& acc, const Expansion<B>& t) {
  assert(acc.n + t.n <= C);
  double sum[C];
  const std::size_t sum_n = sum_kernel<Negate>(acc.c, acc.n, t.c, t.n, sum);
  std::copy(sum, sum + sum_n, acc.c);
  acc.n = sum_n;
}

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
inline Expansion<12> orient_from_crosses(const Expansion<4>& pq, const Expansion<4>& qr,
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
inline double scale_by_pow2(double x, int k) {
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
        v = scale_by_pow2(v, shift);
      }
    }
  }

  double diff[K - 1][D];
  for (std::size_t i = 0; i + 1 < K; ++i) {
    for (std::size_t d = 0; d < D; ++d) {
      double tail = 0.0;
      two_diff(p[i][d], p[K - 1][d], diff[i][d], tail);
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
// Exact stages. Kept out of line so that the filters stay small.

[[gnu::noinline]] int orient2d_exact(const glm::dvec2& pa, const glm::dvec2& pb, const glm::dvec2& pc) {
  double p[3][2] = {{pa.x, pa.y}, {pb.x, pb.y}, {pc.x, pc.y}};
  if (!normalize(p, kScaleOrient2d)) {
    return 0;
  }
  const Point2 a{p[0][0], p[0][1]};
  const Point2 b{p[1][0], p[1][1]};
  const Point2 c{p[2][0], p[2][1]};
  return orient_from_crosses(cross(a, b), cross(b, c), cross(a, c)).sign();
}

[[gnu::noinline]] int incircle_exact(const glm::dvec2& pa, const glm::dvec2& pb, const glm::dvec2& pc,
                                     const glm::dvec2& pd) {
  double p[4][2] = {{pa.x, pa.y}, {pb.x, pb.y}, {pc.x, pc.y}, {pd.x, pd.y}};
  if (!normalize(p, kScaleIncircle)) {
    return 0;
  }
  Point2 q[4];
  Expansion<4> lift[4];
  for (std::size_t i = 0; i < 4; ++i) {
    q[i] = Point2{p[i][0], p[i][1]};
    lift[i] = compressed(product(q[i].x, q[i].x) + product(q[i].y, q[i].y));
  }
  const Expansion<4> ab = cross(q[0], q[1]);
  const Expansion<4> ac = cross(q[0], q[2]);
  const Expansion<4> ad = cross(q[0], q[3]);
  const Expansion<4> bc = cross(q[1], q[2]);
  const Expansion<4> bd = cross(q[1], q[3]);
  const Expansion<4> cd = cross(q[2], q[3]);
  // det[[x y x^2+y^2 1]] for rows a, b, c, d, expanded along the lift column:
  //   la O(b,c,d) - lb O(a,c,d) + lc O(a,b,d) - ld O(a,b,c).
  // It equals Shewchuk's incircle determinant on differences to d.
  auto term_a = orient_from_crosses(bc, cd, bd) * lift[0];
  auto term_b = orient_from_crosses(ac, cd, ad) * lift[1];
  auto term_c = orient_from_crosses(ab, bd, ad) * lift[2];
  auto term_d = orient_from_crosses(ab, bc, ac) * lift[3];
  return ((compress(term_a) - compress(term_b)) + (compress(term_c) - compress(term_d))).sign();
}

// det[[x y z 1]] for rows i < j < k < l of the (scaled) points, which is
// Shewchuk's orient3d(p_i, p_j, p_k, p_l), expanded along the z column:
//   z_i O(j,k,l) - z_j O(i,k,l) + z_k O(i,j,l) - z_l O(i,j,k),
// from the 2D orientations O of the xy-projections.
inline Expansion<96> orient3d_from_orients(const Point3& pi, const Point3& pj, const Point3& pk,
                                           const Point3& pl, const Expansion<12>& jkl,
                                           const Expansion<12>& ikl, const Expansion<12>& ijl,
                                           const Expansion<12>& ijk) {
  return compressed(((jkl * pi.z) - (ikl * pj.z)) + ((ijl * pk.z) - (ijk * pl.z)));
}

[[gnu::noinline]] int orient3d_exact(const glm::dvec3& pa, const glm::dvec3& pb, const glm::dvec3& pc,
                                     const glm::dvec3& pd) {
  double p[4][3] = {{pa.x, pa.y, pa.z}, {pb.x, pb.y, pb.z}, {pc.x, pc.y, pc.z}, {pd.x, pd.y, pd.z}};
  if (!normalize(p, kScaleOrient3d)) {
    return 0;
  }
  Point3 q[4];
  for (std::size_t i = 0; i < 4; ++i) {
    q[i] = Point3{p[i][0], p[i][1], p[i][2]};
  }
  const Expansion<4> ab = cross(q[0], q[1]);
  const Expansion<4> ac = cross(q[0], q[2]);
  const Expansion<4> ad = cross(q[0], q[3]);
  const Expansion<4> bc = cross(q[1], q[2]);
  const Expansion<4> bd = cross(q[1], q[3]);
  const Expansion<4> cd = cross(q[2], q[3]);
  return orient3d_from_orients(q[0], q[1], q[2], q[3], orient_from_crosses(bc, cd, bd),
                               orient_from_crosses(ac, cd, ad), orient_from_crosses(ab, bd, ad),
                               orient_from_crosses(ab, bc, ac))
      .sign();
}

[[gnu::noinline]] int insphere_exact(const glm::dvec3& pa, const glm::dvec3& pb, const glm::dvec3& pc,
                                     const glm::dvec3& pd, const glm::dvec3& pe) {
  constexpr std::size_t kPoints = 5;
  double p[kPoints][3] = {
      {pa.x, pa.y, pa.z}, {pb.x, pb.y, pb.z}, {pc.x, pc.y, pc.z}, {pd.x, pd.y, pd.z}, {pe.x, pe.y, pe.z}};
  if (!normalize(p, kScaleInsphere)) {
    return 0;
  }
  Point3 q[kPoints];
  for (std::size_t i = 0; i < kPoints; ++i) {
    q[i] = Point3{p[i][0], p[i][1], p[i][2]};
  }
  // All pairwise crosses and all 2D orientations of point triples.
  Expansion<4> crosses[kPoints][kPoints];
  for (std::size_t i = 0; i < kPoints; ++i) {
    for (std::size_t j = i + 1; j < kPoints; ++j) {
      crosses[i][j] = compressed(cross(q[i], q[j]));
    }
  }
  // orients[mask]: O(i, j, k) for i < j < k, mask = 2^i + 2^j + 2^k.
  const auto mask = [](std::size_t i, std::size_t j, std::size_t k) {
    return (std::size_t{1} << i) | (std::size_t{1} << j) | (std::size_t{1} << k);
  };
  Expansion<12> orients[1 << kPoints];
  for (std::size_t i = 0; i < kPoints; ++i) {
    for (std::size_t j = i + 1; j < kPoints; ++j) {
      for (std::size_t k = j + 1; k < kPoints; ++k) {
        orients[mask(i, j, k)] = orient_from_crosses(crosses[i][j], crosses[j][k], crosses[i][k]);
      }
    }
  }
  // det[[x y z x^2+y^2+z^2 1]] for rows a..e, expanded along the lift column:
  //   sum_r (-1)^(r+1) lift_r orient3d(the other four, in order), r = 0..4.
  // It equals Shewchuk's insphere determinant on differences to e.
  Expansion<5 * 1152> det;
  for (std::size_t r = 0; r < kPoints; ++r) {
    std::size_t rest[4];
    std::size_t m = 0;
    for (std::size_t i = 0; i < kPoints; ++i) {
      if (i != r) {
        rest[m++] = i;
      }
    }
    const auto [i, j, k, l] = rest;
    const Expansion<96> orient =
        orient3d_from_orients(q[i], q[j], q[k], q[l], orients[mask(j, k, l)], orients[mask(i, k, l)],
                              orients[mask(i, j, l)], orients[mask(i, j, k)]);
    const Expansion<6> lift =
        compressed((product(q[r].x, q[r].x) + product(q[r].y, q[r].y)) + product(q[r].z, q[r].z));
    Expansion<1152> term = orient * lift;
    compress(term);
    if (r % 2 == 1) {
      accumulate<false>(det, term);
    } else {
      accumulate<true>(det, term);
    }
    compress(det);
  }
  return det.sign();
}

// ---------------------------------------------------------------------------
// Stage B (Shewchuk): the determinant of the rounded differences, computed
// exactly. It is the exact result when no difference was rounded (lattices,
// nearby points); otherwise its estimate decides when it clears the stage-B
// bound. Everything else goes to the exact stage above.

// x - y as a rounded difference and its rounding error.
struct Difference {
  double value = 0.0;
  double tail = 0.0;
};
inline Difference difference(double x, double y) {
  Difference d;
  two_diff(x, y, d.value, d.tail);
  return d;
}

template <std::size_t N> bool tails_vanish(const Difference (&d)[N]) {
  bool vanish = true;
  for (const Difference& x : d) {
    vanish &= x.tail == 0.0;
  }
  return vanish;
}

// Returns the sign, or 2 when stage B cannot decide.
template <std::size_t N, std::size_t M>
int stage_b_sign(const Expansion<N>& det, const Difference (&d)[M], double bound) {
  if (tails_vanish(d)) {
    return det.sign();
  }
  const double estimate = det.estimate();
  if (estimate > bound || -estimate > bound) {
    return sign_of(estimate);
  }
  return 2;
}

inline bool stage_b_applies(double permanent, double min_permanent) {
  return permanent > min_permanent && permanent < kMaxPermanent;
}

[[gnu::noinline]] int orient2d_adapt(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                                     double permanent) {
  if (stage_b_applies(permanent, kMinPermanent2)) {
    const Difference d[4] = {difference(a.x, c.x), difference(b.x, c.x), difference(a.y, c.y),
                             difference(b.y, c.y)};
    const double acx = d[0].value, bcx = d[1].value, acy = d[2].value, bcy = d[3].value;
    const int sign = stage_b_sign(product(acx, bcy) - product(acy, bcx), d, kOrient2dBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return orient2d_exact(a, b, c);
}

[[gnu::noinline]] int incircle_adapt(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                                     const glm::dvec2& pd, double permanent) {
  if (stage_b_applies(permanent, kMinPermanent4)) {
    const Difference d[6] = {difference(a.x, pd.x), difference(b.x, pd.x), difference(c.x, pd.x),
                             difference(a.y, pd.y), difference(b.y, pd.y), difference(c.y, pd.y)};
    const double adx = d[0].value, bdx = d[1].value, cdx = d[2].value;
    const double ady = d[3].value, bdy = d[4].value, cdy = d[5].value;
    const Expansion<4> alift = compressed(product(adx, adx) + product(ady, ady));
    const Expansion<4> blift = compressed(product(bdx, bdx) + product(bdy, bdy));
    const Expansion<4> clift = compressed(product(cdx, cdx) + product(cdy, cdy));
    const Expansion<4> bc = compressed(product(bdx, cdy) - product(cdx, bdy));
    const Expansion<4> ca = compressed(product(cdx, ady) - product(adx, cdy));
    const Expansion<4> ab = compressed(product(adx, bdy) - product(bdx, ady));
    const int sign = stage_b_sign((alift * bc + blift * ca) + clift * ab, d, kIncircleBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return incircle_exact(a, b, c, pd);
}

[[gnu::noinline]] int orient3d_adapt(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                     const glm::dvec3& pd, double permanent) {
  if (stage_b_applies(permanent, kMinPermanent3)) {
    const Difference d[9] = {difference(a.x, pd.x), difference(b.x, pd.x), difference(c.x, pd.x),
                             difference(a.y, pd.y), difference(b.y, pd.y), difference(c.y, pd.y),
                             difference(a.z, pd.z), difference(b.z, pd.z), difference(c.z, pd.z)};
    const double adx = d[0].value, bdx = d[1].value, cdx = d[2].value;
    const double ady = d[3].value, bdy = d[4].value, cdy = d[5].value;
    const double adz = d[6].value, bdz = d[7].value, cdz = d[8].value;
    const Expansion<4> bc = compressed(product(bdx, cdy) - product(cdx, bdy));
    const Expansion<4> ca = compressed(product(cdx, ady) - product(adx, cdy));
    const Expansion<4> ab = compressed(product(adx, bdy) - product(bdx, ady));
    const int sign = stage_b_sign((bc * adz + ca * bdz) + ab * cdz, d, kOrient3dBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return orient3d_exact(a, b, c, pd);
}

[[gnu::noinline]] int insphere_adapt(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                     const glm::dvec3& pd, const glm::dvec3& e, double permanent) {
  if (stage_b_applies(permanent, kMinPermanent5)) {
    const Difference d[12] = {difference(a.x, e.x),  difference(b.x, e.x),  difference(c.x, e.x),
                              difference(pd.x, e.x), difference(a.y, e.y),  difference(b.y, e.y),
                              difference(c.y, e.y),  difference(pd.y, e.y), difference(a.z, e.z),
                              difference(b.z, e.z),  difference(c.z, e.z),  difference(pd.z, e.z)};
    // Rows p = a, b, c, d of differences to e.
    Point3 p[4];
    for (std::size_t i = 0; i < 4; ++i) {
      p[i] = Point3{d[i].value, d[4 + i].value, d[8 + i].value};
    }
    const Expansion<4> ab = compressed(cross(p[0], p[1]));
    const Expansion<4> bc = compressed(cross(p[1], p[2]));
    const Expansion<4> cd = compressed(cross(p[2], p[3]));
    const Expansion<4> da = compressed(cross(p[3], p[0]));
    const Expansion<4> ac = compressed(cross(p[0], p[2]));
    const Expansion<4> bd = compressed(cross(p[1], p[3]));
    // 3x3 minors det[p; q; r] expanded along z, then the lift column.
    const Expansion<24> abc = compressed((bc * p[0].z - ac * p[1].z) + ab * p[2].z);
    const Expansion<24> bcd = compressed((cd * p[1].z - bd * p[2].z) + bc * p[3].z);
    const Expansion<24> cda = compressed((da * p[2].z + ac * p[3].z) + cd * p[0].z);
    const Expansion<24> dab = compressed((ab * p[3].z + bd * p[0].z) + da * p[1].z);
    Expansion<6> lift[4];
    for (std::size_t i = 0; i < 4; ++i) {
      lift[i] = compressed((product(p[i].x, p[i].x) + product(p[i].y, p[i].y)) + product(p[i].z, p[i].z));
    }
    const int sign = stage_b_sign((abc * lift[3] - dab * lift[2]) + (cda * lift[1] - bcd * lift[0]), d,
                                  kInsphereBoundB * permanent);
    if (sign != 2) {
      return sign;
    }
  }
  return insphere_exact(a, b, c, pd, e);
}

} // namespace

// ---------------------------------------------------------------------------
// Filters. Each computes Shewchuk's stage-A expression on differences to the
// last point, in the operation order his error analysis assumes.

int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double acx = a.x - c.x;
  const double bcx = b.x - c.x;
  const double acy = a.y - c.y;
  const double bcy = b.y - c.y;
  const double left = acx * bcy;
  const double right = acy * bcx;
  const double det = left - right;
  const double permanent = std::fabs(left) + std::fabs(right);
  const double bound = kOrient2dBound * permanent;
  if (permanent > kMinPermanent2 && (det > bound || -det > bound)) {
    return sign_of(det);
  }
  return orient2d_adapt(a, b, c, permanent);
}

int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  const double adx = a.x - d.x;
  const double bdx = b.x - d.x;
  const double cdx = c.x - d.x;
  const double ady = a.y - d.y;
  const double bdy = b.y - d.y;
  const double cdy = c.y - d.y;

  const double bdxcdy = bdx * cdy;
  const double cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;

  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double bound = kIncircleBound * permanent;
  if (permanent > kMinPermanent4 && (det > bound || -det > bound)) {
    return sign_of(det);
  }
  return incircle_adapt(a, b, c, d, permanent);
}

int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const double adx = a.x - d.x;
  const double bdx = b.x - d.x;
  const double cdx = c.x - d.x;
  const double ady = a.y - d.y;
  const double bdy = b.y - d.y;
  const double cdy = c.y - d.y;
  const double adz = a.z - d.z;
  const double bdz = b.z - d.z;
  const double cdz = c.z - d.z;

  const double bdxcdy = bdx * cdy;
  const double cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;

  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  const double bound = kOrient3dBound * permanent;
  if (permanent > kMinPermanent3 && (det > bound || -det > bound)) {
    return sign_of(det);
  }
  return orient3d_adapt(a, b, c, d, permanent);
}

int insphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
             const glm::dvec3& e) {
  const double aex = a.x - e.x;
  const double bex = b.x - e.x;
  const double cex = c.x - e.x;
  const double dex = d.x - e.x;
  const double aey = a.y - e.y;
  const double bey = b.y - e.y;
  const double cey = c.y - e.y;
  const double dey = d.y - e.y;
  const double aez = a.z - e.z;
  const double bez = b.z - e.z;
  const double cez = c.z - e.z;
  const double dez = d.z - e.z;

  // 2x2 minors of the xy columns: pq = pex qey - qex pey.
  const double aexbey = aex * bey;
  const double bexaey = bex * aey;
  const double ab = aexbey - bexaey;
  const double bexcey = bex * cey;
  const double cexbey = cex * bey;
  const double bc = bexcey - cexbey;
  const double cexdey = cex * dey;
  const double dexcey = dex * cey;
  const double cd = cexdey - dexcey;
  const double dexaey = dex * aey;
  const double aexdey = aex * dey;
  const double da = dexaey - aexdey;
  const double aexcey = aex * cey;
  const double cexaey = cex * aey;
  const double ac = aexcey - cexaey;
  const double bexdey = bex * dey;
  const double dexbey = dex * bey;
  const double bd = bexdey - dexbey;

  // 3x3 minors det[p-e; q-e; r-e], expanded along z.
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;

  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;

  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);

  const double aezplus = std::fabs(aez);
  const double bezplus = std::fabs(bez);
  const double cezplus = std::fabs(cez);
  const double dezplus = std::fabs(dez);
  const double abplus = std::fabs(aexbey) + std::fabs(bexaey);
  const double bcplus = std::fabs(bexcey) + std::fabs(cexbey);
  const double cdplus = std::fabs(cexdey) + std::fabs(dexcey);
  const double daplus = std::fabs(dexaey) + std::fabs(aexdey);
  const double acplus = std::fabs(aexcey) + std::fabs(cexaey);
  const double bdplus = std::fabs(bexdey) + std::fabs(dexbey);
  const double permanent = (cdplus * bezplus + bdplus * cezplus + bcplus * dezplus) * alift +
                           (daplus * cezplus + acplus * dezplus + cdplus * aezplus) * blift +
                           (abplus * dezplus + bdplus * aezplus + daplus * bezplus) * clift +
                           (bcplus * aezplus + acplus * bezplus + abplus * cezplus) * dlift;
  const double bound = kInsphereBound * permanent;
  if (permanent > kMinPermanent5 && (det > bound || -det > bound)) {
    return sign_of(det);
  }
  return insphere_adapt(a, b, c, d, e, permanent);
}

} // namespace vdt::predicates
