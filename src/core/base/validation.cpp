#include "core/base/validation.h"

#include <utility>

namespace vdt {

void ValidationReport::add(std::string problem) {
  result_.ok = false;
  if (count_++ < kMaxListed)
    result_.problems.push_back(std::move(problem));
}

void ValidationReport::addNotDelaunay(std::string problem) {
  ++result_.notDelaunay;
  add(std::move(problem));
}

void ValidationReport::addNotPositive(std::string problem) {
  ++result_.notPositive;
  add(std::move(problem));
}

Validation ValidationReport::finish() && {
  if (count_ > kMaxListed)
    result_.problems.push_back("... and " + std::to_string(count_ - kMaxListed) + " more problems");
  return std::move(result_);
}

} // namespace vdt
