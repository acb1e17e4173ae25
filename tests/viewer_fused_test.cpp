// wedge-fused (docs/scenes.md section 10): its targets on the stability scenes against the
// 1024-sample Embree reference, beside wedge-batched; its agreement with lutgen's
// common-fused, which runs the same rule in double on the CPU; and its refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "gl_fixture.h"
#include "lutgen/asset_planar_light.h"
#include "lutgen/fused_coverage.h"
#include "meshprep/scene_build.h"
#include "scene_fixture.h"
#include "tests/fixtures/mesh_fixtures.h"
#include "viewer/frame/metrics.h"
#include "viewer/geometry/potential_silhouette_wedges.h"
#include "viewer/methods/method_registry.h"
#include "viewer/render.h"

namespace wedge::viewer {
namespace {

struct Measured {
  ErrorMetrics fused, batched;
  size_t out_of_range = 0;  ///< wedge-fused values that are NaN or outside [0, 1]
};

// Where the camera looks from: the stability tests' view, or the whole scene.
enum class View { stability, whole_scene };

class Fused : public GlTest {
 protected:
  // wedge-fused and wedge-batched on the scene file at `path`, both against the
  // 1024-sample reference, at `width` x `height`.
  static Measured measure(const std::string& path, FusedSampling sampling = {},
                          View view = View::stability, int width = 128, int height = 96) {
    meshprep::SceneReport report;
    const ShadowAsset asset = meshprep::build_scene(path, {}, report);
    const GpuScene scene = upload_scene(asset);
    RenderOptions options = stability_view();
    if (view == View::whole_scene) options.camera = default_camera(scene.bounds);
    options.width = width;
    options.height = height;
    options.method = &find_method("reference");
    options.settings.samples = 1024;
    const FloatImage truth = visibility_image(render_frame(asset, scene, options));
    options.method = &find_method("wedge-fused");
    options.settings.fused = sampling;
    const FrameResult fused = render_frame(asset, scene, options);
    options.method = &find_method("wedge-batched");
    const FrameResult batched = render_frame(asset, scene, options);
    Measured measured{compare_visibility(fused, truth, asset.lights, "truth"),
                      compare_visibility(batched, truth, asset.lights, "truth")};
    for (const auto& light : fused.visibility)
      for (float v : light) measured.out_of_range += !(v >= 0.0f && v <= 1.0f);
    std::printf(
        "%s: wedge-fused RMS %.4f max %.3f, %.2f%% over 0.05; wedge-batched RMS %.4f, "
        "%.2f%% over 0.05\n",
        path.c_str(), measured.fused.rms, measured.fused.max, 100 * measured.fused.share_over_0_05,
        measured.batched.rms, 100 * measured.batched.share_over_0_05);
    return measured;
  }

  // A bundled scene of data/scenes.
  static std::string bundled(const std::string& name) { return WEDGE_DATA_DIR "/scenes/" + name; }

  // The overlap scene, built and uploaded, and wedge-fused's options at the stability view.
  struct OverlapScene {
    meshprep::SceneReport report;
    ShadowAsset asset = meshprep::build_scene(bundled("stability_overlap.gltf"), {}, report);
    GpuScene scene = upload_scene(asset);
    RenderOptions options = fused_at_stability_view();
  };

  static RenderOptions fused_at_stability_view() {
    RenderOptions options = stability_view();
    options.method = &find_method("wedge-fused");
    return options;
  }

