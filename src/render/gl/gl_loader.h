#pragma once
// Loading the OpenGL 3.3 core entry points through glad. glad keeps one global
// table of function pointers per process: load again after making a context
// of another provider current (a GLFW window after an OSMesa context, or back).
#include <glad/gl.h>

#include <string>

namespace vdt::render {

// Loads GL with the provider's lookup function, e.g.
// loadGl(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) with the
// window's context current. Throws std::runtime_error when loading fails or
// the context is older than 3.3.
void loadGl(GLADloadfunc getProcAddress);

// "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" of the
// current context.
std::string glDescription();

// Throws std::runtime_error naming `what` and the GL error when glGetError
// reports one; clears all pending errors.
void checkGl(const char* what);

} // namespace vdt::render
