// `reference`: the Embree ray tracer (viewer/reference/traced_visibility.h) behind the same
// interface as the GPU methods. Per frame it reads the geometry pass's positions and normals once;
// per light it traces every pixel on the CPU and hands the visible fraction in through the
// intensity buffer, so the frame is read back exactly as a GPU method's. The registry's
// ray-traced family makes render_frame give it every light and caster (no culling: the
// truth must not depend on the view) and time it on the CPU clock.
#include <memory>

#include "viewer/methods/factories.h"
#include "viewer/reference/traced_visibility.h"

namespace wedge::viewer {

namespace {

class RayTracedReference : public ShadowMethod {
 public:
  RayTracedReference(int samples, TracedCasters casters) : samples_(samples), casters_(casters) {}

  void prepare(const GpuScene& scene) override {
    tracer_ = std::make_unique<Reference>(*scene.asset, casters_);
  }

  void begin_frame(const FrameTargets& frame, const glm::dvec3& eye) override {
    positions_ = frame.read_positions();
    normals_ = frame.read_normals();
    eye_ = eye;
  }

  void render_light(const GpuScene& scene, std::uint32_t light, const std::vector<std::uint32_t>&,
                    const glm::mat4&, FrameTargets& frame, MethodCounters&) override {
    ReferenceResult traced =
        tracer_->visibility(positions_, normals_, eye_, scene.asset->lights[light], samples_);
    frame.target_intensity();
    frame.write_intensity(traced.visibility);
    standard_error_ = std::move(traced.standard_error);
  }

  std::vector<float> standard_error() const override { return standard_error_; }

 private:
  int samples_;
  TracedCasters casters_;
  std::unique_ptr<Reference> tracer_;
  std::vector<float> positions_, normals_, standard_error_;
  glm::dvec3 eye_{0.0};
};

}  // namespace

std::unique_ptr<ShadowMethod> make_ray_traced_reference(const MethodSettings& settings) {
  return std::make_unique<RayTracedReference>(settings.samples, settings.traced_casters);
}

}  // namespace wedge::viewer
