// Tet energy gradient and angles against references (SPEC §1.3).
//
// Besides the SPEC vectors (test_tet_energy_values.cpp), the gradient is checked against central
// differences of the energy on well-shaped tets, and against an independent long double evaluation of
// the SPEC's atan2 forms with forward-mode dual numbers (on thin tets: slivers, needles, caps, wedges,
// where a difference quotient in double precision would need a step below the tet's thickness and lose
// most digits to rounding). The dual reference is itself checked against Richardson-extrapolated long
// double differences.
#include "tet_energy_test_util.h"

#include "core/tet/tet_numbering.h"
#include "optim/energy/tet_energy.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace {

using namespace vdt::tet_energy_testing;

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
  const auto& ev = vdt::kEdgeVertex;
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
} // namespace
