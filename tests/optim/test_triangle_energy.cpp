// Triangle energy and gradient (SPEC §1.2).
#include "optim/energy/lobachevsky.h"
#include "optim/energy/triangle_energy.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

namespace {

using V2 = glm::dvec2;
constexpr double kPi = std::numbers::pi;

nlohmann::json referenceValues() {
  std::ifstream in(VDT_TEST_DATA "/reference_values.json");
  EXPECT_TRUE(in.good()) << "cannot open " << VDT_TEST_DATA "/reference_values.json";
  return nlohmann::json::parse(in);
}

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

V2 point(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

// Unit normal of the line through a, b pointing to the side of c.
V2 inwardNormal(V2 a, V2 b, V2 c) {
  const V2 d = b - a;
  V2 n = glm::normalize(V2(-d.y, d.x));
  return glm::dot(n, c - a) > 0 ? n : -n;
}

TEST(TriangleEnergy, ReferenceVectorsFromJson) {
  const auto ref = referenceValues();
  double maxErr = 0;
  for (const auto& t : ref.at("triangles")) {
    const V2 a = point(t.at("points")[0]), b = point(t.at("points")[1]), c = point(t.at("points")[2]);
    const double e = t.at("energy").get<double>();
    EXPECT_NEAR(vdt::triangleEnergy(a, b, c), e, 1e-10);
    const auto g = vdt::triangleEnergyGradient(a, b, c);
    EXPECT_NEAR(g.energy, e, 1e-10);
    for (int i = 0; i < 3; ++i) {
      const V2 gr = point(t.at("gradient")[static_cast<std::size_t>(i)]);
      EXPECT_NEAR(g.grad[static_cast<std::size_t>(i)].x, gr.x, 1e-10) << "vertex " << i;
      EXPECT_NEAR(g.grad[static_cast<std::size_t>(i)].y, gr.y, 1e-10) << "vertex " << i;
      maxErr = std::max({maxErr, std::abs(g.grad[static_cast<std::size_t>(i)].x - gr.x),
                         std::abs(g.grad[static_cast<std::size_t>(i)].y - gr.y)});
    }
    maxErr = std::max(maxErr, std::abs(g.energy - e));
  }
  RecordProperty("max_abs_error", sci(maxErr));
}

TEST(TriangleEnergy, EquilateralIsTheMaximum) {
  const V2 a(0, 0), b(1, 0), c(0.5, std::sqrt(3.0) / 2);
  const auto ref = referenceValues();
  EXPECT_NEAR(vdt::triangleEnergy(a, b, c), ref.at("equilateral_triangle_energy").get<double>(), 1e-15);
  EXPECT_NEAR(vdt::kTriangleEnergyMax, ref.at("equilateral_triangle_energy").get<double>(), 1e-16);
  EXPECT_NEAR(vdt::triangleEnergy(a, b, c), 3 * vdt::lobachevsky(kPi / 3), 1e-15);
  const auto g = vdt::triangleEnergyGradient(a, b, c);
  for (const auto& v : g.grad)
    EXPECT_LT(glm::length(v), 1e-15);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const V2 cc = c + V2(u(rng), u(rng));
    EXPECT_LT(vdt::triangleEnergy(a, b, cc), vdt::kTriangleEnergyMax + 1e-15);
  }
}

TEST(TriangleEnergy, AnglesSumToPiAndMatchAcos) {
  const auto ang = vdt::triangleAngles(V2(0, 0), V2(1, 0), V2(0.3, 0.8));
  EXPECT_NEAR(ang[0] + ang[1] + ang[2], kPi, 1e-15);
  EXPECT_NEAR(ang[0], std::atan2(0.8, 0.3), 1e-15);
  EXPECT_NEAR(ang[1], std::atan2(0.8, 0.7), 1e-15);
  const auto right = vdt::triangleAngles(V2(0, 0), V2(1, 0), V2(0, 1));
  EXPECT_NEAR(right[0], kPi / 2, 1e-15);
  EXPECT_NEAR(right[1], kPi / 4, 1e-15);
  EXPECT_NEAR(right[2], kPi / 4, 1e-15);
  // Orientation-independent.
  const auto mirrored = vdt::triangleAngles(V2(0, 0), V2(0.3, 0.8), V2(1, 0));
  EXPECT_NEAR(mirrored[0], ang[0], 1e-15);
  EXPECT_NEAR(mirrored[1], ang[2], 1e-15);
  EXPECT_NEAR(mirrored[2], ang[1], 1e-15);
}

// SPEC §1.2 quad vector: ρ_AB and ∇_A(E_ABC + E_ABD), and the mesh form of the gradient
// ∇_A = (log ρ_AB/|AB|)·n_{AB→C} + the two boundary-edge terms of AC (in ABC) and AD (in ABD).
TEST(TriangleEnergy, CrossRatioQuadVector) {
  const auto ref = referenceValues().at("cross_ratio");
  const V2 A = point(ref.at("A")), B = point(ref.at("B")), C = point(ref.at("C")), D = point(ref.at("D"));
  const double rho = glm::length(C - A) * glm::length(D - B) / (glm::length(C - B) * glm::length(D - A));
  EXPECT_NEAR(rho, ref.at("rho_AB").get<double>(), 1e-13);

  const V2 gA = vdt::triangleEnergyGradient(A, B, C).grad[0] + vdt::triangleEnergyGradient(A, B, D).grad[0];
  const V2 expected = point(ref.at("grad_A_of_E_ABC_plus_E_ABD"));
  EXPECT_NEAR(gA.x, expected.x, 1e-10);
  EXPECT_NEAR(gA.y, expected.y, 1e-10);

  // Mesh form. The AB term of ABC is (1/|AB|)·log(|CA|/|CB|)·n_{AB→C} and that of ABD is
  // (1/|AB|)·log(|DA|/|DB|)·n_{AB→D}; since n_{AB→D} = −n_{AB→C} they add up to (log ρ_AB/|AB|)·n_{AB→C}.
  // The boundary edge AX of AXY contributes (1/|AX|)·log(|YA|/|YX|)·n_{AX→Y}.
  V2 mesh = (std::log(rho) / glm::length(B - A)) * inwardNormal(A, B, C);
  mesh +=
      (1.0 / glm::length(C - A)) * std::log(glm::length(B - A) / glm::length(B - C)) * inwardNormal(A, C, B);
  mesh +=
      (1.0 / glm::length(D - A)) * std::log(glm::length(B - A) / glm::length(B - D)) * inwardNormal(A, D, B);
  EXPECT_NEAR(mesh.x, gA.x, 1e-14);
  EXPECT_NEAR(mesh.y, gA.y, 1e-14);
}

// Random triangles: well shaped, obtuse, needles (one tiny angle) and caps (one angle near π), with
// the smallest angle down to ~1e-4, in random position, size and orientation.
struct RandomTriangle {
  V2 p[3];
  double minEdge;
};

RandomTriangle randomTriangle(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double alpha = 0, beta = 0;
  switch (kind) {
  case 0: // any
    alpha = 0.05 + 3.0 * u(rng);
    beta = (kPi - alpha) * (0.02 + 0.96 * u(rng));
    break;
  case 1: // obtuse
    alpha = kPi / 2 + (kPi / 2 - 0.02) * u(rng);
    beta = (kPi - alpha) * (0.1 + 0.8 * u(rng));
    break;
  case 2: // needle: tiny alpha, the other two near π/2
    alpha = std::pow(10.0, -4.0 + 3.0 * u(rng));
    beta = (kPi - alpha) * (0.3 + 0.4 * u(rng));
    break;
  default: // cap: alpha near π, beta tiny
    alpha = kPi - std::pow(10.0, -3.7 + 3.0 * u(rng));
    beta = (kPi - alpha) * (0.05 + 0.9 * u(rng));
    break;
  }
  const double gamma = kPi - alpha - beta;
  // A at the origin, B on the x axis; law of sines gives C.
  const double c = 1.0, b = c * std::sin(beta) / std::sin(gamma);
  V2 q[3] = {V2(0, 0), V2(c, 0), V2(b * std::cos(alpha), b * std::sin(alpha))};
  const double rot = 2 * kPi * u(rng), s = std::pow(10.0, -2.0 + 4.0 * u(rng));
  const V2 shift(4 * u(rng) - 2, 4 * u(rng) - 2);
  RandomTriangle t;
  for (int i = 0; i < 3; ++i) {
    const V2 r(std::cos(rot) * q[i].x - std::sin(rot) * q[i].y,
               std::sin(rot) * q[i].x + std::cos(rot) * q[i].y);
    t.p[i] = s * (r + shift);
  }
  std::shuffle(t.p, t.p + 3, rng);
  t.minEdge =
      std::min({glm::length(t.p[1] - t.p[0]), glm::length(t.p[2] - t.p[1]), glm::length(t.p[0] - t.p[2])});
  return t;
}

TEST(TriangleEnergy, GradientMatchesCentralDifferences) {
  std::mt19937_64 rng(5);
  double worst = 0;
  for (int it = 0; it < 1000; ++it) {
    const RandomTriangle t = randomTriangle(rng, it % 4);
    const auto g = vdt::triangleEnergyGradient(t.p[0], t.p[1], t.p[2]);
    double gmax = 0;
    for (const auto& v : g.grad)
      gmax = std::max(gmax, glm::length(v));
    // E varies on the scale of the shortest edge: step 1e-4 of it keeps the truncation error ~1e-8
    // relative while the rounding error of E (~1e-15) over 2h stays ~1e-11·(1/minEdge).
    const double h = 1e-4 * t.minEdge;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 2; ++c) {
        RandomTriangle plus = t, minus = t;
        plus.p[i][c] += h;
        minus.p[i][c] -= h;
        const double ep = vdt::triangleEnergy(plus.p[0], plus.p[1], plus.p[2]);
        const double em = vdt::triangleEnergy(minus.p[0], minus.p[1], minus.p[2]);
        const double hh = plus.p[i][c] - minus.p[i][c]; // the step actually taken
        const double fd = (ep - em) / hh;
        const double err = std::abs(fd - g.grad[static_cast<std::size_t>(i)][c]);
        worst = std::max(worst, err / gmax);
        EXPECT_LT(err, 1e-6 * gmax) << "triangle " << it << " vertex " << i << " coord " << c;
      }
  }
  RecordProperty("max_relative_fd_error", sci(worst));
}

