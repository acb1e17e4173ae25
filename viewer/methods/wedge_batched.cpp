// `wedge-batched`, beyond the thesis: soft shadows from penumbra wedges with every wedge of
// a light in one instanced draw call, coverage summed in a 32-bit float buffer with
// additive blending (modern GL lifts the 8-bit limits of thesis 4.3.2), the common-plane
// projection and the analytic disk term E of docs/coverage.md section 1 in the shader:
//   C = [O inside P] - sum_e sigma_e E_e,   visible fraction = 1 - clamp(C, 0, 1).
// [O inside P] is the z-fail count of the `hard` volumes (per loop, added; counted in the
// float buffer itself), and
// sigma_e is decided per pixel from the plane through the pixel's point and the edge:
// the same plane whose crossing flips the volume count, so the hard-shadow and the
// penumbra classifications agree (thesis 4.3.3) without splitting the wedges.
#include <memory>

#include "viewer/methods/factories.h"
#include "viewer/passes/horizon_clip.h"
#include "viewer/passes/prepared_wedges.h"
#include "viewer/passes/stencil_volumes.h"
#include "viewer/passes/wedge_shading.h"

namespace wedge::viewer {

namespace {

class WedgeBatched : public ShadowMethod {
 public:
  WedgeBatched(const CoverageMode& coverage, bool horizon)
      : horizon_(horizon ? std::make_unique<HorizonClip>() : nullptr),
        shader_("wedge-batched wedges", shaders::wedge_batched_frag, coverage) {}

  void prepare(const GpuScene& scene) override {
    wedges_.prepare(scene);
    shader_.prepare(scene);
  }

  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    const AssetLight& light = scene.asset->lights[light_index];
    // [O inside P], summed over loops, then every wedge of the light in one draw.
    volumes_.sum_hard_shadows(scene, light, casters, view_projection, frame, counters);
    // One draw when every caster survives the culling (one per run of kept loops else).
    const std::vector<WedgeRange> ranges =
        wedges_.kept_ranges(light_index, wedges_.kept_loops(light_index, casters));
    if (!ranges.empty()) {
      wedges_.bind(light_index);
      shader_.begin(scene, light_index, view_projection, frame);
      for (const WedgeRange& range : ranges) {
        counters.wedges += range.count;
        shader_.draw(range.first, range.count, counters);
      }
      shader_.end();
    }
    // The sphere's horizon; a rectangle's is the planar clip's (render.cpp).
    if (horizon_ && light.shape != AssetLightShape::rect)
      horizon_->apply(scene, light, view_projection, frame, counters);
    StencilVolumes::end_coverage();
  }

 private:
  StencilVolumes volumes_;
  std::unique_ptr<HorizonClip> horizon_;
  PreparedWedges wedges_;
  WedgeShader shader_;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_batched(const MethodSettings& settings) {
  return std::make_unique<WedgeBatched>(settings.coverage, settings.horizon);
}

}  // namespace wedge::viewer
