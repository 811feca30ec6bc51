#include "ui/widgets/plot_widget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vdt::ui {

namespace {

// Okabe–Ito colours: distinguishable with the common colour-vision deficiencies.
constexpr ImU32 kPalette[] = {IM_COL32(86, 180, 233, 255), IM_COL32(230, 159, 0, 255),
                              IM_COL32(0, 158, 115, 255), IM_COL32(204, 121, 167, 255)};
constexpr ImU32 kMarkerColour = IM_COL32(240, 60, 40, 255);
constexpr ImU32 kOverlayColour = IM_COL32(230, 159, 0, 255);
constexpr ImU32 kBarColour = IM_COL32(86, 180, 233, 200);
constexpr ImU32 kBarHoverColour = IM_COL32(150, 210, 245, 255);

// A multiple k·step is computed as k·step (not by accumulation) and k is
// rounded with a little slack, so 0.1-steps land on 0.3 rather than
// 0.30000000000000004 and an end point equal to a multiple counts as one.
constexpr double kSlack = 1e-9;

double niceStep(double span, int target) {
  const double raw = span / double(std::max(target, 1));
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return nice * mag;
}

struct AxisMap {
  double t0 = 0.0, t1 = 1.0;  // axis range in plotted units (log10 for a log axis)
  float p0 = 0.0f, p1 = 1.0f; // pixel positions of t0 and t1
  bool log = false;

  double t(double v) const { return log ? std::log10(v) : v; }
  float operator()(double v) const { return p0 + float((t(v) - t0) / (t1 - t0)) * (p1 - p0); }
  double inverse(float p) const {
    const double tv = t0 + double((p - p0) / (p1 - p0)) * (t1 - t0);
    return log ? std::pow(10.0, tv) : tv;
  }
};

struct LogTicks {
  std::vector<double> values;
  double lo = 1.0, hi = 10.0;
};

// Decades, plus 2· and 5· when fewer than two decades show, so a short log
// axis still has labels to read values from.
LogTicks logTicks(double lo, double hi) {
  LogTicks r;
  double e0 = std::floor(std::log10(lo) + kSlack), e1 = std::ceil(std::log10(hi) - kSlack);
  if (e1 <= e0)
    e1 = e0 + 1.0;
  r.lo = std::pow(10.0, e0);
  r.hi = std::pow(10.0, e1);
  const bool dense = e1 - e0 < 2.0;
  for (double e = e0; e <= e1; e += 1.0) {
    const double d = std::pow(10.0, e);
    r.values.push_back(d);
    if (dense && e < e1) {
      r.values.push_back(2.0 * d);
      r.values.push_back(5.0 * d);
    }
  }
  return r;
}

std::string formatLogTick(double v) {
  const int e = int(std::floor(std::log10(v) + kSlack));
  const double mantissa = v / std::pow(10.0, e);
  char buf[32];
  if (e >= -3 && e <= 3)
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -e), v);
  else if (std::abs(mantissa - 1.0) < 1e-6)
    std::snprintf(buf, sizeof buf, "1e%d", e);
  else
    std::snprintf(buf, sizeof buf, "%.0fe%d", mantissa, e);
  return buf;
}

