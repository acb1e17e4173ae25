#include "viewer/render.h"

#include <chrono>

#include "viewer/culling.h"
#include "viewer/gl/debug_output.h"
#include "viewer/reference.h"

namespace wedge::viewer {

namespace {

// Renders every light once over the frame's geometry pass; reads each light's buffer
// back when `out` is given. A light whose sphere of influence misses the view is skipped:
// it reaches no visible pixel, so its buffer is left fully lit.
void render_lights(ShadowMethod& method, const ShadowAsset& asset, const GpuScene& scene,
                   const glm::mat4& view_projection, bool culling, FrameTargets& frame,
                   FrameResult* out, MethodCounters& counters) {
  const meshprep::Frustum frustum = frustum_planes(view_projection);
  std::vector<std::uint32_t> everything(asset.meshes.size());
  for (std::uint32_t m = 0; m < everything.size(); ++m) everything[m] = m;
  for (std::uint32_t index = 0; index < asset.lights.size(); ++index) {
    const AssetLight& light = asset.lights[index];
    LightCulling kept;
    if (culling) {
      kept = cull_for_light(asset, *scene.tree, light, scene.extrusion_length(light), frustum);
      counters.casters_out_of_range += kept.out_of_range;
      counters.volumes_outside_view += kept.volumes_outside_view;
      counters.lights_culled += !kept.light_visible;
    } else {
      kept.casters = everything;
    }
    if (kept.light_visible) {
      method.render_light(scene, index, kept.casters, view_projection, frame, counters);
    } else {
      frame.begin_intensity(1.0f);
    }
    if (out) out->visibility.push_back(frame.read_intensity());
  }
}

// Times GL work: GPU time from a timer query where the driver gives a plausible one (it
// cannot exceed the wall time to glFinish); llvmpipe sometimes does not, and it renders on
// the CPU anyway, so there the wall time is its GPU time.
class PassTimer {
 public:
  PassTimer() { glCreateQueries(GL_TIME_ELAPSED, 1, &query_); }
  ~PassTimer() { glDeleteQueries(1, &query_); }
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  /// Runs `work` and returns its time in milliseconds, after a glFinish.
  template <typename Work>
  double time(const Work& work) {
    const auto start = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, query_);
    work();
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &nanoseconds);
    const double gpu = double(nanoseconds) * 1e-6;
    return gpu > 0 && gpu <= wall ? gpu : wall;
  }

 private:
  GLuint query_ = 0;
};

}  // namespace

FrameResult render_frame(const ShadowAsset& asset, const GpuScene& scene,
                         const RenderOptions& options) {
  FrameResult result;
  result.width = options.width;
  result.height = options.height;
  FrameTargets frame(options.width, options.height);
  const glm::mat4 view_projection =
      options.camera.view_projection(double(options.width) / options.height);
  if (options.method == "reference") {
    frame.geometry_pass(scene, view_projection);
    result.positions = frame.read_positions();
    result.normals = frame.read_normals();
    const Reference tracer(asset);
    for (int f = 0; f < std::max(1, options.frames); ++f) {
      const auto start = std::chrono::steady_clock::now();
      result.visibility.clear();
      result.standard_error.clear();
      for (const AssetLight& light : asset.lights) {
        ReferenceResult traced = tracer.visibility(result.positions, result.normals,
                                                   options.camera.eye, light, options.samples);
        result.visibility.push_back(std::move(traced.visibility));
        result.standard_error.push_back(std::move(traced.standard_error));
      }
      result.frame_milliseconds.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
    return result;
  }
  const std::unique_ptr<ShadowMethod> method =
      make_shadow_method(options.method, options.coverage, options.horizon);
  PassTimer timer;
  for (int f = 0; f < std::max(1, options.frames); ++f) {
    MethodCounters counters;
    const double geometry = timer.time([&] { frame.geometry_pass(scene, view_projection); });
    const double shadows = timer.time([&] {
      render_lights(*method, asset, scene, view_projection, options.culling, frame, nullptr,
                    counters);
    });
    result.frame_milliseconds.push_back(geometry + shadows);
    result.shadow_milliseconds.push_back(shadows);
  }
  frame.geometry_pass(scene, view_projection);
  render_lights(*method, asset, scene, view_projection, options.culling, frame, &result,
                result.counters);
  result.positions = frame.read_positions();
  result.normals = frame.read_normals();
  throw_on_gl_errors(options.method);
  return result;
}

}  // namespace wedge::viewer
