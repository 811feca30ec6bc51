#pragma once
// The filters of the exact predicates (predicates.h), inline: Shewchuk's
// stage A, a few dozen flops with a proven error bound, decides almost every
// call, and a call out of line cost a fifth of the time of the 2D
// construction's walk and flips (issue 14). Only the undecided calls go to
// the out-of-line stages B and C (predicates2.cpp, predicates3.cpp;
// predicates_detail.h describes the scheme and proves the constants).
//
// The error analysis assumes each operation rounded on its own: no fused
// multiply-add contracted from these expressions and no fast-math. The
// project compiles everything with -ffp-contract=off (CMakeLists.txt), and
// fast-math is refused here.
#if defined(__FAST_MATH__)
#error "the exact predicates' filters need IEEE double arithmetic: do not compile with -ffast-math"
#endif
#include <cmath>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace vdt::predicates {

namespace filter {
// Half an ulp of 1: the relative rounding error of one operation.
inline constexpr double kEpsilon = 0x1p-53;
// Shewchuk's stage-A error bounds (relative to the permanent).
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
inline constexpr double kIncircleBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;
inline constexpr double kInsphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon;
// Underflow guards: below these permanents the filter is not trusted
// (predicates_detail.h derives them).
inline constexpr double kMinPermanent2 = 0x1p-128; // orient2d, degree 2
inline constexpr double kMinPermanent3 = 0x1p-192; // orient3d, degree 3
inline constexpr double kMinPermanent4 = 0x1p-256; // incircle, degree 4
inline constexpr double kMinPermanent5 = 0x1p-320; // insphere, degree 5
} // namespace filter

namespace detail {
// Stages B and C, for the calls the filter left undecided.
int orient2dAdapt(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double permanent);
int incircleAdapt(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d,
                  double permanent);
int orient3dAdapt(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                  double permanent);
int insphereAdapt(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                  const glm::dvec3& e, double permanent);
} // namespace detail

// Each filter computes Shewchuk's stage-A expression on differences to the
// last point, in the operation order his error analysis assumes.

inline int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const double acx = a.x - c.x;
  const double bcx = b.x - c.x;
  const double acy = a.y - c.y;
  const double bcy = b.y - c.y;
  const double left = acx * bcy;
  const double right = acy * bcx;
  const double det = left - right;
  const double permanent = std::fabs(left) + std::fabs(right);
  const double bound = filter::kOrient2dBound * permanent;
  if (permanent > filter::kMinPermanent2 && (det > bound || -det > bound)) {
    return (det > 0.0) - (det < 0.0);
  }
  return detail::orient2dAdapt(a, b, c, permanent);
}

inline int incircle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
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
  const double bound = filter::kIncircleBound * permanent;
  if (permanent > filter::kMinPermanent4 && (det > bound || -det > bound)) {
    return (det > 0.0) - (det < 0.0);
  }
  return detail::incircleAdapt(a, b, c, d, permanent);
}

inline int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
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
  const double bound = filter::kOrient3dBound * permanent;
  if (permanent > filter::kMinPermanent3 && (det > bound || -det > bound)) {
    return (det > 0.0) - (det < 0.0);
  }
  return detail::orient3dAdapt(a, b, c, d, permanent);
}

inline int insphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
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
  const double bound = filter::kInsphereBound * permanent;
  if (permanent > filter::kMinPermanent5 && (det > bound || -det > bound)) {
    return (det > 0.0) - (det < 0.0);
  }
  return detail::insphereAdapt(a, b, c, d, e, permanent);
}

} // namespace vdt::predicates