std::string formatValue(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

ImU32 textColour(float alpha = 1.0f) {
  return ImGui::GetColorU32(ImGuiCol_Text, alpha);
}

void centredText(ImDrawList* dl, ImVec2 centre, ImU32 colour, const std::string& s) {
  const ImVec2 sz = ImGui::CalcTextSize(s.c_str());
  dl->AddText(ImVec2(centre.x - 0.5f * sz.x, centre.y - 0.5f * sz.y), colour, s.c_str());
}

struct Frame {
  ImVec2 outerMin, outerMax; // the whole widget
  ImVec2 min, max;           // the plotting area inside the axes
  bool hovered = false;
};

// Reserves the widget's space and splits it into labels and plotting area.
Frame layoutFrame(const char* id, ImVec2 size, float yLabelWidth, bool hasYTitle, bool hasXTitle) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0.0f)
    size.x = std::max(avail.x, 60.0f);
  if (size.y <= 0.0f)
    size.y = std::max(avail.y, 60.0f);
  ImGui::InvisibleButton(id, size);
  Frame f;
  f.hovered = ImGui::IsItemHovered();
  f.outerMin = ImGui::GetItemRectMin();
  f.outerMax = ImGui::GetItemRectMax();
  const float line = ImGui::GetTextLineHeight();
  f.min = ImVec2(f.outerMin.x + yLabelWidth + 8.0f, f.outerMin.y + (hasYTitle ? line + 4.0f : 0.5f * line));
  f.max = ImVec2(f.outerMax.x - 0.5f * ImGui::CalcTextSize("0000").x,
                 f.outerMax.y - line - 4.0f - (hasXTitle ? line + 2.0f : 0.0f));
  f.max.x = std::max(f.max.x, f.min.x + 10.0f);
  f.max.y = std::max(f.max.y, f.min.y + 10.0f);
  return f;
}

void drawTitles(ImDrawList* dl, const Frame& f, const std::string& xLabel, const std::string& yLabel) {
  // ImGui cannot rotate text, so the y title sits above the axis.
  if (!yLabel.empty())
    dl->AddText(ImVec2(f.outerMin.x, f.outerMin.y), textColour(), yLabel.c_str());
  if (!xLabel.empty()) {
    const float line = ImGui::GetTextLineHeight();
    centredText(dl, ImVec2(0.5f * (f.min.x + f.max.x), f.outerMax.y - 0.5f * line), textColour(), xLabel);
  }
}

void drawXTicks(ImDrawList* dl, const Frame& f, const AxisMap& mx, const NiceTicks& ticks) {
  const float line = ImGui::GetTextLineHeight();
  float lastRight = -std::numeric_limits<float>::infinity();
  for (double v : ticks.values) {
    const float x = mx(v);
    if (x < f.min.x - 0.5f || x > f.max.x + 0.5f)
      continue;
    dl->AddLine(ImVec2(x, f.min.y), ImVec2(x, f.max.y), textColour(0.10f));
    dl->AddLine(ImVec2(x, f.max.y), ImVec2(x, f.max.y + 4.0f), textColour(0.8f));
    // A label that would touch the previous one is left out; its tick stays.
    const std::string label = formatTick(v, ticks.decimals);
    const float half = 0.5f * ImGui::CalcTextSize(label.c_str()).x;
    if (x - half < lastRight + 6.0f)
      continue;
    centredText(dl, ImVec2(x, f.max.y + 4.0f + 0.5f * line), textColour(), label);
    lastRight = x + half;
  }
}

void drawYTicks(ImDrawList* dl, const Frame& f, const AxisMap& my, const std::vector<double>& values,
                const std::vector<std::string>& labels) {
  const float line = ImGui::GetTextLineHeight();
  float lastY = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float y = my(values[i]);
    if (y < f.min.y - 0.5f || y > f.max.y + 0.5f)
      continue;
    dl->AddLine(ImVec2(f.min.x, y), ImVec2(f.max.x, y), textColour(0.10f));
    dl->AddLine(ImVec2(f.min.x - 4.0f, y), ImVec2(f.min.x, y), textColour(0.8f));
    // Many decades on a short log axis: keep the labels a line apart.
    if (lastY - y < line)
      continue;
    lastY = y;
    const ImVec2 sz = ImGui::CalcTextSize(labels[i].c_str());
    dl->AddText(ImVec2(f.min.x - 6.0f - sz.x, y - 0.5f * line), textColour(), labels[i].c_str());
  }
}

float maxWidth(const std::vector<std::string>& labels) {
  float w = 0.0f;
  for (const auto& s : labels)
    w = std::max(w, ImGui::CalcTextSize(s.c_str()).x);
  return w;
}

