#pragma once
// One picture of a 2D mesh state without a window: an OSMesa context of the
// picture's size, a renderer, one draw, the pixels. For `vdt` subcommands and
// tests. Not for the GUI, which keeps one renderer and draws every frame
// (use Framebuffer + MeshRenderer2 + readPixels for its screenshots).
#include "core/tri/mesh_state2.h"
#include "render/gl/image.h"
#include "render/view/style2.h"
#include "render/view/view2.h"

#include <string>

namespace vdt::render {

// The mesh framed in the picture beside the legend (fitView).
Image renderPicture2(const MeshState2& state, const Style2& style, int width, int height);
// With a given view (e.g. the window's, View2::scaled for a larger picture).
Image renderPicture2(const MeshState2& state, const Style2& style, const View2& view, int width, int height);

// renderPicture2, then writePng. Throws std::runtime_error when no context
// can be made and vdt::InputError when the file cannot be written.
void writePicture2(const MeshState2& state, const Style2& style, int width, int height,
                   const std::string& path);

} // namespace vdt::render
