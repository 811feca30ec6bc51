// Tet energy, angles and gradient (SPEC §1.3).
//
// The gradient is checked three ways: against the SPEC vectors, against central differences of the
// energy on well-shaped tets, and against an independent long double evaluation of the SPEC's atan2
// forms with forward-mode dual numbers (on thin tets: slivers, needles, caps, wedges, where a
// difference quotient in double precision would need a step below the tet's thickness and lose most
// digits to rounding). The dual reference is itself checked against Richardson-extrapolated long double
// differences.
#include "optim/tet_energy.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using V3 = glm::dvec3;
constexpr double kPi = std::numbers::pi;

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

nlohmann::json referenceValues() {
  std::ifstream in(VDT_TEST_DATA "/reference_values.json");
  EXPECT_TRUE(in.good()) << "cannot open " << VDT_TEST_DATA "/reference_values.json";
  return nlohmann::json::parse(in);
}

V3 point(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

using Tet = std::array<V3, 4>;

// ---------------------------------------------------------------------------------------------------
// Long double reference with forward-mode dual numbers: value and its 12 partial derivatives.
using LD = long double;
struct Dual {
  LD v = 0;
  LD d[12] = {};
  Dual() = default;
  Dual(LD x) : v(x) {} // NOLINT: implicit from constants
};
Dual operator+(const Dual& a, const Dual& b) {
  Dual r(a.v + b.v);
  for (int i = 0; i < 12; ++i)
    r.d[i] = a.d[i] + b.d[i];
  return r;
}
Dual operator-(const Dual& a, const Dual& b) {
  Dual r(a.v - b.v);
  for (int i = 0; i < 12; ++i)
    r.d[i] = a.d[i] - b.d[i];
  return r;
}
Dual operator-(const Dual& a) {
  return Dual(0) - a;
}
Dual operator*(const Dual& a, const Dual& b) {
  Dual r(a.v * b.v);
  for (int i = 0; i < 12; ++i)
    r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
Dual operator/(const Dual& a, const Dual& b) {
  Dual r(a.v / b.v);
  for (int i = 0; i < 12; ++i)
    r.d[i] = (a.d[i] - r.v * b.d[i]) / b.v;
  return r;
}
Dual sqrt(const Dual& a) {
  Dual r(std::sqrt(a.v));
  for (int i = 0; i < 12; ++i)
    r.d[i] = a.d[i] / (2 * r.v);
  return r;
}
Dual abs(const Dual& a) {
  return a.v < 0 ? -a : a;
}
Dual atan2(const Dual& s, const Dual& c) {
  Dual r(std::atan2(s.v, c.v));
  const LD den = s.v * s.v + c.v * c.v;
  for (int i = 0; i < 12; ++i)
    r.d[i] = (c.v * s.d[i] - s.v * c.d[i]) / den;
  return r;
}

struct DV {
  Dual x, y, z;
};
DV operator-(const DV& a, const DV& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
DV operator+(const DV& a, const DV& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
DV operator*(const Dual& s, const DV& a) {
  return {s * a.x, s * a.y, s * a.z};
}
Dual dot(const DV& a, const DV& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
DV cross(const DV& a, const DV& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Dual norm(const DV& a) {
  return sqrt(dot(a, a));
}

struct Reference {
  LD energy;
  std::array<LD, 10> angles; // header order: edges 01 02 03 12 13 23, then φ_0..φ_3
  std::array<V3, 4> grad;
};

// (b − a) × (c − a), computed as the cross product of the triangle's two shortest edges (a cyclic
// rotation of the vertices gives the same vector): the most accurate of the three equal forms.
DV orientedNormal(const DV& a, const DV& b, const DV& c) {
  const LD ab = dot(b - a, b - a).v, bc = dot(c - b, c - b).v, ca = dot(a - c, a - c).v;
  if (bc >= ab && bc >= ca)
    return cross(b - a, c - a);
  if (ca >= ab)
    return cross(c - b, a - b);
  return cross(a - c, b - c);
}

// SPEC §1.3 as written: unit outward normals n_i, areas A_i, volume V, circumcentre c, face circumradii
// r_i, signed distances d_i. Two choices only serve the precision of the reference on thin tets: the
// volume and the circumcentre are taken relative to the vertex with the shortest incident edges, and
// every cross product of two edges of a triangle is taken between its two shortest edges; the volume is
// the triple product with the smallest rounding-error bound.
Reference reference(const Tet& t, bool derivatives = true) {
  DV p[4];
  for (std::size_t k = 0; k < 4; ++k) {
    p[k] = {Dual(t[k].x), Dual(t[k].y), Dual(t[k].z)};
    if (derivatives) {
      p[k].x.d[3 * k] = 1;
      p[k].y.d[3 * k + 1] = 1;
      p[k].z.d[3 * k + 2] = 1;
    }
  }
  auto len = [&](int a, int b) { return norm(p[b] - p[a]); };
  int base = 0;
  LD best = -1;
  for (int q = 0; q < 4; ++q) {
    LD prod = 1;
    for (int k = 0; k < 4; ++k)
      if (k != q)
        prod *= len(q, k).v;
    if (best < 0 || prod < best) {
      best = prod;
      base = q;
    }
  }
  int o[3], j = 0;
  for (int k = 0; k < 4; ++k)
    if (k != base)
      o[j++] = k;
  const DV u[3] = {p[o[0]] - p[base], p[o[1]] - p[base], p[o[2]] - p[base]};
  // w[m] = u[m+1] × u[m+2] (indices mod 3), so det = u[m]·w[m] for each m.
  DV w[3];
  LD bound[3];
  for (int m = 0; m < 3; ++m) {
    const int m1 = (m + 1) % 3, m2 = (m + 2) % 3;
    w[m] = orientedNormal(p[base], p[o[m1]], p[o[m2]]);
    const LD l1 = len(base, o[m1]).v, l2 = len(base, o[m2]).v, l3 = len(o[m1], o[m2]).v;
    bound[m] = len(base, o[m]).v * l1 * l2 * l3 / std::max({l1, l2, l3});
  }
  const int mb = int(std::min_element(bound, bound + 3) - bound);
  const Dual det = dot(u[mb], w[mb]);
  const Dual vol = abs(det) / Dual(6);

  DV n[4];
  Dual area[4], circ[4];
  for (int i = 0; i < 4; ++i) {
    int f[3], m = 0;
    for (int k = 0; k < 4; ++k)
      if (k != i)
        f[m++] = k;
    DV v = Dual(0.5) * orientedNormal(p[f[0]], p[f[1]], p[f[2]]);
    if (dot(v, p[i] - p[f[0]]).v > 0) // outward: away from vertex i
      v = Dual(-1) * v;
    area[i] = norm(v);
    n[i] = (Dual(1) / area[i]) * v;
    circ[i] = len(f[0], f[1]) * len(f[0], f[2]) * len(f[1], f[2]) / (Dual(4) * area[i]);
  }
  const DV num = dot(u[0], u[0]) * w[0] + dot(u[1], u[1]) * w[1] + dot(u[2], u[2]) * w[2];
  const DV centre = p[base] + (Dual(1) / (Dual(2) * det)) * num;

  Reference r{};
  Dual sum(0);
  const int ev[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int k = 0; k < 6; ++k) {
    int fi = -1, fj = -1;
    for (int f = 0; f < 4; ++f)
      if (f != ev[k][0] && f != ev[k][1])
        (fi < 0 ? fi : fj) = f;
    const Dual th =
        atan2(Dual(3) * vol * len(ev[k][0], ev[k][1]) / (Dual(2) * area[fi] * area[fj]), -dot(n[fi], n[fj]));
    r.angles[static_cast<std::size_t>(k)] = th.v;
    sum = sum + th;
  }
  for (int i = 0; i < 4; ++i) {
    const DV& onFace = p[(i + 1) % 4];
    const Dual d = -dot(centre - onFace, n[i]); // positive on the tet's side
    const Dual phi = atan2(circ[i], d);
    r.angles[static_cast<std::size_t>(6 + i)] = phi.v;
    sum = sum + phi;
  }
  const LD pi = std::numbers::pi_v<long double>;
  const Dual e = Dual(4 * pi * pi / 3) - Dual(pi / 3) * sum;
  r.energy = e.v;
  for (int k = 0; k < 4; ++k)
    r.grad[static_cast<std::size_t>(k)] =
        V3(double(e.d[3 * k]), double(e.d[3 * k + 1]), double(e.d[3 * k + 2]));
  return r;
}

// ---------------------------------------------------------------------------------------------------
// Random shapes.

V3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(V3(g(rng), g(rng), g(rng)));
}

// A random rotation (from a random unit quaternion).
struct Rotation {
  V3 c0, c1, c2;
  V3 operator()(const V3& v) const { return v.x * c0 + v.y * c1 + v.z * c2; }
};
Rotation randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
  const double s = 1 / std::sqrt(w * w + x * x + y * y + z * z);
  w *= s, x *= s, y *= s, z *= s;
  return {V3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)),
          V3(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)),
          V3(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y))};
}