void drawAxes(ImDrawList* dl, const Frame& f) {
  dl->AddLine(ImVec2(f.min.x, f.max.y), ImVec2(f.max.x, f.max.y), textColour(0.8f));
  dl->AddLine(ImVec2(f.min.x, f.min.y), ImVec2(f.min.x, f.max.y), textColour(0.8f));
}

void drawLegend(ImDrawList* dl, const Frame& f, const std::vector<std::pair<std::string, ImU32>>& entries) {
  const float line = ImGui::GetTextLineHeight();
  float y = f.min.y + 2.0f;
  for (const auto& [label, colour] : entries) {
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    const float x = f.max.x - w - 4.0f;
    dl->AddRectFilled(ImVec2(x - 14.0f, y + 0.5f * line - 1.5f), ImVec2(x - 4.0f, y + 0.5f * line + 1.5f),
                      colour);
    dl->AddText(ImVec2(x, y), textColour(), label.c_str());
    y += line;
  }
}

bool plottable(double x, double y, bool logY) {
  return std::isfinite(x) && std::isfinite(y) && (!logY || y > 0.0);
}

// Screen points of one series; with more samples than pixels, each pixel
// column keeps only its lowest and highest point, which is what a
// polyline of all of them would show.
std::vector<ImVec2> screenPoints(const PlotSeries& s, const AxisMap& mx, const AxisMap& my, bool logY,
                                 float width) {
  std::vector<ImVec2> pts;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  const bool decimate = double(n) > 4.0 * double(width);
  int column = std::numeric_limits<int>::min();
  std::size_t lowIdx = 0, highIdx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!plottable(s.x[i], s.y[i], logY))
      continue;
    const ImVec2 p(mx(s.x[i]), my(s.y[i]));
    if (!decimate) {
      pts.push_back(p);
      continue;
    }
    const int c = int(std::floor(p.x));
    if (c != column) {
      column = c;
      pts.push_back(p);
      pts.push_back(p);
      lowIdx = pts.size() - 2;
      highIdx = pts.size() - 1;
      continue;
    }
    // Screen y grows downwards: "low" is the largest y.
    if (p.y > pts[lowIdx].y)
      pts[lowIdx] = p;
    if (p.y < pts[highIdx].y)
      pts[highIdx] = p;
  }
  return pts;
}

// Index of the plottable sample whose x is nearest to `x`, or n if none.
std::size_t nearestSample(const PlotSeries& s, double x, bool logY) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  const auto it = std::lower_bound(s.x.begin(), s.x.begin() + std::ptrdiff_t(n), x);
  const std::size_t mid = std::size_t(it - s.x.begin());
  std::size_t best = n;
  double bestDist = std::numeric_limits<double>::infinity();
  // Walk outwards until a plottable sample on each side (log axes skip some).
  for (std::size_t i = mid; i < n; ++i)
    if (plottable(s.x[i], s.y[i], logY)) {
      bestDist = std::abs(s.x[i] - x);
      best = i;
      break;
    }
  for (std::size_t i = mid; i-- > 0;)
    if (plottable(s.x[i], s.y[i], logY)) {
      if (std::abs(s.x[i] - x) < bestDist)
        best = i;
      break;
    }
  return best;
}

} // namespace

NiceTicks niceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi < lo)
    std::swap(lo, hi);
  // Too narrow to tell ticks apart in doubles (or a single value): widen.
  const double scale = std::max(std::abs(lo), std::abs(hi));
  if (hi - lo <= scale * 1e-12) {
    const double d = scale > 0.0 ? 0.05 * scale : 1.0;
    lo -= d;
    hi += d;
  }
  NiceTicks t;
  t.step = niceStep(hi - lo, target);
  const double k0 = std::ceil(lo / t.step - kSlack), k1 = std::floor(hi / t.step + kSlack);
  for (double k = k0; k <= k1; k += 1.0)
    t.values.push_back(k * t.step + 0.0); // + 0.0 turns -0 into 0
  t.lo = std::floor(lo / t.step + kSlack) * t.step + 0.0;
  t.hi = std::ceil(hi / t.step - kSlack) * t.step + 0.0;
  t.decimals = std::max(0, -int(std::floor(std::log10(t.step) + kSlack)));
  return t;
}

