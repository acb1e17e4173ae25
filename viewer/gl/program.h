// GLSL programs and buffers with RAII, and compile errors that name the shader.
#pragma once

#include <epoxy/gl.h>

#include <functional>
#include <string>
#include <vector>

#include "viewer_shaders.h"

namespace wedge::viewer {

/// A linked GLSL program from embedded stage files (viewer/shaders/, embedded at build
/// time). Throws GraphicsError with the info log on failure, its line numbers turned into
/// the names and lines of the .glsl files.
class Program {
 public:
  /// Compiles and links `stages`, each a stage file whose name says its stage
  /// (NAME.vert.glsl, .frag.glsl, .geom.glsl or .comp.glsl); `name` appears in errors.
  /// `defines` (lines such as "#define X 1\n") go after each stage's #version line.
  Program(const std::string& name,
          const std::vector<std::reference_wrapper<const shaders::StageSource>>& stages,
          const std::string& defines = {});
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
