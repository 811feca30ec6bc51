#include "render/draw/picture2.h"

#include "render/draw/mesh_renderer2.h"
#include "render/gl/gl_loader.h"
#include "render/gl/offscreen_context.h"
#include "render/view/picture_layout.h"

#include <optional>

namespace vdt::render {
namespace {

Image render(const MeshState2& state, const Style2& style, const std::optional<View2>& view, int width,
             int height) {
  OffscreenContext context(width, height);
  Image image;
  { // the renderer's GL objects go before the context
    MeshRenderer2 renderer;
    renderer.update(state);
    renderer.draw(view ? *view : fitView2(renderer.bounds(), style, width, height), style, width, height);
    glFinish();
    image = readPixels(width, height);
  }
  return image;
}

} // namespace

Image renderPicture2(const MeshState2& state, const Style2& style, int width, int height) {
  return render(state, style, std::nullopt, width, height);
}

Image renderPicture2(const MeshState2& state, const Style2& style, const View2& view, int width, int height) {
  return render(state, style, view, width, height);
}

void writePicture2(const MeshState2& state, const Style2& style, int width, int height,
                   const std::string& path) {
  writePng(renderPicture2(state, style, width, height), path);
}

} // namespace vdt::render
