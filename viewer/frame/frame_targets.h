// The off-screen frame: world position and normal of the surface in each pixel (the
// geometry pass), a depth-stencil buffer the shadow methods test against, and one 32-bit
// float light-intensity buffer that a method fills per light.
#pragma once

#include <epoxy/gl.h>

#include <glm/glm.hpp>
#include <vector>

#include "viewer/gl/program.h"
#include "viewer/scene/scene_gpu.h"

namespace wedge::viewer {

/// The framebuffer and its attachments for a `width` x `height` frame.
class FrameTargets {
 public:
  FrameTargets(int width, int height);
  ~FrameTargets();
  FrameTargets(const FrameTargets&) = delete;
  FrameTargets& operator=(const FrameTargets&) = delete;

  /// Draws `scene.geometry` into position, normal and depth (background: NaN position).
  void geometry_pass(const GpuScene& scene, const glm::mat4& view_projection);
  /// Binds the framebuffer with only the light-intensity buffer as colour target, cleared
  /// to `clear_value`, and the stencil cleared to 0; depth is kept.
  void begin_intensity(float clear_value);
  /// Thesis 4.4's LoopBuffer (RGBA32F, made on first use) as the only colour target.
  void target_loop_buffer();
  /// The light-intensity buffer as the only colour target, its contents kept.
  void target_intensity();
  /// The LoopBuffer texture (0 before target_loop_buffer()).
  GLuint loop_buffer_texture() const { return loop_buffer_; }
  /// Reads an attachment back as floats, `components` per pixel, top row first.
  std::vector<float> read_positions() const { return read(position_, 4); }
  std::vector<float> read_normals() const { return read(normal_, 4); }
  /// The light-intensity buffer, saturated to [0, 1] (wedge methods leave 1 - C in it).
  std::vector<float> read_intensity() const;
  /// Replaces the light-intensity buffer with `visible`, one value per pixel, top row
  /// first (as the read functions return them): how a CPU method hands in its result.
  void write_intensity(const std::vector<float>& visible);
  /// The frame's size in pixels.
  int width() const { return width_; }
  int height() const { return height_; }
  /// The position texture (RGBA32F, NaN for the background), for shaders.
  GLuint position_texture() const { return position_; }
  /// The light-intensity texture (R32F), for a method's own framebuffer or image writes.
  GLuint intensity_texture() const { return intensity_; }
  /// The framebuffer object itself.
  GLuint framebuffer() const { return framebuffer_; }
  /// The normal texture (RGBA32F, the surface's flat normal), for shaders.
  GLuint normal_texture() const { return normal_; }
  /// The depth-stencil renderbuffer, for a method's own framebuffer over the same depth.
  GLuint depth_stencil() const { return depth_stencil_; }

 private:
  std::vector<float> read(GLuint texture, int components) const;

  int width_, height_;
  Program geometry_;
  GLuint framebuffer_ = 0, position_ = 0, normal_ = 0, intensity_ = 0, depth_stencil_ = 0;
  GLuint loop_buffer_ = 0;
};

}  // namespace wedge::viewer
