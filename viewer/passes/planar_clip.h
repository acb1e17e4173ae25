// A planar light's limits on the light-intensity buffer (docs/scenes.md section 9), for
// every GPU method: zero on the unlit side of the light's plane, and for a uniform
// rectangle at most its share above the surface's tangent plane. Shadow volumes and
// wedges occlude by silhouettes alone, so neither knows that a rectangle lights one side.
#pragma once

#include <glm/glm.hpp>

#include "viewer/frame/frame_targets.h"
#include "viewer/gl/program.h"
#include "viewer/methods/shadow_method.h"

namespace wedge::viewer {

/// Sets light_plane.glsl's uniforms (light_u, light_v, light_half_size) for rectangle
/// `light` in `program`, which is in use.
void set_light_plane_uniforms(const Program& program, const AssetLight& light);

/// The full-screen pass of viewer/shaders/planar_clip.frag.glsl, in a variant for uniform
/// and one for textured rectangles.
class PlanarClip {
 public:
  PlanarClip();
  ~PlanarClip();
  PlanarClip(const PlanarClip&) = delete;
  PlanarClip& operator=(const PlanarClip&) = delete;

  /// Min-blends the limits of `light` (shape `rect`) into `frame`'s intensity buffer; the
  /// eye is the one `view_projection` looks from. One draw call.
  void apply(const AssetLight& light, const glm::mat4& view_projection, FrameTargets& frame,
             MethodCounters& counters) const;

 private:
  Program uniform_light_, textured_light_;
  GLuint vertex_array_ = 0;
};

}  // namespace wedge::viewer
