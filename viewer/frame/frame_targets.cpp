#include "viewer/frame/frame_targets.h"

#include <algorithm>
#include <array>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <stdexcept>

#include "core/errors.h"
#include "viewer/gl/program.h"

namespace wedge::viewer {

namespace {

GLuint make_texture(GLenum format, int width, int height) {
  GLuint texture = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, format, width, height);
  return texture;
}

}  // namespace

FrameTargets::FrameTargets(int width, int height)
    : width_(width),
      height_(height),
      geometry_("geometry", {shaders::geometry_vert, shaders::geometry_frag}) {
  position_ = make_texture(GL_RGBA32F, width, height);
  normal_ = make_texture(GL_RGBA32F, width, height);
  intensity_ = make_texture(GL_R32F, width, height);
  glCreateRenderbuffers(1, &depth_stencil_);
  glNamedRenderbufferStorage(depth_stencil_, GL_DEPTH32F_STENCIL8, width, height);
  glCreateFramebuffers(1, &framebuffer_);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, position_, 0);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT1, normal_, 0);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT2, intensity_, 0);
  glNamedFramebufferRenderbuffer(framebuffer_, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                 depth_stencil_);
  if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GraphicsError("GL: the frame's framebuffer is incomplete");
}

FrameTargets::~FrameTargets() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &depth_stencil_);
  const GLuint textures[] = {position_, normal_, intensity_, loop_buffer_};
  glDeleteTextures(4, textures);
}

void FrameTargets::geometry_pass(const GpuScene& scene, const glm::mat4& view_projection) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
  const GLenum targets[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glNamedFramebufferDrawBuffers(framebuffer_, 2, targets);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float background[] = {nan, nan, nan, nan};
  const float zero[] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 0, background);
  glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 1, zero);
  // Reversed depth (viewer/camera.h): 0 is infinitely far, nearer is greater.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glClearNamedFramebufferfi(framebuffer_, GL_DEPTH_STENCIL, 0, 0.0f, 0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  geometry_.use();
  glUniformMatrix4fv(geometry_.uniform("view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  scene.geometry.draw();
}

void FrameTargets::target_intensity() {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const GLenum target = GL_COLOR_ATTACHMENT2;
  glNamedFramebufferDrawBuffers(framebuffer_, 1, &target);
}

void FrameTargets::target_loop_buffer() {
  if (loop_buffer_ == 0) {
    loop_buffer_ = make_texture(GL_RGBA32F, width_, height_);
    glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT3, loop_buffer_, 0);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const GLenum target = GL_COLOR_ATTACHMENT3;
  glNamedFramebufferDrawBuffers(framebuffer_, 1, &target);
}

void FrameTargets::begin_intensity(float clear_value) {
  target_intensity();
  const float value[] = {clear_value, 0, 0, 0};
  glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 0, value);
  glClearNamedFramebufferiv(framebuffer_, GL_STENCIL, 0, std::array<GLint, 1>{0}.data());
}

std::vector<float> FrameTargets::read_intensity() const {
  std::vector<float> visible = read(intensity_, 1);
  for (float& v : visible) v = std::clamp(v, 0.0f, 1.0f);
  return visible;
}

void FrameTargets::write_intensity(const std::vector<float>& visible) {
  const auto row = size_t(width_);
  std::vector<float> bottom_up(visible.size());
  for (int y = 0; y < height_; ++y)
    std::copy_n(visible.begin() + std::ptrdiff_t(size_t(height_ - 1 - y) * row), row,
                bottom_up.begin() + std::ptrdiff_t(size_t(y) * row));
  glTextureSubImage2D(intensity_, 0, 0, 0, width_, height_, GL_RED, GL_FLOAT, bottom_up.data());
}

std::vector<float> FrameTargets::read(GLuint texture, int components) const {
  const size_t row = size_t(width_) * size_t(components);
  std::vector<float> bottom_up(row * size_t(height_));
  glGetTextureImage(texture, 0, components == 4 ? GL_RGBA : GL_RED, GL_FLOAT,
                    GLsizei(bottom_up.size() * sizeof(float)), bottom_up.data());
  std::vector<float> top_down(bottom_up.size());
  for (int y = 0; y < height_; ++y)
    std::copy_n(bottom_up.begin() + std::ptrdiff_t(size_t(height_ - 1 - y) * row), row,
                top_down.begin() + std::ptrdiff_t(size_t(y) * row));
  return top_down;
}

}  // namespace wedge::viewer
