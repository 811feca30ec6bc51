#pragma once
// Restarts (issue 12): the Delaunay-restricted energy has several local
// maxima and an ascent stops at the first it reaches. From the converged
// mesh, perturb the interior vertices (OptimizerBase::perturb), ascend
// again, and keep the best of the runs: basin hopping from the best mesh so
// far. The same in both dimensions; the caller's ascend(optimizer) iterates
// to convergence (its history, its checks, its limit).
#include <cstdint>
#include <vector>

namespace vdt {

// How far a restart moves a vertex, in its mean edge lengths: enough to
// change many edges' flips, not so far as to undo the ascent.
inline constexpr double kRestartFraction = 0.25;

struct RestartOptions {
  int count = 0; // restarts after the first run
  double fraction = kRestartFraction;
  std::uint64_t seed = 1;
};

struct RestartsReport {
  int tried = 0;
  int improved = 0;             // restarts that scored higher than the best before them
  std::vector<double> energies; // each run's converged energy, the first run's first
  std::vector<double> scores;   // each run's score, where the runs are scored other than by energy
  int bestRun = 0;              // index into energies of the mesh kept
  double seconds = 0.0;
};

// A portable stream of reproducible numbers (splitmix64): the standard
// distributions are not the same across libraries.
class RestartRandom {
public:
  explicit RestartRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)
  // A uniform point in the unit ball (disk in 2D).
  template <class Vec> Vec inBall() {
    for (;;) {
      Vec v;
      double r2 = 0.0;
      for (int k = 0; k < Vec::length(); ++k) {
        v[k] = 2.0 * uniform() - 1.0;
        r2 += v[k] * v[k];
      }
      if (r2 <= 1.0)
        return v;
    }
  }

private:
  std::uint64_t state_;
};

// The seed of restart k (1-based) of a run seeded `seed`.
inline std::uint64_t restartSeed(std::uint64_t seed, int k) {
  RestartRandom r(seed ^ (0x5bd1e995ULL * static_cast<std::uint64_t>(k)));
  return r.next();
}

// Runs options.count restarts of an optimiser that has converged, leaving it
// on the best mesh: the one of highest score(optimizer), by default its
// energy (2D --polish scores a run by its polished smallest angle instead,
// cmd_optimize2.cpp: the polish is what is delivered). A run replaces the
// best only with a higher score and, under the never-worse rule, a mesh
// that meets the input's floor (unless the best does not either: in 3D a
// flip can break it). Held to the first run's worst element instead, the 3D
// restarts found nothing on cube-shell (every higher maximum had a
// flip-made tet below it) and ascended slower.
template <class Optimizer, class Ascend, class Score>
RestartsReport runRestarts(Optimizer& optimizer, const RestartOptions& options, Ascend&& ascend,
                           Score&& score, bool scoresReported) {
  RestartsReport report;
  report.energies.push_back(optimizer.energy());
  if (options.count <= 0)
    return report;
  auto best = optimizer.mesh();
  double bestScore = score(optimizer);
  if (scoresReported)
    report.scores.push_back(bestScore);
  bool bestMeetsFloor = optimizer.meetsFloor();
  bool onBest = true;
  for (int k = 1; k <= options.count; ++k) {
    if (!onBest)
      optimizer.restoreMesh(best);
    optimizer.perturb(options.fraction, restartSeed(options.seed, k));
    ascend(optimizer);
    ++report.tried;
    report.energies.push_back(optimizer.energy());
    const double s = score(optimizer);
    if (scoresReported)
      report.scores.push_back(s);
    const bool meets = optimizer.meetsFloor();
    onBest = s > bestScore && (meets || !bestMeetsFloor);
    if (onBest) {
      best = optimizer.mesh();
      bestScore = s;
      bestMeetsFloor = meets;
      report.bestRun = k;
      ++report.improved;
    }
  }
  if (!onBest)
    optimizer.restoreMesh(best);
  return report;
}

template <class Optimizer, class Ascend>
RestartsReport runRestarts(Optimizer& optimizer, const RestartOptions& options, Ascend&& ascend) {
  return runRestarts(
      optimizer, options, ascend, [](const Optimizer& o) { return o.energy(); }, false);
}

} // namespace vdt
