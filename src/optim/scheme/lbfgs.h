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
    for (std::size_t i = 0; i < gf.size(); ++i)
      pair.y[i] = gf[i] - previousGradF[i];
    const double sy = blockDot(pair.s, pair.y);
    if (sy > 1e-12 * std::sqrt(blockDot(pair.s, pair.s) * blockDot(pair.y, pair.y))) {
      pair.rho = 1.0 / sy;
      pairs_.push_back(std::move(pair));
      if (pairs_.size() > kPairs)
        pairs_.pop_front();
    }
  }

  // The ascent direction for E (−H·∇f) given gf = ∇f and the diagonal
  // preconditioner (one weight per block entry). Needs !empty().
  std::vector<Vec> direction(const std::vector<Vec>& gf, const std::vector<double>& precond) const {
    const std::size_t m = gf.size();
    std::vector<Vec> q = gf;
    std::vector<double> alpha(pairs_.size());
    for (std::size_t j = pairs_.size(); j-- > 0;) {
      alpha[j] = pairs_[j].rho * blockDot(pairs_[j].s, q);
      for (std::size_t i = 0; i < m; ++i)
        q[i] -= alpha[j] * pairs_[j].y[i];
    }
    const Pair& last = pairs_.back();
    double yPy = 0.0;
    for (std::size_t i = 0; i < m; ++i)
      yPy += precond[i] * glm::dot(last.y[i], last.y[i]);
    const double gamma = 1.0 / (last.rho * yPy);
    for (std::size_t i = 0; i < m; ++i)
      q[i] *= gamma * precond[i];
    for (std::size_t j = 0; j < pairs_.size(); ++j) {
      const double beta = pairs_[j].rho * blockDot(pairs_[j].y, q);
      for (std::size_t i = 0; i < m; ++i)
        q[i] += (alpha[j] - beta) * pairs_[j].s[i];
    }
    for (auto& qi : q)
      qi = -qi;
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
