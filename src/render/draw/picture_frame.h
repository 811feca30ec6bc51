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

// Draws a width x height picture (width, height > 0) into the current
// framebuffer in the order both mesh renderers share: the background (when
// style.clear), the mesh (drawMesh(), which sets the depth and blending
// state it needs; when hasMesh), then over it the colour bar
// (buildLegend(ui), when style.showLegend) and the title line at the
// top-left margin (when style.showTitle: style.title, or defaultTitle() when
// that is empty and there is a mesh). Leaves no program in use.
template <class Style, class DrawMesh, class BuildLegend, class DefaultTitle>
void drawPicture(const Style& style, bool hasMesh, const UiMetrics& m, ScreenLayer& screen,
                 const ColorMapTexture& map, int width, int height, const DrawMesh& drawMesh,
                 const BuildLegend& buildLegend, const DefaultTitle& defaultTitle) {
  glViewport(0, 0, width, height);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  if (style.clear)
    clearPicture(style.background);
  if (hasMesh)
    drawMesh();
  screen.ui.clear();
  if (style.showLegend)
    buildLegend(screen.ui);
  std::string title;
  if (style.showTitle)
    title = !style.title.empty() ? style.title : hasMesh ? defaultTitle() : std::string();
  drawScreenLayer(screen, map, title, m, style.textColor, width, height);
}

} // namespace vdt::render
