#pragma once
// VDT_TBB_THREADS=K in the environment limits all of vdt's parallel work
// (TBB) to K threads, for the whole process: for shared machines, and for
// ThreadSanitizer runs, where the uninstrumented TBB library's work stealing
// would read as races on its own task objects (scripts/sanitize.sh).
#include <tbb/global_control.h>

#include <cstddef>
#include <memory>

namespace vdt {

inline constexpr long kMaxThreadLimit = 1024;

// The limit the environment asks for (null: unset or empty); it holds while
// the returned object lives. Anything but a whole number from 1 to
// kMaxThreadLimit throws InputError naming the variable.
std::unique_ptr<tbb::global_control> threadLimitFromEnvironment();

// How many threads parallel work gets here: the current arena's, within
// any global limit (this_task_arena::max_concurrency alone does not see a
// tbb::global_control).
std::size_t usableThreads();

} // namespace vdt
