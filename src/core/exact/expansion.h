#pragma once
// Floating-point expansion arithmetic after J. R. Shewchuk, "Adaptive
// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates"
// (1997). Private to the exact predicates (predicates2.cpp,
// predicates3.cpp).
//
// Expansions (sums of non-overlapping doubles, Shewchuk's representation) use
// Two-Product (std::fma gives the exact error term) and Two-Sum, drop zero
// components as they appear and are renormalised by Compress, so structured
// inputs give very short expansions. Storage is fixed-size on the stack, sized
// for the worst case. The sign of an expansion is the sign of its largest
// component.
//
// Everything here has internal linkage on purpose: each file that includes
// this header gets its own copy, compiled with that file's flags, and the
// linker can never substitute one compiled without strict IEEE double
// semantics. Include it only from files compiled with -fno-fast-math
// -ffp-contract=off (see CMakeLists.txt), and run in the default
// round-to-nearest-even mode.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

namespace vdt::predicates {
namespace {

inline int signOf(double value) {
  return (value > 0.0) - (value < 0.0);
}

// ---------------------------------------------------------------------------
// Error-free transformations. Each returns the rounded result x and the exact
// rounding error y: x + y equals the exact result (barring overflow).

// Knuth's Two-Sum: a + b = x + y for any a, b.
inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  const double b_round = b - b_virtual;
  const double a_round = a - a_virtual;
  y = a_round + b_round;
}

// Dekker's Fast-Two-Sum: a + b = x + y, provided |a| >= |b| (or a == 0).
inline void fastTwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  y = b - b_virtual;
}

// Two-Diff: a - b = x + y for any a, b.
inline void twoDiff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  const double b_round = b_virtual - b;
  const double a_round = a - a_virtual;
  y = a_round + b_round;
}

// Two-Product: a * b = x + y. The fused multiply-add computes a * b - x with
// a single rounding, and that difference is representable, so it is exact.
inline void twoProduct(double a, double b, double& x, double& y) {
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

  int sign() const { return n == 0 ? 0 : signOf(c[n - 1]); }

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
std::size_t sumKernel(const double* e, std::size_t en, const double* f, std::size_t fn, double* h) {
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
  fastTwoSum(next(), q, q, err); // the second component dominates the first
  if (err != 0.0) {
    h[k++] = err;
  }
  for (std::size_t m = 2; m < total; ++m) {
    twoSum(q, next(), q, err);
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
std::size_t scaleKernel(const double* e, std::size_t en, double b, double* h) {
  if (en == 0 || b == 0.0) {
    return 0;
  }
  std::size_t k = 0;
  double q = 0.0;
  double err = 0.0;
  twoProduct(e[0], b, q, err);
  h[k] = err;
  k += err != 0.0;
  for (std::size_t i = 1; i < en; ++i) {
    double product_hi = 0.0;
    double product_lo = 0.0;
    twoProduct(e[i], b, product_hi, product_lo);
    double partial = 0.0;
    twoSum(q, product_lo, partial, err);
    h[k] = err;
    k += err != 0.0;
    fastTwoSum(product_hi, partial, q, err);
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
    fastTwoSum(q, g[i], big, small);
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
    fastTwoSum(g[i], q, big, small);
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
  twoProduct(a, b, hi, lo);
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
  h.n = sumKernel<false>(e.c, e.n, f.c, f.n, h.c);
  return h;
}

template <std::size_t A, std::size_t B>
Expansion<A + B> operator-(const Expansion<A>& e, const Expansion<B>& f) {
  Expansion<A + B> h;
  h.n = sumKernel<true>(e.c, e.n, f.c, f.n, h.c);
  return h;
}

template <std::size_t A> Expansion<2 * A> operator*(const Expansion<A>& e, double b) {
  Expansion<2 * A> h;
  h.n = scaleKernel(e.c, e.n, b, h.c);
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
  h.n = scaleKernel(longer, longer_n, shorter[0], h.c);
  for (std::size_t j = 1; j < shorter_n; ++j) {
    const std::size_t scaled_n = scaleKernel(longer, longer_n, shorter[j], scaled);
    const std::size_t sum_n = sumKernel<false>(h.c, h.n, scaled, scaled_n, sum);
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
  const std::size_t sum_n = sumKernel<Negate>(acc.c, acc.n, t.c, t.n, sum);
  std::copy(sum, sum + sum_n, acc.c);
  acc.n = sum_n;
}

} // namespace
} // namespace vdt::predicates
