#include "viewer/gl/program.h"

#include <regex>
#include <string_view>
#include <vector>

#include "core/errors.h"

namespace wedge::viewer {

namespace {

struct Stage {
  GLenum type;
  const char* name;
};

// The stage a file holds, from its name (NAME.STAGE.glsl, as embed_shaders.py requires).
Stage stage_of(std::string_view file) {
  if (file.ends_with(".vert.glsl")) return {GL_VERTEX_SHADER, "vertex"};
  if (file.ends_with(".frag.glsl")) return {GL_FRAGMENT_SHADER, "fragment"};
  if (file.ends_with(".geom.glsl")) return {GL_GEOMETRY_SHADER, "geometry"};
  if (file.ends_with(".comp.glsl")) return {GL_COMPUTE_SHADER, "compute"};
  throw GraphicsError(std::string(file) + ": not a stage file (NAME.STAGE.glsl)");
}

// Compilers report "N:LINE(COLUMN): ..." (Mesa) or "ERROR: N:LINE: ..." (glslang, NVIDIA
// writes "N(LINE)"), N the #line source-string number; embed_shaders.py numbers files, so
// N names one.
std::string name_files(const std::string& log, const shaders::StageSource& source) {
  static const std::regex number(R"((^|\n|ERROR: |WARNING: )(\d+)([:(])(\d+))");
  std::string named;
  auto last = log.cbegin();
  for (std::sregex_iterator match(log.begin(), log.end(), number), end; match != end; ++match) {
    named.append(last, (*match)[2].first);
    const size_t file = std::stoul((*match)[2].str());
    named.append(file < source.files.size() ? std::string(source.files[file]) : (*match)[2].str());
    named.push_back(':');
    named.append((*match)[4].first, (*match)[4].second);
    last = (*match)[0].second;
  }
  named.append(last, log.cend());
  return named;
}

GLuint compile(const shaders::StageSource& source, const std::string& name,
               const std::string& defines) {
  const Stage stage = stage_of(source.file);
  const GLuint shader = glCreateShader(stage.type);
  // The #version line first, the defines, then the rest, whose #line directives keep the
  // compiler's line numbers those of the files.
  const size_t first_line = source.source.find('\n') + 1;
  const char* texts[3] = {source.source.data(), defines.data(), source.source.data() + first_line};
  const GLint lengths[3] = {GLint(first_line), GLint(defines.size()),
                            GLint(source.source.size() - first_line)};
  glShaderSource(shader, 3, texts, lengths);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw GraphicsError(name + " " + stage.name + " shader (" + std::string(source.file) +
                        "): " + name_files(log, source));
  }
  return shader;
}

}  // namespace

Program::Program(const std::string& name,
                 const std::vector<std::reference_wrapper<const shaders::StageSource>>& stages,
                 const std::string& defines) {
  std::vector<GLuint> shaders;
  try {
    for (const shaders::StageSource& stage : stages)
      shaders.push_back(compile(stage, name, defines));
  } catch (...) {
    for (GLuint shader : shaders) glDeleteShader(shader);
    throw;
  }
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
