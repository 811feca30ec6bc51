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

// What the optimiser improves: the hyperbolic volume (by gradient ascent,
// either scheme), or one of the classical relaxations it is compared with
// (relaxation.h), which move every interior vertex towards its ODT or CVT
// position at once, then flip.
enum class Energy { Hyperbolic, Odt, Cvt };
Energy parseEnergy(const std::string& name); // "hyperbolic" | "odt" | "cvt"; throws InputError
const char* energyName(Energy energy);

// The scheme's step when OptimizerOptions::step is 0: ε = 1e-3 mesh units
// for the thesis scheme, a first trial step of 0.1 local edge lengths for fast.
double defaultStep(Scheme scheme);

struct OptimizerOptions {
  Energy energy = Energy::Hyperbolic;
  Scheme scheme = Scheme::Fast; // the hyperbolic energy's scheme
  // Thesis: the step ε in the mesh's units. Fast: the first trial step as a
  // fraction of each vertex's mean edge length. <= 0 picks defaultStep.
  double step = 0.0;
  double tol = 1e-10; // stop when the relative energy change falls below it
  int threads = 0;    // 0: all hardware threads
  // Thesis: halve ε after every sweep that does not reach a new highest
  // energy, and stop once ε is kThesisStepFloor of its start. Off, ε stays
  // fixed (the thesis' method) and the sweep stops by its stall rule.
  bool stepSchedule = false;
  // Fast scheme: the never-worse rule of quality_floor.h (no iteration leaves
  // the worst element worse than the input's). Off, the ascent is the pure
  // method, which may buy energy with one flat element.
  bool keepWorst = true;
  // Fast scheme, hyperbolic energy: boundary vertices where the boundary is
  // straight (2D) or flat (3D) slide along it (boundary_slide.h). Ignored by
  // the other schemes and energies.
  bool slideBoundary = false;
  // With slideBoundary, vertices of smooth curved parts slide too, on a
  // smooth curve or surface through the input's boundary (boundary_curve2.h,
  // boundary_surface3.h): for a domain's mesh, whose boundary samples a
  // curved shape. Not for a point cloud's convex hull.
  bool slideCurved = false;
  bool operator==(const OptimizerOptions&) const = default;
};

// The thesis scheme's stopping rule. With a fixed ε the energy does not
// settle: once every vertex is within ε of its best position the sweeps go
// back and forth around a maximum, so a tolerance on the change alone never
// stops them. A thesis run therefore stops when a sweep changes the energy
// by less than tol (relative), when kThesisStallSweeps sweeps in a row
// bring no new highest energy, or, with the ε schedule, when ε has shrunk
// below kThesisStepFloor times its start.
inline constexpr int kThesisStallSweeps = 10;
inline constexpr double kThesisStepFloor = 1.0 / 1024.0;

// Why an optimiser stopped, for the statistics and stats.json.
enum class StopReason { None, Tolerance, Stalled, StepFloor, NoAscent };
const char* stopReasonText(StopReason reason);

// Throws InputError naming the first option that no optimiser can use: a
// step or tolerance that is not finite, a negative tolerance or thread count.
void checkOptions(const OptimizerOptions& options);

} // namespace vdt
