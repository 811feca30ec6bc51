#include "core/base/signal_cleanup.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

namespace vdt {
namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
enum SlotState : int { Free = 0, Filling = 1, LiveFile = 2, LiveFolder = 3 };

// Fixed storage, no allocation: the handler may interrupt malloc.
struct Slot {
  std::atomic<int> state{Free};
  char path[kPathMax];
};
Slot slots[kSlots];

// Running: a signal cleans up and ends the process. Deferring: a signal is
// noted for ~DeferSignals. Dying: a handler is cleaning up; the rest waits.
enum Phase : int { Running = 0, Deferring = 1, Dying = 2 };
std::atomic<int> phase{Running};
std::atomic<int> deferredSignal{0};

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// A folder's entries, then the folder; our own folders hold files only.
// getdents64 and unlinkat are system calls (async-signal-safe), unlike
// opendir/readdir.
void removeFolder(const char* path) {
  for (int pass = 0; pass < 4; ++pass) {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
      return;
    alignas(dirent64) char buffer[8192];
    bool removed = false;
    for (;;) {
      const ssize_t n = ::getdents64(fd, buffer, sizeof buffer);
      if (n <= 0)
        break;
      for (ssize_t at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const dirent64*>(buffer + at);
        at += entry->d_reclen;
        const char* name = entry->d_name;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0)
          removed = ::unlinkat(fd, name, 0) == 0 || removed;
      }
    }
    ::close(fd);
    if (::rmdir(path) == 0 || !removed)
      return;
  }
}

void removeRegistered() {
  for (Slot& s : slots)
    if (s.state.load(std::memory_order_acquire) == LiveFile)
      ::unlink(s.path);
  for (Slot& s : slots)
    if (s.state.load(std::memory_order_acquire) == LiveFolder)
      removeFolder(s.path);
}

void onSignal(int sig) {
  const int savedErrno = errno;
  int expected = Running;
  if (!phase.compare_exchange_strong(expected, Dying)) {
    if (expected == Deferring)
      deferredSignal.store(sig);
    errno = savedErrno;
    return; // Dying: another thread's handler ends the process
  }
  removeRegistered();
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig); // delivered when this handler returns
  errno = savedErrno;
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

} // namespace

void removeTemporariesOnSignal() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : kSignals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN)
        continue;
      struct sigaction sa {};
      sa.sa_handler = onSignal;
      sigemptyset(&sa.sa_mask);
      for (int other : kSignals) // one handler at a time in a thread
        sigaddset(&sa.sa_mask, other);
      sa.sa_flags = SA_RESTART;
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

TemporaryPath::TemporaryPath(const std::string& path, Kind kind) : slot_(-1) {
  if (path.size() >= kPathMax)
    throw std::length_error("temporary path too long to register: " + path);
  for (int i = 0; i < kSlots; ++i) {
    int expected = Free;
    if (slots[i].state.compare_exchange_strong(expected, Filling)) {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].state.store(kind == Kind::File ? LiveFile : LiveFolder, std::memory_order_release);
      slot_ = i;
      return;
    }
  }
  throw std::length_error("more than 64 temporaries at once: " + path);
}

TemporaryPath::~TemporaryPath() {
  slots[slot_].state.store(Free, std::memory_order_release);
}

DeferSignals::DeferSignals() {
  int expected = Running;
  while (!phase.compare_exchange_weak(expected, Deferring)) {
    if (expected == Dying)
      for (;;)
        ::pause(); // a handler is ending the process
    expected = Running;
  }
}

DeferSignals::~DeferSignals() {
  phase.store(Running);
  if (const int sig = deferredSignal.exchange(0))
    ::raise(sig); // handled now: clean up and end as the signal asked
}

} // namespace vdt
