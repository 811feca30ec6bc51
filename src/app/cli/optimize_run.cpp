#include "app/cli/optimize_run.h"

#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/io/text_write.h"

namespace vdt {

std::string meshExtension(const std::string& format, const char* meshKind,
                          std::initializer_list<const char*> formats) {
  const std::string chosen = format.empty() ? *formats.begin() : format;
  std::string names;
  std::size_t k = 0;
  bool known = false;
  for (const char* f : formats) {
    known = known || chosen == f;
    names += (k == 0 ? "" : k + 1 == formats.size() ? " or " : ", ") + std::string(f);
    ++k;
  }
  if (!known)
    throw InputError("--format " + chosen + ": " + meshKind + " is written as " + names);
  return "." + chosen;
}

void checkThesisStep(const OptimizeOptions& opts, double diagonal) {
  if (opts.scheme != "thesis" || opts.step == 0.0 || opts.step <= diagonal)
    return;
  std::string step;
  text::appendNumber(step, opts.step);
  char size[32];
  std::snprintf(size, sizeof size, "%.3g", diagonal);
  throw InputError("--step " + step + ": the thesis scheme's step is in mesh units and must not exceed the " +
                   "mesh's size (bounding box diagonal " + std::string(size) + "); the default is 1e-3");
}

std::string restartsLine(const RestartsReport& r, const char* scoreName) {
  std::string line =
      "restarts: " + std::to_string(r.tried) + " tried, " + std::to_string(r.improved) +
      (scoreName != nullptr ? std::string(" found a higher ") + scoreName : " found a higher maximum") +
      "; energies";
  char number[32];
  for (std::size_t i = 0; i < r.energies.size(); ++i) {
    std::snprintf(number, sizeof number, "%s%.12g", i == 0 ? " " : ", ", r.energies[i]);
    line += number;
  }
  if (scoreName != nullptr) {
    line += std::string("; ") + scoreName;
    for (std::size_t i = 0; i < r.scores.size(); ++i) {
      std::snprintf(number, sizeof number, "%s%.6g", i == 0 ? " " : ", ", r.scores[i]);
      line += number;
    }
  }
  std::snprintf(number, sizeof number, " (%.3g s)", r.seconds);
  return line + "; kept run " + std::to_string(r.bestRun) + number;
}

nlohmann::json toJson(const RestartsReport& r) {
  nlohmann::json j = {{"tried", r.tried},
                      {"improved", r.improved},
                      {"energies", r.energies},
                      {"best_run", r.bestRun},
                      {"seconds", r.seconds}};
  if (!r.scores.empty())
    j["scores"] = r.scores; // what the runs were compared by, when not their energy
  return j;
}

std::vector<std::string> optimizeOutputNames() {
  std::vector<std::string> names{"stats.json", "history.csv", "before.png", "after.png"};
  for (const char* stem : {"before", "after"})
    for (const char* ext : {"off", "obj", "ply", "msh", "mesh", "ele", "node", "vtk"})
      names.push_back(std::string(stem) + "." + ext);
  return names;
}

nlohmann::json runStats(const RunReport& run, const OptimizeOptions& opts, nlohmann::json before,
                        nlohmann::json after) {
  return {
      {"dim", run.dim},
      {"vertices", run.vertices},
      {"boundary_vertices", run.boundaryVertices},
      {"iterations", run.iterations},
      {"seconds", run.seconds},
      {"converged", run.converged},
      {"stop_reason", run.stopReason},
      {"scheme", opts.scheme},
      {"step_schedule", opts.stepSchedule},
      {"keep_worst", !opts.allowWorse},
      {"final_step", run.finalStep},
      {"energy", opts.energy},
      {"scene", run.scene},
      {"before", std::move(before)},
      {"after", std::move(after)},
  };
}

void writeRunFiles(const OutputFolder& dir, const std::string& history, const nlohmann::json& stats) {
  dir.write("history.csv", [&](const std::string& path) { writeTextAtomically(path, history); });
  dir.write("stats.json", [&](const std::string& path) { writeTextAtomically(path, stats.dump(2) + "\n"); });
}

std::ostream& printOptimized(const RunReport& run) {
  return std::cout << "optimized " << run.scene << ": " << run.iterations << " iterations in " << run.seconds
                   << " s, energy " << run.energyBefore << " -> " << run.energyAfter
                   << (run.converged ? " (converged)" : " (iteration limit)");
}

} // namespace vdt
