// Linked into every test program: VDT_TBB_THREADS=K limits TBB for the whole
// run, as it does for vdt itself (core/base/thread_limit.h). scripts/sanitize.sh
// sets 1 under ThreadSanitizer, leaving the project's own threads (the
// optimisation workers, the background geometry builder, the UI thread) to
// be checked.
#include "core/base/thread_limit.h"

namespace {
const auto kLimit = vdt::threadLimitFromEnvironment();
} // namespace
