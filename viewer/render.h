// One headless frame: the geometry pass, then per light a registered shadow method (GPU,
// or the ray-traced reference), read back as world positions and per-light visible
// fractions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/camera.h"
#include "viewer/methods/method_registry.h"
#include "viewer/methods/shadow_method.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

/// What to render.
struct RenderOptions {
  /// The method, from the registry (viewer/methods/method_registry.h).
  const MethodEntry* method = &find_method(kDefaultMethod);
  /// What the method's factory is given: coverage, horizon clip, rays, fused sampling.
  MethodSettings settings;
  int width = 320, height = 240;
  int frames = 1;       ///< frames timed (the last one is read back)
  bool culling = true;  ///< thesis 5.4; off draws every shadow volume of every light
                        ///< (the ray-traced family never culls)
  Camera camera;
};

/// A rendered frame, rows top first.
struct FrameResult {
  int width = 0, height = 0;
  std::vector<float> positions;                    ///< xyzw per pixel; NaN where nothing is hit
  std::vector<float> normals;                      ///< xyz0 per pixel
  std::vector<std::vector<float>> visibility;      ///< per light, per pixel, in [0, 1]
  std::vector<std::vector<float>> standard_error;  ///< per light (sampling methods only)
  MethodCounters counters;                         ///< of the last frame
  /// Per timed frame: GPU time (timer queries) of the geometry pass and the lights, or
  /// for the ray-traced family the CPU time of its tracing alone.
  std::vector<double> frame_milliseconds;
  /// Per timed frame, the shadow passes alone (the frame less its geometry pass); empty
  /// for the reference.
  std::vector<double> shadow_milliseconds;
};

/// Renders `asset` (uploaded as `scene`) with a current GL 4.5 context: builds
/// options.method from the registry, prepares it, and renders with render_prepared().
FrameResult render_frame(const ShadowAsset& asset, const GpuScene& scene,
                         const RenderOptions& options);

/// Renders with `method`, built from options.method and already prepared for `scene`
/// (ShadowMethod::prepare), so a caller that renders many frames of one scene (the
/// window) builds the method's per-scene work once. options.settings are the method's
/// business and are not read here.
FrameResult render_prepared(const ShadowAsset& asset, const GpuScene& scene,
                            const RenderOptions& options, ShadowMethod& method);

/// options.method built with options.settings, and prepared for `scene` (as render_frame
/// builds it).
std::unique_ptr<ShadowMethod> prepared_method(const RenderOptions& options, const GpuScene& scene);

/// One side of a paired timing: a scene and a GPU method prepared for it.
struct TimedRender {
  const ShadowAsset& asset;
  const GpuScene& scene;
  ShadowMethod& method;
};

/// The median over `pairs` pairs of frames of `other`'s shadow-pass time over `base`'s, the
/// two drawn one after the other into one frame of options' size and camera (lights as
/// render_prepared draws them, timed as it times them), after one untimed pair that builds
/// the programs. A drift in the machine's speed between two separate runs, large on a
/// shared machine, falls on both sides alike.
double paired_shadow_pass_ratio(const TimedRender& base, const TimedRender& other,
                                const RenderOptions& options, int pairs);

}  // namespace wedge::viewer
