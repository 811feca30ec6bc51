#include "render/draw/screen_text.h"

#include <stb_easy_font.h>

#include <string>
#include <vector>

namespace vdt::render {
namespace {

// stb_easy_font takes a mutable char* and indexes a table with c - 32.
std::string printable(std::string_view text) {
  std::string s(text);
  for (char& c : s)
    if (c != '\n' && (c < 32 || c > 126))
      c = '?';
  return s;
}

struct EasyFontVertex {
  float x, y, z;
  unsigned char color[4];
};

} // namespace

float textWidth(std::string_view text, float scale) {
  if (text.empty())
    return 0.0f;
  std::string s = printable(text);
  // The advance of the last glyph includes one unit of spacing.
  return static_cast<float>(stb_easy_font_width(s.data()) - 1) * scale;
}

std::vector<TextRect> textRects(std::string_view text, glm::vec2 topLeft, float scale) {
  std::vector<TextRect> rects;
  if (text.empty())
    return rects;
  std::string s = printable(text);
  std::vector<EasyFontVertex> quads(s.size() * 80 + 64); // ~270 bytes per glyph per the header; 4x margin
  const int bytes = static_cast<int>(quads.size() * sizeof(EasyFontVertex));
  const int n = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, quads.data(), bytes);
  rects.reserve(static_cast<std::size_t>(n));
  for (int q = 0; q < n; ++q) {
    const EasyFontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
    // Vertices 0..3 go around the rectangle: (x0,y0) (x1,y0) (x1,y1) (x0,y1).
    const float x0 = topLeft.x + v[0].x * scale, y0 = topLeft.y + v[0].y * scale;
    const float x1 = topLeft.x + v[2].x * scale, y1 = topLeft.y + v[2].y * scale;
    rects.push_back({x0, y0, x1 - x0, y1 - y0});
  }
  return rects;
}

void appendText(OverlayGeometry& out, std::string_view text, glm::vec2 topLeft, float scale,
                const glm::vec4& color) {
  for (const TextRect& r : textRects(text, topLeft, scale))
    out.addRect(r.x, r.y, r.w, r.h, color);
}

} // namespace vdt::render
