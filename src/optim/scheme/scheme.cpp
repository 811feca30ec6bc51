#include "optim/scheme/scheme.h"

#include "core/base/errors.h"

#include <cmath>

namespace vdt {

Scheme parseScheme(const std::string& name) {
  if (name == "fast")
    return Scheme::Fast;
  if (name == "thesis")
    return Scheme::Thesis;
  throw InputError("unknown scheme '" + name + "' (expected fast or thesis)");
}

double defaultStep(Scheme scheme) {
  return scheme == Scheme::Thesis ? 1e-3 : 0.1;
}

void checkOptions(const OptimizerOptions& o) {
  if (!std::isfinite(o.step))
    throw InputError("optimiser step must be a finite number, got " + std::to_string(o.step));
  if (!std::isfinite(o.tol) || o.tol < 0.0)
    throw InputError("optimiser tolerance must be a finite number >= 0, got " + std::to_string(o.tol));
  if (o.threads < 0)
    throw InputError("optimiser threads must be >= 0, got " + std::to_string(o.threads));
}

const char* stopReasonText(StopReason reason) {
  switch (reason) {
  case StopReason::None:
    return "running";
  case StopReason::Tolerance:
    return "the energy changed by less than the tolerance";
  case StopReason::Stalled:
    return "no new highest energy for 10 sweeps (fixed step: it oscillates around a maximum)";
  case StopReason::StepFloor:
    return "the step shrank below 1/1024 of its start";
  case StopReason::NoAscent:
    return "no ascent step is left";
  }
  return "";
}

Energy parseEnergy(const std::string& name) {
  if (name == "hyperbolic")
    return Energy::Hyperbolic;
  if (name == "odt")
    return Energy::Odt;
  if (name == "cvt")
    return Energy::Cvt;
  throw InputError("unknown energy '" + name + "' (expected hyperbolic, odt or cvt)");
}

const char* energyName(Energy energy) {
  switch (energy) {
  case Energy::Hyperbolic:
    return "hyperbolic";
  case Energy::Odt:
    return "odt";
  case Energy::Cvt:
    return "cvt";
  }
  return "";
}

} // namespace vdt
