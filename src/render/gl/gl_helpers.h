#pragma once
// Small GL calls the renderers repeat: a colour uniform, a buffer upload,
// interleaved vertex attributes, clearing the picture. Need a current context with GL loaded.
#include <glad/gl.h>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <span>

namespace vdt::render {

inline void setColorUniform(GLint location, const glm::vec4& c) {
  glUniform4f(location, c.r, c.g, c.b, c.a);
}

// Replaces the store of the buffer bound to `target` with `data`
// (GL_DYNAMIC_DRAW). One smaller than 16 bytes gets a 16-byte store (the
// rest undefined): some drivers reject a buffer texture over a buffer
// without storage.
template <class T> void uploadDynamic(GLenum target, std::span<const T> data) {
  // The store is at least 16 bytes, but only the data's own bytes are read:
  // glBufferData copies the whole size it is given from the pointer (ASan
  // caught a read past a two-triangle value array).
  const std::size_t bytes = data.size_bytes();
  if (bytes >= 16) {
    glBufferData(target, static_cast<GLsizeiptr>(bytes), data.data(), GL_DYNAMIC_DRAW);
    return;
  }
  glBufferData(target, 16, nullptr, GL_DYNAMIC_DRAW);
  if (bytes > 0)
    glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data.data());
}

// One attribute of interleaved vertices: `components` values of `type` at
// `offset` bytes into each vertex (normalized: integers read as [0, 1]).
struct VertexAttribute {
  GLint components;
  GLenum type;
  GLboolean normalized;
  std::size_t offset;
};

// Makes vao read vbo's interleaved vertices of `stride` bytes, attribute i
// (shader location i) being attributes[i]. Leaves vbo bound to
// GL_ARRAY_BUFFER and no vertex array bound.
inline void setVertexLayout(GLuint vao, GLuint vbo, GLsizei stride,
                            std::initializer_list<VertexAttribute> attributes) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  GLuint index = 0;
  for (const VertexAttribute& a : attributes) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, a.components, a.type, a.normalized, stride,
                          reinterpret_cast<const void*>(a.offset));
    ++index;
  }
  glBindVertexArray(0);
}

// Clears colour and depth (depth writes on, so the depth clear happens).
inline void clearPicture(const glm::vec4& background) {
  glClearColor(background.r, background.g, background.b, background.a);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

} // namespace vdt::render