double maxEdge(const Tet& t) {
  double m = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      m = std::max(m, glm::length(t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)]));
  return m;
}

// 6√2·V / l_rms³: 1 for the regular tet, → 0 for flat ones.
double volumeLength(const Tet& t) {
  const double v = std::abs(glm::dot(t[1] - t[0], glm::cross(t[2] - t[0], t[3] - t[0]))) / 6;
  double s = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      s += glm::dot(t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)],
                    t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)]);
  const double lrms = std::sqrt(s / 6);
  return 6 * std::sqrt(2.0) * v / (lrms * lrms * lrms);
}

Tet randomTet(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    Tet t;
    for (auto& p : t)
      p = V3(u(rng), u(rng), u(rng));
    if (volumeLength(t) > 0.1)
      return t;
  }
}

enum class Thin { Sliver, ShortEdge, Needle, TwoShortEdges, Cap, Wedge, Count };
const char* thinName(Thin k) {
  static const char* names[] = {"sliver", "short edge", "needle", "two short edges", "cap", "wedge"};
  return names[static_cast<int>(k)];
}

// Thin tets of relative thickness ~eps, in random position, size, orientation and vertex order.
Tet thinTet(std::mt19937_64& rng, Thin kind, double eps) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto r = [&](double a, double b) { return a + (b - a) * (u(rng) + 1) / 2; };
  Tet t;
  switch (kind) {
  case Thin::Sliver: { // four points near a circle, alternately just above and below its plane
    const double t0 = r(0, 2 * kPi);
    for (int k = 0; k < 4; ++k) {
      const double a = t0 + k * kPi / 2 + r(-0.3, 0.3);
      t[static_cast<std::size_t>(k)] = V3(std::cos(a), std::sin(a), (k % 2 ? -eps : eps) * r(0.5, 1.5));
    }
    break;
  }
  case Thin::ShortEdge: // two vertices eps apart
    t = {V3(0, 0, 0), eps * V3(r(0.5, 1.5), r(-0.5, 0.5), r(-0.5, 0.5)),
         V3(r(0.3, 1), r(0.5, 1), r(-0.2, 0.2)), V3(r(-0.3, 0.3), r(-0.5, 0.5), r(0.5, 1))};
    break;
  case Thin::Needle: // three vertices within eps of each other, the fourth far away
    t = {V3(0, 0, 0), V3(1, 0, 0) + eps * V3(u(rng), u(rng), u(rng)),
         V3(1, 0, 0) + eps * V3(u(rng), u(rng), u(rng)), V3(1, 0, 0) + eps * V3(u(rng), u(rng), u(rng))};
    break;
  case Thin::TwoShortEdges: { // two opposite edges of length eps, far apart
    const V3 far(r(0.8, 1.2), r(-0.3, 0.3), r(-0.3, 0.3));
    t = {V3(0, 0, 0), eps * V3(u(rng), u(rng), u(rng)), far, far + eps * V3(u(rng), u(rng), u(rng))};
    break;
  }
  case Thin::Cap: // a vertex just above the interior of the opposite face
    t = {V3(1, 0, 0), V3(-0.5, 0.87, 0), V3(-0.5, -0.87, 0),
         V3(r(-0.3, 0.3), r(-0.3, 0.3), eps * r(0.5, 1.5))};
    break;
  default: // wedge: a vertex just above the plane of the other three, outside their triangle
    t = {V3(0, 0, 0), V3(1, 0, 0), V3(r(0.2, 0.8), r(0.3, 1), 0),
         V3(r(-0.5, 1.5), r(-1.5, -0.2), eps * r(0.5, 1.5))};
    break;
  }
  const Rotation rot = randomRotation(rng);
  const double s = std::pow(10.0, 2 * u(rng));
  const V3 shift(u(rng), u(rng), u(rng));
  for (auto& p : t)
    p = s * (rot(p) + shift);
  std::shuffle(t.begin(), t.end(), rng);
  return t;
}

