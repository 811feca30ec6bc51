#pragma once
// Axis ticks at "nice" values (1, 2 or 5 times a power of ten), as a plot
// library chooses them. Pure math.
#include <string>
#include <vector>

namespace vdt::render {

struct Ticks {
  std::vector<double> values; // increasing, all within [lo, hi]
  int decimals = 0;           // digits after the point that tell them apart
};

// About `target` ticks (at least 2 when lo < hi) covering [lo, hi].
Ticks niceTicks(double lo, double hi, int target = 5);

// The value with the ticks' number of decimals ("0.85", "30", "-0.5").
std::string formatTick(double value, int decimals);

} // namespace vdt::render
