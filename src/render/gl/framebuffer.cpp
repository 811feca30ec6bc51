#include "render/gl/framebuffer.h"

#include "render/gl/gl_loader.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace vdt::render {

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0)
    throw std::runtime_error("framebuffer: size " + size + " is not positive");
  GLint maxRenderbuffer = 0;
  GLint maxViewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int limitW = std::min(maxRenderbuffer, maxViewport[0]);
  const int limitH = std::min(maxRenderbuffer, maxViewport[1]);
  if (width > limitW || height > limitH)
    throw std::runtime_error("framebuffer: size " + size + " exceeds the GL limit " + std::to_string(limitW) +
                             "x" + std::to_string(limitH));

  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindRenderbuffer(GL_RENDERBUFFER, color_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("framebuffer: " + size + " is incomplete (status 0x" + [status] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%04x", status);
      return std::string(hex);
    }() + ")");
  checkGl("Framebuffer");
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::bindDefault() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

} // namespace vdt::render