double maxNorm(const std::array<V3, 4>& g) {
  double m = 0;
  for (const auto& v : g)
    m = std::max(m, glm::length(v));
  return m;
}

vdt::TetEnergyGradient grad(const Tet& t) {
  return vdt::tetEnergyGradient(t[0], t[1], t[2], t[3]);
}
double energy(const Tet& t) {
  return vdt::tetEnergy(t[0], t[1], t[2], t[3]);
}

// ---------------------------------------------------------------------------------------------------

TEST(TetEnergy, ReferenceVectorsFromJson) {
  const auto ref = referenceValues();
  double maxErr = 0;
  for (const auto& j : ref.at("tets")) {
    Tet t;
    for (std::size_t k = 0; k < 4; ++k)
      t[k] = point(j.at("points")[k]);
    const double e = j.at("energy").get<double>();
    EXPECT_NEAR(energy(t), e, 1e-10);
    const auto g = grad(t);
    EXPECT_NEAR(g.energy, e, 1e-10);
    maxErr = std::max(maxErr, std::abs(g.energy - e));
    for (std::size_t k = 0; k < 4; ++k) {
      const V3 gr = point(j.at("gradient")[k]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(g.grad[k][c], gr[c], 1e-10) << "vertex " << k << " coord " << c;
        maxErr = std::max(maxErr, std::abs(g.grad[k][c] - gr[c]));
      }
    }
  }
  RecordProperty("max_abs_error", sci(maxErr));
}

