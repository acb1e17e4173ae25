// `wedge-thesis`: the original penumbra-wedge algorithm, kept as the baseline (thesis 4.1,
// 4.2.2, 4.3.3; AAM03, docs/references.md): the hard-shadow count of the stencil volumes, then
// every wedge through the split-half passes, four draws per wedge.
#include <memory>

#include "core/errors.h"
#include "viewer/methods/factories.h"
#include "viewer/passes/split_wedge_passes.h"
#include "viewer/passes/stencil_volumes.h"

namespace wedge::viewer {

namespace {

class WedgeThesis : public ShadowMethod {
 public:
  void prepare(const GpuScene& scene) override {
    // The thesis's split-half passes project per edge onto a lightPlane through a sphere's
    // basePoint (thesis 4.2.1); there is no planar light in it to take.
    for (const AssetLight& light : scene.asset->lights) {
      if (light.shape == AssetLightShape::rect)
        throw UsageError("wedge-thesis: light '" + light.name +
                         "' is a rectangle, and the thesis has no planar lights; use "
                         "wedge-batched or wedge-loop");
    }
    wedges_.prepare(scene);
    halves_.prepare(scene, wedges_);
  }

  void render_light(const GpuScene& scene, std::uint32_t light_index,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    const AssetLight& light = scene.asset->lights[light_index];
    // The hard-shadow count goes into colour; the stencil stays clear for the half-wedges.
    volumes_.sum_hard_shadows(scene, light, casters, view_projection, frame, counters);
    const std::vector<size_t> kept =
        wedges_.wedges_of_loops(light_index, wedges_.kept_loops(light_index, casters));
    counters.wedges += kept.size();
    halves_.draw(scene, light_index, kept, wedges_, view_projection, frame.position_texture(),
                 counters);
    StencilVolumes::end_coverage();
  }

 private:
  StencilVolumes volumes_;
  PreparedWedges wedges_;
  SplitWedgePasses halves_;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_wedge_thesis(const MethodSettings&) {
  return std::make_unique<WedgeThesis>();
}

}  // namespace wedge::viewer
