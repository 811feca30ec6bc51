#pragma once
// Two programs timed on the same input in alternating runs (A, B, A, B, ...),
// as issue 14 asks of every ratio: a slow phase of a shared machine then
// falls on both, and the median of the per-pair ratios ignores the odd
// disturbed pair. Bench programs only.
#include <algorithm>
#include <chrono>
#include <vector>

namespace vdt_bench {

struct Alternating {
  double a = 0, b = 0; // median seconds of each
  double ratio = 0;    // median of the pairs' a/b
};

template <class A, class B> Alternating alternate(int runs, A&& runA, B&& runB) {
  using Clock = std::chrono::steady_clock;
  const auto time = [](auto&& f) {
    const auto t = Clock::now();
    f();
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  std::vector<double> ta, tb, ratio;
  for (int r = 0; r < std::max(runs, 1); ++r) {
    ta.push_back(time(runA));
    tb.push_back(time(runB));
    ratio.push_back(ta.back() / tb.back());
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  };
  return {median(ta), median(tb), median(ratio)};
}

} // namespace vdt_bench