TEST(TetEnergy, RegularTetIsTheStrictMaximumWithZeroGradient) {
  const Tet reg = {V3(1, 1, 1), V3(1, -1, -1), V3(-1, 1, -1), V3(-1, -1, 1)};
  const auto ref = referenceValues();
  EXPECT_NEAR(vdt::kTetEnergyMax, ref.at("regular_tet_energy").get<double>(), 1e-16);
  EXPECT_NEAR(energy(reg), vdt::kTetEnergyMax, 1e-15);
  EXPECT_NEAR(4 * kPi * kPi / 3 - 10 * kPi / 3 * std::acos(1.0 / 3), vdt::kTetEnergyMax, 1e-14);
  for (double a : vdt::idealSimplexAngles(reg[0], reg[1], reg[2], reg[3]))
    EXPECT_NEAR(a, std::acos(1.0 / 3), 1e-15);
  const auto g = grad(reg);
  EXPECT_LT(maxNorm(g.grad), 1e-15);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    Tet t = reg;
    for (auto& p : t)
      p += 0.1 * randomUnit(rng) * std::uniform_real_distribution<double>(0, 1)(rng);
    EXPECT_LT(energy(t), vdt::kTetEnergyMax);
  }
}

TEST(TetEnergy, AnglesOfTheCornerTet) {
  // (0,0,0), e_x, e_y, e_z: right dihedral angles at the three edges through the origin, arccos(1/√3) at
  // the others; the circumcentre (½,½,½) lies beyond the slanted face 0, so φ_0 = π − arccos(1/3) > π/2.
  const auto a = vdt::idealSimplexAngles(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1));
  const double c = std::acos(1 / std::sqrt(3.0));
  const double expected[10] = {kPi / 2, kPi / 2, kPi / 2, c, c, c, kPi - std::acos(1.0 / 3), c, c, c};
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(a[static_cast<std::size_t>(k)], expected[k], 1e-15) << k;
  double sum = 0;
  for (double x : a)
    sum += x;
  EXPECT_NEAR(4 * kPi * kPi / 3 - kPi / 3 * sum, 0.22142854930192, 1e-13);
}

