// `hard`: stencil shadow volumes (thesis 3.2 and 3.3), one pass per light: z-fail with
// two-sided stencil (StencilVolumes), then 1 where no volume holds the pixel's point and
// its surface faces the light.
#include <memory>

#include "viewer/methods/factories.h"
#include "viewer/passes/stencil_volumes.h"

namespace wedge::viewer {

namespace {

class HardShadows : public ShadowMethod {
 public:
  void prepare(const GpuScene&) override {}  // the shadow meshes are the scene's

  void render_light(const GpuScene& scene, std::uint32_t light,
                    const std::vector<std::uint32_t>& casters, const glm::mat4& view_projection,
                    FrameTargets& frame, MethodCounters& counters) override {
    frame.begin_intensity(0.0f);
    volumes_.count_into_stencil(scene, scene.asset->lights[light], casters, view_projection,
                                counters);
    volumes_.write_where_unshadowed(scene.asset->lights[light], view_projection, frame, counters);
    glDepthMask(GL_TRUE);
  }

 private:
  StencilVolumes volumes_;
};

}  // namespace

std::unique_ptr<ShadowMethod> make_hard_shadows(const MethodSettings&) {
  return std::make_unique<HardShadows>();
}

}  // namespace wedge::viewer
