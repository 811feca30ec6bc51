// BackgroundPrefault maps pages ahead of a construction's writes: it must
// keep every byte there (the construction writes the same pages meanwhile)
// and, where the kernel knows MADV_POPULATE_WRITE, leave the pages resident.
#include "core/base/background_prefault.h"
#include "core/base/thread_limit.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdint>
#include <vector>

namespace vdt {
namespace {

constexpr std::size_t kBytes = std::size_t{64} << 20; // 64 MiB

// Fresh anonymous memory, none of it touched yet.
struct FreshPages {
  void* base = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ~FreshPages() { munmap(base, kBytes); }
  std::size_t resident() const {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    std::vector<unsigned char> in((kBytes + page - 1) / page);
    if (mincore(base, kBytes, in.data()) != 0)
      return 0;
    std::size_t count = 0;
    for (unsigned char c : in)
      count += c & 1u;
    return count;
  }
};

bool kernelPopulates() {
#ifdef MADV_POPULATE_WRITE
  FreshPages probe;
  return madvise(probe.base, static_cast<std::size_t>(sysconf(_SC_PAGESIZE)), MADV_POPULATE_WRITE) == 0;
#else
  return false;
#endif
}

TEST(BackgroundPrefault, KeepsWhatIsWrittenMeanwhileAndWhatWasThere) {
  tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  FreshPages mem;
  ASSERT_NE(mem.base, MAP_FAILED);
  auto* words = static_cast<std::uint64_t*>(mem.base);
  const std::size_t n = kBytes / sizeof(std::uint64_t);
  // What was there before: the first quarter.
  for (std::size_t i = 0; i < n / 4; ++i)
    words[i] = i * 0x9E3779B97F4A7C15ull;
  {
    BackgroundPrefault prefault;
    prefault.add(mem.base, kBytes); // the written quarter too
    // The rest written while the pages are mapped.
    for (std::size_t i = n / 4; i < n; ++i)
      words[i] = i * 0x9E3779B97F4A7C15ull;
  }
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ(words[i], i * 0x9E3779B97F4A7C15ull) << "word " << i;
}

TEST(BackgroundPrefault, LeavesThePagesResidentWhereTheKernelCan) {
  if (!kernelPopulates())
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE";
  tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  if (usableThreads() < 2)
    GTEST_SKIP() << "one usable thread: the prefault is off";
  FreshPages mem;
  ASSERT_NE(mem.base, MAP_FAILED);
  const std::size_t pages = kBytes / static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  ASSERT_LT(mem.resident(), pages / 100);
  {
    BackgroundPrefault prefault;
    prefault.add(static_cast<char*>(mem.base) + 1, kBytes - 1); // whole pages inside only
  }
  // All but the first page (partly outside the range given).
  EXPECT_GE(mem.resident(), pages - 1);
}

TEST(BackgroundPrefault, DoesNothingOnOneThread) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  FreshPages mem;
  ASSERT_NE(mem.base, MAP_FAILED);
  {
    BackgroundPrefault prefault;
    prefault.add(mem.base, kBytes);
  }
  const std::size_t pages = kBytes / static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  EXPECT_LT(mem.resident(), pages / 100);
}

} // namespace
} // namespace vdt
