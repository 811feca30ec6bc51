#include "core/points/spatial_sort.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

// f(i) for every point index, in parallel: the Hilbert keys are independent
// (the 3D ones were about 4 % of the 3D construction, on one thread).
template <class F> void forEachPoint(std::size_t n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i)
      f(i);
  });
}

// A stable LSD radix sort of (key, index) pairs by key, 11 bits a pass,
// passing over the digits every pair shares. The keys are computed once, so
// moving them with their indices replaces the comparison sort's indirect
// loads (key[order[i]], a cache miss each at 10^6 points) by streaming
// passes: a BRIO order of 10^6 points took a fifth of the 2D construction.
struct KeyIndex {
  std::uint64_t key;
  std::uint32_t index;
};

void radixSortByKey(std::vector<KeyIndex>& a, std::vector<KeyIndex>& scratch) {
  constexpr int kBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kBits;
  if (a.size() < 64) { // small rounds: the histograms would cost more than the sort
    std::stable_sort(a.begin(), a.end(), [](const KeyIndex& x, const KeyIndex& y) { return x.key < y.key; });
    return;
  }
  std::uint64_t all = 0;
  for (const KeyIndex& e : a)
    all |= e.key;
  scratch.resize(a.size());
  std::vector<std::size_t> count(kBuckets);
  for (int shift = 0; shift < 64 && (all >> shift) != 0; shift += kBits) {
    std::fill(count.begin(), count.end(), 0);
    for (const KeyIndex& e : a)
      ++count[(e.key >> shift) & (kBuckets - 1)];
    if (count[a.front().key >> shift & (kBuckets - 1)] == a.size())
      continue; // one digit for all: this pass would not move anything
    std::size_t sum = 0;
    for (std::size_t& c : count)
      sum += std::exchange(c, sum);
    for (const KeyIndex& e : a)
      scratch[count[(e.key >> shift) & (kBuckets - 1)]++] = e;
    a.swap(scratch);
  }
}

// BRIO rounds [0, n/2^k), ..., [n/4, n/2), [n/2, n) of a shuffled order, each
// sorted by key (stably: points of one Hilbert cell keep the shuffle's order).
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
  std::vector<KeyIndex> round, scratch;
  for (std::size_t r = 0; r + 1 < bounds.size(); ++r) {
    round.clear();
    for (std::size_t i = bounds[r]; i < bounds[r + 1]; ++i)
      round.push_back({key[order[i]], order[i]});
    radixSortByKey(round, scratch);
    for (std::size_t i = 0; i < round.size(); ++i)
      order[bounds[r] + i] = round[i].index;
  }
}

} // namespace

namespace {

// The classic conversion, level by level from bit `top` down: pick the
// quadrant, then rotate/reflect the lower bits so the sub-curve has the
// standard shape. The rotation is one of four states that commute (swap x
// and y; reflect both), tracked in *swap and *reflect.
std::uint64_t hilbertLevels2(std::uint32_t x, std::uint32_t y, int levels, bool* swap, bool* reflect) {
  std::uint64_t d = 0;
  for (int level = levels - 1; level >= 0; --level) {
    std::uint32_t rx = (x >> level) & 1u, ry = (y >> level) & 1u;
    if (*reflect) {
      rx ^= 1u;
      ry ^= 1u;
    }
    if (*swap)
      std::swap(rx, ry);
    d = (d << 2) | ((3u * rx) ^ ry);
    if (ry == 0) {
      *reflect = *reflect != (rx == 1);
      *swap = !*swap;
    }
  }
  return d;
}

// hilbertLevels2 four levels at a time: for each state and pair of nibbles,
// the 8 bits of index and the state after them. Without it the per-level
// branches, taken at random, cost a sixth of the 2D construction.
struct HilbertTable2 {
  std::uint16_t entry[4][256]; // digits | next state << 8; state = swap + 2 reflect
  HilbertTable2() {
    for (int state = 0; state < 4; ++state)
      for (std::uint32_t x = 0; x < 16; ++x)
        for (std::uint32_t y = 0; y < 16; ++y) {
          bool swap = (state & 1) != 0, reflect = (state & 2) != 0;
          const std::uint64_t d = hilbertLevels2(x, y, 4, &swap, &reflect);
          entry[state][x << 4 | y] =
              static_cast<std::uint16_t>(d | (std::uint64_t(swap) + 2u * reflect) << 8);
        }
  }
};

} // namespace

