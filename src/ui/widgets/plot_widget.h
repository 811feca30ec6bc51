#pragma once
// Small plotting widgets drawn with ImDrawList (ImGui 1.86 has no ImPlot):
// a line plot with nice ticks, an optional log-scale y axis and a marked
// current point, and a histogram with an outline overlay. The tick and
// binning arithmetic is exposed for tests.
#include <imgui.h>

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace vdt::ui {

struct NiceTicks {
  double step = 0.0;          // 1, 2 or 5 times a power of ten
  std::vector<double> values; // increasing multiples of step inside [lo, hi]
  double lo = 0.0, hi = 0.0;  // [lo, hi] widened outwards to multiples of step
  int decimals = 0;           // digits after the point that tell the ticks apart
};

// About `target` ticks over [lo, hi]. A degenerate range is widened first so
// the result always has a positive step and at least one tick.
NiceTicks niceTicks(double lo, double hi, int target = 5);

// Tick label: fixed with `decimals` digits, scientific when that would be
// unreadably long.
std::string formatTick(double value, int decimals);

// niceTicks for whole-number data (iterations): whole ticks only, over at
// least [lo, lo + 1].
NiceTicks wholeTicks(double lo, double hi, int target);

// Number of bins of width `binWidth` that cover [lo, hi] (the last one may
// stick out past hi); at least 1.
std::size_t binCount(double lo, double hi, double binWidth);

// Counts of values in [lo + k·w, lo + (k+1)·w); hi itself goes to the last
// bin; values outside [lo, hi] and NaN are not counted.
std::vector<std::size_t> binCounts(std::span<const double> values, double lo, double hi, double binWidth);

struct PlotSeries {
  std::string label;
  std::span<const double> x, y; // same length; x increasing
  ImU32 colour = 0;             // 0: the next colour of the widget's palette
};

struct LinePlot {
  std::string xLabel, yLabel;
  std::vector<PlotSeries> series;
  // Log10 y axis; points with y <= 0 are left out (they have no place on it).
  bool logY = false;
  // x counts something whole (iterations): ticks fall on whole numbers and
  // the axis spans at least 1, so a lone iteration 0 reads 0 to 1.
  bool wholeX = false;
  bool hasMarker = false; // mark (markerX, markerY), the current point
  double markerX = 0.0, markerY = 0.0;
  // More marked points (x, y), drawn as the marker's dot: a triangle's angles
  // on the Lobachevsky curve, say.
  std::vector<std::array<double, 2>> points;
  // Printed in the middle of the plot when no series has a point to draw.
  std::string emptyText = "no data yet";
};

// Takes `size` (-1 for the available width); the mouse over it shows the
// values of the nearest samples.
void drawLinePlot(const char* id, const LinePlot& plot, ImVec2 size);

struct Histogram {
  double lo = 0.0, hi = 180.0, binWidth = 1.0;
  std::vector<std::size_t> counts;  // filled bars
  std::vector<std::size_t> overlay; // drawn as an outline over the bars; empty: none
  std::string label = "now", overlayLabel = "iteration 0";
  std::string xLabel, yLabel = "count";
};

// Takes `size` (-1 for the available width); the mouse over a bin shows its
// range and counts.
void drawHistogram(const char* id, const Histogram& histogram, ImVec2 size);

} // namespace vdt::ui
