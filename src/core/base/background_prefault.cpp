#include "core/base/background_prefault.h"

#include "core/base/thread_limit.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>

namespace vdt {

void BackgroundPrefault::add(const void* begin, std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
  if (usableThreads() < 2)
    return;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto start = reinterpret_cast<std::uintptr_t>(begin);
  const std::uintptr_t first = (start + page - 1) / page * page, last = (start + bytes) / page * page;
  // Below a few pages the task would cost more than the faults it saves.
  if (last <= first + 16 * page)
    return;
  group_.run([first, last] {
    // An error (EINVAL from an older kernel, ENOMEM for memory freed
    // meanwhile) leaves the faults to the writes, as without this.
    madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
  });
#else
  (void)begin;
  (void)bytes;
#endif
}

} // namespace vdt
