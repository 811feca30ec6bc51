#pragma once
// What the 2D and the 3D optimisation workers (worker2.h, worker3.h) have
// in common: the phase they report and the step count they owe.
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <utility>

namespace vdt {

enum class WorkerPhase {
  Idle,       // asleep on the condition variable
  Preparing,  // building the optimiser and the iteration-0 snapshot of a scene, or applying new options
  Iterating,  // inside the optimiser's iterate()
  Publishing, // building the snapshot of the iteration just done
};

// stepsLeft + n, saturating at INT_MAX: step(n) calls add up.
inline int addSteps(int stepsLeft, int n) {
  return n > std::numeric_limits<int>::max() - stepsLeft ? std::numeric_limits<int>::max() : stepsLeft + n;
}

// The newest published snapshot and its version counters. latest() takes
// only the slot's own mutex, so the UI never waits behind the worker's
// bookkeeping; publish() is called under the worker's mutex (which guards
// the counters) and takes the slot's inside it, never the other way round.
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