TEST(TetEnergy, GradientMatchesCentralDifferencesOnRandomTets) {
  std::mt19937_64 rng(12);
  double worst = 0;
  for (int it = 0; it < 1000; ++it) {
    const Tet t = randomTet(rng);
    const auto g = grad(t);
    EXPECT_NEAR(g.energy, energy(t), 1e-15);
    const double gmax = maxNorm(g.grad);
    const double h = 1e-6 * maxEdge(t);
    for (std::size_t k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) {
        Tet plus = t, minus = t;
        plus[k][c] += h;
        minus[k][c] -= h;
        const double fd = (energy(plus) - energy(minus)) / (plus[k][c] - minus[k][c]);
        const double err = std::abs(fd - g.grad[k][c]);
        worst = std::max(worst, err / gmax);
        EXPECT_LT(err, 1e-6 * gmax) << "tet " << it << " vertex " << k << " coord " << c;
      }
  }
  RecordProperty("max_relative_fd_error", sci(worst));
}

TEST(TetEnergy, MatchesLongDoubleDualReferenceOnRandomTets) {
  std::mt19937_64 rng(13);
  double worstE = 0, worstG = 0, worstA = 0;
  for (int it = 0; it < 1000; ++it) {
    const Tet t = randomTet(rng);
    const Reference ref = reference(t);
    const auto g = grad(t);
    const auto ang = vdt::idealSimplexAngles(t[0], t[1], t[2], t[3]);
    worstE = std::max(worstE, double(std::abs(g.energy - ref.energy)));
    EXPECT_NEAR(g.energy, double(ref.energy), 2e-15) << it;
    for (std::size_t k = 0; k < 10; ++k) {
      worstA = std::max(worstA, double(std::abs(ang[k] - ref.angles[k])));
      EXPECT_NEAR(ang[k], double(ref.angles[k]), 2e-15) << it << " angle " << k;
    }
    const double L = maxEdge(t);
    for (std::size_t k = 0; k < 4; ++k) {
      const double err = glm::length(g.grad[k] - ref.grad[k]) * L;
      worstG = std::max(worstG, err);
      EXPECT_LT(err, 1e-13) << it << " vertex " << k;
    }
  }
  RecordProperty("max_abs_energy_error", sci(worstE));
  RecordProperty("max_abs_angle_error", sci(worstA));
  RecordProperty("max_gradient_error_times_L", sci(worstG));
}

// The dual-number reference against Richardson-extrapolated long double central differences, on
// moderately thin tets (the step stays a small fraction of the thickness).
TEST(TetEnergy, DualReferenceMatchesLongDoubleDifferences) {
  std::mt19937_64 rng(14);
  for (int kind = 0; kind < static_cast<int>(Thin::Count); ++kind)
    for (double eps : {1e-1, 1e-2, 1e-3}) {
      const Tet t = thinTet(rng, static_cast<Thin>(kind), eps);
      const Reference ref = reference(t);
      const double gmax = maxNorm(ref.grad);
      const double h = 1e-2 * eps * maxEdge(t);
      for (std::size_t k = 0; k < 4; ++k)
        for (int c = 0; c < 3; ++c) {
          auto diff = [&](double step) {
            Tet plus = t, minus = t;
            plus[k][c] += step;
            minus[k][c] -= step;
            return (reference(plus, false).energy - reference(minus, false).energy) /
                   LD(plus[k][c] - minus[k][c]);
          };
          const LD richardson = (4 * diff(h / 2) - diff(h)) / 3;
          EXPECT_NEAR(double(richardson), ref.grad[k][c], 1e-7 * gmax)
              << thinName(static_cast<Thin>(kind)) << " eps " << eps << " vertex " << k << " coord " << c;
        }
    }
}

// Thin tets: energy, angles and gradient against the long double reference. The per-angle terms of the
// gradient grow like 1/ε and cancel, so its error grows like C/ε in units of 1/L (the gradient scale of a
// well-shaped tet of size L), with C ~ 1e-15 for slivers, caps and wedges and up to ~1e-13 for needles and
// tets with two short opposite edges (seen against a 113-bit evaluation; the tolerances leave a margin of
// about 10). The energy stays accurate to ~1e-15 absolute. On the two-short-edges shape the gradient itself
// is only ~ε/L, so its relative error there is ~1e-13/ε².
double gradientTolerance(Thin kind) {
  switch (kind) {
  case Thin::Needle:
  case Thin::TwoShortEdges:
    return 1e-12;
  case Thin::ShortEdge:
    return 3e-14;
  default:
    return 1e-14;
  }
}

