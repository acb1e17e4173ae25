#include "viewer/render.h"

#include <chrono>

#include "viewer/frame/metrics.h"
#include "viewer/gl/debug_output.h"
#include "viewer/methods/method_registry.h"
#include "viewer/passes/planar_clip.h"
#include "viewer/scene/culling.h"

namespace wedge::viewer {

namespace {

// Renders every light once over the frame's geometry pass; reads each light's buffer
// back (and its standard error, where the method samples) when `out` is given. A light
// whose sphere of influence misses the view is skipped: it reaches no visible pixel, so
// its buffer is left fully lit. With `cpu_milliseconds`, adds the wall time of the
// method's light passes to it (for the ray-traced family, whose work is on the CPU).
// With `planar_clip`, a planar light's buffer is clipped to its lit side (and horizon).
void render_lights(ShadowMethod& method, const ShadowAsset& asset, const GpuScene& scene,
                   const glm::mat4& view_projection, bool culling, FrameTargets& frame,
                   FrameResult* out, MethodCounters& counters, double* cpu_milliseconds,
                   const PlanarClip* planar_clip) {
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
      const auto start = std::chrono::steady_clock::now();
      method.render_light(scene, index, kept.casters, view_projection, frame, counters);
      if (planar_clip != nullptr && light.shape == AssetLightShape::rect)
        planar_clip->apply(light, view_projection, frame, counters);
      if (cpu_milliseconds != nullptr)
        *cpu_milliseconds +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
    } else {
      frame.begin_intensity(1.0f);
    }
    if (out == nullptr) continue;
    out->visibility.push_back(frame.read_intensity());
    std::vector<float> error = method.standard_error();
    if (!error.empty()) out->standard_error.push_back(std::move(error));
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

// The lights of one frame over its geometry pass, timed.
double timed_lights(const ShadowAsset& asset, const GpuScene& scene, const RenderOptions& options,
                    ShadowMethod& method, FrameTargets& frame, const glm::mat4& view_projection,
                    PassTimer& timer, const PlanarClip& planar_clip) {
  method.begin_frame(frame, options.camera.eye);
  MethodCounters counters;
  return timer.time([&] {
    render_lights(method, asset, scene, view_projection, options.culling, frame, nullptr, counters,
                  nullptr, &planar_clip);
  });
}

}  // namespace

std::unique_ptr<ShadowMethod> prepared_method(const RenderOptions& options, const GpuScene& scene) {
  std::unique_ptr<ShadowMethod> method = options.method->make(options.settings);
  method->prepare(scene);
  return method;
}

double paired_shadow_pass_ratio(const TimedRender& base, const TimedRender& other,
                                const RenderOptions& options, int pairs) {
  FrameTargets frame(options.width, options.height);
  const glm::mat4 view_projection =
      options.camera.view_projection(double(options.width) / options.height);
  PassTimer timer;
  const PlanarClip planar_clip;
  const auto time = [&](const TimedRender& side) {
    frame.geometry_pass(side.scene, view_projection);
    return timed_lights(side.asset, side.scene, options, side.method, frame, view_projection, timer,
                        planar_clip);
  };
  std::vector<double> ratios;
  for (int pair = -1; pair < pairs; ++pair) {
    const double base_ms = time(base), other_ms = time(other);
    if (pair >= 0) ratios.push_back(other_ms / base_ms);
  }
  return spread_of(ratios).median;
}

FrameResult render_frame(const ShadowAsset& asset, const GpuScene& scene,
                         const RenderOptions& options) {
  const std::unique_ptr<ShadowMethod> method = prepared_method(options, scene);
  return render_prepared(asset, scene, options, *method);
}

FrameResult render_prepared(const ShadowAsset& asset, const GpuScene& scene,
                            const RenderOptions& options, ShadowMethod& method) {
  const MethodEntry& entry = *options.method;
  FrameResult result;
  result.width = options.width;
  result.height = options.height;
  FrameTargets frame(options.width, options.height);
  const glm::mat4 view_projection =
      options.camera.view_projection(double(options.width) / options.height);
  const int frames = std::max(1, options.frames);
  if (entry.family == MethodFamily::ray_traced) {
    // The truth traces every light and caster, whatever the view (no culling); its frame
    // time is the CPU time of the tracing, and the last timed frame is the one read back.
    for (int f = 0; f < frames; ++f) {
      frame.geometry_pass(scene, view_projection);
      method.begin_frame(frame, options.camera.eye);
      result.visibility.clear();
      result.standard_error.clear();
      MethodCounters counters;
      double traced = 0;
      render_lights(method, asset, scene, view_projection, false, frame,
                    f + 1 == frames ? &result : nullptr, counters, &traced, nullptr);
      result.frame_milliseconds.push_back(traced);
      result.counters = counters;
    }
  } else {
    PassTimer timer;
    const PlanarClip planar_clip;
    for (int f = 0; f < frames; ++f) {
      const double geometry = timer.time([&] { frame.geometry_pass(scene, view_projection); });
      const double shadows =
          timed_lights(asset, scene, options, method, frame, view_projection, timer, planar_clip);
      result.frame_milliseconds.push_back(geometry + shadows);
      result.shadow_milliseconds.push_back(shadows);
    }
    frame.geometry_pass(scene, view_projection);
    method.begin_frame(frame, options.camera.eye);
    render_lights(method, asset, scene, view_projection, options.culling, frame, &result,
                  result.counters, nullptr, &planar_clip);
  }
  result.positions = frame.read_positions();
  result.normals = frame.read_normals();
  throw_on_gl_errors(std::string(options.method->name));
  return result;
}

}  // namespace wedge::viewer
