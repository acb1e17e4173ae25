// The z-fail stencil shadow volumes that `hard` and the wedge methods share (thesis 3.2
// and 3.3; Everitt and Kilgard 2002): two-sided stencil, the 6.5 vertex-shader extrusion
// of the degenerate-quad mesh, depth clamping against the infinite far plane.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "viewer/frame/frame_targets.h"
#include "viewer/gl/program.h"
#include "viewer/methods/shadow_method.h"
#include "viewer/scene/scene_gpu.h"

namespace wedge::viewer {

/// The stencil passes of shadow-volume rendering.
class StencilVolumes {
 public:
  StencilVolumes();
  ~StencilVolumes();
  StencilVolumes(const StencilVolumes&) = delete;
  StencilVolumes& operator=(const StencilVolumes&) = delete;

  /// Leaves in the stencil buffer, per pixel, the number of `casters`' volumes of `light`
  /// that hold the pixel's surface point (z-fail: back faces behind it +1, front faces -1).
  /// Colour writes are off afterwards; the caller's next pass turns them back on.
  void count_into_stencil(const GpuScene& scene, const AssetLight& light,
                          const std::vector<std::uint32_t>& casters,
                          const glm::mat4& view_projection, MethodCounters& counters);
  /// Writes into colour, where the stencil count is 0, 1 for a pixel whose surface faces
  /// `light`'s centre from the side the eye sees (a lit pixel) and 0 for one turned from
  /// it (lit_facing.frag.glsl says why); `frame` gives the pixels' points and normals.
  void write_where_unshadowed(const AssetLight& light, const glm::mat4& view_projection,
                              FrameTargets& frame, MethodCounters& counters);
  /// The start of a wedge method's light: the intensity buffer set to 1 and blending set
  /// to subtract, so every coverage term drawn after is taken off it (it ends as 1 - C);
  /// the stencil cleared.
  static void begin_coverage(FrameTargets& frame);
  /// begin_coverage(), then [O inside P] summed over loops taken off the intensity
  /// buffer: the z-fail count of `casters`' volumes, in float with additive blending (no
  /// stencil, so no 8-bit wrap and no per-layer passes: modern GL lifts thesis 4.3.2's
  /// limits; the stencil is left clear). One draw call, none for no casters; blending
  /// stays on for the wedges that follow.
  void sum_hard_shadows(const GpuScene& scene, const AssetLight& light,
                        const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                        FrameTargets& frame, MethodCounters& counters);
  /// Blends each pixel's z-fail count of `casters`' volumes (back faces behind the surface
  /// +1, front faces -1) into the current colour target's first channel, with the blend
  /// state the caller set; one draw call, none for no casters.
  /// With `program` (shadow_volume.vert.glsl and the caller's fragment stage), the
  /// fragments of that count run the caller's stage instead. The volumes are cast from
  /// the light's centre moved by `reference_offset` (wedge-fused's reference point).
  void add_volume_counts(const GpuScene& scene, const AssetLight& light,
                         const std::vector<std::uint32_t>& casters,
                         const glm::mat4& view_projection, MethodCounters& counters,
                         const Program* program = nullptr,
                         const glm::dvec3& reference_offset = glm::dvec3(0.0));
  /// The end of a wedge method's light: blending off. The intensity buffer holds 1 - C
  /// unclamped; its readers saturate it to the visible fraction 1 - clamp(C, 0, 1), as a
  /// lighting shader would, which saves a full-screen resolve pass per light.
  static void end_coverage();
  /// GL state for counting a closed volume's faces behind the depth buffer (z-fail:
  /// back faces +1, front faces -1), colour and depth writes off, depth clamped.
  static void begin_zfail_counting();
  /// One full-screen triangle drawn with `program` (whose vertex stage is
  /// full_screen.vert.glsl), depth test off, stencil kept; blending as the caller set it.
  void full_screen(const Program& program, MethodCounters& counters) const;

 private:
  /// How many steps of float depth the shadow proxies' volumes are drawn farther
  /// (stencil_volumes.cpp says why).
  static constexpr float kTieUnits = 4;
  // Draws `casters`' volumes with the state the caller set: one draw for the casters that
  // are their own shadow meshes, one for those with a shadow proxy, kTieUnits steps of
  // depth farther, so that a proxy face through the surface counts as behind it.
  static void draw_volumes(const GpuScene& scene, const std::vector<std::uint32_t>& casters,
                           MethodCounters& counters);
  // Sets `program` (the volume vertex stage) in use with `light`'s uniforms, the volumes
  // cast from its centre moved by `offset`.
  static void use_volumes(const Program& program, const GpuScene& scene, const AssetLight& light,
                          const glm::mat4& view_projection,
                          const glm::dvec3& offset = glm::dvec3(0.0));

  Program volume_, counted_, lit_facing_;
  GLuint empty_vertex_array_ = 0;
};

}  // namespace wedge::viewer