TEST(TetEnergy, ThinTetsAreFiniteAndAccurate) {
  std::mt19937_64 rng(15);
  for (int kind = 0; kind < static_cast<int>(Thin::Count); ++kind) {
    double worstE = 0, worstG = 0;
    for (double eps : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
      for (int it = 0; it < 40; ++it) {
        const Tet t = thinTet(rng, static_cast<Thin>(kind), eps);
        const Reference ref = reference(t);
        const auto g = grad(t);
        const auto ang = vdt::idealSimplexAngles(t[0], t[1], t[2], t[3]);
        const double L = maxEdge(t);
        const std::string what = std::string(thinName(static_cast<Thin>(kind))) + " eps " + sci(eps);
        ASSERT_TRUE(std::isfinite(g.energy)) << what;
        EXPECT_GE(g.energy, 0.0) << what;
        EXPECT_NEAR(g.energy, energy(t), 1e-15) << what;
        EXPECT_NEAR(g.energy, double(ref.energy), 2e-14) << what;
        worstE = std::max(worstE, double(std::abs(g.energy - ref.energy)));
        for (std::size_t k = 0; k < 10; ++k) {
          ASSERT_TRUE(std::isfinite(ang[k])) << what;
          // The face angles φ_i of a thin tet are individually ill-conditioned (the circumcentre is);
          // only their sum with the dihedral angles is not.
          const double tol = k < 6 ? 1e-14 : 1e-14 / eps;
          EXPECT_NEAR(ang[k], double(ref.angles[k]), tol) << what << " angle " << k;
        }
        for (std::size_t k = 0; k < 4; ++k) {
          ASSERT_TRUE(std::isfinite(g.grad[k].x) && std::isfinite(g.grad[k].y) && std::isfinite(g.grad[k].z))
              << what;
          const double err = glm::length(g.grad[k] - ref.grad[k]) * L;
          worstG = std::max(worstG, err * eps);
          EXPECT_LT(err, 1e-13 + gradientTolerance(static_cast<Thin>(kind)) / eps) << what << " vertex " << k;
        }
      }
    }
    RecordProperty(std::string("max_abs_energy_error_") + std::to_string(kind), sci(worstE));
    RecordProperty(std::string("max_gradient_error_times_L_eps_") + std::to_string(kind), sci(worstG));
  }
}

// E → 0 for every flat tet, at most linearly in the relative thickness ε. It tracks the volume–length
// measure VL (SPEC §1.3) for slivers, caps, wedges and tets with short edges, E ≈ 0.3–0.6·VL, but not for
// needles (three vertices within ε of each other, the fourth far away): there VL ~ ε² while E ~ ε.
TEST(TetEnergy, FlatTetsHaveEnergyTendingToZero) {
  std::mt19937_64 rng(16);
  for (int kind = 0; kind < static_cast<int>(Thin::Count); ++kind) {
    const Thin thin = static_cast<Thin>(kind);
    for (int it = 0; it < 20; ++it) {
      const std::uint64_t seed = rng();
      double previous = vdt::kTetEnergyMax;
      for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10, 1e-12}) {
        std::mt19937_64 same(seed); // the same shape, thinner
        const Tet t = thinTet(same, thin, eps);
        const double e = energy(t), vl = volumeLength(t);
        const std::string what = std::string(thinName(thin)) + " eps " + sci(eps);
        EXPECT_GE(e, 0.0) << what;
        EXPECT_LT(e, eps + 1e-14) << what;
        EXPECT_LE(e, previous + 1e-15) << what;
        previous = e;
        if (vl > 1e-8 && eps < 0.1) {
          if (thin == Thin::Needle) {
            if (eps <= 1e-3) {
              EXPECT_GT(e, 20 * vl) << what;
            }
          } else {
            EXPECT_GT(e, 0.2 * vl) << what;
            EXPECT_LT(e, 0.7 * vl) << what;
          }
        }
      }
      EXPECT_LT(previous, 1e-11);
    }
  }
  // Very thin needles: E stays proportional to ε (the product of the ten (C, S) pairs, ~ε^28, must not
  // underflow).
  std::mt19937_64 seeds(20);
  for (int it = 0; it < 20; ++it) {
    const std::uint64_t seed = seeds();
    std::mt19937_64 a(seed), b(seed);
    const double e6 = energy(thinTet(a, Thin::Needle, 1e-6)), e11 = energy(thinTet(b, Thin::Needle, 1e-11));
    EXPECT_NEAR(e11 / 1e-11, e6 / 1e-6, 1e-3 * e6 / 1e-6);
  }
}

