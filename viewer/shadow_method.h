// The one interface every GPU shadow method implements (ARCHITECTURE.md, after RenderPark's
// plug-ins): given the frame's depth buffer, fill the light-intensity buffer with each
// pixel's visible fraction of one light.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/frame_targets.h"
#include "viewer/scene_gpu.h"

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

/// A GPU shadow method.
class ShadowMethod {
 public:
  virtual ~ShadowMethod() = default;
  /// The `--method` name.
  virtual std::string name() const = 0;
  /// Writes the visible fraction (0..1) of light `light` (an index into the scene's asset)
  /// into the intensity buffer of `frame`, whose depth and positions hold the scene as seen
  /// through `view_projection`, drawing shadow volumes only for the meshes in `casters`
  /// (the culling's survivors).
  virtual void render_light(const GpuScene& scene, std::uint32_t light,
                            const std::vector<std::uint32_t>& casters,
                            const glm::mat4& view_projection, FrameTargets& frame,
                            MethodCounters& counters) = 0;
};

struct CoverageMode;

/// The method called `name` ("hard", "wedge-batched"); methods that evaluate coverage use
/// `coverage`, and wedge-loop and wedge-batched clip to the receiver's horizon when
/// `horizon` is set (viewer/methods/horizon_clip.h). Throws UsageError for another name.
std::unique_ptr<ShadowMethod> make_shadow_method(const std::string& name,
                                                 const CoverageMode& coverage, bool horizon);

}  // namespace wedge::viewer
