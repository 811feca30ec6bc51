#pragma once
// Issue 14's target "one fast iteration <= 2.5x its energy + gradient pass",
// measured in the same run as the iterations (bench_iteration2/3): the pass
// over the optimiser's final mesh with as many threads, the median of five,
// against the mean iteration (the first one included: it evaluates one pass
// more than the others, the energy cache being empty) and the median one.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <tbb/task_arena.h>
#include <vector>

namespace vdt_bench {

template <class Pass>
void printIterationAgainstPass(std::vector<double> iterationSeconds, int threads, Pass&& pass) {
  tbb::task_arena arena = threads > 0 ? tbb::task_arena(threads) : tbb::task_arena();
  std::vector<double> passSeconds;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    arena.execute([&] { pass(); });
    passSeconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  double mean = 0.0;
  for (double s : iterationSeconds)
    mean += s / static_cast<double>(iterationSeconds.size());
  const double p = median(passSeconds), m = median(iterationSeconds);
  std::printf("energy + gradient pass %.2f ms; iteration mean %.2f ms = %.2fx the pass, median %.2f ms = "
              "%.2fx (target <= 2.5x)\n",
              1e3 * p, 1e3 * mean, mean / p, 1e3 * m, m / p);
}

} // namespace vdt_bench