TEST(TetEnergy, DegenerateTetsGiveZeroEnergyAndFiniteGradient) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> grid(-1000, 1000);
  std::vector<Tet> cases = {
      {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.3, 0.4, 0)}, // coplanar, z = 0
      {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(1, 1, 0)},     // coplanar and cocircular
      {V3(0, 0, 0), V3(1, 1, 1), V3(2, 2, 2), V3(3, 3, 3)},     // collinear
      {V3(0, 0, 0), V3(0, 0, 0), V3(0, 1, 0), V3(0, 0, 1)},     // two coincident points
      {V3(1, 2, 3), V3(1, 2, 3), V3(1, 2, 3), V3(1, 2, 3)},     // all coincident
      {V3(0, 0, 0), V3(1, 0, 0), V3(1, 0, 0), V3(0, 1, 1)},     // coincident, distinct indices
  };
  // Exactly coplanar points on a tilted plane: dyadic coordinates with z = (3x + 5y)/8 exactly.
  for (int i = 0; i < 50; ++i) {
    Tet t;
    for (auto& p : t) {
      const double x = grid(rng) / 1024.0, y = grid(rng) / 1024.0;
      p = V3(x, y, (3 * x + 5 * y) / 8);
    }
    cases.push_back(t);
  }
  for (const Tet& t : cases) {
    const auto g = grad(t);
    EXPECT_EQ(g.energy, 0.0);
    EXPECT_EQ(energy(t), 0.0);
    for (const auto& v : g.grad) {
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
      EXPECT_EQ(glm::length(v), 0.0);
    }
    for (double a : vdt::idealSimplexAngles(t[0], t[1], t[2], t[3])) {
      EXPECT_TRUE(std::isfinite(a));
      EXPECT_GE(a, 0.0);
      EXPECT_LE(a, kPi);
    }
  }
  // Coplanar up to the rounding of the coordinates (a general plane, full-precision coordinates): the
  // volume is rounding noise; the energy must be negligible and everything finite.
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const V3 o(u(rng), u(rng), u(rng)), a = randomUnit(rng), b0 = randomUnit(rng);
    const V3 b = glm::normalize(b0 - glm::dot(a, b0) * a);
    Tet t;
    for (auto& p : t)
      p = o + u(rng) * a + u(rng) * b;
    const auto g = grad(t);
    EXPECT_TRUE(std::isfinite(g.energy));
    EXPECT_LT(g.energy, 1e-12);
    for (const auto& v : g.grad)
      EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  }
}

// The scale of a gradient for comparisons: a thin tet's own gradient can be far smaller than 1/L, the
// gradient of a well-shaped tet of its size, but its rounding errors are relative to 1/L.
double gradientScale(const Tet& t, const std::array<V3, 4>& g) {
  return std::max(maxNorm(g), 1 / maxEdge(t));
}

