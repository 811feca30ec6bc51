#include "render/view/figure_plots.h"

#include "render/view/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

namespace vdt::render {
namespace {

// Distinct colours for the series (Okabe and Ito's colour-blind-safe set).
constexpr const char* kSeriesColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"};
constexpr const char* kInk = "#333333";
constexpr const char* kGrid = "#dddddd";

const char* seriesColour(std::size_t k) {
  return kSeriesColours[k % std::size(kSeriesColours)];
}

// The plot frame: maps data to the rectangle (x0, y0)-(x1, y1), y up; the
// limits of a log axis are log10 values.
struct Frame {
  double x0, y0, x1, y1;
  double xlo, xhi, ylo, yhi;
  bool logX, logY;
  double px(double x) const {
    const double v = logX ? std::log10(x) : x;
    return x0 + (v - xlo) / (xhi - xlo) * (x1 - x0);
  }
  double py(double y) const {
    const double v = logY ? std::log10(y) : y;
    return y1 - (v - ylo) / (yhi - ylo) * (y1 - y0);
  }
};

// Ticks of a log axis (its limits are log10 values): whole decades when
// the range spans two or more, else 1, 2 and 5 times the powers of ten in
// it; the linear rule's when not even two of those fall inside. Labelled
// with the values themselves ("0.01", "20000", "1e+06").
Ticks axisTicks(double lo, double hi, bool log, int target) {
  if (!log)
    return niceTicks(lo, hi, target);
  Ticks t;
  if (hi - lo >= 2.0) {
    const double step = std::max(1.0, std::round((hi - lo) / target));
    for (double k = std::ceil(lo / step) * step; k <= hi + 1e-9; k += step)
      t.values.push_back(k);
    return t;
  }
  for (double k = std::floor(lo); k <= std::ceil(hi); k += 1.0)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = k + std::log10(m);
      if (v >= lo - 1e-9 && v <= hi + 1e-9)
        t.values.push_back(v);
    }
  return t.values.size() >= 2 ? t : niceTicks(lo, hi, target);
}
std::string tickLabel(double v, const Ticks& t, bool log) {
  if (!log)
    return formatTick(v, t.decimals);
  char b[32];
  std::snprintf(b, sizeof b, "%g", std::pow(10.0, v));
  return b;
}

// About 0.55 em per character of the figures' sans-serif (and wider than
// stb's): what the layout reserves for a label it places.
double textWidthEstimate(const std::string& s, int size) {
  return 0.6 * double(size) * double(s.size());
}

void axes(FigureCanvas& c, const Frame& f, const std::string& xLabel, const std::string& yLabel) {
  const Ticks xt = axisTicks(f.xlo, f.xhi, f.logX, 6);
  for (double v : xt.values) {
    const double x = f.x0 + (v - f.xlo) / (f.xhi - f.xlo) * (f.x1 - f.x0);
    c.line({x, f.y0}, {x, f.y1}, kGrid, 1.0);
    c.line({x, f.y1}, {x, f.y1 + 5}, kInk, 1.0);
    c.text({x, f.y1 + 19}, tickLabel(v, xt, f.logX), TextAnchor::Middle, 13);
  }
  const Ticks yt = axisTicks(f.ylo, f.yhi, f.logY, 5);
  double widest = 0.0;
  for (double v : yt.values) {
    const double y = f.y1 - (v - f.ylo) / (f.yhi - f.ylo) * (f.y1 - f.y0);
    c.line({f.x0, y}, {f.x1, y}, kGrid, 1.0);
    c.line({f.x0 - 5, y}, {f.x0, y}, kInk, 1.0);
    const std::string label = tickLabel(v, yt, f.logY);
    widest = std::max(widest, textWidthEstimate(label, 13));
    c.text({f.x0 - 8, y + 4}, label, TextAnchor::End, 13);
  }
  c.outline(f.x0, f.y0, f.x1 - f.x0, f.y1 - f.y0, kInk); // over the grid lines at its edges
  c.text({0.5 * (f.x0 + f.x1), f.y1 + 38}, xLabel, TextAnchor::Middle, 13);
  // The y label beside the widest tick label, never off the figure.
  c.text({std::max(16.0, f.x0 - 18 - widest), 0.5 * (f.y0 + f.y1)}, yLabel, TextAnchor::Middle, 13, true);
}

// The plot's right edge: room for the legend's longest name beside it.
double frameRight(const std::vector<SvgSeries>& series) {
  double widest = 0.0;
  for (const auto& s : series)
    widest = std::max(widest, textWidthEstimate(s.name, 13));
  return std::clamp(double(kFigureWidth) - 20.0 - (28.0 + widest) - 15.0, 360.0, 560.0);
}

void legend(FigureCanvas& c, const std::vector<SvgSeries>& series, double x, double y) {
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double yy = y + 18.0 * double(i);
    c.line({x, yy}, {x + 22, yy}, seriesColour(i), 2.5);
    c.text({x + 28, yy + 4}, series[i].name, TextAnchor::Start, 13);
  }
}

