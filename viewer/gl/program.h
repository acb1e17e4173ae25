// GLSL programs and buffers with RAII, and compile errors that name the shader.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace wedge::viewer {

/// A linked GLSL program. Throws std::runtime_error with the info log on failure.
class Program {
 public:
  /// Compiles `vertex`, `fragment` and, when not empty, `geometry` GLSL sources; `name`
  /// appears in errors.
  Program(const std::string& name, const std::string& vertex, const std::string& fragment,
          const std::string& geometry = "");
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  GLuint id() const { return id_; }
  /// glUseProgram.
  void use() const { glUseProgram(id_); }
  /// The location of uniform `name` (-1 when the compiler removed it).
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

/// A GL buffer object holding `data` (immutable storage, glNamedBufferStorage).
class Buffer {
 public:
  Buffer() = default;
  Buffer(const void* data, size_t bytes);
  template <typename T>
  explicit Buffer(const std::vector<T>& values)
      : Buffer(values.data(), values.size() * sizeof(T)) {}
  ~Buffer();
  Buffer(Buffer&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace wedge::viewer
