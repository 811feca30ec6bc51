#pragma once
// A linked GLSL program built from two embedded shaders (shaders/NAME).
#include <glad/gl.h>

#include <string>

namespace vdt::render {

class ShaderProgram {
public:
  // Compiles and links shaders/vertexName and shaders/fragmentName; throws
  // std::runtime_error with the compiler's log on failure.
  ShaderProgram(const std::string& vertexName, const std::string& fragmentName);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  // -1 for a uniform the linker removed (GL then ignores the set).
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

private:
  GLuint id_ = 0;
};

} // namespace vdt::render
