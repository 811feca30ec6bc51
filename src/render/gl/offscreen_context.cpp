#include "render/gl/offscreen_context.h"

#include "render/gl/gl_loader.h"

// glad's header must come before any other GL header (STACK.md).
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace vdt::render {
namespace {

GLADapiproc osmesaProc(const char* name) {
  return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name));
}

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

} // namespace

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  int width = 0;
  int height = 0;
  std::vector<unsigned char> buffer; // the default framebuffer's colour, RGBA8
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("offscreen context: size " + sizeText(width, height) + " is not positive");
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl_->context)
    throw std::runtime_error("offscreen context: OSMesa cannot create an OpenGL 3.3 core context "
                             "(RGBA, 24-bit depth); is Mesa's libOSMesa installed?");
  impl_->width = width;
  impl_->height = height;
  try {
    GLint maxWidth = 0, maxHeight = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxWidth);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxHeight);
    if ((maxWidth > 0 && width > maxWidth) || (maxHeight > 0 && height > maxHeight))
      throw std::runtime_error("offscreen context: size " + sizeText(width, height) +
                               " exceeds OSMesa's limit " + sizeText(maxWidth, maxHeight));
    impl_->buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(impl_->context);
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  if (OSMesaGetCurrentContext() == impl_->context)
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height))
    throw std::runtime_error("offscreen context: OSMesa cannot make the " +
                             sizeText(impl_->width, impl_->height) + " context current");
  loadGl(osmesaProc);
}

int OffscreenContext::width() const {
  return impl_->width;
}
int OffscreenContext::height() const {
  return impl_->height;
}

} // namespace vdt::render
