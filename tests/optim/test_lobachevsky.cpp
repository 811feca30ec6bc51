// Λ(θ) (SPEC §1.1): reference values, symmetries, derivative, continuity, maximum.
#include "optim/energy/lobachevsky.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

namespace {

constexpr double kPi = std::numbers::pi;

// "pi/6", "pi", "0.1" → the double nearest to it.
double parseTheta(const std::string& s) {
  if (s == "pi")
    return kPi;
  if (s.rfind("pi/", 0) == 0)
    return kPi / std::stod(s.substr(3));
  return std::stod(s);
}

nlohmann::json referenceValues() {
  std::ifstream in(VDT_TEST_DATA "/reference_values.json");
  EXPECT_TRUE(in.good()) << "cannot open " << VDT_TEST_DATA "/reference_values.json";
  return nlohmann::json::parse(in);
}

TEST(Lobachevsky, ReferenceValuesFromJson) {
  const auto ref = referenceValues();
  ASSERT_GE(ref.at("lobachevsky").size(), 9u);
  for (const auto& v : ref.at("lobachevsky")) {
    const std::string name = v.at("theta");
    const double theta = parseTheta(name);
    // The reference is Λ of the exact number; Λ(double(π)) = −4.5e-15, since double(π) is 1.2e-16 short
    // of π and Λ′ is unbounded there. Still within 1e-14.
    EXPECT_NEAR(vdt::lobachevsky(theta), v.at("value").get<double>(), 1e-14) << "theta = " << name;
  }
}

// Λ of the exact double argument, from mpmath (Cl₂(2θ)/2 after exact reduction mod π, 60+ digits):
// tiny and huge arguments, both sides of π/2 and π, and both sides of the switch from Cody–Waite reduction
// to the libm-based one near 1.57e6.
TEST(Lobachevsky, HighPrecisionValues) {
  struct Case {
    double theta, value;
  };
  const Case cases[] = {
      {1e-300, 6.91082380717653777189e-298},
      {1e-10, 2.33327037493805123444e-9},
      {0.5, 0.506979566180384252147},
      {1.5, 0.0490131046956507105807},
      {1.5707963267948966, 4.24430238005374745067e-17},
      {1.5707963267948968, -1.11466568061794923113e-16},
      {2.5, -0.496410066273478359355},
      {3.141592653589793, -4.52452640404419334137e-15},
      {3.1415926535897936, 1.1572050485524088652e-14},
      {-7.25, -0.380485166280279026058},
      {100.0, -0.507424077432014154581},
      {12345.678, -0.459453371719486699599},
      {1572863.0, -0.506734198275298955668},
      {1572865.0, 0.0453938691888879750949},
      {1e7, -0.50000580042883133768},
      {1e15, -0.346651506264907705916},
      {1e20, -0.483372247069211559467},
      {1e300, 0.384989577823750477914},
  };
  for (const auto& c : cases) {
    // Absolute accuracy ~1e-15 everywhere, and relative accuracy near 0 (where Λ(θ) ≈ θ·(1 − log 2θ)).
    const double tol = std::abs(c.theta) < 0.1 ? 1e-15 * std::abs(c.value) : 1e-15;
    EXPECT_NEAR(vdt::lobachevsky(c.theta), c.value, tol) << "theta = " << c.theta;
  }
}

TEST(Lobachevsky, ZeroAndSpecialValues) {
  EXPECT_EQ(vdt::lobachevsky(0.0), 0.0);
  EXPECT_EQ(vdt::lobachevsky(-0.0), 0.0);
  // At the top of the series' range its terms cancel: ~3e-16 of rounding remains.
  EXPECT_NEAR(vdt::lobachevsky(kPi / 2), 0.0, 5e-16);
  EXPECT_NEAR(vdt::lobachevsky(-kPi / 2), 0.0, 5e-16);
  EXPECT_TRUE(std::isnan(vdt::lobachevsky(std::nan(""))));
  EXPECT_TRUE(std::isnan(vdt::lobachevsky(INFINITY)));
}

TEST(Lobachevsky, OddOnRandomArguments) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 10000; ++i) {
    const double t = u(rng);
    EXPECT_NEAR(vdt::lobachevsky(-t), -vdt::lobachevsky(t), 1e-16) << t;
  }
}

TEST(Lobachevsky, PeriodPiOnRandomArguments) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::uniform_int_distribution<int> k(-100, 100);
  for (int i = 0; i < 10000; ++i) {
    const double t = u(rng);
    const double shifted = t + k(rng) * kPi;
    // shifted carries the rounding of kπ and of the sum, ~ulp(shifted) plus |k|·1.2e-16, which Λ′ scales.
    const double argError = std::abs(shifted) * 2.3e-16 + std::abs(shifted - t) / kPi * 1.3e-16;
    const double tol = 1e-15 + 2.0 * std::abs(vdt::lobachevskyDerivative(t)) * argError;
    EXPECT_NEAR(vdt::lobachevsky(shifted), vdt::lobachevsky(t), tol) << t << " " << shifted;
  }
}

