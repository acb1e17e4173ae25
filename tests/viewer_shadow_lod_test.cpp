// The screen target for `meshprep build --shadow-lod auto`: on scans 2 m
// tall on a floor under a 0.5 m light (tests/tools/scan_scene.py), wedge-batched and
// wedge-fused with the shadow proxies stay within 0.005 RMS of each with the full meshes, all
// against the 256-sample Embree reference, from wedgeview's default view and from a
// close one. And the proxies' own error, the reference traced with the proxies
// (wedgeview --trace shadow) against the truth, stays small apart from any method's.
// The two scans are where the rule once failed: the blob's wide penumbrae under one
// change per pixel of 1/16 for every receiver (+0.009); the dragon's shadows on its own
// coils before the rule bounded them (+0.007), and on its body, close, while its proxy
// sank 1e-4 of its diagonal (its own error 0.0056).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>

#include "gl_fixture.h"
#include "meshprep/scene_build.h"
#include "viewer/frame/metrics.h"
#include "viewer/render.h"

namespace wedge::viewer {
namespace {

size_t silhouette_edges(const ShadowAsset& asset) {
  size_t edges = 0;
  for (const auto& table : asset.loops) edges += table.edges.size();
  return edges;
}

bool has_proxy(const ShadowAsset& asset) {
  for (const auto& mesh : asset.meshes)
    if (mesh.lod) return true;
  return false;
}

class ShadowLodOnScreen : public GlTest {};

TEST_F(ShadowLodOnScreen, AutoRaisesTheScreenErrorByAtMostFiveThousandths) {
  // wedgeview's own default view of the whole floor, and a close one of the scan and its
  // shadow from the light's side, where the scan's body (its shadow on itself) fills a
  // sixth of the frame.
  Camera close;
  close.eye = {1.5, 2.6, 3.4};
  close.target = {-0.7, 0.5, -0.6};
  for (const std::string name : {"blobby_scan", "dragon_scan"}) {
    const std::string path = WEDGE_TESTDATA_DIR "/derived/" + name + ".gltf";
    meshprep::SceneReport report;
    const ShadowAsset full = meshprep::build_scene(path, {}, report);
    meshprep::BuildOptions lod;
    lod.shadow_lod.mode = meshprep::ShadowLod::Mode::automatic;
    const ShadowAsset proxied = meshprep::build_scene(path, lod, report);
    ASSERT_TRUE(has_proxy(proxied)) << name;
    EXPECT_LT(silhouette_edges(proxied), silhouette_edges(full)) << name;

    const GpuScene full_scene = upload_scene(full);
    const GpuScene proxied_scene = upload_scene(proxied);
    const std::pair<Camera, std::string> views[] = {{default_camera(full.tree.bounds), "default"},
                                                    {close, "close"}};
    for (const auto& [camera, label] : views) {
      const std::string view = name + ", " + label + " view";
      RenderOptions options;
      options.camera = camera;
      options.width = 320;
      options.height = 240;
      options.method = &find_method("reference");
      options.settings.samples = 256;
      const FloatImage truth = visibility_image(render_frame(full, full_scene, options));
      // The reference traces a proxied caster's render mesh: the same truth.
      const ErrorMetrics truths = compare_visibility(render_frame(proxied, proxied_scene, options),
                                                     truth, full.lights, "truth");
      EXPECT_EQ(truths.max, 0) << view;
      // Traced with the proxies instead (same rays, same jitter): the proxies' own error.
      options.settings.traced_casters = TracedCasters::shadow;
      const ErrorMetrics own = compare_visibility(render_frame(proxied, proxied_scene, options),
                                                  truth, proxied.lights, "truth");
      options.settings.traced_casters = TracedCasters::render;

      // The bound holds for wedge-fused too: a proxy, inside the render mesh, once left
      // lit the render faces past a terminator whose rays to the light cross only a skin
      // thinner than its tolerance (the horizon clip skipped them), and tied in depth with
      // the lit surface where it meets it (docs/shadow-lod.md section 3).
      for (const char* method : {"wedge-batched", "wedge-fused"}) {
        options.method = &find_method(method);
        const ErrorMetrics off = compare_visibility(render_frame(full, full_scene, options), truth,
                                                    full.lights, "truth");
        const ErrorMetrics on = compare_visibility(render_frame(proxied, proxied_scene, options),
                                                   truth, proxied.lights, "truth");
        std::printf("%s: %s RMS %.4f with LOD off, %.4f auto; %zu -> %zu wedges\n", view.c_str(),
                    method, off.rms, on.rms, silhouette_edges(full), silhouette_edges(proxied));
        // Measured: wedge-batched +0.0010 at most (the dragon, default view); wedge-fused
        // falls in all four (0.0045 -> 0.0020 on the blob, default view).
        EXPECT_LE(on.rms, off.rms + 0.005) << view << ", " << method;
      }
      std::printf("%s: the proxies' own RMS %.4f (max %.3f)\n", view.c_str(), own.rms, own.max);
      // Measured 0.0022 at most (the blob, close).
      EXPECT_LE(own.rms, 0.0035) << view;
      EXPECT_LE(own.max, 0.25) << view;
    }
  }
}

}  // namespace
}  // namespace wedge::viewer