TEST(TriangleEnergy, GradientSumsToZeroAndScalesAsOneOverS) {
  std::mt19937_64 rng(6);
  for (int it = 0; it < 1000; ++it) {
    const RandomTriangle t = randomTriangle(rng, it % 4);
    const auto g = vdt::triangleEnergyGradient(t.p[0], t.p[1], t.p[2]);
    double gmax = 0;
    for (const auto& v : g.grad)
      gmax = std::max(gmax, glm::length(v));
    EXPECT_LT(glm::length(g.grad[0] + g.grad[1] + g.grad[2]), 1e-13 * gmax) << it;
    const double s = 7.25; // scaling by s scales the gradient by 1/s
    const auto gs = vdt::triangleEnergyGradient(s * t.p[0], s * t.p[1], s * t.p[2]);
    EXPECT_NEAR(gs.energy, g.energy, 1e-14);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_LT(glm::length(s * gs.grad[i] - g.grad[i]), 1e-11 * gmax) << it;
  }
}

TEST(TriangleEnergy, InvariantUnderSimilaritiesAndPermutations) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int it = 0; it < 1000; ++it) {
    const RandomTriangle t = randomTriangle(rng, it % 4);
    const auto g = vdt::triangleEnergyGradient(t.p[0], t.p[1], t.p[2]);
    const double e = g.energy;
    double gmax = 0;
    for (const auto& v : g.grad)
      gmax = std::max(gmax, glm::length(v));
    EXPECT_NEAR(vdt::triangleEnergy(t.p[0], t.p[1], t.p[2]), e, 1e-15);
    EXPECT_GE(e, 0.0);
    EXPECT_LE(e, vdt::kTriangleEnergyMax + 1e-15);

    // Translation: rounding of the shifted coordinates perturbs the shape by ~1e-16·|shift|/minEdge.
    const V2 shift(u(rng) - 0.5, u(rng) - 0.5);
    const auto gt = vdt::triangleEnergyGradient(t.p[0] + shift, t.p[1] + shift, t.p[2] + shift);
    const double shapeNoise = 1e-14 * (glm::length(shift) + glm::length(t.p[0])) / t.minEdge;
    EXPECT_NEAR(gt.energy, e, 1e-14 + shapeNoise);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_LT(glm::length(gt.grad[i] - g.grad[i]), (1e-12 + 10 * shapeNoise) * gmax) << it;

    // Rotation by a random angle: the gradient rotates with the points.
    const double a = 2 * kPi * u(rng), ca = std::cos(a), sa = std::sin(a);
    auto rot = [&](V2 v) { return V2(ca * v.x - sa * v.y, sa * v.x + ca * v.y); };
    const auto gr = vdt::triangleEnergyGradient(rot(t.p[0]), rot(t.p[1]), rot(t.p[2]));
    const double rotNoise = 1e-14 * glm::length(t.p[0]) / t.minEdge;
    EXPECT_NEAR(gr.energy, e, 1e-14 + rotNoise);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_LT(glm::length(gr.grad[i] - rot(g.grad[i])), (1e-12 + 10 * rotNoise) * gmax) << it;

    // Scaling by a power of two is exact.
    const auto g2 = vdt::triangleEnergyGradient(0.25 * t.p[0], 0.25 * t.p[1], 0.25 * t.p[2]);
    EXPECT_EQ(g2.energy, e);

    // Every permutation, including the orientation-reversing ones.
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    for (const auto& p : perms) {
      const auto gp = vdt::triangleEnergyGradient(t.p[p[0]], t.p[p[1]], t.p[p[2]]);
      EXPECT_NEAR(gp.energy, e, 2e-14) << it;
      for (std::size_t i = 0; i < 3; ++i)
        EXPECT_LT(glm::length(gp.grad[i] - g.grad[static_cast<std::size_t>(p[i])]), 1e-12 * gmax) << it;
    }
  }
}

