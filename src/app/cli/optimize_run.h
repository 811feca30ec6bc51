#pragma once
// What `vdt optimize` does the same in 2D and 3D, around each dimension's
// own mesh, optimiser, validation and report: the optimiser's options from
// the command line, the output folder and format, the iterations with their
// history and progress, the pictures (which may fail without a GL context),
// and the files and summary line of the run.
#include "app/cli/commands.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "optim/scheme/restarts.h"
#include "optim/scheme/run_history.h"
#include "optim/scheme/scheme.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/glm.hpp>
#include <initializer_list>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdt {

// The optimiser options that the command line gives as they are.
template <class Options> Options optimizerOptions(const OptimizeOptions& opts) {
  Options o;
  o.energy = parseEnergy(opts.energy);
  o.scheme = parseScheme(opts.scheme);
  o.step = opts.step;
  o.stepSchedule = opts.stepSchedule;
  o.keepWorst = !opts.allowWorse;
  o.slideBoundary = opts.boundary == "slide";
  o.tol = opts.tol;
  o.threads = opts.threads;
  return o;
}

// ".FORMAT" of --format, one of `formats` (the first when none is given);
// throws InputError naming what `meshKind` ("a 2D mesh") is written as.
std::string meshExtension(const std::string& format, const char* meshKind,
                          std::initializer_list<const char*> formats);

// The thesis' step ε is in mesh units (SPEC §1.5): one beyond the mesh's
// size (its bounding box's diagonal) moves every vertex out of its star and
// the run would report "converged" having moved nothing. Throws InputError.
void checkThesisStep(const OptimizeOptions& opts, double diagonal);

// The diagonal of the points' bounding box.
template <class Points> double boundingDiagonal(const Points& points) {
  if (points.empty())
    return 0.0;
  bool first = true;
  auto lo = *points.begin(), hi = lo;
  for (const auto& p : points) {
    lo = first ? p : glm::min(lo, p);
    hi = first ? p : glm::max(hi, p);
    first = false;
  }
  return glm::length(hi - lo);
}

// What an optimize run leaves in --out DIR, in any dimension and format:
// an earlier run's files that the new one replaces (OutputFolder::commit).
std::vector<std::string> optimizeOutputNames();

// NAME.png in dir (unless --no-pictures), titled with the scene and the
// iteration; write(options, path) draws it. One that fails (no GL context)
// is a warning: the numbers are still worth having; a file that cannot be
// written (InputError "cannot write ...") fails the run.
template <class Write>
void writePicture(const OptimizeOptions& opts, const OutputFolder& dir, const std::string& scene,
                  const char* name, int iteration, PictureOptions p, Write&& write) {
  if (!opts.pictures)
    return;
  p.title = scene + ", " + name + ": iteration " + std::to_string(iteration);
  if (opts.polish && std::string(name) == "after")
    p.title += ", polished"; // a figure must not pass for the optimiser's own mesh
  try {
    dir.write(std::string(name) + ".png", [&](const std::string& path) { write(p, path); });
  } catch (const InputError&) {
    throw; // the file could not be written: as every other output
  } catch (const std::runtime_error& e) {
    std::cerr << "warning: " << name << ".png not written: " << e.what() << "\n";
  }
}

// "restarts: K tried, n found a higher maximum, energies ..., kept run j".
// scoreName: what the runs were compared by, when not their energy.
std::string restartsLine(const RestartsReport& r, const char* scoreName = nullptr);
// stats.json's "restarts": {"tried", "improved", "energies", "best_run", "seconds"}.
nlohmann::json toJson(const RestartsReport& r);

struct IterationsRun {
  std::string history; // history.csv
  double seconds = 0.0;
  RestartsReport restarts; // runOptimizer's --restarts
};

