#pragma once
// The newest published snapshot and its version counters. latest() takes
// only the slot's own mutex, so the UI never waits behind the worker's
// bookkeeping; publish() is called under the worker's mutex (which guards
// the counters) and takes the slot's inside it, never the other way round.
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>

namespace vdt {

template <class Snapshot> class SnapshotSlot {
public:
  using Ptr = std::shared_ptr<const Snapshot>;

  // Stamps `snapshot` with the versions, bumped for what changed since the
  // last one (`moved`: positions, `flipped`: connectivity), and makes it the
  // latest. Returns the one it replaces, for the caller to free outside its
  // locks.
  Ptr publish(std::shared_ptr<Snapshot> snapshot, bool moved, bool flipped) {
    if (moved)
      ++positionsVersion_;
    if (flipped)
      ++connectivityVersion_;
    snapshot->positionsVersion = positionsVersion_;
    snapshot->connectivityVersion = connectivityVersion_;
    snapshot->published = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    return std::exchange(latest_, Ptr(std::move(snapshot)));
  }

  Ptr latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

private:
  std::uint64_t connectivityVersion_ = 0;
  std::uint64_t positionsVersion_ = 0;
  mutable std::mutex mutex_;
  Ptr latest_;
};

} // namespace vdt
