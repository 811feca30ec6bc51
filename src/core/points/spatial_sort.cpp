#include "core/points/spatial_sort.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <numeric>
#include <random>
#include <utility>

namespace vdt {
namespace {

// The smallest axis-aligned box holding the (non-empty) points: lo, hi.
template <class Vec> std::pair<Vec, Vec> boundsOf(std::span<const Vec> points) {
  Vec lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return {lo, hi};
}

// BRIO rounds [0, n/2^k), ..., [n/4, n/2), [n/2, n) of a shuffled order, each
// sorted by key.
void sortRoundsByKey(std::vector<std::uint32_t>& order, const std::vector<std::uint64_t>& key,
                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::size_t end = order.size();
  std::vector<std::size_t> bounds{end};
  while (end > 256) {
    end /= 2;
    bounds.push_back(end);
  }
  bounds.push_back(0);
  std::reverse(bounds.begin(), bounds.end());
  for (std::size_t r = 0; r + 1 < bounds.size(); ++r)
    std::sort(order.begin() + static_cast<std::ptrdiff_t>(bounds[r]),
              order.begin() + static_cast<std::ptrdiff_t>(bounds[r + 1]),
              [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
}

} // namespace

std::uint64_t hilbertIndex2(std::uint32_t x, std::uint32_t y, int order) {
  // The classic iterative conversion: at each level pick the quadrant, then
  // rotate/reflect the coordinates so the sub-curve has the standard shape.
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << (order - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    d += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - (x & (s - 1)) + (x & ~(s - 1));
        y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
      }
      std::swap(x, y);
    }
  }
  return d;
}

std::vector<std::uint32_t> brioHilbertOrder2(std::span<const glm::dvec2> points, std::uint64_t seed) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2)
    return order;

  const auto [lo, hi] = boundsOf(points);
  constexpr int kOrder = 20; // 2^20 cells per axis: finer than any realistic point spacing
  const double cells = double(1u << kOrder) - 1.0;
  const double span = std::max(hi.x - lo.x, hi.y - lo.y);
  const double scale = span > 0 ? cells / span : 0.0;
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto qx = static_cast<std::uint32_t>((points[i].x - lo.x) * scale);
    const auto qy = static_cast<std::uint32_t>((points[i].y - lo.y) * scale);
    key[i] = hilbertIndex2(qx, qy, kOrder);
  }

  sortRoundsByKey(order, key, seed);
  return order;
}

std::uint64_t hilbertIndex3(std::uint32_t x, std::uint32_t y, std::uint32_t z, int order) {
  // Skilling's method ("Programming the Hilbert curve", 2004): turn the
  // coordinates into the "transposed" Hilbert index in place, then
  // interleave its bits. Level by level from the top, each coordinate whose
  // bit is set inverts the lower bits of x; otherwise x and it exchange their
  // lower bits. That undoes the rotation of the sub-cube the point is in.
  std::uint32_t c[3] = {x, y, z};
  const std::uint32_t top = 1u << (order - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t low = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (c[i] & q) {
        c[0] ^= low;
      } else {
        const std::uint32_t t = (c[0] ^ c[i]) & low;
        c[0] ^= t;
        c[i] ^= t;
      }
    }
  }
  // Gray code.
  c[1] ^= c[0];
  c[2] ^= c[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (c[2] & q)
      t ^= q - 1;
  for (auto& ci : c)
    ci ^= t;
  std::uint64_t d = 0;
  for (int b = order - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i)
      d = (d << 1) | ((c[i] >> b) & 1u);
  return d;
}

std::vector<std::uint32_t> brioHilbertOrder3(std::span<const glm::dvec3> points, std::uint64_t seed) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2)
    return order;

  const auto [lo, hi] = boundsOf(points);
  constexpr int kOrder = 21; // 63 bits of index: 2^21 cells per axis
  const double cells = double(1u << kOrder) - 1.0;
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double scale = span > 0 ? cells / span : 0.0;
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto qx = static_cast<std::uint32_t>((points[i].x - lo.x) * scale);
    const auto qy = static_cast<std::uint32_t>((points[i].y - lo.y) * scale);
    const auto qz = static_cast<std::uint32_t>((points[i].z - lo.z) * scale);
    key[i] = hilbertIndex3(qx, qy, qz, kOrder);
  }
  sortRoundsByKey(order, key, seed);
  return order;
}

} // namespace vdt
