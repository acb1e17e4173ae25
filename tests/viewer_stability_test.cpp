// The stability scenes of data/scenes/stability_*.gltf: each states
// what must hold for wedge-batched against the 256-sample Embree reference, in pixels
// and in error, and how it compares with hard shadows. Limits are the measured values
// with a margin; where the method is known to err (the additive rule under overlapping
// penumbrae) the test pins the error's size so a change in it is seen.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gl_fixture.h"
#include "meshprep/scene_build.h"
#include "viewer/frame/metrics.h"
#include "viewer/render.h"

namespace wedge::viewer {
namespace {

struct Outcome {
  ErrorMetrics wedges, hard;
  size_t sparkles = 0;      ///< isolated wedge pixels off by > 0.5 where the truth is smooth
  size_t out_of_range = 0;  ///< NaN or outside [0, 1]
};

class Stability : public GlTest {
 protected:
  static Outcome run(const std::string& scene_name, const std::string& method = "wedge-batched",
                     const Camera* camera = nullptr, bool horizon = true) {
    meshprep::SceneReport report;
    const ShadowAsset asset =
        meshprep::build_scene(WEDGE_DATA_DIR "/scenes/" + scene_name, {}, report);
    const GpuScene scene = upload_scene(asset);
    RenderOptions options;
    options.width = 128;
    options.height = 96;
    options.camera = default_camera(scene.bounds);
    options.camera.target = {0, 0.5, 0};
    options.camera.eye = {3, 4.5, 5};
    if (camera != nullptr) options.camera = *camera;
    options.method = &find_method("reference");
    options.settings.samples = 256;
    const FrameResult truth = render_frame(asset, scene, options);
    options.method = &find_method(method);
    options.settings.horizon = horizon;
    const FrameResult wedges = render_frame(asset, scene, options);
    options.method = &find_method("hard");
    const FrameResult hard = render_frame(asset, scene, options);
    const FloatImage truth_image = visibility_image(truth);
    Outcome outcome{compare_visibility(wedges, truth_image, asset.lights, "truth"),
                    compare_visibility(hard, truth_image, asset.lights, "truth")};
    const auto& v = wedges.visibility[0];
    const auto& t = truth.visibility[0];
    const int w = wedges.width;
    for (int y = 1; y + 1 < wedges.height; ++y) {
      for (int x = 1; x + 1 < w; ++x) {
        const size_t p = size_t(y * w + x);
        if (!(v[p] >= 0.0f && v[p] <= 1.0f)) ++outcome.out_of_range;
        if (std::isnan(wedges.positions[4 * p])) continue;
        bool isolated = std::abs(v[p] - t[p]) > 0.5f, smooth = true;
        for (const size_t q : {p - 1, p + 1, p - size_t(w), p + size_t(w)}) {
          isolated &= std::abs(v[q] - v[p]) > 0.5f;
          smooth &= std::abs(t[q] - t[p]) < 0.2f;
        }
        outcome.sparkles += isolated && smooth;
      }
    }
    return outcome;
  }
};

void expect_sound(const Outcome& o) {
  EXPECT_EQ(o.out_of_range, 0u) << "NaN or values outside [0, 1]";
  EXPECT_EQ(o.sparkles, 0u) << "isolated black or white pixels";
  EXPECT_LE(o.wedges.rms, o.hard.rms) << "soft shadows must not be worse than hard ones";
}

TEST_F(Stability, NonConvexLoopsAreExact) {
  const Outcome o = run("stability_nonconvex.gltf");
  expect_sound(o);
  EXPECT_LT(o.wedges.rms, 0.01);  // measured 0.0028
  EXPECT_LT(o.wedges.max, 0.1);
}

// wedge-loop on every scene: its per-loop rule (convex loops) and its per-wedge fallback
// (the L prism, the ring's two loops) are as sound as wedge-batched and as accurate,
// within 0.005 RMS.
TEST_F(Stability, WedgeLoopIsAsSoundAsWedgeBatched) {
  for (const char* scene :
       {"stability_nonconvex.gltf", "stability_grazing.gltf", "stability_overlap.gltf",
        "stability_tiny_light.gltf", "stability_huge_light.gltf"}) {
    SCOPED_TRACE(scene);
    const Outcome loop = run(scene, "wedge-loop");
    const Outcome batched = run(scene);
    EXPECT_EQ(loop.out_of_range, 0u);
    EXPECT_LE(loop.sparkles, batched.sparkles);
    EXPECT_LT(loop.wedges.rms, batched.wedges.rms + 0.005);
  }
}

// The asset with only mesh `keep` (its loop tables renumbered).
ShadowAsset only_mesh(ShadowAsset asset, std::uint32_t keep) {
  asset.meshes = {asset.meshes[keep]};
  std::vector<AssetLoops> loops;
  for (AssetLoops table : asset.loops) {
    if (table.mesh != keep) continue;
    table.mesh = 0;
    loops.push_back(table);
  }
  asset.loops = loops;
  return asset;
}

TEST_F(Stability, OverlappingPenumbraeOverDarkenByAMeasuredAmount) {
  const Outcome o = run("stability_overlap.gltf");
  expect_sound(o);
  EXPECT_LT(o.wedges.rms, 0.04);  // measured 0.026
  // Where both boxes hide parts of the light, the additive per-loop rule counts the part
  // they both hide twice. Find those pixels from each box's own truth, and measure.
  meshprep::SceneReport report;
  const ShadowAsset both =
      meshprep::build_scene(WEDGE_DATA_DIR "/scenes/stability_overlap.gltf", {}, report);
  RenderOptions options;
  options.width = 128;
  options.height = 96;
  options.camera.target = {0, 0.5, 0};
  options.camera.eye = {3, 4.5, 5};
  auto render = [&](const ShadowAsset& asset, const std::string& method) {
    const GpuScene scene = upload_scene(asset);
    options.method = &find_method(method);
    options.settings.samples = 256;
    return render_frame(asset, scene, options).visibility[0];
  };
  const auto truth = render(both, "reference"), wedges = render(both, "wedge-batched");
  const auto first = render(only_mesh(both, 0), "reference"),
             second = render(only_mesh(both, 1), "reference");
  // The additive rule applied to the exact per-box truths, against the exact union:
  // how much the rule itself over-darkens; and how closely wedge-batched follows the rule.
  double rule_darker = 0, method_off = 0;
  size_t overlap = 0;
  for (size_t p = 0; p < truth.size(); ++p) {
    const double hidden_twice = (1 - first[p]) + (1 - second[p]) - (1 - truth[p]);
    if (hidden_twice < 0.1) continue;
    const double additive = 1 - std::min(1.0, (1.0 - first[p]) + (1.0 - second[p]));
    rule_darker += truth[p] - additive;
    method_off += std::abs(wedges[p] - additive);
    ++overlap;
  }
  ASSERT_GT(overlap, 50u) << "the penumbrae do not overlap in view";
  const double over_darkening = rule_darker / double(overlap),
               following = method_off / double(overlap);
  EXPECT_GT(over_darkening, 0.05);  // the rule darkens where the light is hidden twice (0.056)
  // The method is lighter than the rule there (measured 0.070 from it, 0.080 before the
  // horizon clip; lighter even than the truth): a single silhouette from the light's
  // centre misdescribes a box whose faces a 0.8 m light half-straddles. Pinned so a
  // change is seen.
  EXPECT_LT(following, 0.12);
  std::printf(
      "overlap: the additive rule over-darkens by %.3f on %zu pixels; wedge-batched is %.3f from "
      "the rule\n",
      over_darkening, overlap, following);
}

TEST_F(Stability, GrazingLightStaysWithinItsPixelBudget) {
  const Outcome o = run("stability_grazing.gltf");
  EXPECT_EQ(o.out_of_range, 0u);
  // The face in the light's plane is lit by half the light in truth and counted unlit
  // by the exact facing test; its pixels and the silhouette's are the ones off.
  EXPECT_LT(o.wedges.share_over_0_05, 0.01);  // measured 0.2%
  EXPECT_LT(o.wedges.rms, 0.02);              // measured 0.008
  EXPECT_LE(o.wedges.rms, o.hard.rms);
}

TEST_F(Stability, TinyLightMatchesHardShadows) {
  const Outcome o = run("stability_tiny_light.gltf");
  expect_sound(o);
  EXPECT_LT(o.wedges.rms, 0.002);  // measured 0.0001 (hard: 0.004)
  EXPECT_LT(std::abs(o.wedges.rms - o.hard.rms), 0.005);
}

TEST_F(Stability, HugeLightStaysSoftAndBounded) {
  const Outcome o = run("stability_huge_light.gltf");
  expect_sound(o);
  // The common plane measures a 2.5 m light by area, the truth by solid angle.
  EXPECT_LT(o.wedges.rms, 0.035);  // measured 0.025
}

// A caster and its shadow 300 m away over a 4 km ground, seen two ways: through a 3
// degree lens from 260 m, where depth values crowd within 2e-4 of the far end; and from
// beside the light, looking along the light's rays, so view rays run inside the shadow
// volume out to its far cap, kilometres away. z-fail must still hold (the infinite far
// plane and depth clamping keep the far caps): hard shadows as close to the truth as on
// near geometry, and the wedges sound.
TEST_F(Stability, GeometryNearTheFarPlaneKeepsItsShadows) {
  Camera distant;
  distant.eye = {-10, 12, -40};
  distant.target = {1, 0.5, -298};
  distant.fov_y_degrees = 3;
  Camera along_the_light;
  along_the_light.eye = {4.5, 13, -294};
  along_the_light.target = {-3, 0, -306};
  for (const Camera* camera : {&distant, &along_the_light}) {
    for (const char* method : {"wedge-batched", "wedge-loop"}) {
      SCOPED_TRACE(method);
      const Outcome o = run("stability_far.gltf", method, camera);
      expect_sound(o);
      EXPECT_LT(o.hard.share_over_0_05, 0.05);
      EXPECT_LT(o.wedges.rms, 0.03);
    }
  }
}

// The light's sphere cuts into the box: from its faces, much of the light lies behind
// their own planes. Silhouettes from the light's centre cannot say so, and the top face
// reads fully lit where a fifth of the light is below it; the horizon clip fixes that
// (measured: RMS 0.010 and max 0.07, against 0.016 and 0.26 without it).
TEST_F(Stability, LightCuttingIntoItsCasterIsClippedToEachFacesHorizon) {
  const Outcome clipped = run("stability_light_inside.gltf");
  const Outcome unclipped = run("stability_light_inside.gltf", "wedge-batched", nullptr, false);
  expect_sound(clipped);
  EXPECT_LT(clipped.wedges.rms, 0.015);
  EXPECT_LT(clipped.wedges.rms, 0.8 * unclipped.wedges.rms);
  EXPECT_LT(clipped.wedges.max, 0.15);
  EXPECT_GT(unclipped.wedges.max, 0.2);
}

// Planar lights (docs/scenes.md section 9). Each scene is sound for wedge-batched and
// wedge-loop; the pinned errors are the two known limits, so a change in them is seen.
TEST_F(Stability, PlanarLightsStaySoundWhereTheyAreHard) {
  for (const char* method : {"wedge-batched", "wedge-loop"}) {
    SCOPED_TRACE(method);
    // Seen edge-on from the ground in front, the unlit side behind: the box's top face
    // plane cuts the panel, so the one silhouette from its centre errs on both sides
    // (wedge-fused's case); the unlit ground is exactly dark.
    const Outcome edge_on = run("stability_rect_edge_on.gltf", method);
    expect_sound(edge_on);
    std::printf("%s: edge-on RMS %.4f\n", method, edge_on.wedges.rms);
    EXPECT_LT(edge_on.wedges.rms, 0.08);
    // A tilted panel whose plane cuts the ground, which it lights on one side only.
    const Outcome behind = run("stability_rect_behind.gltf", method);
    expect_sound(behind);
    std::printf("%s: behind RMS %.4f\n", method, behind.wedges.rms);
    EXPECT_LT(behind.wedges.rms, 0.03);
    // A caster through the panel's plane: its part beyond the plane still darkens, since
    // a wedge does not know its loop's closing edge on the plane.
    const Outcome crossing = run("stability_rect_crossing.gltf", method);
    EXPECT_EQ(crossing.out_of_range, 0u);
    std::printf("%s: crossing RMS %.4f\n", method, crossing.wedges.rms);
    EXPECT_LT(crossing.wedges.rms, 0.15);
  }
}

}  // namespace
}  // namespace wedge::viewer