NiceTicks wholeTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    return niceTicks(0.0, 1.0, 1);
  lo = std::floor(std::min(lo, hi));
  hi = std::max(std::ceil(std::max(lo, hi)), lo + 1.0);
  // No more ticks than whole numbers in the range: the step is then at
  // least 1, and a 1-2-5 step of at least 1 is whole.
  const double span = hi - lo;
  return niceTicks(lo, hi, int(std::clamp(span, 1.0, double(std::max(target, 1)))));
}

std::string formatTick(double value, int decimals) {
  char buf[48];
  if (decimals <= 8 && std::abs(value) < 1e9)
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value + 0.0);
  else
    std::snprintf(buf, sizeof buf, "%.4g", value + 0.0);
  return buf;
}

std::size_t binCount(double lo, double hi, double binWidth) {
  if (!(binWidth > 0.0) || !(hi > lo) || !std::isfinite(hi - lo))
    return 1;
  // The slack keeps 180/0.1 from becoming 1801 bins.
  return std::max<std::size_t>(1, std::size_t(std::ceil((hi - lo) / binWidth - kSlack)));
}

std::vector<std::size_t> binCounts(std::span<const double> values, double lo, double hi, double binWidth) {
  const std::size_t n = binCount(lo, hi, binWidth);
  std::vector<std::size_t> counts(n, 0);
  if (!(binWidth > 0.0))
    return counts;
  for (double v : values) {
    if (!(v >= lo && v <= hi))
      continue;
    const auto k = std::size_t(std::floor((v - lo) / binWidth));
    counts[std::min(k, n - 1)]++;
  }
  return counts;
}

