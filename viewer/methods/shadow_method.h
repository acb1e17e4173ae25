// The one interface every shadow method implements (docs/architecture.md, after RenderPark's
// plug-ins): given the frame's geometry pass, fill the light-intensity buffer with each
// pixel's visible fraction of one light. The GPU methods and the Embree reference sit
// behind it alike; viewer/methods/method_registry.h lists them.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/frame/frame_targets.h"
#include "viewer/scene/scene_gpu.h"

namespace wedge::viewer {

/// What a method did for one frame, for the report.
struct MethodCounters {
  size_t draw_calls = 0;
  size_t wedges = 0;
  size_t shadow_volume_triangles = 0;
  size_t lights_culled = 0;         ///< sphere of influence outside the view (5.4 a)
  size_t casters_out_of_range = 0;  ///< per light, outside its sphere of influence (5.4 b)
  size_t volumes_outside_view = 0;  ///< per light, shadow-volume box outside the view (5.4 c)
};

/// A shadow method.
class ShadowMethod {
 public:
  virtual ~ShadowMethod() = default;
  /// Builds what does not change from frame to frame for `scene` (wedges, their hulls and
  /// split halves, GPU buffers, a ray-tracing scene). Called once before the frames of a
  /// render; `scene` must outlive the method's use of it.
  virtual void prepare(const GpuScene& scene) = 0;
  /// Called after each frame's geometry pass, before its lights, with the camera's eye: a
  /// method that needs the frame's surface on the CPU (the reference) reads it here. Not
  /// timed as shadow work.
  virtual void begin_frame(const FrameTargets& frame, const glm::dvec3& eye) {
    (void)frame;
    (void)eye;
  }
  /// Writes the visible fraction (0..1) of light `light` (an index into the scene's asset)
  /// into the intensity buffer of `frame`, whose depth and positions hold the scene as seen
  /// through `view_projection`, drawing shadow volumes only for the meshes in `casters`
  /// (the culling's survivors).
  virtual void render_light(const GpuScene& scene, std::uint32_t light,
                            const std::vector<std::uint32_t>& casters,
                            const glm::mat4& view_projection, FrameTargets& frame,
                            MethodCounters& counters) = 0;
  /// The per-pixel standard error of the last render_light, top row first, for methods
  /// that estimate by sampling (the reference); empty for exact ones.
  virtual std::vector<float> standard_error() const { return {}; }
};

}  // namespace wedge::viewer
