#include "render/draw/picture3.h"

#include "render/gl/framebuffer.h"
#include "render/gl/gl_loader.h"
#include "render/gl/gl_objects.h"
#include "render/gl/offscreen_context.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace vdt::render {
namespace {

// A multisampled colour + depth target, resolved into a plain Framebuffer
// for reading. OSMesa's own buffer has one sample per pixel.
class MultisampleTarget {
public:
  MultisampleTarget(int width, int height, int samples) : width_(width), height_(height) {
    glBindRenderbuffer(GL_RENDERBUFFER, color_.id());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("multisampled framebuffer is incomplete");
    checkGl("MultisampleTarget");
  }
  void bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, width_, height_);
  }
  void resolveInto(const Framebuffer& target) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    target.bind();
  }

private:
  int width_, height_;
  GlFramebuffer fbo_;
  GlRenderbuffer color_;
  GlRenderbuffer depth_;
};

// The box of what the slice and the filter leave: the figure frames that
// (the whole mesh when nothing is left, so the picture is not empty of
// framing).
Box3 visibleBounds(const TetMesh& mesh, std::span<const double> values, const TetGeometryOptions& options,
                   const Box3& all) {
  const std::vector<std::uint8_t> visible = visibleTets(mesh, values, options, all);
  Box3 box;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (visible[t])
      for (std::uint32_t v : mesh.tets[t])
        box.add(mesh.points[v]);
  return box.empty() ? all : box;
}

} // namespace

Image renderPicture3(const TetMesh& mesh, std::span<const double> perTetValue,
                     const std::string& quantityName, const Picture3Options& options) {
  const int w = options.width, h = options.height;
  // A small default buffer: the picture is drawn into framebuffers of its
  // own size, which may exceed what OSMesa's buffer allows.
  OffscreenContext context(16, 16);
  Image image;
  { // GL objects go before the context
    Style3 style = options.style;
    if (!quantityName.empty())
      style.quantityName = quantityName;
    MeshRenderer3 renderer;
    renderer.setMesh(mesh, perTetValue);
    View3 view = fitView3(visibleBounds(mesh, perTetValue, style.geometry, renderer.bounds()), style, w, h,
                          options.yawDeg, options.pitchDeg);
    view.zoom(options.zoom);

    Framebuffer resolved(w, h);
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    const int samples = std::clamp(options.samples, 1, std::max(1, static_cast<int>(maxSamples)));
    if (samples > 1) {
      MultisampleTarget target(w, h, samples);
      target.bind();
      renderer.draw(view, style, w, h);
      target.resolveInto(resolved);
    } else {
      resolved.bind();
      renderer.draw(view, style, w, h);
    }
    glFinish();
    image = readPixels(w, h);
    Framebuffer::bindDefault();
    checkGl("renderPicture3");
  }
  return image;
}

void writePicture3(const TetMesh& mesh, std::span<const double> perTetValue, const std::string& quantityName,
                   const Picture3Options& options, const std::string& pngPath) {
  writePng(renderPicture3(mesh, perTetValue, quantityName, options), pngPath);
}

} // namespace vdt::render
