#pragma once
// Polling the worker the UI's way: until a condition holds or the time is up.
#include <chrono>
#include <thread>

namespace vdt {

template <class F> bool waitFor(F done, std::chrono::milliseconds limit = std::chrono::seconds(20)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

} // namespace vdt