void drawLinePlot(const char* id, const LinePlot& plot, ImVec2 size) {
  const bool logY = plot.logY;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto include = [&](double x, double y) {
    if (!plottable(x, y, logY))
      return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      include(s.x[i], s.y[i]);
  const bool empty = !(x0 <= x1);
  if (!empty && plot.hasMarker)
    include(plot.markerX, plot.markerY);
  if (!empty)
    for (const auto& p : plot.points)
      include(p[0], p[1]);

  // Tick density follows the widget's size, known only after layout; the
  // label width needed for layout depends on the ticks. Estimate the size
  // from the available region first.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float estW = size.x > 0.0f ? size.x : avail.x, estH = size.y > 0.0f ? size.y : avail.y;
  const int targetX = std::clamp(int(estW / 70.0f), 2, 10), targetY = std::clamp(int(estH / 35.0f), 2, 8);

  NiceTicks xt, yt;
  LogTicks lt;
  std::vector<double> yValues;
  std::vector<std::string> yLabels;
  if (!empty) {
    xt = plot.wholeX ? wholeTicks(x0, x1, targetX) : niceTicks(x0, x1, targetX);
    if (logY) {
      lt = logTicks(y0, y1);
      yValues = lt.values;
      for (double v : yValues)
        yLabels.push_back(formatLogTick(v));
    } else {
      yt = niceTicks(y0, y1, targetY);
      yValues = yt.values;
      for (double v : yValues)
        yLabels.push_back(formatTick(v, yt.decimals));
    }
  }
  const Frame f =
      layoutFrame(id, size, empty ? 0.0f : maxWidth(yLabels), !plot.yLabel.empty(), !plot.xLabel.empty());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(f.min, f.max, ImGui::GetColorU32(ImGuiCol_FrameBg));
  drawTitles(dl, f, plot.xLabel, plot.yLabel);
  if (empty) {
    centredText(dl, ImVec2(0.5f * (f.min.x + f.max.x), 0.5f * (f.min.y + f.max.y)), textColour(0.6f),
                plot.emptyText);
    drawAxes(dl, f);
    return;
  }

  AxisMap mx{xt.lo, xt.hi, f.min.x, f.max.x, false};
  AxisMap my;
  my.log = logY;
  my.p0 = f.max.y;
  my.p1 = f.min.y;
  if (logY) {
    my.t0 = std::log10(lt.lo);
    my.t1 = std::log10(lt.hi);
  } else {
    my.t0 = yt.lo;
    my.t1 = yt.hi;
  }
  drawXTicks(dl, f, mx, xt);
  drawYTicks(dl, f, my, yValues, yLabels);

  dl->PushClipRect(f.min, f.max, true);
  std::vector<std::pair<std::string, ImU32>> legend;
  std::vector<ImU32> colours;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const auto& s = plot.series[i];
    const ImU32 colour = s.colour ? s.colour : kPalette[i % std::size(kPalette)];
    colours.push_back(colour);
    legend.emplace_back(s.label, colour);
    const auto pts = screenPoints(s, mx, my, logY, f.max.x - f.min.x);
    if (pts.size() == 1)
      dl->AddCircleFilled(pts[0], 2.5f, colour);
    else if (pts.size() > 1)
      dl->AddPolyline(pts.data(), int(pts.size()), colour, ImDrawFlags_None, 1.5f);
  }
  dl->PopClipRect();
  // Outside the clip: the current point is often the last, on the axis' end.
  if (plot.hasMarker && plottable(plot.markerX, plot.markerY, logY)) {
    const ImVec2 p(mx(plot.markerX), my(plot.markerY));
    dl->AddCircleFilled(p, 4.0f, kMarkerColour);
    dl->AddCircle(p, 6.5f, kMarkerColour, 0, 1.5f);
  }
  for (const auto& q : plot.points)
    if (plottable(q[0], q[1], logY))
      dl->AddCircleFilled(ImVec2(mx(q[0]), my(q[1])), 4.0f, kMarkerColour);
  drawAxes(dl, f);
  if (plot.series.size() > 1)
    drawLegend(dl, f, legend);

  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (f.hovered && mouse.x >= f.min.x && mouse.x <= f.max.x) {
    dl->AddLine(ImVec2(mouse.x, f.min.y), ImVec2(mouse.x, f.max.y), textColour(0.35f));
    const double xAtMouse = mx.inverse(mouse.x);
    ImGui::BeginTooltip();
    bool any = false;
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
      const auto& s = plot.series[i];
      const std::size_t k = nearestSample(s, xAtMouse, logY);
      if (k >= std::min(s.x.size(), s.y.size()))
        continue;
      dl->AddCircle(ImVec2(mx(s.x[k]), my(s.y[k])), 4.0f, colours[i], 0, 1.5f);
      if (!any)
        ImGui::Text("%s = %s", plot.xLabel.empty() ? "x" : plot.xLabel.c_str(), formatValue(s.x[k]).c_str());
      any = true;
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colours[i]), "%s = %s",
                         s.label.empty() ? "y" : s.label.c_str(), formatValue(s.y[k]).c_str());
    }
    if (!any)
      ImGui::TextUnformatted("no sample here");
    ImGui::EndTooltip();
  }
}

