#pragma once
// GLSL sources from the top-level shaders/ directory, embedded at build time
// (see embed_shaders.cmake) so the program needs no files at run time.
#include <string_view>

namespace vdt::render {

// The source of shaders/NAME (e.g. "mesh_fill.frag"); throws
// std::runtime_error for a name that was not embedded.
std::string_view shaderSource(std::string_view name);

} // namespace vdt::render
