#pragma once
// Where a published mesh state sits in its run, and its version stamps, so
// that a renderer uploads only what changed since the state it drew last.
#include <chrono>
#include <cstdint>

namespace vdt {

struct StateStamp {
  int iteration = 0;
  double energy = 0.0;
  // Bumped whenever the elements change (flips, a rebuild, a new scene) or
  // the positions do. Compare for inequality: a reset may go back to older
  // content.
  std::uint64_t connectivityVersion = 0;
  std::uint64_t positionsVersion = 0;
  // When the worker published it (the window measures the time to display).
  std::chrono::steady_clock::time_point published{};
};

} // namespace vdt
