#include "render/gl/gl_loader.h"

#include <stdexcept>

namespace vdt::render {
namespace {

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "?";
}

const char* errorName(GLenum e) {
  switch (e) {
  case GL_INVALID_ENUM:
    return "GL_INVALID_ENUM";
  case GL_INVALID_VALUE:
    return "GL_INVALID_VALUE";
  case GL_INVALID_OPERATION:
    return "GL_INVALID_OPERATION";
  case GL_INVALID_FRAMEBUFFER_OPERATION:
    return "GL_INVALID_FRAMEBUFFER_OPERATION";
  case GL_OUT_OF_MEMORY:
    return "GL_OUT_OF_MEMORY";
  default:
    return "unknown GL error";
  }
}

} // namespace

void loadGl(GLADloadfunc getProcAddress) {
  if (!getProcAddress)
    throw std::runtime_error("OpenGL: no function loader given");
  const int version = gladLoadGL(getProcAddress);
  if (version == 0)
    throw std::runtime_error("OpenGL: cannot load the entry points (is a context current?)");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw std::runtime_error("OpenGL 3.3 core is needed, the context offers " + glString(GL_VERSION));
}

std::string glDescription() {
  return glString(GL_VERSION) + ", " + glString(GL_RENDERER);
}

void checkGl(const char* what) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR)
    return;
  while (glGetError() != GL_NO_ERROR) {
  }
  throw std::runtime_error(std::string("OpenGL error in ") + what + ": " + errorName(first));
}

} // namespace vdt::render
