#pragma once
// Text from stb_easy_font (Sean Barrett, public domain): glyphs made of
// rectangles, no texture, ASCII only. One font unit is `scale` pixels; a
// capital letter is 7 units high and a digit advances 6 units. Whole-pixel
// scales and positions keep the strokes crisp.
#include "render/draw/screen_overlay.h"

#include <string_view>
#include <vector>

namespace vdt::render {

inline constexpr float kTextCapHeight = 7.0f; // font units

// Width in pixels of the inked text (without the gap after the last glyph).
float textWidth(std::string_view text, float scale);
// The glyphs' rectangles (x, y, width, height in pixels, y down) with the
// top of the capitals at topLeft.y: what appendText draws, for other
// drawing (figure_raster.h).
struct TextRect {
  float x, y, w, h;
};
std::vector<TextRect> textRects(std::string_view text, glm::vec2 topLeft, float scale);
// Appends the glyphs with the top of the capitals at topLeft.y. Characters
// outside printable ASCII are drawn as '?'.
void appendText(OverlayGeometry& out, std::string_view text, glm::vec2 topLeft, float scale,
                const glm::vec4& color);

} // namespace vdt::render
