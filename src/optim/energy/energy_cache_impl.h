#pragma once
// EnergyGradientCache's evaluation (energy_cache.h), for the file that
// instantiates it for its dimension's kernel (mesh_energy2.cpp,
// mesh_energy3.cpp).
#include "optim/energy/energy_cache.h"
#include "optim/energy/parallel_blocks.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cstring>
#include <functional>

namespace vdt {

template <class Kernel>
double EnergyGradientCache<Kernel>::energyGradient(const Soup& soup, std::span<const Vec> pos,
                                                   std::vector<Vec>& grad, const std::atomic<bool>* cancel) {
  const std::size_t n = soup.numVertices();
  if (!valid_ || pos_.size() != n || call_ >= kUnknown - 1)
    return fullPass(soup, pos, grad, cancel);
  // The vertices that moved since the last call, compared bit for bit (the
  // values are a function of the bits).
  moved_.resize(n);
  const std::size_t movedCount = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, Kernel::kVertexGrain), std::size_t{0},
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t count) {
        for (std::size_t v = r.begin(); v != r.end(); ++v) {
          const bool moved = std::memcmp(&pos[v], &pos_[v], sizeof(Vec)) != 0;
          moved_[v] = moved ? 1 : 0;
          if (moved) {
            pos_[v] = pos[v];
            ++count;
          }
        }
        return count;
      },
      std::plus<>());
  if (static_cast<double>(movedCount) > kFullPassFraction * static_cast<double>(n))
    return fullPass(soup, pos, grad, cancel);

  const auto& elements = Kernel::elements(soup);
  // The soup of the last call (its stamp) at the same positions: the last
  // result. The fast scheme asks this at the start of every iteration, after
  // the repair's call at the same positions.
  // (A soup filled by hand, never built, has stamp 0 and is always compared.)
  if (movedCount == 0 && soup.connectivityStamp != 0 && soup.connectivityStamp == stamp0_ &&
      elements.size() == count0_) {
    recomputed_ = 0;
    grad = grad0_;
    return energy0_;
  }
  const std::uint32_t previous = call_++;
  if (!elements.empty()) {
    const std::size_t keys = std::size_t{Kernel::key(soup, elements.size() - 1)} + 1;
    if (keys > tuple_.size()) {
      tuple_.resize(keys);
      stamp_.resize(keys, kUnknown);
      energy_.resize(keys);
      corner_.resize(Kernel::kCorners * keys);
    }
  }
  // Which elements to compute again, in parallel (each element writes its
  // own key's entries and its own flag), then listed in element order.
  staleFlag_.resize(elements.size());
  forEachInBlocks(elements.size(), Kernel::kElementGrain, nullptr, [&](std::size_t e) {
    const std::uint32_t key = Kernel::key(soup, e);
    const Element& t = elements[e];
    bool same = stamp_[key] == previous && tuple_[key] == t;
    for (std::size_t k = 0; same && k < Kernel::kCorners; ++k)
      same = !moved_[t[k]];
    staleFlag_[e] = same ? 0 : 1;
    if (!same)
      tuple_[key] = t;
    stamp_[key] = call_;
  });
  stale_.clear();
  affected_.assign(n, 0);
  for (std::size_t e = 0; e < elements.size(); ++e)
    if (staleFlag_[e]) {
      stale_.push_back(static_cast<std::uint32_t>(e));
      for (std::uint32_t v : elements[e])
        affected_[v] = 1;
    }
  forEachInBlocks(stale_.size(), Kernel::kElementGrain, cancel, [&](std::size_t i) {
    const std::size_t e = stale_[i];
    const std::size_t key = Kernel::key(soup, e);
    const auto eg = Kernel::energyGradient(pos, elements[e]);
    energy_[key] = eg.energy;
    for (std::size_t k = 0; k < Kernel::kCorners; ++k)
      corner_[Kernel::kCorners * key + k] = eg.grad[k];
  });
  recomputed_ = stale_.size();
  if (stale_.empty() && elements.size() == count0_ && !(cancel && cancel->load(std::memory_order_relaxed))) {
    stamp0_ = soup.connectivityStamp;
    grad = grad0_;
    return energy0_;
  }
  return finish(soup, grad, cancel, false);
}

