#include "viewer/gl/program.h"

#include <stdexcept>
#include <vector>

#include "formats/errors.h"

namespace wedge::viewer {

namespace {

GLuint compile(GLenum stage, const std::string& source, const std::string& name) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    const char* kind = stage == GL_VERTEX_SHADER     ? " vertex"
                       : stage == GL_GEOMETRY_SHADER ? " geometry"
                                                     : " fragment";
    throw GraphicsError(name + kind + " shader: " + log);
  }
  return shader;
}

}  // namespace

Program::Program(const std::string& name, const std::string& vertex, const std::string& fragment,
                 const std::string& geometry) {
  std::vector<GLuint> shaders = {compile(GL_VERTEX_SHADER, vertex, name),
                                 compile(GL_FRAGMENT_SHADER, fragment, name)};
  if (!geometry.empty()) shaders.push_back(compile(GL_GEOMETRY_SHADER, geometry, name));
  id_ = glCreateProgram();
  for (GLuint shader : shaders) glAttachShader(id_, shader);
  glLinkProgram(id_);
  for (GLuint shader : shaders) glDeleteShader(shader);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw GraphicsError(name + " program: " + log);
  }
}

Program::~Program() { glDeleteProgram(id_); }

Buffer::Buffer(const void* data, size_t bytes) {
  glCreateBuffers(1, &id_);
  glNamedBufferStorage(id_, static_cast<GLsizeiptr>(bytes == 0 ? 4 : bytes),
                       bytes == 0 ? nullptr : data, 0);
}

Buffer::~Buffer() {
  if (id_ != 0) glDeleteBuffers(1, &id_);
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteBuffers(1, &id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

}  // namespace wedge::viewer
