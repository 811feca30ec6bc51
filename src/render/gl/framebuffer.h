#pragma once
// An offscreen render target of any size (colour RGBA8 + 24-bit depth
// renderbuffers): screenshots larger than the window, and pictures under
// OSMesa of a size other than the context's buffer.
#include "render/gl/gl_objects.h"

namespace vdt::render {

class Framebuffer {
public:
  // Needs a current context with GL loaded. Throws std::runtime_error when the
  // size is not positive, exceeds GL_MAX_RENDERBUFFER_SIZE / the viewport
  // limit, or the framebuffer is incomplete.
  Framebuffer(int width, int height);

  // Binds it for drawing and reading and sets the viewport to its size.
  void bind() const;
  // Binds the default framebuffer (the window's, or OSMesa's buffer).
  static void bindDefault();

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint id() const { return fbo_.id(); }

private:
  int width_;
  int height_;
  GlFramebuffer fbo_;
  GlRenderbuffer color_;
  GlRenderbuffer depth_;
};

} // namespace vdt::render