template <class Kernel>
double EnergyGradientCache<Kernel>::fullPass(const Soup& soup, std::span<const Vec> pos,
                                             std::vector<Vec>& grad, const std::atomic<bool>* cancel) {
  const auto& elements = Kernel::elements(soup);
  const std::size_t n = soup.numVertices();
  if (call_ >= kUnknown - 1) { // the stamps start again
    call_ = 0;
    std::fill(stamp_.begin(), stamp_.end(), kUnknown);
  }
  ++call_;
  pos_.assign(pos.begin(), pos.begin() + static_cast<std::ptrdiff_t>(n));
  const std::size_t keys = elements.empty() ? 0 : std::size_t{Kernel::key(soup, elements.size() - 1)} + 1;
  tuple_.resize(keys);
  stamp_.assign(keys, kUnknown);
  energy_.resize(keys);
  corner_.resize(Kernel::kCorners * keys);
  forEachInBlocks(elements.size(), Kernel::kElementGrain, cancel, [&](std::size_t e) {
    const std::size_t key = Kernel::key(soup, e);
    const auto eg = Kernel::energyGradient(pos, elements[e]);
    tuple_[key] = elements[e];
    stamp_[key] = call_;
    energy_[key] = eg.energy;
    for (std::size_t k = 0; k < Kernel::kCorners; ++k)
      corner_[Kernel::kCorners * key + k] = eg.grad[k];
  });
  valid_ = true;
  recomputed_ = elements.size();
  return finish(soup, grad, cancel, true);
}

// The sum and the gather of MeshEnergy::energyGradient, reading each
// element's values under its key. Only the vertices of recomputed elements
// and those whose number of elements changed are gathered again (unless
// `all`): any other vertex has the same elements with the same values in
// the same order (keys increase with the soup's order), so the same sum. A
// vertex that lost elements without gaining a recomputed one is caught by
// its count: with the count unchanged and no new element, its set is the
// same.
template <class Kernel>
double EnergyGradientCache<Kernel>::finish(const Soup& soup, std::vector<Vec>& grad,
                                           const std::atomic<bool>* cancel, bool all) {
  constexpr std::size_t K = Kernel::kCorners;
  const auto& elements = Kernel::elements(soup);
  const std::size_t n = soup.numVertices();
  // The energies in element order: where the key is the element's index
  // (2D), energy_ itself.
  std::span<const double> ordered(energy_.data(), elements.size());
  if constexpr (!Kernel::kKeyIsIndex) {
    ordered_.resize(elements.size());
    forEachInBlocks(elements.size(), Kernel::kElementGrain, nullptr,
                    [&](std::size_t e) { ordered_[e] = energy_[Kernel::key(soup, e)]; });
    ordered = ordered_;
  }
  if (all) {
    grad0_.resize(n); // every entry is written below
    degree0_.resize(n);
  }
  forEachInBlocks(n, Kernel::kVertexGrain, cancel, [&](std::size_t v) {
    // The corner values a few vertices ahead, which lie anywhere in corner_
    // (their keys, in 3D, are read at random too): asked for now, they are
    // in cache when that vertex's turn comes.
    if (const std::size_t ahead = v + kGatherPrefetch; ahead < n)
      for (std::uint32_t i = soup.incStart[ahead]; i < soup.incStart[ahead + 1]; ++i) {
        const std::uint32_t c = soup.incCorner[i];
        __builtin_prefetch(&corner_[K * Kernel::key(soup, c / K) + c % K]);
      }
    const std::uint32_t degree = soup.incStart[v + 1] - soup.incStart[v];
    if (!all && !affected_[v] && degree == degree0_[v])
      return;
    Vec g(0.0);
    for (std::uint32_t i = soup.incStart[v]; i < soup.incStart[v + 1]; ++i) {
      const std::uint32_t c = soup.incCorner[i];
      g += corner_[K * Kernel::key(soup, c / K) + c % K];
    }
    grad0_[v] = g;
    degree0_[v] = degree;
  });
  if (cancel && cancel->load(std::memory_order_relaxed)) {
    valid_ = false; // some values were skipped
    return 0.0;
  }
  energy0_ = compensatedSum(ordered);
  grad = grad0_;
  count0_ = elements.size();
  stamp0_ = soup.connectivityStamp;
  return energy0_;
}

} // namespace vdt
