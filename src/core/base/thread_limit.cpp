#include "core/base/thread_limit.h"

#include "core/base/errors.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>

namespace vdt {

std::unique_ptr<tbb::global_control> threadLimitFromEnvironment() {
  const char* k = std::getenv("VDT_TBB_THREADS");
  if (!k || !*k)
    return nullptr;
  const std::string_view text(k);
  long n = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  // A typo must not pass for "no limit", nor a huge count reserve a thread
  // table of that size.
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 1 || n > kMaxThreadLimit)
    throw InputError("VDT_TBB_THREADS=" + std::string(text.substr(0, 40)) +
                     ": expected a whole number of threads from 1 to " + std::to_string(kMaxThreadLimit));
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(n));
}

std::size_t usableThreads() {
  const auto arena = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  const std::size_t global = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return std::max<std::size_t>(1, std::min(arena, global));
}

} // namespace vdt
