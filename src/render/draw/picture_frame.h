#pragma once
// The frame both mesh renderers (2D and 3D) draw a picture in: the
// background, the mesh, then in screen space the colour bar and the title
// line. What differs between them (the mesh, the colour bar's labels, the
// default title) is passed in.
#include "render/draw/color_bar.h"
#include "render/draw/screen_overlay.h"
#include "render/gl/gl_helpers.h"
#include "render/view/picture_layout.h"

#include <glm/vec4.hpp>

#include <string>

namespace vdt::render {

// What lies over the mesh in a picture, in screen pixels: the colour bar and
// the title line, rebuilt every frame, and what draws them.
struct ScreenLayer {
  OverlayRenderer overlay;
  OverlayGeometry ui;
};

// The screen layer's last step: the title line (none when title is empty)
// added to screen.ui, all of it drawn over what is there (no depth test)
// with coverage blending.
void drawScreenLayer(ScreenLayer& screen, const ColorMapTexture& map, const std::string& title,
                     const UiMetrics& m, const glm::vec4& textColor, int width, int height);

// Draws a width x height picture into the current framebuffer (nothing when
// a side is not positive) in the order both mesh renderers share: the
// background (when style.clear), the mesh (when hasMesh; the renderer's
// drawMesh sets the depth and blending state it needs), then over it the
// colour bar (when style.showLegend) and the title line at the top-left
// margin (when style.showTitle: style.title, or the renderer's default title
// when that is empty and there is a mesh). Leaves no program in use. The
// Renderer has
//   ScreenLayer screen; ColorMapTexture colorMap;
//   void drawMesh(const View&, const Style&, int width, int height);
//   void buildLegend(OverlayGeometry& ui, const Style&, int width, int height) const;
//   std::string defaultTitle() const;
template <class Renderer, class View, class Style>
void drawPicture(Renderer& r, const View& view, const Style& style, bool hasMesh, const UiMetrics& m,
                 int width, int height) {
  if (width <= 0 || height <= 0)
    return;
  glViewport(0, 0, width, height);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  if (style.clear)
    clearPicture(style.background);
  if (hasMesh)
    r.drawMesh(view, style, width, height);
  r.screen.ui.clear();
  if (style.showLegend)
    r.buildLegend(r.screen.ui, style, width, height);
  std::string title;
  if (style.showTitle)
    title = !style.title.empty() ? style.title : hasMesh ? r.defaultTitle() : std::string();
  drawScreenLayer(r.screen, r.colorMap, title, m, style.textColor, width, height);
}

} // namespace vdt::render
