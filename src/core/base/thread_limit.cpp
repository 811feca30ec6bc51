#include "core/base/thread_limit.h"

#include <cstdlib>

namespace vdt {

std::unique_ptr<tbb::global_control> threadLimitFromEnvironment() {
  const char* k = std::getenv("VDT_TBB_THREADS");
  const long n = k ? std::strtol(k, nullptr, 10) : 0;
  if (n <= 0)
    return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(n));
}

} // namespace vdt