TEST(TetEnergy, GradientSumsToZeroAndScalesAsOneOverS) {
  std::mt19937_64 rng(18);
  for (int it = 0; it < 1000; ++it) {
    const bool thin = it % 2 == 0;
    const Tet t = thin ? thinTet(rng, static_cast<Thin>(it / 2 % 6), 1e-3) : randomTet(rng);
    const auto g = grad(t);
    // Thin (ε = 1e-3) tets: errors ~1e-16/ε relative, see ThinTetsAreFiniteAndAccurate.
    const double tol = (thin ? 1e-10 : 1e-13) * gradientScale(t, g.grad);
    EXPECT_LT(glm::length(g.grad[0] + g.grad[1] + g.grad[2] + g.grad[3]), tol) << it;
    for (double s : {0.001, 3.7, 1000.0}) {
      Tet ts = t;
      for (auto& p : ts)
        p *= s;
      const auto gs = grad(ts);
      EXPECT_NEAR(gs.energy, g.energy, thin ? 1e-13 : 1e-14) << it;
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_LT(glm::length(s * gs.grad[k] - g.grad[k]), 10 * tol) << it;
    }
    // Powers of two scale exactly, for any size the exponent range allows.
    for (double s : {0x1p-500, 0x1p-20, 0x1p30, 0x1p500}) {
      Tet ts = t;
      for (auto& p : ts)
        p *= s;
      const auto gs = grad(ts);
      EXPECT_EQ(gs.energy, g.energy) << it;
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_EQ(s * gs.grad[k], g.grad[k]) << it;
    }
  }
}

TEST(TetEnergy, InvariantUnderSimilaritiesAndPermutations) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<std::size_t, 4> perm = {0, 1, 2, 3};
  std::vector<std::array<std::size_t, 4>> perms;
  do
    perms.push_back(perm);
  while (std::next_permutation(perm.begin(), perm.end()));
  ASSERT_EQ(perms.size(), 24u);

  for (int it = 0; it < 300; ++it) {
    const bool thin = it % 2 == 0;
    const Tet t = thin ? thinTet(rng, static_cast<Thin>(it / 2 % 6), 1e-3) : randomTet(rng);
    const auto g = grad(t);
    const double G = gradientScale(t, g.grad), L = maxEdge(t);
    const auto ang = vdt::idealSimplexAngles(t[0], t[1], t[2], t[3]);
    double coord = 0;
    for (const auto& p : t)
      coord = std::max(coord, glm::length(p));
    // Moving the tet rounds its coordinates: a shape change of ~1e-16·(|p| + |shift|)/L relative, to which a
    // tet 1e-3 thin is up to 1e3 times more sensitive.
    auto tol = [&](double moved) { return (thin ? 1e-12 : 1e-14) * (1 + (coord + moved) / L); };

    const V3 shift(u(rng), u(rng), u(rng));
    Tet tt = t;
    for (auto& p : tt)
      p += shift;
    const auto gt = grad(tt);
    EXPECT_NEAR(gt.energy, g.energy, tol(glm::length(shift))) << it;
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_LT(glm::length(gt.grad[k] - g.grad[k]), 10 * tol(glm::length(shift)) * G) << it;

    const Rotation rot = randomRotation(rng);
    Tet tr = t;
    for (auto& p : tr)
      p = rot(p);
    const auto gr = grad(tr);
    EXPECT_NEAR(gr.energy, g.energy, tol(0)) << it;
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_LT(glm::length(gr.grad[k] - rot(g.grad[k])), 10 * tol(0) * G) << it;

    // Vertex order (both orientations): energy, gradient and angles are permuted, not changed, up to
    // rounding (the same edge vectors enter in another order).
    for (const auto& p : perms) {
      const Tet tp = {t[p[0]], t[p[1]], t[p[2]], t[p[3]]};
      const auto gp = grad(tp);
      EXPECT_NEAR(gp.energy, g.energy, 2e-15) << it;
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_LT(glm::length(gp.grad[k] - g.grad[p[k]]), (thin ? 1e-10 : 1e-13) * G) << it;
      const auto ap = vdt::idealSimplexAngles(tp[0], tp[1], tp[2], tp[3]);
      const std::size_t ev[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
      for (std::size_t e = 0; e < 6; ++e) {
        const std::size_t a = std::min(p[ev[e][0]], p[ev[e][1]]), b = std::max(p[ev[e][0]], p[ev[e][1]]);
        const std::size_t orig = a == 0 ? b - 1 : a + b;
        EXPECT_NEAR(ap[e], ang[orig], 1e-14) << it;
      }
      for (std::size_t i = 0; i < 4; ++i) // the face angles of a thin tet are ill-conditioned, ~1e-16/ε
        EXPECT_NEAR(ap[6 + i], ang[6 + p[i]], thin ? 1e-11 : 1e-14) << it;
    }
  }
}

} // namespace
