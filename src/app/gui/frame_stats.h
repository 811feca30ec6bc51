#pragma once
// How the window keeps up (issue 14): frames per second over the session,
// and for each new snapshot, the time from its publication by the worker to
// the swap of the first frame that shows it. Said when the window closes
// (WindowSession::run), so a script can measure it; the renderer is
// whatever GL the window has (llvmpipe under Xvfb: software).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace vdt {

class FrameStats {
public:
  using Clock = std::chrono::steady_clock;

  // After a frame's swap; `published`: the shown snapshot's publication
  // (a default time point when none is shown).
  void frameShown(Clock::time_point published) {
    const Clock::time_point now = Clock::now();
    if (frames_++ == 0)
      first_ = now;
    last_ = now;
    if (published != Clock::time_point{} && published != lastPublished_) {
      lastPublished_ = published;
      latencyMs_.push_back(std::chrono::duration<double, std::milli>(now - published).count());
    }
  }

  // "12.3 frames per second over 20.1 s; 240 snapshots shown, 35 ms median
  // (120 ms at most) from publication to display"; empty before two frames.
  std::string summary() const {
    if (frames_ < 2)
      return {};
    const double seconds = std::chrono::duration<double>(last_ - first_).count();
    char b[256];
    int n = std::snprintf(b, sizeof b, "%.1f frames per second over %.1f s", double(frames_ - 1) / seconds,
                          seconds);
    if (!latencyMs_.empty()) {
      std::vector<double> l = latencyMs_;
      std::sort(l.begin(), l.end());
      std::snprintf(b + n, sizeof b - std::size_t(n),
                    "; %zu snapshots shown, %.0f ms median (%.0f ms at most) from publication to display",
                    l.size(), l[l.size() / 2], l.back());
    }
    return b;
  }

private:
  long frames_ = 0;
  Clock::time_point first_{}, last_{}, lastPublished_{};
  std::vector<double> latencyMs_;
};

} // namespace vdt
