#pragma once
// Fresh memory is mapped by the kernel at its first write, one page fault
// per 4 KiB page: a construction that fills a few hundred MB of reserved
// arrays on one thread spends a few percent of its time there (10^6 points
// in 3D: about 53,000 faults for the tet arrays alone). BackgroundPrefault
// has those pages mapped on another thread while the caller works, with
// madvise(MADV_POPULATE_WRITE) (Linux 5.14+): the kernel maps them as a
// write would, without writing, so the caller's own writes to the same
// pages meanwhile are safe, and what is there already is kept. It does
// nothing on one thread (the caller would only wait for it) or where the
// kernel does not know the call; it is a speed-up, never needed.
#include <cstddef>

#include <tbb/task_group.h>

namespace vdt {

class BackgroundPrefault {
public:
  BackgroundPrefault() = default;
  BackgroundPrefault(const BackgroundPrefault&) = delete;
  BackgroundPrefault& operator=(const BackgroundPrefault&) = delete;
  // Waits for the mapping under way.
  ~BackgroundPrefault() { group_.wait(); }

  // Starts mapping the whole pages inside [begin, begin + bytes). The range
  // must stay allocated until this object is destroyed, or the memory
  // freed meanwhile may be mapped for its next owner, which does no harm
  // either (nothing is written).
  void add(const void* begin, std::size_t bytes);

private:
  tbb::task_group group_;
};

} // namespace vdt
