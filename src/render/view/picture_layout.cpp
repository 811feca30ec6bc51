#include "render/view/picture_layout.h"

#include "render/draw/screen_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vdt::render {

UiMetrics uiMetrics2(const Style2& style) {
  const float s = std::max(style.uiScale, 0.25f);
  UiMetrics m{};
  m.margin = std::round(20.0f * s);
  m.gap = std::round(6.0f * s);
  m.textScale = std::max(1.0f, std::round(style.textScale * s));
  m.textHeight = kTextCapHeight * m.textScale;
  m.lineWidth = std::max(1.0f, std::round(s));
  return m;
}

LegendSizes legendSizes(const UiMetrics& m, float uiScale, std::string_view labelSample,
                        std::string_view name) {
  const float s = std::max(uiScale, 0.25f);
  LegendSizes z{};
  z.barWidth = std::round(18.0f * s);
  z.tickLength = std::round(5.0f * s);
  z.markerHeight = std::round(z.barWidth * 0.8f);
  z.labelWidth = textWidth(labelSample, m.textScale);
  z.nameWidth = textWidth(name, m.textScale);
  return z;
}

LegendLayout hiddenLegend(int width, int height) {
  LegendLayout L{};
  L.column = {static_cast<float>(width), 0.0, 0.0, static_cast<float>(height)};
  return L;
}

void placeLegendBar(LegendLayout& L, const LegendSizes& z, const UiMetrics& m, float barX, float barY,
                    float barHeight) {
  L.markerHeight = z.markerHeight;
  L.bar = {barX, barY, z.barWidth, barHeight};
  L.tickX = barX + z.barWidth + z.tickLength;
  L.labelX = L.tickX + m.gap;
}

LegendLayout legendLayout2(const Style2& style, int width, int height) {
  if (!style.showLegend)
    return hiddenLegend(width, height);
  const UiMetrics m = uiMetrics2(style);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  // Room for labels such as "0.85", "100", "-0.25" without depending on the
  // data, so the mesh does not move when the range changes.
  const LegendSizes z = legendSizes(m, style.uiScale, "-0.00", quantityLabel(style.quantity));
  const float ticksAndLabels = z.barWidth + z.tickLength + m.gap + z.labelWidth;
  const float columnWidth = std::max(ticksAndLabels, z.nameWidth) + 2.0f * m.margin;

  LegendLayout L{};
  L.column = {w - columnWidth, 0.0, columnWidth, h};
  // The bar, its label and its end markers centred vertically; at most 60%
  // of the height, at least what leaves room for the label and markers.
  const float above = m.textHeight + 2.0f * m.gap + z.markerHeight; // name + top marker
  const float below = z.markerHeight + m.gap;
  // Below the title line: a narrow view (large UI scale) must not draw the
  // legend's name over the title.
  const float top = style.showTitle ? m.margin + m.textHeight + m.gap : m.margin;
  const float available = std::max(h - top - m.margin - above - below, 10.0f);
  const float barHeight = std::round(std::min(0.6f * h, available));
  const float stackTop = std::round(std::max((h - (above + barHeight + below)) * 0.5f, top));
  // The name and the bar start at the column's left edge (inside its margin).
  const float barX = std::round(w - m.margin - std::max(ticksAndLabels, z.nameWidth));
  placeLegendBar(L, z, m, barX, stackTop + above, barHeight);
  L.labelPos = {barX, stackTop};
  return L;
}

PixelRect meshAreaBeside(const UiMetrics& m, const LegendLayout& L, bool showTitle, bool showLegend,
                         int width, int height) {
  const double top = showTitle ? m.margin + m.textHeight : 0.0;
  const double right = showLegend ? L.column.x : width;
  return {0.0, top, std::max(right, 1.0), std::max(height - top, 1.0)};
}

PixelRect meshArea2(const Style2& style, int width, int height) {
  return meshAreaBeside(uiMetrics2(style), legendLayout2(style, width, height), style.showTitle,
                        style.showLegend, width, height);
}

View2 fitView2(const Box2& bounds, const Style2& style, int width, int height) {
  const PixelRect area = meshArea2(style, width, height);
  const double margin = uiMetrics2(style).margin;
  View2 view;
  view.fit(bounds, width, height, area, margin);
  if (bounds.empty())
    return view;
  // When the height decides the scale, the mesh would sit in the middle of
  // the area left of the legend with a wide gap to the legend; centring it in
  // the whole picture balances the figure. Keep it clear of the legend.
  const double meshWidth = bounds.size().x * view.pixelsPerUnit;
  const double leftmost = area.x + margin;
  const double rightmost = area.x + area.width - margin - meshWidth;
  const double left = std::clamp(0.5 * (width - meshWidth), leftmost, std::max(leftmost, rightmost));
  const double shift = left - view.meshToPixel(bounds.lo, width, height).x; // pixels to the right
  view.center.x -= shift / view.pixelsPerUnit;
  return view;
}

float barY(const LegendLayout& layout, double v, double lo, double hi) {
  const double u = hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5;
  return static_cast<float>(layout.bar.y + layout.bar.height * (1.0 - u));
}

std::string defaultTitle2(int iteration, double energy, std::size_t vertices, std::size_t triangles) {
  char text[160];
  std::snprintf(text, sizeof text, "iteration %d   E = %.4f   %zu vertices, %zu triangles", iteration, energy,
                vertices, triangles);
  return text;
}

} // namespace vdt::render
