#pragma once
// Scaling a point set by a power of two, exactly. The energies and quality
// measures are invariant under similarities (SPEC §1.2, §1.3), but their
// floating evaluation and the optimiser's steps are not: squared lengths and
// products of them overflow above about 2^250 and underflow below 2^-250,
// and the optimiser then sees NaN or zero (issue 13). Multiplying every
// coordinate by 2^k changes no exact predicate's sign and no energy, and is
// undone exactly by 2^-k, as long as no coordinate underflows on the way;
// that is checked, not assumed.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace vdt {

// Inputs whose largest coordinate magnitude lies in [2^-kSafeScale,
// 2^kSafeScale] are left as they are (bit for bit what every test and user
// has had): the floating code is sound there with a wide margin (it was
// measured sound to about 2^±200).
inline constexpr int kSafeScale = 100;

// The k that brings the largest coordinate magnitude M of `points` into
// [2^-kSafeScale, 2^kSafeScale]; 0 when M is already there, or 0 or not
// finite. A huge M is scaled down no further than 2^(kSafeScale - 1), so that
// no more small coordinates than needed underflow; a tiny one is scaled up
// to [1/2, 1) (always exact), where the predicates' floating filters decide
// nearly every call (near 2^-100 they often fall through to the slow exact
// stage).
template <class Vec> int safeScaleExponent(std::span<const Vec> points) {
  double m = 0.0;
  for (const Vec& p : points)
    for (int i = 0; i < Vec::length(); ++i)
      m = std::max(m, std::abs(p[i]));
  if (!(m > 0.0) || !std::isfinite(m))
    return 0;
  const int e = std::ilogb(m); // 2^e <= m < 2^(e+1)
  if (e > kSafeScale - 1)
    return kSafeScale - 1 - e;
  if (e < -kSafeScale)
    return -1 - e;
  return 0;
}

// Multiplies every coordinate by 2^k. False, with `points` unchanged, when
// that is not exact for some coordinate (it would underflow to a subnormal
// and lose bits, or overflow), so that 2^-k would not give it back.
template <class Vec> bool scaleExactly(std::span<Vec> points, int k) {
  if (k == 0)
    return true;
  for (const Vec& p : points)
    for (int i = 0; i < Vec::length(); ++i) {
      const double y = std::ldexp(p[i], k);
      if (!std::isfinite(y) || std::ldexp(y, -k) != p[i])
        return false;
    }
  for (Vec& p : points)
    for (int i = 0; i < Vec::length(); ++i)
      p[i] = std::ldexp(p[i], k);
  return true;
}

// Multiplies every coordinate by 2^k, rounding where it must (the way back
// of a scaleExactly: exact for every point it scaled and did not move).
template <class Vec> void scaleBy(std::span<Vec> points, int k) {
  if (k != 0)
    for (Vec& p : points)
      for (int i = 0; i < Vec::length(); ++i)
        p[i] = std::ldexp(p[i], k);
}

} // namespace vdt
