#include "optim/energy/tet_energy.h"

#include "core/tet/tet_numbering.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

// SPEC §1.3. With D = 6V (signed) and N_i twice the area vector of face i (the face opposite vertex i),
// outward when D > 0, both atan2 forms of the SPEC can be multiplied through by positive factors so that
// every angle is atan2(S_k, C_k) of polynomials in the edge vectors:
//
//   dihedral at edge e = face i ∩ face j:  atan2(3V·l_e/(2·A_i·A_j), −n_i·n_j) = atan2(|D|·l_e, −N_i·N_j);
//   face angle φ_i = atan2(r_i, d_i):       multiply by 2·|D|·|N_i|, with r_i = (l_a·l_b·l_c)/(2·|N_i|) and
//                                           c − p_0 = Q/(2D), Q = −Σ_{k=1..3} |p_k − p_0|²·N_k, giving
//     φ_0 = atan2(|D|·l_12·l_13·l_23, 2D² − Q·N_0),  φ_i = atan2(|D|·l_a·l_b·l_c, −Q·N_i) for i = 1, 2, 3
//   (faces 1..3 contain p_0; for face 0, (p_1 − p_0)·N_0 = D). Swapping two vertices flips D, every N_i
//   and Q, so every S_k and C_k, and hence E, is independent of the orientation.
//
// The gradient is the reverse-mode (adjoint) derivative of exactly this computation, written out by hand:
// d atan2(S, C) = (C·dS − S·dC)/(S² + C²). It needs no Cayley–Menger inverse (whose entries grow like 1/V²
// and lose all accuracy on flat tets) and has the accuracy of forward-mode dual numbers through the same
// forms at a fraction of their cost: on a tet of relative thickness ε the per-angle terms grow like 1/ε
// and cancel, so the gradient's error is about 1e-16/ε relative.
namespace vdt {
namespace {

using Vec = glm::dvec3;

// E = 4π²/3 − (π/3)·Σ angles: each of the 10 angles weighs −π/3.
constexpr double kAngleWeight = std::numbers::pi / 3.0;

// Edges, faces and their tables are tet_numbering.h's: e_k = p_b − p_a for edge k = (a, b) = kEdgeVertex[k].
// N_i = e_x × e_y for the two edges of face i other than its m-th edge kFaceEdge[i][m], each pair ordered
// so that all three choices give the same vector (N_1 = e_03 × e_02 = e_23 × e_03 = e_23 × e_02, ...).
// The cross product of the two SHORTER edges loses the least to cancellation (they enclose the largest
// angle), which matters on needles and wedges where two long edges of a face are almost parallel.
constexpr int kFaceCross[4][3][2] = {
    {{4, 5}, {3, 5}, {3, 4}}, // face 0 (1,2,3): N_0 = e_12 × e_13
    {{5, 2}, {5, 1}, {2, 1}}, // face 1 (0,2,3): N_1 = e_03 × e_02
    {{2, 4}, {0, 4}, {0, 2}}, // face 2 (0,1,3): N_2 = e_01 × e_03
    {{3, 1}, {3, 0}, {1, 0}}, // face 3 (0,1,2): N_3 = e_02 × e_01
};
// Even relabellings putting vertex q first (each is its own inverse). D and the circumcentre are computed
// from the vertex whose three edges have the smallest product of lengths (on a needle the far vertex has
// three long, nearly parallel edges, and the circumcentre relative to it loses a factor (L/ε)²).
constexpr int kRelabel[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};

// Under relabelling q, edge k is ±(input edge `source`), so that no branch is needed.
struct RelabelledEdge {
  int source;
  double sign;
};
struct RelabelTable {
  RelabelledEdge edge[4][6];
};
constexpr RelabelTable makeRelabelTable() {
  RelabelTable table{};
  for (int q = 0; q < 4; ++q)
    for (int k = 0; k < 6; ++k) {
      const int a = kRelabel[q][kEdgeVertex[k][0]], b = kRelabel[q][kEdgeVertex[k][1]];
      table.edge[q][k] = {kEdgeIndex[a][b], a < b ? 1.0 : -1.0};
    }
  return table;
}
constexpr RelabelTable kRelabelEdge = makeRelabelTable();

constexpr double kEps = std::numeric_limits<double>::epsilon();
// |D| below this multiple of its rounding-error bound (ε·|e_0k|·|x|·|y|, see setup) has no meaningful
// digit; the tet is treated as flat. Its true energy is then below ~1e-14.
constexpr double kFlatTol = 16.0 * kEps;

inline double sq(double x) {
  return x * x;
}

// 2^−⌊log2 m⌋ for m > 0, exactly: scaling the edge vectors by it leaves every rounding unchanged (E is
// scale invariant) and keeps the degree-6 polynomials S_k, C_k and their squares from overflowing or
// underflowing for tets of any size.
inline double powerOfTwoScale(double m) {
  const auto bits = std::bit_cast<std::uint64_t>(m);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0x7ff)
    return 1.0; // inf or NaN: let it propagate
  const int exponent = std::max(biased, 1) - 1023;
  return std::bit_cast<double>(static_cast<std::uint64_t>(1023 - exponent) << 52);
}

struct Tet {
  int base = 0;       // the input vertex relabelled as 0 (kRelabel)
  double scale = 1.0; // the edge vectors below are (p_b − p_a)·scale
  Vec e[6];
  double sq[6], len[6];
  int crossPair[4][2];
  Vec N[4];
  int dFace = 1; // D = −e_{0,dFace}·N_dFace
  double D = 0.0, absD = 0.0;
  Vec Q;
  double lenProd[10];            // S_k = |D|·lenProd[k]
  double S[10] = {}, C[10] = {}; // all 0 (so every angle 0) when the four points coincide
  bool flat = false;
};

// Index of the smallest of four values, without branches (the choices are data-dependent and
// unpredictable on a random mesh; a mispredicted branch costs as much as a dozen flops).
inline int argMin4(const double v[4]) {
  const int a = int(v[1] < v[0]);
  const int b = 2 + int(v[3] < v[2]);
  const int c = int(std::min(v[2], v[3]) < std::min(v[0], v[1]));
  return a + c * (b - a);
}

Tet setup(const Vec& q0, const Vec& q1, const Vec& q2, const Vec& q3) {
  Tet t;
  const Vec* in[4] = {&q0, &q1, &q2, &q3};
  Vec raw[6];
  Vec maxAbs(0.0);
  for (int k = 0; k < 6; ++k) {
    raw[k] = *in[kEdgeVertex[k][1]] - *in[kEdgeVertex[k][0]];
    // std::abs, not glm::abs: the latter is a branch, mispredicted half the time.
    maxAbs = glm::max(maxAbs, Vec(std::abs(raw[k].x), std::abs(raw[k].y), std::abs(raw[k].z)));
  }
  const double m = std::max({maxAbs.x, maxAbs.y, maxAbs.z});
  if (m == 0.0) {
    t.flat = true;
    return t;
  }
  t.scale = powerOfTwoScale(m);
  double rawSq[6];
  for (int k = 0; k < 6; ++k) {
    raw[k] *= t.scale;
    rawSq[k] = glm::dot(raw[k], raw[k]);
  }
  // The vertex with the smallest product of incident edge lengths becomes vertex 0. The relabelled edge
  // vectors are ± the ones above, exactly.
  const double incident[4] = {rawSq[0] * rawSq[1] * rawSq[2], rawSq[0] * rawSq[3] * rawSq[4],
                              rawSq[1] * rawSq[3] * rawSq[5], rawSq[2] * rawSq[4] * rawSq[5]};
  t.base = argMin4(incident);
  for (int k = 0; k < 6; ++k) {
    const RelabelledEdge& r = kRelabelEdge.edge[t.base][k];
    t.e[k] = r.sign * raw[r.source];
    t.sq[k] = rawSq[r.source];
    t.len[k] = std::sqrt(t.sq[k]);
  }
  for (int i = 0; i < 4; ++i) {
    const int* fe = kFaceEdge[i];
    // Branch-free: bool arithmetic instead of ?: (which compiles to unpredictable jumps).
    const int m01 = int(t.sq[fe[1]] > t.sq[fe[0]]);
    const int c2 = int(t.sq[fe[2]] > std::max(t.sq[fe[0]], t.sq[fe[1]]));
    const int longest = m01 + c2 * (2 - m01);
    t.crossPair[i][0] = kFaceCross[i][longest][0];
    t.crossPair[i][1] = kFaceCross[i][longest][1];
    t.N[i] = glm::cross(t.e[t.crossPair[i][0]], t.e[t.crossPair[i][1]]);
  }
  // D = −e_0k·N_k for each face k = 1..3 (the faces through vertex 0; e_0k = e[k − 1]). Its rounding error
  // is about ε·|e_0k|·(the two edges whose cross product gave N_k); take the k with the smallest bound.
  // On a tet with two short opposite edges every plain triple product crosses two long, nearly parallel
  // edges, and loses a factor L/ε.
  double bound[3];
  for (int k = 0; k < 3; ++k)
    bound[k] = t.sq[k] * t.sq[t.crossPair[k + 1][0]] * t.sq[t.crossPair[k + 1][1]];
  const int a01 = int(bound[1] < bound[0]);
  const int best = a01 + int(bound[2] < std::min(bound[0], bound[1])) * (2 - a01);
  t.dFace = best + 1;
  t.D = -glm::dot(t.e[best], t.N[t.dFace]);
  t.absD = std::abs(t.D);
  if (!(sq(t.D) > sq(kFlatTol) * bound[best])) {
    t.flat = true;
    t.D = t.absD = 0.0;
  }
  t.Q = -(t.sq[0] * t.N[1] + t.sq[1] * t.N[2] + t.sq[2] * t.N[3]);
  for (int k = 0; k < 6; ++k) {
    t.lenProd[k] = t.len[k];
    t.C[k] = -glm::dot(t.N[kEdgeFace[k][0]], t.N[kEdgeFace[k][1]]);
  }
  for (int i = 0; i < 4; ++i) {
    const int* fe = kFaceEdge[i];
    t.lenProd[6 + i] = t.len[fe[0]] * t.len[fe[1]] * t.len[fe[2]];
    t.C[6 + i] = -glm::dot(t.Q, t.N[i]);
  }
  t.C[6] += 2.0 * sq(t.D);
  for (int k = 0; k < 10; ++k)
    t.S[k] = t.absD * t.lenProd[k];
  return t;
}

// atan2(im, re) for the argument of the angle product below, which lies in [−3E_reg/π, 0] ⊂ (−0.257, 0]:
// there re > 0 and |im/re| ≤ tan(0.257) < 0.2626, where atan's Taylor series, 14 terms (the tail is below
// 2e-17 relative for |x| ≤ 0.28125), is accurate to an ulp or two and cheaper than libm's atan2, which
// handles every quadrant (tetEnergy 120 -> 108 ns per call). Anything else (a flat tet's rounding noise,
// NaN) goes to std::atan2.
constexpr double kAtanCoef[14] = {1.0,       -1.0 / 3, 1.0 / 5,   -1.0 / 7, 1.0 / 9,   -1.0 / 11, 1.0 / 13,
                                  -1.0 / 15, 1.0 / 17, -1.0 / 19, 1.0 / 21, -1.0 / 23, 1.0 / 25,  -1.0 / 27};
inline double productArgument(double im, double re) {
  if (re > 0.0 && std::abs(im) <= 0.28125 * re) {
    const double x = im / re;
    const double y = x * x, y2 = y * y, y4 = y2 * y2;
    const double* c = kAtanCoef;
    // x·(1 + y·q(y)), q(y) = Σ_{n=1..13} c_n y^(n−1), by Estrin (a chain of ~5 steps instead of 13).
    const double q01 = c[1] + c[2] * y, q23 = c[3] + c[4] * y, q45 = c[5] + c[6] * y, q67 = c[7] + c[8] * y;
    const double q89 = c[9] + c[10] * y, q1011 = c[11] + c[12] * y;
    const double q03 = q01 + y2 * q23, q47 = q45 + y2 * q67, q811 = q89 + y2 * q1011;
    const double q = (q03 + y4 * q47) + (y4 * y4) * (q811 + y4 * c[13]);
    return x + (x * y) * q;
  }
  return std::atan2(im, re);
}

struct Complex {
  double re, im;
};
// a·b, rescaled (exactly, by 2^500) when |a·b| is below 2^-500: on a needle of relative thickness ε the
// product of the ten factors is ~ε^28 and would underflow. A rescaled or unrescaled product is then
// above ~2^-501 in modulus, so multiplying two of them gives nothing subnormal. The scaled edge vectors
// are O(1) (at most 2√3 long), so a factor is below ~1e4 in modulus and the product of all ten cannot
// overflow; the branch is almost never taken.
inline Complex mul(const Complex& a, const Complex& b) {
  Complex r{a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
  if (std::abs(r.re) + std::abs(r.im) < 0x1p-500) {
    r.re *= 0x1p500;
    r.im *= 0x1p500;
  }
  return r;
}

// E = (π/3)·(4π − Σ angles) (SPEC §1.3). Since 0 ≤ E ≤ E_reg, the sum lies in [4π − 3E_reg/π, 4π], so it
// is fixed by its value modulo 2π, which is the argument of Π_k (C_k + i·S_k): one atan2 instead of ten.
// Each complex product is accurate to a few ulps in norm, so the argument is accurate to ~1e-15 absolute,
// like a sum of ten atan2.
[[gnu::always_inline]] inline double energyOf(const Tet& t) {
  Complex z[10];
  for (int k = 0; k < 10; ++k)
    z[k] = {t.C[k], t.S[k]};
  // A balanced tree of products (4 dependent multiplications instead of 9 in a chain).
  const Complex p =
      mul(mul(mul(z[0], z[1]), mul(z[2], z[3])), mul(mul(mul(z[4], z[5]), mul(z[6], z[7])), mul(z[8], z[9])));
  // A flat tet's angles sum to 4π up to rounding; E ≥ 0 holds exactly.
  return std::max(0.0, -kAngleWeight * productArgument(p.im, p.re));
}

} // namespace

std::array<double, 10> idealSimplexAngles(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                          const glm::dvec3& p3) {
  const Tet t = setup(p0, p1, p2, p3);
  std::array<double, 10> out{};
  for (int k = 0; k < 6; ++k)
    out[static_cast<std::size_t>(kRelabelEdge.edge[t.base][k].source)] = std::atan2(t.S[k], t.C[k]);
  for (int i = 0; i < 4; ++i)
    out[static_cast<std::size_t>(6 + kRelabel[t.base][i])] = std::atan2(t.S[6 + i], t.C[6 + i]);
  return out;
}

double tetEnergy(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3) {
  const Tet t = setup(p0, p1, p2, p3);
  return t.flat ? 0.0 : energyOf(t);
}

TetEnergyGradient tetEnergyGradient(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                    const glm::dvec3& p3) {
  TetEnergyGradient r;
  r.grad = {Vec(0.0), Vec(0.0), Vec(0.0), Vec(0.0)};
  const Tet t = setup(p0, p1, p2, p3);
  if (t.flat) {
    // E = 0 is the limit from every side and its minimum; E has a kink there (the one-sided gradients
    // are opposite), so the gradient returned is the symmetric choice 0.
    return r;
  }
  r.energy = energyOf(t);

  // Adjoints: w = dE/d(angle) = −π/3 for every angle.
  constexpr double w = -kAngleWeight;
  double aS[10], aC[10];
  for (int k = 0; k < 10; ++k) {
    const double den = sq(t.S[k]) + sq(t.C[k]);
    // den = 0 only where a face has collapsed to a segment inside a tet that is not quite flat by the
    // test above; that angle's derivative is undefined and dropped.
    const double f = den > 0.0 ? w / den : 0.0;
    aS[k] = f * t.C[k];
    aC[k] = -f * t.S[k];
  }
  double aAbsD = 0.0, aLen[6] = {0, 0, 0, 0, 0, 0};
  Vec aN[4] = {Vec(0.0), Vec(0.0), Vec(0.0), Vec(0.0)};
  Vec aQ(0.0);
  for (int k = 0; k < 6; ++k) {
    aAbsD += aS[k] * t.lenProd[k];
    aLen[k] += aS[k] * t.absD;
    const int i = kEdgeFace[k][0], j = kEdgeFace[k][1];
    aN[i] -= aC[k] * t.N[j];
    aN[j] -= aC[k] * t.N[i];
  }
  for (int i = 0; i < 4; ++i) {
    const double as = aS[6 + i];
    const int* fe = kFaceEdge[i];
    aAbsD += as * t.lenProd[6 + i];
    const double s = as * t.absD;
    aLen[fe[0]] += s * t.len[fe[1]] * t.len[fe[2]];
    aLen[fe[1]] += s * t.len[fe[0]] * t.len[fe[2]];
    aLen[fe[2]] += s * t.len[fe[0]] * t.len[fe[1]];
    aQ -= aC[6 + i] * t.N[i];
    aN[i] -= aC[6 + i] * t.Q;
  }
  const double aD = std::copysign(1.0, t.D) * aAbsD + aC[6] * 4.0 * t.D;

  Vec ae[6] = {Vec(0.0), Vec(0.0), Vec(0.0), Vec(0.0), Vec(0.0), Vec(0.0)};
  // Q = −(|e_0|²·N_1 + |e_1|²·N_2 + |e_2|²·N_3)
  for (int k = 0; k < 3; ++k) {
    aN[k + 1] -= t.sq[k] * aQ;
    ae[k] -= (2.0 * glm::dot(aQ, t.N[k + 1])) * t.e[k];
  }
  // D = −e_{0k}·N_k (before the normals' adjoints are passed on to the edges below)
  ae[t.dFace - 1] -= aD * t.N[t.dFace];
  aN[t.dFace] -= aD * t.e[t.dFace - 1];
  for (int k = 0; k < 6; ++k)
    if (t.len[k] > 0.0)
      ae[k] += (aLen[k] / t.len[k]) * t.e[k];
  // N = x × y: d(g·N) = dx·(y × g) + dy·(g × x)
  for (int i = 0; i < 4; ++i) {
    const int x = t.crossPair[i][0], y = t.crossPair[i][1];
    ae[x] += glm::cross(t.e[y], aN[i]);
    ae[y] += glm::cross(aN[i], t.e[x]);
  }

  // e_k = (p_b − p_a)·scale in the relabelled order; relabelled vertex v is input vertex perm[v].
  const int* perm = kRelabel[t.base];
  for (int k = 0; k < 6; ++k) {
    const Vec g = t.scale * ae[k];
    r.grad[static_cast<std::size_t>(perm[kEdgeVertex[k][1]])] += g;
    r.grad[static_cast<std::size_t>(perm[kEdgeVertex[k][0]])] -= g;
  }
  return r;
}

} // namespace vdt
