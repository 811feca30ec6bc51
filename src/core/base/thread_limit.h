#pragma once
// VDT_TBB_THREADS=K in the environment limits all of vdt's parallel work
// (TBB) to K threads, for the whole process: for shared machines, and for
// ThreadSanitizer runs, where the uninstrumented TBB library's work stealing
// would read as races on its own task objects (scripts/sanitize.sh).
#include <tbb/global_control.h>

#include <memory>

namespace vdt {

// The limit the environment asks for (null: none, or not a positive
// number); it holds while the returned object lives.
std::unique_ptr<tbb::global_control> threadLimitFromEnvironment();

} // namespace vdt