std::uint64_t hilbertIndex2(std::uint32_t x, std::uint32_t y, int order) {
  static const HilbertTable2 table;
  const int lead = order % 4; // levels above the last multiple of 4, one by one
  bool swap = false, reflect = false;
  std::uint64_t d =
      lead > 0 ? hilbertLevels2(x >> (order - lead), y >> (order - lead), lead, &swap, &reflect) : 0;
  unsigned state = unsigned(swap) + 2u * unsigned(reflect);
  for (int shift = order - lead - 4; shift >= 0; shift -= 4) {
    const std::uint16_t e = table.entry[state][((x >> shift) & 15u) << 4 | ((y >> shift) & 15u)];
    d = (d << 8) | (e & 0xffu);
    state = e >> 8;
  }
  return d;
}

std::vector<std::uint32_t> brioHilbertOrder2(std::span<const glm::dvec2> points, std::uint64_t seed) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2)
    return order;

  // Plain variables, not a structured binding: clang 14 cannot capture one.
  const auto bounds = boundsOf(points);
  const auto lo = bounds.first, hi = bounds.second;
  constexpr int kOrder = 20; // 2^20 cells per axis: finer than any realistic point spacing
  const double cells = double(1u << kOrder) - 1.0;
  const double span = std::max(hi.x - lo.x, hi.y - lo.y);
  const double scale = span > 0 ? cells / span : 0.0;
  std::vector<std::uint64_t> key(n);
  forEachPoint(n, [&](std::size_t i) {
    const auto qx = static_cast<std::uint32_t>((points[i].x - lo.x) * scale);
    const auto qy = static_cast<std::uint32_t>((points[i].y - lo.y) * scale);
    key[i] = hilbertIndex2(qx, qy, kOrder);
  });

  sortRoundsByKey(order, key, seed);
  return order;
}

namespace {

// Bits 0..20 of x moved to bits 0, 3, 6, ..., 60 (the Morton spread).
std::uint64_t spreadBy3(std::uint32_t x) {
  std::uint64_t v = x & 0x1fffffu;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

} // namespace

std::uint64_t hilbertIndex3(std::uint32_t x, std::uint32_t y, std::uint32_t z, int order) {
  // Skilling's method ("Programming the Hilbert curve", 2004): turn the
  // coordinates into the "transposed" Hilbert index in place, then
  // interleave its bits. Level by level from the top, each coordinate whose
  // bit is set inverts the lower bits of x; otherwise x and it exchange their
  // lower bits. That undoes the rotation of the sub-cube the point is in.
  // Written with masks, not branches: the bits are random for random points,
  // and the mispredicted branches made a key cost about 180 ns.
  std::uint32_t c[3] = {x, y, z};
  const std::uint32_t top = 1u << (order - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t low = q - 1;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t set = 0u - ((c[i] & q) != 0); // all ones when the bit is set
      const std::uint32_t t = (c[0] ^ c[i]) & low & ~set;
      c[0] ^= (low & set) | t;
      c[i] ^= t;
    }
  }
  // Gray code.
  c[1] ^= c[0];
  c[2] ^= c[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    t ^= (q - 1) & (0u - ((c[2] & q) != 0));
  for (auto& ci : c)
    ci ^= t;
  // Bit b of c[0], c[1], c[2] at bits 3b + 2, 3b + 1, 3b.
  return spreadBy3(c[0]) << 2 | spreadBy3(c[1]) << 1 | spreadBy3(c[2]);
}

std::vector<std::uint32_t> brioHilbertOrder3(std::span<const glm::dvec3> points, std::uint64_t seed) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2)
    return order;

  // Plain variables, not a structured binding: clang 14 cannot capture one.
  const auto bounds = boundsOf(points);
  const auto lo = bounds.first, hi = bounds.second;
  constexpr int kOrder = 21; // 63 bits of index: 2^21 cells per axis
  const double cells = double(1u << kOrder) - 1.0;
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double scale = span > 0 ? cells / span : 0.0;
  std::vector<std::uint64_t> key(n);
  forEachPoint(n, [&](std::size_t i) {
    const auto qx = static_cast<std::uint32_t>((points[i].x - lo.x) * scale);
    const auto qy = static_cast<std::uint32_t>((points[i].y - lo.y) * scale);
    const auto qz = static_cast<std::uint32_t>((points[i].z - lo.z) * scale);
    key[i] = hilbertIndex3(qx, qy, qz, kOrder);
  });
  sortRoundsByKey(order, key, seed);
  return order;
}

} // namespace vdt
