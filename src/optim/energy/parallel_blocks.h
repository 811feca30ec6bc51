#pragma once
// The parallel loops the 2D and 3D mesh energies share: per-element work in
// blocks that a raised cancel flag skips, the corner gradients gathered per
// vertex, and an all-of test that stops early. Work goes to per-index slots,
// so results do not depend on the number of threads.
#include "core/base/thread_limit.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vdt {

// [0, n) cut into consecutive blocks, one per usable thread (at most
// `most`, none shorter than `least` unless there is one block), for
// two-pass work: count per block, then fill each block from where the
// blocks before it end. The blocks' results joined in order are one pass's,
// however many there are.
struct IndexBlocks {
  std::size_t n, count;
  IndexBlocks(std::size_t size, std::size_t least, std::size_t most)
      : n(size), count(std::clamp<std::size_t>(std::min(usableThreads(), size / least), 1, most)) {}
  std::size_t begin(std::size_t b) const { return n * b / count; }
  std::size_t end(std::size_t b) const { return n * (b + 1) / count; }
  // body(b) for every block, in parallel.
  template <class Body> void forEach(const Body& body) const {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t b) { body(b); });
  }
};

inline bool raised(const std::atomic<bool>* cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}

// body(i) for every i in [0, n), in parallel blocks of `grain`; blocks that
// start after *cancel is raised do nothing (cancel may be null).
template <class Body>
void forEachInBlocks(std::size_t n, std::size_t grain, const std::atomic<bool>* cancel, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const auto& r) {
    if (raised(cancel))
      return;
    for (std::size_t i = r.begin(); i != r.end(); ++i)
      body(i);
  });
}

// grad[v] = the sum of cornerGrad over v's corners in the soup's incidence
// order (incStart, incCorner): deterministic, no atomics.
template <class Soup, class Vec>
void gatherCornerGradients(const Soup& soup, const std::vector<Vec>& cornerGrad, std::size_t grain,
                           const std::atomic<bool>* cancel, std::vector<Vec>& grad) {
  grad.resize(soup.numVertices());
  forEachInBlocks(soup.numVertices(), grain, cancel, [&](std::size_t v) {
    Vec g(0.0);
    for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i)
      g += cornerGrad[soup.incCorner[i]];
    grad[v] = g;
  });
}

// What body(i, list) appends to `list` for each i in [0, n), in index
// order: in parallel blocks of `grain`, the blocks' lists joined in order
// (tbb's reduction joins a range's left part with its right part).
template <class Body>
std::vector<std::uint32_t> collectInOrder(std::size_t n, std::size_t grain, const Body& body) {
  using List = std::vector<std::uint32_t>;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, grain), List{},
      [&](const tbb::blocked_range<std::size_t>& r, List acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
          body(i, acc);
        return acc;
      },
      [](List a, const List& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
      });
}

// Asks for the positions of element e's corners: per-element loops read
// them at random (vertex ids need not follow the elements' order), and a
// loop that asks a few elements ahead finds them in cache.
template <class Element, class Vec> inline void prefetchCorners(const Element& element, const Vec* pos) {
  for (std::uint32_t v : element)
    __builtin_prefetch(pos + v);
}
inline constexpr std::size_t kCornerPrefetch = 8; // elements ahead

// Whether test(i) holds for every i in [0, n); false, early, once one fails
// or *cancel is raised.
template <class Test>
bool allInBlocks(std::size_t n, std::size_t grain, const std::atomic<bool>* cancel, const Test& test) {
  std::atomic<bool> ok{true};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const auto& r) {
    if (raised(cancel))
      ok.store(false, std::memory_order_relaxed);
    for (std::size_t i = r.begin(); i != r.end() && ok.load(std::memory_order_relaxed); ++i)
      if (!test(i))
        ok.store(false, std::memory_order_relaxed);
  });
  return ok.load();
}

} // namespace vdt