// Iterates until convergence or --iters: a history row each, the exact
// validation of --check (problem(mesh): what is wrong, empty when valid)
// and, unless --quiet, progress on stderr at most once a second and for the
// last. onIteration(record) sees each record and returns a note for its
// progress line. The mesh is the input scaled by 2^scaleExponent
// (normaliseScale): displacements are reported in the input's units.
// The rows are appended to run.history, which gets the header and the
// initial row when it is empty.
template <class Optimizer, class Problem, class OnIteration>
void runIterations(IterationsRun& run, Optimizer& optimizer, const OptimizeOptions& opts, Problem&& problem,
                   OnIteration&& onIteration, int scaleExponent = 0) {
  if (run.history.empty()) {
    HistoryRow initial;
    initial.energy = optimizer.energy();
    run.history = historyCsvHeader() + historyCsvLine(initial);
  }
  const auto start = std::chrono::steady_clock::now();
  auto lastReport = start;
  for (int k = 0; k < opts.iters && !optimizer.converged(); ++k) {
    auto r = optimizer.iterate();
    r.maxDisplacement = std::ldexp(r.maxDisplacement, -scaleExponent);
    const char* note = onIteration(r);
    if (opts.check) {
      const std::string what = problem(optimizer.mesh());
      if (!what.empty())
        throw std::logic_error("mesh invalid after iteration " + std::to_string(r.iteration) + ": " + what);
    }
    run.history += historyCsvLine(historyRow(r));
    const auto now = std::chrono::steady_clock::now();
    if (!opts.quiet &&
        (now - lastReport > std::chrono::seconds(1) || optimizer.converged() || k + 1 == opts.iters)) {
      std::fprintf(stderr, "iteration %d  energy %.12g  max move %.3g  flips %zu%s\n", r.iteration, r.energy,
                   r.maxDisplacement, r.flips, note);
      lastReport = now;
    }
  }
  run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// runIterations to convergence, then --restarts K (restarts.h) seeded by
// the scene's seed, each restart's iterations appended to the history, and
// unless --quiet a line on stderr saying what they found. afterRun(optimizer)
// finishes each run before the runs are compared (3D: the sliver escape);
// score, when given, compares them instead of their energy (scoreName says
// what it is on stderr).
template <class Optimizer, class Problem, class OnIteration, class AfterRun, class Score>
IterationsRun runOptimizer(Optimizer& optimizer, const OptimizeOptions& opts, std::uint64_t seed,
                           Problem&& problem, OnIteration&& onIteration, AfterRun&& afterRun,
                           int scaleExponent, Score&& score, const char* scoreName) {
  IterationsRun run;
  runIterations(run, optimizer, opts, problem, onIteration, scaleExponent);
  auto start = std::chrono::steady_clock::now();
  afterRun(optimizer);
  run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (opts.restarts <= 0)
    return run;
  start = std::chrono::steady_clock::now();
  const double seconds = run.seconds;
  auto ascend = [&](Optimizer& o) {
    runIterations(run, o, opts, problem, onIteration, scaleExponent);
    afterRun(o);
  };
  const RestartOptions restarts{opts.restarts, kRestartFraction, seed};
  run.restarts = scoreName != nullptr ? runRestarts(optimizer, restarts, ascend, score, true)
                                      : runRestarts(optimizer, restarts, ascend);
  run.restarts.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.seconds = seconds + run.restarts.seconds;
  if (!opts.quiet)
    std::cerr << restartsLine(run.restarts, scoreName) << "\n";
  return run;
}

template <class Optimizer, class Problem, class OnIteration, class AfterRun>
IterationsRun runOptimizer(Optimizer& optimizer, const OptimizeOptions& opts, std::uint64_t seed,
                           Problem&& problem, OnIteration&& onIteration, AfterRun&& afterRun,
                           int scaleExponent = 0) {
  return runOptimizer(
      optimizer, opts, seed, problem, onIteration, afterRun, scaleExponent,
      [](const Optimizer& o) { return o.energy(); }, nullptr);
}

// The thesis step of the command line, in the units of a mesh that is the
// input scaled by 2^k (the fast scheme's step is relative, and the default
// is the scheme's own).
template <class Options> Options inMeshUnits(Options o, const OptimizeOptions& opts, int k) {
  if (opts.step > 0.0)
    o.step = std::ldexp(opts.step, k);
  return o;
}

// A boundary measure (area, volume) of the scaled mesh in the input's units,
// stored in stats (json) under the key.
inline void measureInInputUnits(nlohmann::json& j, const std::string& key, int dim, int k) {
  if (k != 0)
    j[key] = std::ldexp(j[key].get<double>(), -dim * k);
}

// What stats.json and the summary line say in either dimension.
struct RunReport {
  int dim = 2;
  std::string scene;
  std::size_t vertices = 0;
  std::size_t boundaryVertices = 0;
  int iterations = 0;
  bool converged = false;
  std::string stopReason; // why it stopped: scheme.h's stopReasonText, or the iteration limit
  double finalStep = 0.0; // thesis: ε at the end (the schedule may have shrunk it)
  double seconds = 0.0;
  double energyBefore = 0.0, energyAfter = 0.0;
};

// The keys of stats.json both dimensions have; each adds its own.
nlohmann::json runStats(const RunReport& run, const OptimizeOptions& opts, nlohmann::json before,
                        nlohmann::json after);
// history.csv and stats.json in dir.
void writeRunFiles(const OutputFolder& dir, const std::string& history, const nlohmann::json& stats);
// "optimized SCENE: N iterations in S s, energy A -> B (converged)" on
// stdout; the caller goes on with its own measures and "; wrote DIR".
std::ostream& printOptimized(const RunReport& run);

} // namespace vdt
