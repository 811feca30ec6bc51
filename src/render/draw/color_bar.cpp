#include "render/draw/color_bar.h"

#include "render/draw/screen_text.h"
#include "render/gl/gl_loader.h"
#include "render/view/color_map.h"

#include <cstdint>

namespace vdt::render {

ColorMapTexture::ColorMapTexture() {
  const std::vector<std::uint8_t> table = ColorMap::viridis().table(kColorMapSize);
  glBindTexture(GL_TEXTURE_1D, texture_.id());
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, kColorMapSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, table.data());
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_1D, 0);
}

void addTickLabels(BarLabels& labels, const Ticks& ticks, const LegendLayout& L, const UiMetrics& m,
                   double lo, double hi, bool makeWay) {
  for (double v : ticks.values) {
    const float y = barY(L, v, lo, hi);
    const bool crowded = makeWay && std::any_of(labels.begin(), labels.end(), [&](const auto& l) {
                           return std::abs(barY(L, l.first, lo, hi) - y) < 1.8f * m.textHeight;
                         });
    if (!crowded)
      labels.emplace_back(v, formatTick(v, ticks.decimals));
  }
}

void appendColorBar(OverlayGeometry& ui, const LegendLayout& L, const UiMetrics& m, double lo, double hi,
                    RangeOverflow overflow, const BarLabels& labels, const glm::vec4& ink) {
  const float bx = static_cast<float>(L.bar.x), by = static_cast<float>(L.bar.y);
  const float bw = static_cast<float>(L.bar.width), bh = static_cast<float>(L.bar.height);
  const float lw = m.lineWidth;
  const float mh = L.markerHeight, cx = bx + 0.5f * bw;
  if (overflow.below) {
    ui.addTriangle({bx - lw, by + bh}, {bx + bw + lw, by + bh}, {cx, by + bh + mh + lw}, ink);
    ui.addMappedTriangle({bx, by + bh}, {bx + bw, by + bh}, {cx, by + bh + mh - lw}, 0.0f);
  }
  if (overflow.above) {
    ui.addTriangle({bx - lw, by}, {bx + bw + lw, by}, {cx, by - mh - lw}, ink);
    ui.addMappedTriangle({bx, by}, {bx + bw, by}, {cx, by - mh + lw}, 1.0f);
  }
  ui.addRect(bx - lw, by - lw, bw + 2 * lw, bh + 2 * lw, ink);
  ui.addGradientRect(bx, by, bw, bh, 0.0f, 1.0f);
  for (const auto& [v, text] : labels) {
    const float y = std::round(barY(L, v, lo, hi));
    const float ty = std::clamp(y - std::floor(lw * 0.5f), by - lw, by + bh); // on the frame at the ends
    ui.addRect(bx + bw, ty, L.tickX - (bx + bw), lw, ink);
    appendText(ui, text, {L.labelX, std::round(y - 0.5f * m.textHeight)}, m.textScale, ink);
  }
}

} // namespace vdt::render
