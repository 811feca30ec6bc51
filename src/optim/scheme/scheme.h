#pragma once
// The optimiser's two schemes (SPEC §1.5) and the options both dimensions
// share.
#include <string>

namespace vdt {

enum class Scheme {
  Fast,   // all vertices at once, preconditioned L-BFGS, line search, Delaunay repair
  Thesis, // the thesis' Algorithm 2: per vertex, normalised gradient, step ε, flips
};

Scheme parseScheme(const std::string& name); // "fast" | "thesis"; throws InputError

// The scheme's step when OptimizerOptions::step is 0: ε = 1e-3 mesh units
// for the thesis scheme, a first trial step of 0.1 local edge lengths for fast.
double defaultStep(Scheme scheme);

struct OptimizerOptions {
  Scheme scheme = Scheme::Fast;
  // Thesis: the step ε in the mesh's units. Fast: the first trial step as a
  // fraction of each vertex's mean edge length. <= 0 picks defaultStep.
  double step = 0.0;
  double tol = 1e-10; // stop when the relative energy change falls below it
  int threads = 0;    // 0: all hardware threads
  bool operator==(const OptimizerOptions&) const = default;
};

// Throws InputError naming the first option that no optimiser can use: a
// step or tolerance that is not finite, a negative tolerance or thread count.
void checkOptions(const OptimizerOptions& options);

} // namespace vdt
