#pragma once
// Limited-memory BFGS directions over a block of per-vertex displacements
// (glm::dvec2 in 2D, glm::dvec3 in 3D), with a diagonal preconditioner: the
// two-loop recursion of Nocedal & Wright (Algorithm 7.4), minimising f = −E.
// Shared by the 2D and 3D optimisers so both take the same steps.
#include <cmath>
#include <cstddef>
#include <deque>
#include <glm/geometric.hpp>
#include <vector>

namespace vdt {

template <class Vec> double blockDot(const std::vector<Vec>& a, const std::vector<Vec>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    s += glm::dot(a[i], b[i]);
  return s;
}

template <class Vec> class LbfgsMemory {
public:
  static constexpr std::size_t kPairs = 8; // pairs (s, y) kept

  bool empty() const { return pairs_.empty(); }
  void clear() { pairs_.clear(); }

  // Records the step s that led from the previous gradient of f to gf
  // (y = gf − previous). Skipped when the curvature condition fails, which
  // flips (a change of the energy's formula) can cause.
  void push(std::vector<Vec> s, const std::vector<Vec>& previousGradF, const std::vector<Vec>& gf) {
    Pair pair{std::move(s), std::vector<Vec>(gf.size()), 0.0};
    // y and the three dot products in one pass (each sum in index order, as
    // blockDot takes it).
    double sy = 0.0, ss = 0.0, yy = 0.0;
    for (std::size_t i = 0; i < gf.size(); ++i) {
      pair.y[i] = gf[i] - previousGradF[i];
      sy += glm::dot(pair.s[i], pair.y[i]);
      ss += glm::dot(pair.s[i], pair.s[i]);
      yy += glm::dot(pair.y[i], pair.y[i]);
    }
    if (sy > 1e-12 * std::sqrt(ss * yy)) {
      pair.rho = 1.0 / sy;
      pairs_.push_back(std::move(pair));
      if (pairs_.size() > kPairs)
        pairs_.pop_front();
    }
  }

  // The ascent direction for E (−H·∇f) given gf = ∇f and the diagonal
  // preconditioner (one weight per block entry). Needs !empty().
  // Each pass over the block applies one pair's update and takes the next
  // pair's dot product of the result: the same operations and sums, in the
  // same order, as one pass for each (half the passes over memory).
  std::vector<Vec> direction(const std::vector<Vec>& gf, const std::vector<double>& precond) const {
    const std::size_t m = gf.size(), n = pairs_.size();
    std::vector<Vec> q = gf;
    std::vector<double> alpha(n);
    const Pair& last = pairs_.back();
    double d = 0.0, yPy = 0.0; // d: the next pair's dot product with q
    for (std::size_t i = 0; i < m; ++i) {
      d += glm::dot(pairs_[n - 1].s[i], q[i]);
      yPy += precond[i] * glm::dot(last.y[i], last.y[i]);
    }
    for (std::size_t j = n; j-- > 0;) { // newest to oldest
      alpha[j] = pairs_[j].rho * d;
      const std::vector<Vec>& y = pairs_[j].y;
      d = 0.0;
      if (j > 0) {
        const std::vector<Vec>& sNext = pairs_[j - 1].s;
        for (std::size_t i = 0; i < m; ++i) {
          q[i] -= alpha[j] * y[i];
          d += glm::dot(sNext[i], q[i]);
        }
      } else {
        for (std::size_t i = 0; i < m; ++i)
          q[i] -= alpha[j] * y[i];
      }
    }
    const double gamma = 1.0 / (last.rho * yPy);
    d = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      q[i] *= gamma * precond[i];
      d += glm::dot(pairs_[0].y[i], q[i]);
    }
    for (std::size_t j = 0; j < n; ++j) { // oldest to newest
      const double beta = pairs_[j].rho * d;
      const double coefficient = alpha[j] - beta;
      const std::vector<Vec>& sj = pairs_[j].s;
      d = 0.0;
      if (j + 1 < n) {
        const std::vector<Vec>& yNext = pairs_[j + 1].y;
        for (std::size_t i = 0; i < m; ++i) {
          q[i] += coefficient * sj[i];
          d += glm::dot(yNext[i], q[i]);
        }
      } else {
        for (std::size_t i = 0; i < m; ++i) {
          q[i] += coefficient * sj[i];
          q[i] = -q[i];
        }
      }
    }
    return q;
  }

private:
  struct Pair {
    std::vector<Vec> s, y;
    double rho;
  };
  std::deque<Pair> pairs_;
};

} // namespace vdt
