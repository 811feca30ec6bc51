#include "optim/energy/lobachevsky.h"

#include <cmath>
#include <cstdint>

namespace vdt {
namespace {

// π in three parts (Cody–Waite). kPi1 and kPi2 have 33 significant bits, so k·kPi1 and k·kPi2 are exact
// for |k| < 2^20; θ − k·kPi1 is then exact (Sterbenz) and the residual r keeps full relative accuracy even
// when θ is within a few ulps of a multiple of π (where Λ′ is unbounded, so an absolute error of one ulp
// of θ in the reduction would cost ~37 ulps of Λ).
constexpr double kPi1 = 0x1.921fb544p+1;
constexpr double kPi2 = 0x1.0b4611a6p-33;
constexpr double kPi3 = 0x1.3198a2e037073p-68;
constexpr double kInvPi = 0.318309886183790671537767526745028724;
// Beyond this the Cody–Waite products are no longer exact; the slow path below is then used.
constexpr double kCodyWaiteMax = 0x1p19 * 3.0;

// c_n = 2^(2n−1)·|B_2n| / (n·(2n)!·(2n+1)), n = 1..25 (SPEC §1.1), from mpmath at 40 digits.
// At |θ| = π/2 the terms decay by ~4.3 per n; the 25th term is 1.1e-18 and the tail beyond it 3e-19,
// so the truncation error is far below one ulp of Λ. The padding zeros complete the last group of four.
constexpr double kC[28] = {5.55555555555555555556e-2,
                           1.11111111111111111111e-3,
                           5.0390526581002771479e-5,
                           2.93944738389182833627e-6,
                           1.94343628687063030497e-7,
                           1.38743864154256231315e-8,
                           1.04409275485113227618e-9,
                           8.16713558455135260149e-11,
                           6.58124167158157685796e-12,
                           5.42979790585528163473e-13,
                           4.56648865592937235109e-14,
                           3.90195113663748065987e-15,
                           3.37906230772559177992e-16,
                           2.95990336617089977575e-17,
                           2.61848968055735147646e-18,
                           2.33652348912614343806e-19,
                           2.10081283791771504033e-20,
                           1.90164897578125738102e-21,
                           1.73175571544037021668e-22,
                           1.58559124756934595052e-23,
                           1.45887336900076419389e-24,
                           1.34824993139262371387e-25,
                           1.25106582891259527772e-26,
                           1.16519547379674802076e-27,
                           1.08892051659468371926e-28,
                           0.0,
                           0.0,
                           0.0};

// Σ c_{n+1} x^n. Plain Horner would be a chain of 24 dependent multiply-adds (the latency, not the
// arithmetic, dominates a call); groups of four in x, then Horner in x⁴, cut the chain to ~8 steps.
// All coefficients and x are positive, so no evaluation order loses accuracy.
inline double seriesSum(double x) {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  double g[7];
  for (int j = 0; j < 7; ++j) {
    const double* c = kC + 4 * j;
    g[j] = (c[0] + c[1] * x) + x2 * (c[2] + c[3] * x);
  }
  double s = g[6];
  for (int j = 5; j >= 0; --j)
    s = g[j] + x4 * s;
  return s;
}

// θ reduced modulo π to about (−π/2, π/2]. The result may overshoot ±π/2 by an ulp; the series converges
// for |θ| < π and Λ is continuous there, so that is harmless.
inline double reduceModPi(double theta) {
  // No separate branch for |θ| ≤ π/2 (k = 0 then, and r = θ exactly): on the triangle kernel's angles in
  // (0, π) it would be mispredicted half the time, which costs more than the three multiply-adds.
  if (std::abs(theta) <= kCodyWaiteMax) {
    const double t = theta * kInvPi;
    const double k = static_cast<double>(static_cast<std::int64_t>(t + std::copysign(0.5, t)));
    return ((theta - k * kPi1) - k * kPi2) - k * kPi3;
  }
  // Huge (or non-finite) θ: libm's tan reduces exactly (Payne–Hanek); atan(tan θ) is θ mod π with an
  // absolute error of about one ulp of 1 and a relative one near 0. NaN and ±inf give NaN.
  return std::atan(std::tan(theta));
}

} // namespace

double lobachevsky(double theta) {
  const double r = reduceModPi(theta);
  const double a = std::abs(r);
  if (a == 0.0)
    return r; // θ·log θ → 0; keeps the sign of a signed zero (Λ is odd)
  // SPEC §1.1: Λ(θ) = θ − θ·log(2θ) + Σ c_n θ^(2n+1) for 0 < θ ≤ π/2.
  const double x = a * a;
  const double v = a * ((1.0 - std::log(2.0 * a)) + x * seriesSum(x));
  // Λ > 0 on (0, π/2), so copysign restores the odd symmetry; unlike ?: it cannot become a branch (which
  // the obtuse angles of a mesh would mispredict half the time).
  return std::copysign(v, r);
}

double lobachevskyDerivative(double theta) {
  return -std::log(2.0 * std::abs(std::sin(theta)));
}

} // namespace vdt
