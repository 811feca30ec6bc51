#include "render/draw/picture_frame.h"

#include "render/draw/screen_text.h"
#include "render/gl/gl_loader.h"

namespace vdt::render {

void drawScreenLayer(ScreenLayer& screen, const ColorMapTexture& map, const std::string& title,
                     const UiMetrics& m, const glm::vec4& textColor, int width, int height) {
  if (!title.empty())
    appendText(screen.ui, title, {m.margin, m.margin}, m.textScale, textColor);
  glDisable(GL_DEPTH_TEST);
  // Coverage blends colour; alpha stays 1 over an opaque background.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glActiveTexture(GL_TEXTURE0 + kColorMapUnit);
  glBindTexture(GL_TEXTURE_1D, map.id());
  screen.overlay.draw(screen.ui, width, height, kColorMapUnit, kColorMapSize);
  glBindTexture(GL_TEXTURE_1D, 0);
  glUseProgram(0);
}

} // namespace vdt::render
