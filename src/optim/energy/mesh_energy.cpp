#include "optim/energy/mesh_energy.h"

#include <cmath>

namespace vdt {

double compensatedSum(std::span<const double> values) {
  double sum = 0.0, c = 0.0;
  for (double x : values) {
    const double t = sum + x;
    c += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  return sum + c;
}

} // namespace vdt