TEST(TriangleEnergy, NearlyDegenerateIsAccurateAndDegenerateIsFinite) {
  // Needle with angles (δ, ~π/2, ~π/2): E = Λ(δ) + Λ(β) + Λ(γ), compare with the angles computed
  // directly in long double.
  for (double delta : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const V2 a(0, 0), b(1, 0), c(1, std::tan(delta));
    const auto ang = vdt::triangleAngles(a, b, c);
    EXPECT_NEAR(ang[0], delta, 1e-16 * delta + 1e-30);
    EXPECT_NEAR(ang[1], kPi / 2, 1e-15);
    const double e = vdt::triangleEnergy(a, b, c);
    EXPECT_NEAR(e, vdt::lobachevsky(delta) + vdt::lobachevsky(kPi / 2 - delta), 1e-15);
    EXPECT_GT(e, 0.0);
  }
  // Collinear and coincident points: E = 0, gradient finite (zero).
  const V2 pts[][3] = {{V2(0, 0), V2(1, 0), V2(2, 0)},
                       {V2(0, 0), V2(2, 0), V2(1, 0)},
                       {V2(0, 0), V2(0, 0), V2(1, 1)},
                       {V2(3, 3), V2(3, 3), V2(3, 3)},
                       {V2(0.1, 0.2), V2(0.2, 0.4), V2(0.4, 0.8)}};
  for (const auto& p : pts) {
    const auto g = vdt::triangleEnergyGradient(p[0], p[1], p[2]);
    EXPECT_TRUE(std::isfinite(g.energy));
    EXPECT_NEAR(g.energy, 0.0, 1e-15);
    EXPECT_NEAR(vdt::triangleEnergy(p[0], p[1], p[2]), 0.0, 1e-15);
    for (const auto& v : g.grad) {
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
    }
    for (double x : vdt::triangleAngles(p[0], p[1], p[2]))
      EXPECT_TRUE(std::isfinite(x));
  }
  // E → 0 as a triangle flattens.
  EXPECT_LT(vdt::triangleEnergy(V2(0, 0), V2(1, 0), V2(0.5, 1e-9)), 1e-7);
  EXPECT_LT(vdt::triangleEnergy(V2(0, 0), V2(1, 0), V2(3.0, 1e-9)), 1e-7);
}

} // namespace
