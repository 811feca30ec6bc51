#include "render/gl/shader_program.h"

#include "render/gl/shader_sources.h"

#include <stdexcept>
#include <vector>

namespace vdt::render {
namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

GLuint compile(GLenum stage, const std::string& name) {
  const std::string_view source = shaderSource(name);
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = shaderLog(shader);
    glDeleteShader(shader);
    throw std::runtime_error("cannot compile shader " + name + ":\n" + log);
  }
  return shader;
}

} // namespace

ShaderProgram::ShaderProgram(const std::string& vertexName, const std::string& fragmentName) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertexName);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragmentName);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glBindFragDataLocation(id_, 0, "fragColor");
  glLinkProgram(id_);
  glDetachShader(id_, vs);
  glDetachShader(id_, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = programLog(id_);
    glDeleteProgram(id_);
    throw std::runtime_error("cannot link " + vertexName + " + " + fragmentName + ":\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_)
    glDeleteProgram(id_);
}

} // namespace vdt::render
