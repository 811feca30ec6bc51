// Linked into every test program: VDT_TBB_THREADS=K limits TBB to K threads
// for the whole run. scripts/sanitize.sh sets 1 under ThreadSanitizer: the
// TBB library is not instrumented, so its work stealing looks like races on
// its own task objects; with one thread TBB runs on the calling thread and
// what is left to check is the project's own threads (the optimisation
// workers, the background geometry builder) against the UI thread.
#include <tbb/global_control.h>

#include <cstdlib>
#include <memory>

namespace {

const std::unique_ptr<tbb::global_control> kLimit = [] {
  const char* k = std::getenv("VDT_TBB_THREADS");
  const int n = k ? std::atoi(k) : 0;
  return n > 0 ? std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<std::size_t>(n))
               : nullptr;
}();

} // namespace