  static RenderOptions stability_view() {
    RenderOptions options;
    options.width = 128;
    options.height = 96;
    options.camera.target = {0, 0.5, 0};
    options.camera.eye = {3, 4.5, 5};
    return options;
  }
};

// Where penumbrae overlap the additive rule over-darkens (wedge-batched
// RMS 0.026, max 0.63); wedge-fused fuses the two boxes.
TEST_F(Fused, OverlappingPenumbraeAreFused) {
  const Measured m = measure(bundled("stability_overlap.gltf"));
  EXPECT_EQ(m.out_of_range, 0u);
  EXPECT_LE(m.fused.rms, 0.01);  // measured 0.0022 (0.0033 at 32 samples)
  EXPECT_LE(m.fused.max, 0.1);   // measured 0.037 (0.060)
  EXPECT_GT(m.batched.rms, 2 * m.fused.rms);
}

// A face in the plane of the light's centre is lit by half the light; the centre's
// silhouette calls it unlit (wedge-batched RMS 0.016, max 0.5).
TEST_F(Fused, AFaceGrazedByTheLightSeesHalfOfIt) {
  const Measured m = measure(bundled("stability_grazing.gltf"));
  EXPECT_EQ(m.out_of_range, 0u);
  EXPECT_LE(m.fused.rms, 0.01);  // measured 0.0009
  EXPECT_LE(m.fused.max, 0.05);  // measured 0.010
}

// The other stability scenes no worse than wedge-batched by more than
// 0.002 RMS; fixed and rotated patterns alike.
TEST_F(Fused, NoWorseThanWedgeBatchedElsewhere) {
  for (const char* scene : {"stability_nonconvex.gltf", "stability_tiny_light.gltf",
                            "stability_huge_light.gltf", "stability_light_inside.gltf"}) {
    SCOPED_TRACE(scene);
    for (bool rotated : {true, false}) {
      const Measured m = measure(bundled(scene), {32, rotated});
      EXPECT_EQ(m.out_of_range, 0u);
      EXPECT_LE(m.fused.rms, m.batched.rms + 0.002);
    }
  }
}

// The courtyard, two lights, a torus and an L wall among its casters, at the bench's size:
// the lamp's centre lies in the plane of the wall's inner face, which a tie rule for
// coplanar faces gets wrong one way or the other (RMS 0.010 or 0.0045 before the
// reference point moved off the centre, wedge_fused.cpp).
TEST_F(Fused, CourtyardIsNoWorseThanWedgeBatched) {
  const Measured m = measure(bundled("courtyard.gltf"), {}, View::whole_scene, 320, 240);
  EXPECT_EQ(m.out_of_range, 0u);
  EXPECT_LE(m.fused.rms, m.batched.rms + 0.002);  // measured 0.0003 against 0.0004
  EXPECT_LE(m.fused.max, 0.1);                    // measured 0.017
}

// The GPU method and lutgen's common-fused run one rule (the same casters, potential
// silhouettes, samples and estimator), in float and in double. On the ground, where the
// CPU sees each pixel's own point, they agree pixel for pixel: within 0.01 at 99% of the
// pixels, the rest within 2/K (a sample whose crossing test rounds the other way, where
// layers overlap), and 0.002 on average.
TEST_F(Fused, AgreesWithCommonFusedPixelForPixel) {
  for (const char* name :
       {"stability_overlap.gltf", "stability_rect_crossing.gltf", "stability_rect_edge_on.gltf"}) {
    SCOPED_TRACE(name);
    meshprep::SceneReport report;
    const ShadowAsset asset = meshprep::build_scene(bundled(name), {}, report);
    const GpuScene scene = upload_scene(asset);
    RenderOptions options = stability_view();
    options.method = &find_method("wedge-fused");
    options.settings.fused = {32, false};  // lutgen's samples are not turned
    const FrameResult frame = render_frame(asset, scene, options);
    Scene cpu_scene;
    const AssetLight& light = asset.lights[0];
    cpu_scene.light = {{light.position[0], light.position[1], light.position[2]}, light.radius};
    if (light.shape == AssetLightShape::rect) cpu_scene.planar_light = planar_light_of(light);
    for (const AssetMesh& mesh : asset.meshes)
      add_mesh(cpu_scene, caster_vertices(mesh), mesh.triangles);
    const FusedEstimator cpu(cpu_scene, 32);
    size_t ground = 0, close = 0, sampled = 0;
    double total = 0, worst = 0;
    for (size_t p = 0; p < frame.visibility[0].size(); ++p) {
      const float* position = &frame.positions[4 * p];
      if (std::isnan(position[0]) || position[1] != 0.0f) continue;  // the ground only
      const FusedEstimate expected = cpu.estimate({position[0], position[1], position[2]});
      const double off = std::abs(frame.visibility[0][p] - expected.visible);
      ++ground;
      sampled += expected.sampled;
      close += off <= 0.01;
      total += off;
      worst = std::max(worst, off);
    }
    ASSERT_GT(ground, 5000u);
    EXPECT_GE(double(close), 0.99 * double(ground));
    EXPECT_LE(worst, 2.0 / 32 + 0.01);
    EXPECT_LE(total / double(ground), 0.002);
    std::printf("%s: CPU against GPU on %zu ground pixels (%zu sampled): mean %.5f, max %.4f\n",
                name, ground, sampled, total / double(ground), worst);
  }
}

// A dense closed scan (the 52k-triangle armadillo of Debian's
// libcgal-demo, 2 m tall on a floor, tests/tools/scan_scene.py) under a light of a third
// of its height. Its 388 silhouette loops are where wedge-batched errs (2.3% of pixels off
// by more than 0.05 here, mostly on the statue near its terminator, where the centre's
// silhouette is not the point's). wedge-fused at its default 64 samples keeps within
// 0.5%; what remains is sampling noise where the statue's limbs overlap on the light
// (0.9% at 32 samples, 0.1% at 128, at a closer view).
TEST_F(Fused, DenseScanStaysWithinHalfAPercentOfPixels) {
  const Measured m = measure(WEDGE_TESTDATA_DIR "/derived/dense_scan.gltf", {}, View::whole_scene);
  EXPECT_EQ(m.out_of_range, 0u);
  EXPECT_LE(m.fused.share_over_0_05, 0.005);  // measured 0.21%
  EXPECT_GT(m.batched.share_over_0_05, 0.02);
  EXPECT_LT(m.fused.rms, m.batched.rms / 2);
}

// Planar lights (docs/scenes.md section 9): samples over the rectangle through its
// texture's inverse distribution, silhouettes from the pixel. A panel seen edge-on, and one
// whose plane cuts the ground, are where the centre's single silhouette fails
// (wedge-batched RMS 0.060 and 0.012). A caster through the light's plane darkens beyond
// it in wedge-batched (0.11); wedge-fused clips there and closes the silhouettes with
// the cut (lutgen's light_plane_cuts).
TEST_F(Fused, PlanarLightsSeeEverySilhouette) {
  const Measured edge_on = measure(bundled("stability_rect_edge_on.gltf"));
  EXPECT_LE(edge_on.fused.rms, 0.01);  // measured 0.0015
  const Measured behind = measure(bundled("stability_rect_behind.gltf"));
  EXPECT_LE(behind.fused.rms, 0.01);  // measured 0.0008
  const Measured crossing = measure(bundled("stability_rect_crossing.gltf"));
  EXPECT_LE(crossing.fused.rms, 0.015);  // measured 0.0085
  EXPECT_GT(crossing.batched.rms, 5 * crossing.fused.rms);
  const Measured softbox = measure(bundled("courtyard_softbox.gltf"), {}, View::whole_scene);
  EXPECT_LE(softbox.fused.rms, softbox.batched.rms + 0.002);
  for (const Measured* m : {&edge_on, &behind, &crossing, &softbox}) EXPECT_EQ(m->out_of_range, 0u);
}

// The lists' pool starts at 1024 nodes here, far fewer than the overlap scene's lights
// ask for: the light is rendered again with a pool that holds them, and the frame is the
// one a pool large from the start gives, bit for bit.
TEST_F(Fused, AFullNodePoolGrowsAndChangesNothing) {
  OverlapScene overlap;
  const FrameResult roomy = render_frame(overlap.asset, overlap.scene, overlap.options);
  overlap.options.settings.fused.list_nodes_per_pixel = 0;  // the smallest pool, 1024 nodes
  const FrameResult grown = render_frame(overlap.asset, overlap.scene, overlap.options);
  ASSERT_EQ(grown.visibility.size(), roomy.visibility.size());
  for (size_t light = 0; light < roomy.visibility.size(); ++light)
    EXPECT_EQ(grown.visibility[light], roomy.visibility[light]) << "light " << light;
  EXPECT_EQ(grown.counters.draw_calls, roomy.counters.draw_calls);
  // The lists were long enough to need growing: a light with no penumbra would prove nothing.
  size_t penumbra = 0;
  for (float v : roomy.visibility[0]) penumbra += v > 0.01f && v < 0.99f;
  EXPECT_GT(penumbra, 1024u);
}

// The pool's limit: a light whose lists need more nodes than the pool may hold is refused
// with a GraphicsError that says so (exit 5 from the CLI), never drawn with lists cut
// short. The limit is 2^27 nodes by default; 2048 here, which the overlap scene passes.
TEST_F(Fused, ALightThatNeedsMoreNodesThanThePoolMayHoldIsRefused) {
  OverlapScene overlap;
  overlap.options.settings.fused.list_nodes_per_pixel = 0;
  overlap.options.settings.fused.max_list_nodes = 2048;
  try {
    render_frame(overlap.asset, overlap.scene, overlap.options);
    FAIL() << "rendered with a pool of 2048 nodes";
  } catch (const GraphicsError& error) {
    EXPECT_NE(std::string(error.what()).find("list nodes, more than the 2048"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("render a smaller --size"), std::string::npos)
        << error.what();
  }
}

// A method outlives the frames it draws into (the window makes a frame per render): a
// second frame, whose objects may take the first's deleted names, renders the same.
TEST_F(Fused, OneMethodRendersEveryFrameItIsGivenAlike) {
  OverlapScene overlap;
  const std::unique_ptr<ShadowMethod> method = prepared_method(overlap.options, overlap.scene);
  const FrameResult first = render_prepared(overlap.asset, overlap.scene, overlap.options, *method);
  const FrameResult second =
      render_prepared(overlap.asset, overlap.scene, overlap.options, *method);
  EXPECT_EQ(second.visibility, first.visibility);
  EXPECT_EQ(first.visibility,
            render_frame(overlap.asset, overlap.scene, overlap.options).visibility);
}

TEST_F(Fused, RefusesOddSampleCounts) {
  OverlapScene overlap;
  overlap.options.settings.fused.samples = 24;  // not a power of two
  EXPECT_THROW(render_frame(overlap.asset, overlap.scene, overlap.options), UsageError);
  overlap.options.settings.fused.samples = 256;  // more than the offered counts
  EXPECT_THROW(render_frame(overlap.asset, overlap.scene, overlap.options), UsageError);
}

}  // namespace
}  // namespace wedge::viewer

namespace wedge::viewer {
namespace {

// The dense scan of DenseScanStaysWithinHalfAPercentOfPixels, built and uploaded, with
// lutgen's common-fused over the same casters and topology.
struct DenseScan {
  meshprep::SceneReport report;
  ShadowAsset asset =
      meshprep::build_scene(WEDGE_TESTDATA_DIR "/derived/dense_scan.gltf", {}, report);
  GpuScene scene = upload_scene(asset);
  Scene cpu_scene() const {
    Scene cpu;
    const AssetLight& light = asset.lights[0];
    cpu.light = {{light.position[0], light.position[1], light.position[2]}, light.radius};
    for (const AssetMesh& mesh : asset.meshes) add_mesh(cpu, caster_vertices(mesh), mesh.triangles);
    return cpu;
  }
};

// GPU and CPU run one rule at every offered sample count, pixel for pixel on the scan's
// floor, where the statue's limbs overlap on the light. (At 128 samples a private array
// of per-sample depths in the sample pass once came out wrong under llvmpipe: at
// 128 x 96, 32 of the 76 sampled floor pixels off by more than 0.05; none at 128 now.)
TEST_F(Fused, AgreesWithCommonFusedOnADenseScanAtEverySampleCount) {
  const DenseScan dense;
  const Scene cpu_scene = dense.cpu_scene();
  for (const int samples : {8, 16, 32, 64, 128}) {
    SCOPED_TRACE(samples);
    RenderOptions options;
    options.width = 96;
    options.height = 72;
    options.camera = default_camera(dense.scene.bounds);
    options.method = &find_method("wedge-fused");
    options.settings.fused = {samples, false};
    const FrameResult frame = render_frame(dense.asset, dense.scene, options);
    const FusedEstimator cpu(cpu_scene, samples);
    size_t floor = 0, close = 0, far = 0, sampled = 0;
    for (size_t p = 0; p < frame.visibility[0].size(); ++p) {
      const float* q = &frame.positions[4 * p];
      if (std::isnan(q[0]) || q[1] != 0.0f) continue;
      const FusedEstimate expected = cpu.estimate({q[0], q[1], q[2]});
      const double off = std::abs(frame.visibility[0][p] - expected.visible);
      ++floor;
      sampled += expected.sampled;
      close += off <= 0.01;
      far += off > 0.05;
    }
    ASSERT_GT(floor, 1000u);
    EXPECT_GT(sampled, 30u) << "the samples are what is compared";
    // Float against double: a sample on an edge's line can fall to either side (one
    // pixel at 32 samples).
    EXPECT_LE(far, floor / 1000);
    EXPECT_GE(double(close), 0.99 * double(floor));
    std::printf("%d samples: %zu floor pixels, %zu sampled, %zu within 0.01, %zu past 0.05\n",
                samples, floor, sampled, close, far);
  }
}

// More samples are never worse: the scan from its default view, from close up and from
// the side, at 32, 64 and 128 samples against one 1024-ray reference per view; at 64, the
// default, and at 128 at most 0.5% of pixels are off by more than 0.05.
TEST_F(Fused, MoreSamplesAreNeverWorseOnADenseScan) {
  const DenseScan dense;
  std::vector<Camera> views = {default_camera(dense.scene.bounds)};
  views.push_back({{1.2, 1.4, 2.2}, {-0.3, 0.3, -0.6}});
  views.push_back({{-3.0, 2.0, 2.5}, {0.2, 0.6, -0.3}});
  for (size_t v = 0; v < views.size(); ++v) {
    SCOPED_TRACE(v);
    RenderOptions options;
    options.width = 128;
    options.height = 96;
    options.camera = views[v];
    options.method = &find_method("reference");
    options.settings.samples = 1024;
    const FloatImage truth = visibility_image(render_frame(dense.asset, dense.scene, options));
    options.method = &find_method("wedge-fused");
    std::optional<ErrorMetrics> fewer;
    double at_default = 1;
    for (const int samples : {32, 64, 128}) {
      options.settings.fused.samples = samples;
      const ErrorMetrics m = compare_visibility(render_frame(dense.asset, dense.scene, options),
                                                truth, dense.asset.lights, "truth");
      std::printf("view %zu, %d samples: RMS %.4f, %.2f%% over 0.05\n", v, samples, m.rms,
                  100 * m.share_over_0_05);
      if (samples == 64) at_default = m.share_over_0_05;
      if (fewer) {
        EXPECT_LE(m.rms, fewer->rms + 0.0002) << samples;
        EXPECT_LE(m.share_over_0_05, fewer->share_over_0_05 + 0.0005) << samples;
      }
      fewer = m;
    }
    EXPECT_LE(fewer->share_over_0_05, 0.005) << "128 samples";
    EXPECT_LE(at_default, 0.005) << "64 samples, the default";
  }
}

// A caster's own terminator: a 48 x 96 UV sphere lit from the side by a 0.4 m light,
// where the light straddles the surface's tangent planes, so each point there sees part
// of the light over its own horizon. The point whose silhouettes are taken is lifted only
// past float rounding (fused_edges.glsl); lifted by 2e-5 of the light's distance, 2.7% of
// the ball's pixels came out dark there, against the reference's 1024 rays.
TEST_F(Fused, ACastersOwnTerminatorIsNotDarkened) {
  const ShadowAsset asset =
      testing::build_parts("fused_terminator", "sphere",
                           {testing::ground_part(-4, -4, 4, 4),
                            {"ball", testing::sphere_mesh({0, 1, 0}, 0.5, 48, 96), ""}},
                           {testing::sphere_light_at("lamp", {2.5, 1.2, 0.3}, 0.4)});
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.camera = {{1.5, 1.5, 2.0}, {0, 1, 0}};
  options.method = &find_method("reference");
  options.settings.samples = 1024;
  const FrameResult truth = render_frame(asset, scene, options);
  for (const char* method : {"wedge-fused", "wedge-batched"}) {
    options.method = &find_method(method);
    const FrameResult frame = render_frame(asset, scene, options);
    size_t ball = 0, off = 0;
    for (size_t p = 0; p < frame.visibility[0].size(); ++p) {
      const float* q = &frame.positions[4 * p];
      if (std::isnan(q[0]) || q[1] == 0.0f) continue;  // the ball only
      ++ball;
      off += std::abs(frame.visibility[0][p] - truth.visibility[0][p]) > 0.05;
    }
    std::printf("%s: %zu of %zu ball pixels off by more than 0.05\n", method, off, ball);
    ASSERT_GT(ball, 1500u);
    EXPECT_LE(double(off), 0.01 * double(ball)) << method;
  }
}

// A louvre: 18 slats 2 m wide, 15 cm deep and 1.5 cm thick, 10 cm apart and tilted 40
// degrees, so that from the ground behind it the slats overlap on the light many deep,
// under a light 0.8 m across. Each slat is its own caster (a glTF node).
ShadowAsset louvre() {
  std::vector<testing::GltfPart> parts;
  const double tilt = 40 * std::acos(-1.0) / 180;
  for (int slat = 0; slat < 18; ++slat) {
    TriangleMesh mesh = testing::box_mesh({-1, -0.0075, -0.075}, {1, 0.0075, 0.075});
    for (auto& p : mesh.positions) {
      const double y = p[1] * std::cos(tilt) - p[2] * std::sin(tilt);
      const double z = p[1] * std::sin(tilt) + p[2] * std::cos(tilt);
      p = {p[0], 0.4 + 0.1 * slat + y, z};
    }
    parts.push_back({"slat" + std::to_string(slat), mesh, ""});
  }
  parts.push_back(testing::ground_part(-6, -8, 6, 4));
  return testing::build_parts("wedge_louvre", "louvre", parts,
                              {testing::sphere_light_at("light", {0.3, 3.2, 2.4}, 0.4)});
}

// Deep stacks: behind the louvre most of the ground sees the light through several
// slats at once, where the samples carry the answer.
// Measured: wedge-fused RMS 0.0061, 0.06% of pixels off by more than 0.05;
// wedge-batched 0.0760 and 14.7%.
TEST_F(Fused, ALouvreOfThinTiltedSlatsStaysWithinHalfAPercentOfPixels) {
  const ShadowAsset asset = louvre();
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.camera.eye = {2.5, 3.0, 2.0};
  options.camera.target = {-0.3, 0, -2.2};
  options.method = &find_method("reference");
  options.settings.samples = 1024;
  const FloatImage truth = visibility_image(render_frame(asset, scene, options));
  options.method = &find_method("wedge-fused");
  const ErrorMetrics fused =
      compare_visibility(render_frame(asset, scene, options), truth, asset.lights, "truth");
  options.method = &find_method("wedge-batched");
  const ErrorMetrics batched =
      compare_visibility(render_frame(asset, scene, options), truth, asset.lights, "truth");
  std::printf("louvre: wedge-fused RMS %.4f, %.2f%% over 0.05; wedge-batched RMS %.4f, %.2f%%\n",
              fused.rms, 100 * fused.share_over_0_05, batched.rms, 100 * batched.share_over_0_05);
  EXPECT_LE(fused.share_over_0_05, 0.005);
  EXPECT_LT(fused.rms, batched.rms / 4);
}

}  // namespace
}  // namespace wedge::viewer