TEST(Lobachevsky, DerivativeMatchesCentralDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 2000; ++i) {
    const double t = u(rng);
    const double s = std::abs(std::sin(t));
    if (s < 1e-2)
      continue; // near the logarithmic singularities the difference quotient is not a good estimate
    const double h = 1e-5;
    const double fd = (vdt::lobachevsky(t + h) - vdt::lobachevsky(t - h)) / (2 * h);
    // Truncation h²·|Λ‴|/6 with Λ‴ = 1/sin²θ, plus rounding ~1e-16/h.
    const double tol = h * h / (s * s) + 1e-10;
    EXPECT_NEAR(vdt::lobachevskyDerivative(t), fd, tol) << t;
  }
  EXPECT_EQ(vdt::lobachevskyDerivative(0.0), INFINITY);
  EXPECT_NEAR(vdt::lobachevskyDerivative(kPi / 2), -std::log(2.0), 1e-15);
}

TEST(Lobachevsky, ContinuousAcrossReductionBoundaries) {
  // ±π/2 (where the series' argument jumps from π/2 to −π/2) and the odd multiples of π/2 further out.
  for (int m = -7; m <= 7; m += 2) {
    const double b = m * kPi / 2;
    const double below = std::nextafter(b, -INFINITY), above = std::nextafter(b, INFINITY);
    const double step = std::abs(above - below);
    // Λ′(π/2) = −log 2, so one ulp step moves Λ by less than one ulp of the argument; the two sides are
    // evaluated at opposite ends of the series' range, each with ~3e-16 of rounding.
    EXPECT_NEAR(vdt::lobachevsky(below), vdt::lobachevsky(b), step + 8e-16) << m;
    EXPECT_NEAR(vdt::lobachevsky(above), vdt::lobachevsky(b), step + 8e-16) << m;
    EXPECT_NEAR(vdt::lobachevsky(b), 0.0, 1e-15) << m;
  }
  // A fine sweep through π/2 from both sides follows the tangent line Λ(π/2 + x) ≈ −x·log 2.
  for (double x = -1e-6; x <= 1e-6; x += 1e-8) {
    const double expected = -x * std::log(2.0);
    EXPECT_NEAR(vdt::lobachevsky(kPi / 2 + x), expected, 1e-15) << x;
  }
}

TEST(Lobachevsky, MaximumAtPiOverSix) {
  const double top = vdt::lobachevsky(kPi / 6);
  EXPECT_NEAR(top, 0.50747080320482681251, 1e-15);
  EXPECT_NEAR(vdt::lobachevskyDerivative(kPi / 6), 0.0, 1e-15);
  for (double d : {1e-1, 1e-2, 1e-3, 1e-4}) {
    EXPECT_LT(vdt::lobachevsky(kPi / 6 + d), top) << d;
    EXPECT_LT(vdt::lobachevsky(kPi / 6 - d), top) << d;
  }
  for (int i = 0; i <= 10000; ++i) {
    const double t = -kPi + 2 * kPi * i / 10000.0;
    EXPECT_LE(vdt::lobachevsky(t), top + 1e-16) << t;
  }
}

// Densely over (0, π/2], against the SPEC's Taylor series (25 terms, coefficients from mpmath) summed in
// long double: the library evaluates the series as a degree-12 near-minimax polynomial, and this pins
// that fit down between the reference points above (max error of the double evaluation ~3e-16).
TEST(Lobachevsky, DenseAgainstTaylorSeriesInLongDouble) {
  constexpr long double c[25] = {
      5.55555555555555555556e-2L,  1.11111111111111111111e-3L,  5.0390526581002771479e-5L,
      2.93944738389182833627e-6L,  1.94343628687063030497e-7L,  1.38743864154256231315e-8L,
      1.04409275485113227618e-9L,  8.16713558455135260149e-11L, 6.58124167158157685796e-12L,
      5.42979790585528163473e-13L, 4.56648865592937235109e-14L, 3.90195113663748065987e-15L,
      3.37906230772559177992e-16L, 2.95990336617089977575e-17L, 2.61848968055735147646e-18L,
      2.33652348912614343806e-19L, 2.10081283791771504033e-20L, 1.90164897578125738102e-21L,
      1.73175571544037021668e-22L, 1.58559124756934595052e-23L, 1.45887336900076419389e-24L,
      1.34824993139262371387e-25L, 1.25106582891259527772e-26L, 1.16519547379674802076e-27L,
      1.08892051659468371926e-28L};
  const auto reference = [&](long double a) {
    const long double x = a * a;
    long double s = 0.0L;
    for (int n = 24; n >= 0; --n)
      s = c[n] + x * s;
    return a * ((1.0L - std::log(2.0L * a)) + x * s);
  };
  double worst = 0.0;
  for (int i = 1; i <= 200000; ++i) {
    const double theta = (kPi / 2) * i / 200000.0;
    worst = std::max(worst, static_cast<double>(std::abs(vdt::lobachevsky(theta) - reference(theta))));
  }
  EXPECT_LT(worst, 4e-16);
  for (double theta = 1e-12; theta < 0.1; theta *= 1.01) { // relative accuracy near 0
    const double r = static_cast<double>(reference(theta));
    EXPECT_NEAR(vdt::lobachevsky(theta), r, 4e-16 * r) << "theta = " << theta;
  }
}

} // namespace
