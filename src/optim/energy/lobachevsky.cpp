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

// Σ_{n≥1} c_n x^(n−1), c_n = 2^(2n−1)·|B_2n| / (n·(2n)!·(2n+1)) (SPEC §1.1), for 0 ≤ x = θ² ≤ (π/2)²:
// the SPEC's Taylor series needs ~25 terms there; this is its near-minimax polynomial of degree 12 on
// [0, 2.5] (mpmath's chebyfit at 50 digits, of the series summed to 80 terms), whose error, 8e-19, is far
// below one ulp of Λ (θ·x·error < 4e-18). The coefficients are close to the c_n for small n. The padding
// zeros complete the last group of four.
constexpr double kC[16] = {5.55555555555555561986e-2,
                           1.11111111111102422968e-3,
                           5.03905265829424157253e-5,
                           2.93944736692833694088e-6,
                           1.94343705508437180767e-7,
                           1.38741802120849493742e-8,
                           1.04444620873949052489e-9,
                           8.12681562614864096252e-11,
                           6.89301074342756299759e-12,
                           3.79908991341638379949e-13,
                           1.01830599805457720084e-13,
                           -7.98134216629256618192e-15,
                           1.6277891200022914343e-15,
                           0.0,
                           0.0,
                           0.0};

// Plain Horner would be a chain of 12 dependent multiply-adds (the latency, not the arithmetic,
// dominates a call); groups of four in x, then Horner in x⁴, cut the chain to ~5 steps. All terms but
// one are positive, and that one is below 2e-10 of the sum, so no evaluation order loses accuracy.
inline double seriesSum(double x) {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  double g[4];
  for (int j = 0; j < 4; ++j) {
    const double* c = kC + 4 * j;
    g[j] = (c[0] + c[1] * x) + x2 * (c[2] + c[3] * x);
  }
  double s = g[3];
  for (int j = 2; j >= 0; --j)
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
