#include "ui/panels/panel_timeline.h"

#include <algorithm>
#include <cstdio>

namespace vdt::ui {

std::size_t shownFrameIndex(const TimelineInfo& timeline, const WorkerStatus& status) {
  const auto& f = timeline.frames;
  if (f.empty())
    return 0;
  if (!status.viewingPast)
    return f.size() - 1;
  auto it = std::lower_bound(f.begin(), f.end(), status.shownFrame,
                             [](const TimelineMark& m, std::uint64_t id) { return m.id < id; });
  if (it == f.end())
    return f.size() - 1;
  return static_cast<std::size_t>(it - f.begin());
}

std::string frameLabel(const TimelineMark& m) {
  std::string s = "iteration " + std::to_string(m.iteration);
  if (m.verticesDone > 0)
    s += " + " + std::to_string(m.verticesDone) + " vertex steps";
  if (m.drag)
    s += ", vertex dragged";
  return s;
}

namespace {

std::string bytesText(double bytes) {
  char text[32];
  if (bytes < 1024.0 * 1024.0)
    std::snprintf(text, sizeof text, "%.0f KB", bytes / 1024.0);
  else if (bytes < 1024.0 * 1024.0 * 1024.0)
    std::snprintf(text, sizeof text, "%.1f MB", bytes / (1024.0 * 1024.0));
  else
    std::snprintf(text, sizeof text, "%.2f GB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

} // namespace

std::string timelineCostLine(const TimelineInfo& t) {
  const std::size_t n = t.frames.size();
  std::string s = std::to_string(n) + (n == 1 ? " state, " : " states, ") + bytesText(double(t.bytes)) +
                  " of the " + bytesText(double(t.budget)) + " budget";
  if (n > 1)
    s += " (" + bytesText(double(t.bytes) / double(n)) + " a state)";
  if (t.thinned > 0)
    s += "; " + std::to_string(t.thinned) + " thinned out to fit";
  return s;
}

long timelineKeyTarget(const TimelineInfo& t, const WorkerStatus& status, const KeyMap& k) {
  if (t.frames.empty())
    return -1;
  const long shown = static_cast<long>(shownFrameIndex(t, status));
  const long last = static_cast<long>(t.frames.size()) - 1;
  if (keyPressed(k.frameFirst, false))
    return 0;
  if (keyPressed(k.frameLast, false))
    return last;
  if (keyPressed(k.frameBack, true))
    return std::max(0L, shown - 1);
  if (status.viewingPast && keyPressed(k.step, true))
    return std::min(last, shown + 1);
  return -1;
}

} // namespace vdt::ui
