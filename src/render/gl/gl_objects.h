#pragma once
// Move-only owners of GL object names, so that every buffer, vertex array and
// texture is deleted exactly once (while its context is current: destroy
// them before the context).
#include <glad/gl.h>

#include <utility>

namespace vdt::render {

template <void (*Create)(GLuint*), void (*Destroy)(const GLuint*)> class GlName {
public:
  GlName() { Create(&id_); }
  ~GlName() {
    if (id_)
      Destroy(&id_);
  }
  GlName(GlName&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlName& operator=(GlName&& o) noexcept {
    if (this != &o) {
      if (id_)
        Destroy(&id_);
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GLuint id() const { return id_; }

private:
  GLuint id_ = 0;
};

namespace detail {
// glad's entry points are pointers loaded at run time, so wrap them in plain
// functions usable as template arguments.
inline void genBuffer(GLuint* id) {
  glGenBuffers(1, id);
}
inline void deleteBuffer(const GLuint* id) {
  glDeleteBuffers(1, id);
}
inline void genVertexArray(GLuint* id) {
  glGenVertexArrays(1, id);
}
inline void deleteVertexArray(const GLuint* id) {
  glDeleteVertexArrays(1, id);
}
inline void genTexture(GLuint* id) {
  glGenTextures(1, id);
}
inline void deleteTexture(const GLuint* id) {
  glDeleteTextures(1, id);
}
inline void genFramebuffer(GLuint* id) {
  glGenFramebuffers(1, id);
}
inline void deleteFramebuffer(const GLuint* id) {
  glDeleteFramebuffers(1, id);
}
inline void genRenderbuffer(GLuint* id) {
  glGenRenderbuffers(1, id);
}
inline void deleteRenderbuffer(const GLuint* id) {
  glDeleteRenderbuffers(1, id);
}
} // namespace detail

using GlBuffer = GlName<detail::genBuffer, detail::deleteBuffer>;
using GlVertexArray = GlName<detail::genVertexArray, detail::deleteVertexArray>;
using GlTexture = GlName<detail::genTexture, detail::deleteTexture>;
using GlFramebuffer = GlName<detail::genFramebuffer, detail::deleteFramebuffer>;
using GlRenderbuffer = GlName<detail::genRenderbuffer, detail::deleteRenderbuffer>;

} // namespace vdt::render
