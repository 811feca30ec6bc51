#pragma once
// Issue 14's target "one fast iteration <= 2.5x its energy + gradient pass",
// measured in the same run as the iterations (bench_iteration2/3): after
// each iteration, one energy + gradient pass over the optimiser's mesh of
// that moment with as many threads, so that iterations and passes alternate
// and a machine that slows down for a while slows both. Printed: the mean
// and the median iteration (the first one included: it evaluates one pass
// more than the others, the energy cache being empty) against the median
// pass.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <tbb/task_arena.h>
#include <vector>

namespace vdt_bench {

class AlternatingPass {
public:
  explicit AlternatingPass(int threads)
      : arena_(threads > 0 ? tbb::task_arena(threads) : tbb::task_arena()) {}

  // Times one pass (the first call also runs it once untimed, to warm up).
  template <class Pass> void measure(Pass&& pass) {
    if (passSeconds_.empty())
      arena_.execute([&] { pass(); });
    const auto t0 = std::chrono::steady_clock::now();
    arena_.execute([&] { pass(); });
    passSeconds_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }

  void print(const std::vector<double>& iterationSeconds) const {
    double mean = 0.0;
    for (double s : iterationSeconds)
      mean += s / static_cast<double>(iterationSeconds.size());
    const double p = median(passSeconds_), m = median(iterationSeconds);
    std::printf("energy + gradient pass %.2f ms (median of %zu, one after each iteration); iteration mean "
                "%.2f ms = %.2fx the pass, median %.2f ms = %.2fx (target <= 2.5x)\n",
                1e3 * p, passSeconds_.size(), 1e3 * mean, mean / p, 1e3 * m, m / p);
  }

private:
  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  }
  tbb::task_arena arena_;
  std::vector<double> passSeconds_;
};

} // namespace vdt_bench
