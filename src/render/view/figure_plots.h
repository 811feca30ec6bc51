#pragma once
// The figures' layout, on any canvas (figure_canvas.h): a line plot with
// axes, ticks, labels and a legend, and a histogram drawn as steps. Both
// are 720 x 440 figure pixels. svg_figure.h writes them as SVG,
// figure_raster.h as pictures.
#include "render/view/figure_canvas.h"

#include <string>
#include <vector>

namespace vdt::render {

inline constexpr int kFigureWidth = 720, kFigureHeight = 440;

struct SvgSeries {
  std::string name;
  std::vector<double> x, y;
};
struct SvgPlot {
  std::string title, xLabel, yLabel;
  std::vector<SvgSeries> series; // one colour each, with a legend
  bool logY = false;             // non-positive values are left out
  bool logX = false;             // likewise
};
void drawLinePlot(FigureCanvas& canvas, const SvgPlot& plot);

struct SvgHistogram {
  std::string title, xLabel;
  double lo = 0.0, bin = 1.0;    // bin k covers [lo + k bin, lo + (k + 1) bin)
  std::vector<SvgSeries> series; // y: the counts (x unused), drawn as steps
};
void drawHistogram(FigureCanvas& canvas, const SvgHistogram& histogram);

} // namespace vdt::render