void drawHistogram(const char* id, const Histogram& h, ImVec2 size) {
  const std::size_t n = std::max(h.counts.size(), h.overlay.size());
  std::size_t top = 0;
  for (auto c : h.counts)
    top = std::max(top, c);
  for (auto c : h.overlay)
    top = std::max(top, c);
  const bool valid = h.hi > h.lo && h.binWidth > 0.0;

  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float estW = size.x > 0.0f ? size.x : avail.x, estH = size.y > 0.0f ? size.y : avail.y;
  const int targetX = std::clamp(int(estW / 60.0f), 2, 12), targetY = std::clamp(int(estH / 35.0f), 2, 6);
  const NiceTicks xt = niceTicks(valid ? h.lo : 0.0, valid ? h.hi : 1.0, targetX);
  // Counts are whole numbers: no tick between two integers.
  NiceTicks yt = niceTicks(0.0, double(std::max<std::size_t>(top, 1)), targetY);
  if (yt.step < 1.0)
    yt = niceTicks(0.0, double(std::max<std::size_t>(top, 1)), int(std::max<std::size_t>(top, 1)));
  std::vector<std::string> yLabels;
  for (double v : yt.values)
    yLabels.push_back(formatTick(v, yt.decimals));

  const Frame f = layoutFrame(id, size, maxWidth(yLabels), !h.yLabel.empty(), !h.xLabel.empty());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(f.min, f.max, ImGui::GetColorU32(ImGuiCol_FrameBg));
  drawTitles(dl, f, h.xLabel, h.yLabel);
  if (!valid || n == 0) {
    centredText(dl, ImVec2(0.5f * (f.min.x + f.max.x), 0.5f * (f.min.y + f.max.y)), textColour(0.6f),
                "no data yet");
    drawAxes(dl, f);
    return;
  }
  // The x axis is the histogram's own range, not widened to ticks: the
  // range means something ([0°, 180°]).
  const AxisMap mx{h.lo, h.hi, f.min.x, f.max.x, false};
  const AxisMap my{yt.lo, yt.hi, f.max.y, f.min.y, false};
  drawXTicks(dl, f, mx, xt);
  drawYTicks(dl, f, my, yt.values, yLabels);

  const ImVec2 mouse = ImGui::GetIO().MousePos;
  std::size_t hoveredBin = n;
  if (f.hovered && mouse.x >= f.min.x && mouse.x < f.max.x) {
    const double v = mx.inverse(mouse.x);
    hoveredBin = std::min(n - 1, std::size_t(std::max(0.0, std::floor((v - h.lo) / h.binWidth))));
  }
  auto binLo = [&](std::size_t k) { return h.lo + double(k) * h.binWidth; };
  auto binHi = [&](std::size_t k) { return std::min(h.hi, h.lo + double(k + 1) * h.binWidth); };

  dl->PushClipRect(f.min, f.max, true);
  for (std::size_t k = 0; k < h.counts.size(); ++k) {
    if (h.counts[k] == 0 && k != hoveredBin)
      continue;
    dl->AddRectFilled(ImVec2(mx(binLo(k)), my(double(h.counts[k]))), ImVec2(mx(binHi(k)), my(0.0)),
                      k == hoveredBin ? kBarHoverColour : kBarColour);
  }
  if (!h.overlay.empty()) {
    std::vector<ImVec2> outline;
    outline.reserve(2 * h.overlay.size() + 2);
    outline.emplace_back(mx(h.lo), my(0.0));
    for (std::size_t k = 0; k < h.overlay.size(); ++k) {
      const float y = my(double(h.overlay[k]));
      outline.emplace_back(mx(binLo(k)), y);
      outline.emplace_back(mx(binHi(k)), y);
    }
    outline.emplace_back(mx(binHi(h.overlay.size() - 1)), my(0.0));
    dl->AddPolyline(outline.data(), int(outline.size()), kOverlayColour, ImDrawFlags_None, 1.5f);
  }
  dl->PopClipRect();
  drawAxes(dl, f);
  if (!h.overlay.empty())
    drawLegend(dl, f, {{h.label, kBarColour}, {h.overlayLabel, kOverlayColour}});

  if (hoveredBin < n) {
    const int dec = std::max(xt.decimals, std::max(0, -int(std::floor(std::log10(h.binWidth) + kSlack))));
    ImGui::BeginTooltip();
    ImGui::Text("[%s, %s)", formatTick(binLo(hoveredBin), dec).c_str(),
                formatTick(binHi(hoveredBin), dec).c_str());
    if (hoveredBin < h.counts.size())
      ImGui::Text("%s: %zu", h.label.c_str(), h.counts[hoveredBin]);
    if (hoveredBin < h.overlay.size())
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kOverlayColour), "%s: %zu", h.overlayLabel.c_str(),
                         h.overlay[hoveredBin]);
    ImGui::EndTooltip();
  }
}

} // namespace vdt::ui
