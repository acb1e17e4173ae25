// Issue 14 section 2's screen target for `meshprep build --shadow-lod auto`: on scans 2 m
// tall on a floor under a 0.5 m light (tests/tools/scan_scene.py), wedge-batched with the
// shadow proxies stays within 0.005 RMS of wedge-batched with the full meshes, both
// against the 256-sample Embree reference. The two scans are where the rule once failed:
// the blob's wide penumbrae under one change per pixel of 1/16 for every receiver
// (+0.009), and the dragon's shadows on its own coils before the rule bounded them
// (+0.007).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "gl_fixture.h"
#include "meshprep/scene_build.h"
#include "viewer/metrics.h"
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
    RenderOptions options;
    options.camera = default_camera(full.tree.bounds);  // wedgeview's own default view
    options.width = 320;
    options.height = 240;
    options.method = "reference";
    options.samples = 256;
    const FloatImage truth = visibility_image(render_frame(full, full_scene, options));
    // The reference traces a proxied caster's render mesh: the same truth.
    const ErrorMetrics truths = compare_visibility(render_frame(proxied, proxied_scene, options),
                                                   truth, full.lights, "truth");
    EXPECT_EQ(truths.max, 0) << name;

    options.method = "wedge-batched";
    const ErrorMetrics off =
        compare_visibility(render_frame(full, full_scene, options), truth, full.lights, "truth");
    const ErrorMetrics on = compare_visibility(render_frame(proxied, proxied_scene, options), truth,
                                               proxied.lights, "truth");
    std::printf("%s: wedge-batched RMS %.4f with LOD off, %.4f auto; %zu -> %zu wedges\n",
                name.c_str(), off.rms, on.rms, silhouette_edges(full), silhouette_edges(proxied));
    EXPECT_LE(on.rms, off.rms + 0.005) << name;  // measured +0.0018 (blob), +0.0028 (dragon)
  }
}

}  // namespace
}  // namespace wedge::viewer
