#include "app/cli/optimize_run.h"

#include "core/base/atomic_file.h"
#include "core/base/errors.h"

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

std::filesystem::path prepareOutputDirectory(const std::string& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec)
    throw InputError("cannot create output directory " + outDir + ": " + ec.message());
  return std::filesystem::path(outDir);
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

void writeRunFiles(const std::filesystem::path& dir, const std::string& history,
                   const nlohmann::json& stats) {
  writeTextAtomically((dir / "history.csv").string(), history);
  writeTextAtomically((dir / "stats.json").string(), stats.dump(2) + "\n");
}

std::ostream& printOptimized(const RunReport& run) {
  return std::cout << "optimized " << run.scene << ": " << run.iterations << " iterations in " << run.seconds
                   << " s, energy " << run.energyBefore << " -> " << run.energyAfter
                   << (run.converged ? " (converged)" : " (iteration limit)");
}

} // namespace vdt