void widen(double& lo, double& hi) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : 0.05 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
}

} // namespace

void drawLinePlot(FigureCanvas& c, const SvgPlot& p) {
  c.text({20, 26}, p.title, TextAnchor::Start, 15);
  auto kept = [&](double x, double y) { return (!p.logX || x > 0.0) && (!p.logY || y > 0.0); };
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto& ser : p.series)
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i) {
      if (!kept(ser.x[i], ser.y[i]))
        continue;
      const double x = p.logX ? std::log10(ser.x[i]) : ser.x[i];
      const double y = p.logY ? std::log10(ser.y[i]) : ser.y[i];
      xlo = std::min(xlo, x);
      xhi = std::max(xhi, x);
      ylo = std::min(ylo, y);
      yhi = std::max(yhi, y);
    }
  if (!(xhi >= xlo)) {
    xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0;
  }
  widen(xlo, xhi);
  widen(ylo, yhi);
  const double pad = 0.04 * (yhi - ylo);
  const Frame f{90, 50, frameRight(p.series), 370, xlo, xhi, ylo - pad, yhi + pad, p.logX, p.logY};
  axes(c, f, p.xLabel, p.yLabel);
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& ser = p.series[k];
    std::vector<glm::dvec2> points;
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i)
      if (kept(ser.x[i], ser.y[i]))
        points.push_back({f.px(ser.x[i]), f.py(ser.y[i])});
    c.polyline(points, seriesColour(k), 2.0);
  }
  legend(c, p.series, f.x1 + 15, 70);
}

void drawHistogram(FigureCanvas& c, const SvgHistogram& hgram) {
  c.text({20, 26}, hgram.title, TextAnchor::Start, 15);
  std::size_t bins = 0;
  double most = 0.0;
  for (const auto& ser : hgram.series) {
    bins = std::max(bins, ser.y.size());
    for (double n : ser.y)
      most = std::max(most, n);
  }
  const double xhi = hgram.lo + hgram.bin * double(std::max<std::size_t>(bins, 1));
  const Frame f{90,  50,  frameRight(hgram.series),       370,   hgram.lo,
                xhi, 0.0, most > 0.0 ? most * 1.05 : 1.0, false, false};
  axes(c, f, hgram.xLabel, "count");
  for (std::size_t k = 0; k < hgram.series.size(); ++k) {
    const auto& ser = hgram.series[k];
    std::vector<glm::dvec2> points{{f.px(hgram.lo), f.py(0.0)}};
    for (std::size_t i = 0; i < ser.y.size(); ++i) {
      const double x0 = hgram.lo + hgram.bin * double(i);
      points.push_back({f.px(x0), f.py(ser.y[i])});
      points.push_back({f.px(x0 + hgram.bin), f.py(ser.y[i])});
    }
    points.push_back({f.px(hgram.lo + hgram.bin * double(ser.y.size())), f.py(0.0)});
    c.polyline(points, seriesColour(k), 1.8);
  }
  legend(c, hgram.series, f.x1 + 15, 70);
}

} // namespace vdt::render
