#include "render/view/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vdt::render {

Ticks niceTicks(double lo, double hi, int target) {
  Ticks ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi))
    return ticks;
  if (hi < lo)
    std::swap(lo, hi);
  if (hi == lo) {
    ticks.values = {lo};
    ticks.decimals =
        std::clamp(static_cast<int>(std::ceil(-std::log10(std::max(std::abs(lo), 1e-12)))) + 2, 0, 8);
    return ticks;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  // The candidate step whose tick count is closest to the target.
  double step = power;
  double bestError = 1e300;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    const double s = m * power;
    const double count = std::floor(hi / s + 1e-5) - std::ceil(lo / s - 1e-5) + 1.0;
    const double error = std::abs(count - (target + 1));
    if (count >= 2.0 && error < bestError) {
      bestError = error;
      step = s;
    }
  }
  // The tolerance admits ends given in single precision (0.8f is not 0.8).
  const double first = std::ceil(lo / step - 1e-5);
  const double last = std::floor(hi / step + 1e-5);
  for (double k = first; k <= last; k += 1.0) {
    double v = k * step;
    if (std::abs(v) < step * 1e-9)
      v = 0.0; // no "-0"
    ticks.values.push_back(std::clamp(v, lo, hi));
  }
  ticks.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return ticks;
}

std::string formatTick(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 12), value);
  std::string s = text;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    // "-0.00" for a value that rounds to zero
    bool allZero = s.find_first_not_of("-0.") == std::string::npos;
    if (allZero)
      s.erase(0, 1);
  }
  return s;
}

} // namespace vdt::render
