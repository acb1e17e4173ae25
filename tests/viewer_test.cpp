// Headless GL (EGL surfaceless, Mesa llvmpipe): the hard stencil shadows against the
// Embree reference and against shadows computed here independently, per pixel, from the
// dumped world positions; the dumps' layout (docs/dumps.md section 8).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/errors.h"
#include "formats/exr_table.h"
#include "formats/image_files.h"
#include "gl_fixture.h"
#include "lutgen/ama4d.h"
#include "lutgen/light_shape.h"
#include "lutgen/sphere3d.h"
#include "meshprep/caster.h"
#include "meshprep/scene_build.h"
#include "scratch_folder.h"
#include "tests/fixtures/asset_fixtures.h"
#include "tests/fixtures/mesh_fixtures.h"
#include "viewer/frame/frame_files.h"
#include "viewer/frame/metrics.h"
#include "viewer/gl/program.h"
#include "viewer/methods/method_registry.h"
#include "viewer/reference/owen_sobol.h"
#include "viewer/reference/traced_visibility.h"
#include "viewer/render.h"
#include "viewer/scene/coverage_table.h"
#include "viewer/scene/culling.h"

namespace wedge::viewer {
namespace {

// A box caster over a ground receiver, with one light above.
ShadowAsset box_over_ground(const std::array<double, 3>& light, double radius) {
  ShadowAsset asset;
  meshprep::CasterReport report;
  asset.meshes.push_back(
      meshprep::prepare_caster("box", testing::box_mesh({-1, 1, -1}, {1, 2, 1}), {}, report));
  asset.receivers.push_back(
      {"ground", {{-8, 0, -8}, {8, 0, -8}, {8, 0, 8}, {-8, 0, 8}}, {{0, 2, 1}, {0, 3, 2}}});
  asset.lights.push_back(testing::sphere_light("light", light, radius, 0, 40));
  asset.tree.bounds = asset.meshes[0].bounds;
  return asset;
}

// Whether the segment from `p` to the light crosses the box [lo, hi].
bool box_blocks(const glm::dvec3& p, const glm::dvec3& light, const glm::dvec3& lo,
                const glm::dvec3& hi) {
  return testing::segment_crosses_box({p.x, p.y, p.z}, {light.x, light.y, light.z},
                                      {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}, 1e-9);
}

// The box under a large light, with its loops baked as meshprep bakes them.
ShadowAsset soft_box_scene() {
  ShadowAsset asset = box_over_ground({0.8, 5, 0.4}, 0.6);
  asset.loops.push_back(meshprep::loop_table(asset.meshes[0], asset.lights[0], 0, 0));
  return asset;
}

// A small wedge-batched view of soft_box_scene()'s shadow.
RenderOptions soft_box_view() {
  RenderOptions options;
  options.width = 96;
  options.height = 72;
  options.camera.eye = {4, 7, 7};
  options.camera.target = {-0.5, 0, -0.5};
  options.method = &find_method("wedge-batched");
  return options;
}

// The 1024-sample Embree reference of `asset` through `options`' camera and size.
FloatImage reference_truth(const ShadowAsset& asset, const GpuScene& scene, RenderOptions options) {
  options.method = &find_method("reference");
  options.settings.samples = 1024;
  return visibility_image(render_frame(asset, scene, options));
}

using HeadlessGl = GlTest;

// The share of surface pixels where `frame` says lit and the independent box test says
// shadowed, or the other way round (pixels within range of nothing are skipped).
double mismatch_against_box(const FrameResult& frame, const glm::dvec3& light) {
  size_t surface = 0, wrong = 0;
  for (size_t p = 0; p < frame.visibility[0].size(); ++p) {
    const glm::dvec3 x(frame.positions[4 * p], frame.positions[4 * p + 1],
                       frame.positions[4 * p + 2]);
    if (std::isnan(x.x)) continue;
    ++surface;
    const bool blocked = box_blocks(x, light, {-1, 1, -1}, {1, 2, 1});
    wrong += (frame.visibility[0][p] < 0.5f) != blocked;
  }
  EXPECT_GT(surface, 1000u);
  return double(wrong) / double(surface);
}

TEST_F(HeadlessGl, RunsOnAnOpenGl45CoreContext) {
  const GLubyte* version = glGetString(GL_VERSION);
  ASSERT_NE(version, nullptr);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(version)).substr(0, 3), "4.5");
  EXPECT_FALSE(context_->renderer().empty());
}

// The KHR_debug callback records GL errors where they happen, and the render path turns
// them into a GraphicsError; the fixture fails any test that leaves one behind.
TEST_F(HeadlessGl, GlErrorsAreCaughtByTheDebugCallback) {
  ASSERT_TRUE(gl_debug_requested());
  glBindTextureUnit(0, 0xdead);  // not a texture name: GL_INVALID_OPERATION
  const std::vector<std::string> errors = take_gl_errors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("GL error"), std::string::npos) << errors[0];
  EXPECT_TRUE(take_gl_errors().empty()) << "taking the errors clears them";
  glBindTextureUnit(0, 0xdead);
  EXPECT_THROW(throw_on_gl_errors("a test"), GraphicsError);
  EXPECT_NO_THROW(throw_on_gl_errors("a test"));
}

// A compile error names the .glsl file and its own line, through embed_shaders.py's
// #line numbering, not the line of the expanded source.
TEST_F(HeadlessGl, ShaderErrorsNameTheGlslFileAndLine) {
  static const std::string_view files[] = {"broken.frag.glsl", "included.glsl"};
  const shaders::StageSource broken{
      "broken.frag.glsl",
      "#version 450 core\n#line 2 0\n// one\n#line 1 1\nfloat f() { return 1.0; }\n"
      "#line 4 0\nvoid main() { float x = ; }\n",
      files};
  try {
    Program program("broken", {shaders::full_screen_vert, broken});
    ADD_FAILURE() << "a syntax error compiled";
  } catch (const GraphicsError& error) {
    EXPECT_NE(std::string(error.what()).find("broken.frag.glsl:4"), std::string::npos)
        << error.what();
  }
  take_gl_errors();
}

TEST_F(HeadlessGl, HardShadowsMatchAnIndependentSegmentTest) {
  const std::array<double, 3> light = {1.5, 6, 0.7};
  const ShadowAsset asset = box_over_ground(light, 0.01);
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.camera.eye = {6, 7, 9};
  options.camera.target = {0, 0, 0};
  const FrameResult frame = render_frame(asset, scene, options);
  ASSERT_EQ(frame.visibility.size(), 1u);
  // Only pixels straddling the shadow's edge may disagree: well under 1% of them.
  EXPECT_LT(mismatch_against_box(frame, {light[0], light[1], light[2]}), 0.01);
  size_t shadowed = 0;
  for (float v : frame.visibility[0]) shadowed += v < 0.5f;
  EXPECT_GT(shadowed, 300u);  // the box's shadow is in view
}

TEST_F(HeadlessGl, ZFailHoldsWithTheEyeInsideTheShadowVolume) {
  const std::array<double, 3> light = {0, 8, 0};
  const ShadowAsset asset = box_over_ground(light, 0.01);
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 96;
  options.height = 96;
  options.camera.eye = {0.2, 0.6, 0.1};  // under the box, inside its shadow volume
  options.camera.target = {3, 0, 2};
  const FrameResult frame = render_frame(asset, scene, options);
  EXPECT_LT(mismatch_against_box(frame, {light[0], light[1], light[2]}), 0.01);
}

TEST_F(HeadlessGl, HardShadowsAgreeWithTheEmbreeReferenceOnAPointLikeLight) {
  const ShadowAsset asset = box_over_ground({-2, 5, 1}, 1e-4);
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 128;
  options.height = 96;
  options.camera.eye = {5, 6, 8};
  options.camera.target = {0, 0, 0};
  const FrameResult hard = render_frame(asset, scene, options);
  options.method = &find_method("reference");
  options.settings.samples = 4;
  const FrameResult reference = render_frame(asset, scene, options);
  const FloatImage dump = visibility_image(reference);
  const ErrorMetrics metrics = compare_visibility(hard, dump, asset.lights, "reference");
  EXPECT_LT(metrics.share_over_0_05, 0.03);
  // Every disagreement sits on the shadow's edge: a pixel whose 8 neighbours are not all
  // of one value in the reference. A wrong volume would disagree in whole regions.
  const auto& truth = reference.visibility[0];
  size_t inner = 0;
  for (int y = 1; y + 1 < hard.height; ++y) {
    for (int x = 1; x + 1 < hard.width; ++x) {
      const size_t p = size_t(y * hard.width + x);
      if (std::isnan(hard.positions[4 * p]) || std::abs(hard.visibility[0][p] - truth[p]) <= 0.05f)
        continue;
      // The box's face z = 1 holds the light's centre: half of the light is above it, which
      // the reference's stratified samples see in every pixel, and hard shadows' tie rule
      // counts as unlit. Not an edge, not a wrong volume: a tie.
      const glm::dvec3 at(hard.positions[4 * p], hard.positions[4 * p + 1],
                          hard.positions[4 * p + 2]);
      const glm::dvec3 normal(hard.normals[4 * p], hard.normals[4 * p + 1],
                              hard.normals[4 * p + 2]);
      if (std::abs(glm::dot(normal, glm::dvec3(-2, 5, 1) - at)) < 1e-3) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          edge |= truth[size_t((y + dy) * hard.width + x + dx)] != truth[p];
      inner += !edge;
    }
  }
  EXPECT_EQ(inner, 0u) << "pixels away from any shadow edge disagree";
  for (float e : reference.standard_error[0]) EXPECT_LE(e, 0.5f);
}

// The accuracy target: wedge-batched with analytic coverage within 0.02 RMS of the
// 1024-sample reference, for a single convex caster over a plane.
TEST_F(HeadlessGl, WedgeBatchedMatchesTheReferenceWithinTwoPercentRms) {
  const ShadowAsset asset = soft_box_scene();
  const GpuScene scene = upload_scene(asset);
  RenderOptions options = soft_box_view();
  const FrameResult wedges = render_frame(asset, scene, options);
  options.method = &find_method("reference");
  options.settings.samples = 1024;
  const FrameResult reference = render_frame(asset, scene, options);
  const FloatImage dump = visibility_image(reference);
  const ErrorMetrics metrics = compare_visibility(wedges, dump, asset.lights, "reference");
  EXPECT_LT(metrics.rms, 0.02);
  // The same with table coverage (the thesis's own 32^3 table, the coarsest there is) and
  // with the solid-angle term.
  const std::filesystem::path table_file = testing::scratch_folder("wedge_accuracy") / "thesis.exr";
  write_exr_table(table_file, sphere3d_to_exr(bake_sphere3d(sphere3d_parameterization("thesis"),
                                                            {32, 32, 32}, PixelStorage::half)));
  CoverageTable table(table_file);
  options.method = &find_method("wedge-batched");
  options.settings.coverage = {CoverageMode::Kind::table, {&table}};
  EXPECT_LT(
      compare_visibility(render_frame(asset, scene, options), dump, asset.lights, "reference").rms,
      0.02);
  options.settings.coverage = {CoverageMode::Kind::solid_angle, {}};
  EXPECT_LT(
      compare_visibility(render_frame(asset, scene, options), dump, asset.lights, "reference").rms,
      0.02);
  std::filesystem::remove(table_file);
  std::printf("single convex caster: wedge-batched RMS %.4f against 1024 samples\n", metrics.rms);
  size_t penumbra = 0;
  for (size_t p = 0; p < wedges.visibility[0].size(); ++p) {
    const float v = wedges.visibility[0][p];
    ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << "pixel " << p << " = " << v;  // no NaN, no overshoot
    penumbra += v > 0.05f && v < 0.95f;
  }
  EXPECT_GT(penumbra, 100u);  // a soft shadow really is in view
  EXPECT_GT(wedges.counters.wedges, 0u);
}

// Every method in the registry, through the one interface: each renders the soft box
// soundly (values in [0, 1], its own name, draw calls only on the GPU), within its
// family's accuracy of the 1024-sample truth, and the same picture over three frames as
// over one (what prepare() builds is reused, not rebuilt or consumed).
TEST_F(HeadlessGl, EveryRegisteredMethodRendersThroughTheOneInterface) {
  const ShadowAsset asset = soft_box_scene();
  const GpuScene scene = upload_scene(asset);
  const FloatImage truth = reference_truth(asset, scene, soft_box_view());
  ASSERT_GE(shadow_methods().size(), 5u);
  for (const MethodEntry& entry : shadow_methods()) {
    SCOPED_TRACE(std::string(entry.name));
    EXPECT_NE(entry.make({}), nullptr);
    EXPECT_EQ(&find_method(entry.name), &entry);
    RenderOptions options = soft_box_view();
    options.method = &entry;
    const FrameResult one = render_frame(asset, scene, options);
    options.frames = 3;
    const FrameResult three = render_frame(asset, scene, options);
    EXPECT_EQ(one.visibility, three.visibility);
    EXPECT_EQ(three.frame_milliseconds.size(), 3u);
    for (const float v : one.visibility[0]) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
    const bool traced = entry.family == MethodFamily::ray_traced;
    EXPECT_EQ(one.counters.draw_calls == 0, traced);
    EXPECT_EQ(one.standard_error.size(), traced ? asset.lights.size() : 0u);
    EXPECT_EQ(one.shadow_milliseconds.empty(), traced);
    const double rms = compare_visibility(one, truth, asset.lights, "truth").rms;
    EXPECT_LT(rms, entry.family == MethodFamily::shadow_volumes ? 0.2 : 0.03);
  }
  try {
    find_method("wedge-bogus");
    ADD_FAILURE() << "an unknown method was found";
  } catch (const UsageError& error) {
    for (const MethodEntry& entry : shadow_methods())
      EXPECT_NE(std::string(error.what()).find(entry.name), std::string::npos) << error.what();
  }
}

// The reference's --trace shadow: its rays meet the casters' shadow meshes. Without a
// proxy that is the render mesh, ray for ray; with one (here a box half the size, inside
// the render box), it lets through light the render mesh blocks and blocks none it lets
// through, while the surfaces shaded stay the render meshes.
TEST_F(HeadlessGl, TheReferenceTracesTheShadowMeshesOnRequest) {
  ShadowAsset asset = soft_box_scene();
  RenderOptions options = soft_box_view();
  options.method = &find_method("reference");
  const auto traced = [&](const ShadowAsset& scene_asset, TracedCasters casters) {
    options.settings.traced_casters = casters;
    const GpuScene scene = upload_scene(scene_asset);
    return render_frame(scene_asset, scene, options);
  };
  const FrameResult truth = traced(asset, TracedCasters::render);
  EXPECT_EQ(traced(asset, TracedCasters::shadow).visibility, truth.visibility);

  AssetMesh& box = asset.meshes[0];
  box.lod = AssetShadowLod{box.positions, box.triangles, 0.25, 0.25};
  for (auto& p : box.positions)  // about the box's centre (0, 1.5, 0)
    p = {0.5f * p[0], 1.5f + 0.5f * (p[1] - 1.5f), 0.5f * p[2]};
  const FrameResult render_traced = traced(asset, TracedCasters::render);
  EXPECT_EQ(render_traced.visibility, truth.visibility);
  const FrameResult proxy_traced = traced(asset, TracedCasters::shadow);
  size_t lighter = 0;
  for (size_t p = 0; p < truth.visibility[0].size(); ++p) {
    ASSERT_GE(proxy_traced.visibility[0][p], truth.visibility[0][p]) << p;
    lighter += proxy_traced.visibility[0][p] > truth.visibility[0][p];
  }
  EXPECT_GT(lighter, truth.visibility[0].size() / 50) << "the smaller box's shadow is smaller";
}

// The truth honours the author: a box marked castShadows false (a receiver) that hangs
// between the light and the floor blocks no ray, so the floor under it is fully lit, as
// every wedge method draws it; the same box as a caster shadows those points, and the
// caster beside it still shadows its own.
TEST(Reference, ANonCasterBetweenTheLightAndTheFloorCastsNothing) {
  const std::array<double, 3> light{0, 6, 0};
  ShadowAsset asset = box_over_ground(light, 0.3);
  const TriangleMesh hanging = testing::box_mesh({2.8, 3, -0.4}, {3.8, 3.4, 0.4});
  AssetReceiver banner{"banner", {}, hanging.triangles};
  for (const auto& p : hanging.positions)
    banner.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
  asset.receivers.push_back(banner);
  // Floor points on the rays from the light's centre through the hanging box's bottom
  // face, and one under the caster box.
  std::vector<float> positions, normals;
  for (const double x : {2.9, 3.3, 3.7})
    for (const double z : {-0.3, 0.0, 0.3}) {
      const double t = light[1] / (light[1] - 3.0);
      positions.insert(positions.end(), {float(x * t), 0, float(z * t), 1});
      normals.insert(normals.end(), {0, 1, 0, 0});
    }
  positions.insert(positions.end(), {0, 0, 0, 1});
  normals.insert(normals.end(), {0, 1, 0, 0});
  const glm::dvec3 eye(0, 10, 10);
  const size_t under_caster = positions.size() / 4 - 1;

  const ReferenceResult traced =
      Reference(asset).visibility(positions, normals, eye, asset.lights[0], 256);
  for (size_t p = 0; p < under_caster; ++p) EXPECT_EQ(traced.visibility[p], 1.0f) << p;
  EXPECT_EQ(traced.visibility[under_caster], 0.0f);

  ShadowAsset cast = asset;
  cast.receivers.pop_back();
  meshprep::CasterReport report;
  cast.meshes.push_back(meshprep::prepare_caster("banner", hanging, {}, report));
  const ReferenceResult blocked =
      Reference(cast).visibility(positions, normals, eye, cast.lights[0], 256);
  for (size_t p = 0; p < under_caster; ++p) EXPECT_LT(blocked.visibility[p], 0.5f) << p;
}

// The reference's samples stratify at every count: the first 2^m points of any pixel's
// scrambled Sobol sequence are a (0, m, 2)-net, one point in each of the 2^m dyadic boxes
// of every shape 2^-a x 2^-(m - a); and distinct pixels get distinct points.
TEST(Reference, SamplesAreAScrambledNetAtEveryPowerOfTwo) {
  for (const std::uint32_t pixel : {0u, 1u, 4711u}) {
    for (int m = 0; m <= 8; ++m) {
      const std::uint32_t count = 1u << m;
      for (int a = 0; a <= m; ++a) {
        std::vector<int> boxes(count, 0);
        for (std::uint32_t i = 0; i < count; ++i) {
          const auto [u, v] = OwenSobol(pixel)(i);
          ASSERT_GE(u, 0.0);
          ASSERT_LT(v, 1.0);
          const auto column = std::uint32_t(u * double(1u << a));
          const auto row = std::uint32_t(v * double(1u << (m - a)));
          ++boxes[(row << a) | column];
        }
        for (int in_box : boxes)
          ASSERT_EQ(in_box, 1) << "pixel " << pixel << ", m " << m << ", a " << a;
      }
    }
  }
  EXPECT_NE(OwenSobol(0)(3), OwenSobol(1)(3));
}

// The reference converges: on the overlap scene its error against 16384 rays falls with
// every step in the count, squares or not (a jittered grid gave 512 rays more error than
// 256 on an overlap-heavy scene).
TEST_F(HeadlessGl, TheReferenceErrorFallsWithEveryStepInTheCount) {
  meshprep::SceneReport report;
  const ShadowAsset asset =
      meshprep::build_scene(WEDGE_DATA_DIR "/scenes/stability_overlap.gltf", {}, report);
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  options.camera.eye = {3, 4.5, 5};
  options.camera.target = {0, 0.5, 0};
  options.method = &find_method("reference");
  options.settings.samples = 16384;
  const FloatImage truth = visibility_image(render_frame(asset, scene, options));
  double previous = 1;
  for (const int samples : {48, 64, 96, 128, 256, 384, 512, 1024}) {
    options.settings.samples = samples;
    const double rms =
        compare_visibility(render_frame(asset, scene, options), truth, asset.lights, "truth").rms;
    std::printf("reference-%d: RMS %.5f against 16384 rays\n", samples, rms);
    EXPECT_LT(rms, previous) << samples;
    previous = rms;
  }
}

// soft_box_scene()'s box cast by `proxy` as a shadow proxy inside it, as meshprep
// --shadow-lod stores one: the box stays the render mesh, and the adjacency, shadow mesh
// and loops come from the proxy.
ShadowAsset soft_box_cast_by(const TriangleMesh& proxy) {
  ShadowAsset asset = soft_box_scene();
  AssetMesh& box = asset.meshes[0];
  box.lod = AssetShadowLod{box.positions, box.triangles, 0.25, 0.25};
  box.positions.clear();
  for (const auto& p : proxy.positions)
    box.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
  box.triangles = proxy.triangles;
  meshprep::CasterReport report;
  meshprep::add_caster_tables(box, box.name, false, report);
  asset.loops = {meshprep::loop_table(box, asset.lights[0], 0, 0)};
  return asset;
}

// Pixel `p`'s surface point in `frame`, and how far `light`'s centre lies above its
// tangent plane on the side the eye at `eye` sees (negative below); none where nothing is
// hit.
struct SeenSurface {
  glm::dvec3 point;
  double light_height = 0;
};
std::optional<SeenSurface> seen_surface(const FrameResult& frame, size_t p, const glm::dvec3& light,
                                        const glm::dvec3& eye) {
  const glm::dvec3 x(frame.positions[4 * p], frame.positions[4 * p + 1],
                     frame.positions[4 * p + 2]);
  if (std::isnan(x.x)) return std::nullopt;
  glm::dvec3 n(frame.normals[4 * p], frame.normals[4 * p + 1], frame.normals[4 * p + 2]);
  if (glm::dot(n, eye - x) < 0) n = -n;
  return SeenSurface{x, glm::dot(glm::normalize(n), light - x)};
}

// With a proxy of half the box's size, the box's faces turned from the light are no
// longer in any volume where the light's rays from them miss the proxy, so the volumes'
// count leaves them lit. The light lies wholly below their horizon: every method with the
// horizon clip must darken them all the same (its geometry shader once dropped them, as
// the count darkens them when the shadow mesh is the render mesh), and `hard`, whose lit
// pixels must face the light's centre.
TEST_F(HeadlessGl, NoFaceTheLightIsWhollyBelowIsLitOverAShadowProxy) {
  const ShadowAsset asset =
      soft_box_cast_by(testing::box_mesh({-0.5, 1.25, -0.5}, {0.5, 1.75, 0.5}));
  const GpuScene scene = upload_scene(asset);
  RenderOptions options = soft_box_view();
  options.camera.eye = {-5, 3, 3};  // the box's -x and +z faces, turned from the light
  options.camera.target = {0, 1.5, 0};
  const glm::dvec3 light(0.8, 5, 0.4), eye(-5, 3, 3);
  const double radius = 0.6;
  for (const char* method : {"hard", "wedge-loop", "wedge-batched", "wedge-fused"}) {
    options.method = &find_method(method);
    const FrameResult frame = render_frame(asset, scene, options);
    size_t below = 0;
    for (size_t p = 0; p < frame.visibility[0].size(); ++p) {
      const std::optional<SeenSurface> seen = seen_surface(frame, p, light, eye);
      if (!seen || seen->light_height > -1.01 * radius) continue;  // not wholly below
      ++below;
      ASSERT_EQ(frame.visibility[0][p], 0.0f) << method << ", pixel " << p;
    }
    EXPECT_GT(below, 300u) << method;
  }
}

// A proxy face through the lit surface (a vertex the sink held, a contact kept at full
// detail) is another triangle through the same points: its depth rounds a step either
// side of the surface's. Here the proxy is the box itself with each face split at its
// centroid, coplanar with every render face; no pixel of a face the light is wholly
// above may be counted in the box's own shadow (the box is convex).
TEST_F(HeadlessGl, AProxyFaceThroughTheLitSurfaceLeavesItLit) {
  const TriangleMesh box = testing::box_mesh({-1, 1, -1}, {1, 2, 1});
  TriangleMesh split;
  split.positions = box.positions;
  for (const auto& t : box.triangles) {
    const auto& a = box.positions[t[0]];
    const auto& b = box.positions[t[1]];
    const auto& c = box.positions[t[2]];
    const auto centroid = static_cast<std::uint32_t>(split.positions.size());
    split.positions.push_back(
        {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3});
    for (int k = 0; k < 3; ++k) split.triangles.push_back({t[k], t[(k + 1) % 3], centroid});
  }
  const ShadowAsset asset = soft_box_cast_by(split);
  const GpuScene scene = upload_scene(asset);
  RenderOptions options = soft_box_view();
  options.width = 320;
  options.height = 240;
  const glm::dvec3 light(0.8, 5, 0.4), eye = options.camera.eye;
  for (const char* method : {"hard", "wedge-batched", "wedge-fused"}) {
    options.method = &find_method(method);
    const FrameResult frame = render_frame(asset, scene, options);
    size_t lit = 0;
    for (size_t p = 0; p < frame.visibility[0].size(); ++p) {
      const std::optional<SeenSurface> seen = seen_surface(frame, p, light, eye);
      if (!seen || seen->point.y < 0.5) continue;     // the box only
      if (seen->light_height < 1.01 * 0.6) continue;  // not wholly above
      ++lit;
      ASSERT_EQ(frame.visibility[0][p], 1.0f) << method << ", pixel " << p;
    }
    EXPECT_GT(lit, 1000u) << method;
  }
}

// The thesis's own algorithm as the baseline: four draws per wedge (two per split half),
// its per-edge lightPlane projection, and a larger error than wedge-batched's common plane.
TEST_F(HeadlessGl, WedgeThesisDrawsFourTimesPerWedgeAndTrailsWedgeBatched) {
  const ShadowAsset asset = soft_box_scene();
  const GpuScene scene = upload_scene(asset);
  RenderOptions options = soft_box_view();
  const FloatImage truth = reference_truth(asset, scene, options);
  options.method = &find_method("wedge-thesis");
  const FrameResult thesis = render_frame(asset, scene, options);
  options.method = &find_method("wedge-batched");
  const FrameResult batched = render_frame(asset, scene, options);
  ASSERT_GT(thesis.counters.wedges, 0u);
  // Per light: the volumes' float count, then 4 draws per wedge (or one for all, and the
  // horizon clip).
  EXPECT_EQ(thesis.counters.draw_calls, 1 + 4 * thesis.counters.wedges);
  EXPECT_EQ(batched.counters.draw_calls, 3u);
  const ErrorMetrics thesis_error = compare_visibility(thesis, truth, asset.lights, "truth");
  const ErrorMetrics batched_error = compare_visibility(batched, truth, asset.lights, "truth");
  EXPECT_LT(thesis_error.rms, 0.05);
  EXPECT_LT(batched_error.rms, thesis_error.rms);
  for (float v : thesis.visibility[0]) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

// The per-loop algorithm of thesis 4.4 on a convex caster: three draws for its one loop
// (volume count, wedges, coverage transfer) and the horizon clip, whatever its wedge
// count, and as accurate as wedge-batched against the 1024-sample reference.
TEST_F(HeadlessGl, WedgeLoopDrawsThreeTimesPerConvexLoopAndMatchesTheReference) {
  const ShadowAsset asset = soft_box_scene();
  ASSERT_EQ(asset.loops[0].flags.size(), 1u);
  ASSERT_TRUE(asset.loops[0].flags[0] & 1);  // one convex loop
  const GpuScene scene = upload_scene(asset);
  RenderOptions options = soft_box_view();
  const FloatImage truth = reference_truth(asset, scene, options);
  options.method = &find_method("wedge-loop");
  const FrameResult loop = render_frame(asset, scene, options);
  options.method = &find_method("wedge-batched");
  const FrameResult batched = render_frame(asset, scene, options);
  EXPECT_EQ(loop.counters.draw_calls, 4u);
  EXPECT_EQ(loop.counters.wedges, batched.counters.wedges);
  const ErrorMetrics loop_error = compare_visibility(loop, truth, asset.lights, "truth");
  const ErrorMetrics batched_error = compare_visibility(batched, truth, asset.lights, "truth");
  EXPECT_LT(loop_error.rms, 0.02);
  EXPECT_LT(loop_error.rms, batched_error.rms + 0.002);
  size_t differing = 0;
  for (size_t p = 0; p < loop.visibility[0].size(); ++p) {
    ASSERT_TRUE(loop.visibility[0][p] >= 0.0f && loop.visibility[0][p] <= 1.0f);
    differing += std::abs(loop.visibility[0][p] - batched.visibility[0][p]) > 0.02f;
  }
  EXPECT_LT(differing, loop.visibility[0].size() / 200);  // under 0.5% of pixels
}

// All wedges of a light go in one instanced draw: the draw calls do not grow with the
// number of silhouette edges.
TEST_F(HeadlessGl, WedgeBatchedDrawCallsDoNotGrowWithTheWedgeCount) {
  auto draw_calls = [&](const TriangleMesh& caster) {
    ShadowAsset asset = box_over_ground({0.5, 6, 0.3}, 0.4);
    meshprep::CasterReport report;
    asset.meshes[0] = meshprep::prepare_caster("caster", caster, {}, report);
    asset.loops.push_back(meshprep::loop_table(asset.meshes[0], asset.lights[0], 0, 0));
    const GpuScene scene = upload_scene(asset);
    RenderOptions options;
    options.width = 32;
    options.height = 24;
    options.camera.eye = {4, 7, 7};
    options.method = &find_method("wedge-batched");
    const FrameResult frame = render_frame(asset, scene, options);
    return std::make_pair(frame.counters.draw_calls, frame.counters.wedges);
  };
  const auto box = draw_calls(testing::box_mesh({-1, 1, -1}, {1, 2, 1}));
  const auto ball = draw_calls(testing::sphere_mesh({0, 2, 0}, 1, 24, 48));
  EXPECT_GT(ball.second, 5 * box.second);  // many more wedges
  EXPECT_EQ(ball.first, box.first);        // the same draw calls
}

// --coverage with a sphere3d table gives what the analytic E gives, within the table's
// own error (angle-sorted 32^3: 0.002 per edge); the thesis's table, with its 0.25 worst
// case, strays further.
TEST_F(HeadlessGl, TableCoverageMatchesTheAnalyticTermWithinTheTablesError) {
  const ShadowAsset asset = soft_box_scene();
  const GpuScene scene = upload_scene(asset);
  RenderOptions options = soft_box_view();
  const FrameResult analytic = render_frame(asset, scene, options);
  const std::filesystem::path folder = testing::scratch_folder("wedge_tables");
  auto deviation = [&](const std::string& name, const ExrTable& image) {
    const std::filesystem::path file = folder / (name + ".exr");
    write_exr_table(file, image);
    CoverageTable table(file);
    options.settings.coverage = {CoverageMode::Kind::table, {&table}};
    const FrameResult looked_up = render_frame(asset, scene, options);
    options.settings.coverage = {};
    double worst = 0, squared = 0;
    for (size_t p = 0; p < analytic.visibility[0].size(); ++p) {
      const double d = std::abs(double(looked_up.visibility[0][p]) - analytic.visibility[0][p]);
      worst = std::max(worst, d);
      squared += d * d;
    }
    return std::make_pair(worst, std::sqrt(squared / double(analytic.visibility[0].size())));
  };
  auto sphere3d = [](const std::string& param) {
    return sphere3d_to_exr(
        bake_sphere3d(sphere3d_parameterization(param), {32, 32, 32}, PixelStorage::half));
  };
  const auto sorted = deviation("angle-sorted", sphere3d("angle-sorted"));
  const auto thesis = deviation("thesis", sphere3d("thesis"));
  EXPECT_LT(sorted.first, 0.01);
  EXPECT_GT(thesis.second, sorted.second);
  // The 4D table of AAM03 at 32^4, nearest in A: per edge it errs by up to 0.23 (RMS
  // 0.009, docs/accuracy.md); on this frame it stays well inside that.
  const auto disk = make_light_shape("disk", nullptr);
  const auto ama4d = deviation("ama4d", ama4d_to_exr(bake_ama4d(*disk, 32, PixelStorage::half)));
  std::printf("max/RMS from analytic: angle-sorted %.4f/%.5f, thesis %.4f/%.5f, ama4d %.4f/%.5f\n",
              sorted.first, sorted.second, thesis.first, thesis.second, ama4d.first, ama4d.second);
  EXPECT_GT(ama4d.second, sorted.second);  // really looked up, not the analytic term
  EXPECT_LT(ama4d.second, 0.004);
  EXPECT_LT(ama4d.first, 0.1);
  // The new 4D layout holds the disk term to its stored precision.
  const auto sector = deviation("sector", ama4d_to_exr(bake_ama4d(*disk, 8, PixelStorage::half,
                                                                  Ama4dLayout::sector_triangle)));
  EXPECT_LT(sector.first, 0.01);
  EXPECT_LT(sector.second, ama4d.second);
  // A table for another light shape serves none of this scene's lights: refused.
  const auto rect = make_light_shape("rect", nullptr);
  const std::filesystem::path rect_file = folder / "rect.exr";
  write_exr_table(rect_file, ama4d_to_exr(bake_ama4d(*rect, 4, PixelStorage::half)));
  EXPECT_THROW(require_table_serves_a_light(CoverageTable{rect_file}, asset), InputError);
  std::filesystem::remove_all(folder);
}

// Beyond the thesis: E measured in solid angle (the cap the light subtends), as the truth
// measures it. Under a large light whose sphere stays clear of the caster's face planes
// (so the one silhouette from the centre holds), it beats the common plane's flat disk.
TEST_F(HeadlessGl, SolidAngleCoverageBeatsTheFlatDiskUnderALargeLight) {
  ShadowAsset asset;
  meshprep::CasterReport report;
  asset.meshes.push_back(meshprep::prepare_caster(
      "slab", testing::box_mesh({-1.5, 1, -1.5}, {1.5, 1.6, 1.5}), {}, report));
  asset.receivers.push_back(
      {"ground", {{-8, 0, -8}, {8, 0, -8}, {8, 0, 8}, {-8, 0, 8}}, {{0, 2, 1}, {0, 3, 2}}});
  asset.lights.push_back(testing::sphere_light("light", {0, 5, 0}, 1.2, 0, 40));
  asset.tree.bounds = asset.meshes[0].bounds;
  asset.loops.push_back(meshprep::loop_table(asset.meshes[0], asset.lights[0], 0, 0));
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 96;
  options.height = 72;
  options.camera.eye = {4.5, 3, 1.5};  // close over the penumbra beside the slab
  options.camera.target = {2.2, 0, 0.5};
  const FloatImage truth = reference_truth(asset, scene, options);
  options.method = &find_method("wedge-batched");
  const ErrorMetrics disk =
      compare_visibility(render_frame(asset, scene, options), truth, asset.lights, "truth");
  options.settings.coverage.kind = CoverageMode::Kind::solid_angle;
  const ErrorMetrics solid =
      compare_visibility(render_frame(asset, scene, options), truth, asset.lights, "truth");
  EXPECT_LT(solid.rms, disk.rms);
  EXPECT_LT(solid.rms, 0.01);
  std::printf("large light: disk RMS %.4f, solid-angle RMS %.4f\n", disk.rms, solid.rms);
}

TEST(Culling, FrustumPlanesHoldWhatTheCameraSees) {
  Camera camera;
  camera.eye = {0, 0, 5};
  camera.target = {0, 0, 0};
  const meshprep::Frustum frustum = frustum_planes(camera.view_projection(1.0));
  EXPECT_EQ(frustum.size(), 5u);  // the infinite projection has no far plane
  auto inside = [&](glm::dvec3 p) {
    for (const auto& plane : frustum)
      if (plane.normal[0] * p.x + plane.normal[1] * p.y + plane.normal[2] * p.z + plane.d < 0)
        return false;
    return true;
  };
  EXPECT_TRUE(inside({0, 0, 0}));
  EXPECT_TRUE(inside({0, 0, -1e6}));  // however far
  EXPECT_FALSE(inside({0, 0, 6}));    // behind the eye
  EXPECT_FALSE(inside({10, 0, 0}));   // beside the 50 degree cone at distance 5
}

// Culling (thesis 5.4) drops what cannot matter and changes no visible pixel.
TEST_F(HeadlessGl, CullingDropsVolumesOutOfViewAndKeepsThePicture) {
  ShadowAsset asset = box_over_ground({0, 6, 0}, 0.01);
  meshprep::CasterReport report;
  // A second box far behind the camera, its shadow thrown further away still.
  asset.meshes.push_back(
      meshprep::prepare_caster("behind", testing::box_mesh({-1, 1, 30}, {1, 2, 32}), {}, report));
  asset.tree.bounds.add(asset.meshes[1].bounds);
  // A small lamp far to the side, out of view with its whole sphere of influence.
  asset.lights.push_back(testing::sphere_light("lamp", {-60, 2, 0}, 0.1, 3, 3));
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 96;
  options.height = 72;
  options.camera.eye = {0, 7, 12};
  options.camera.target = {0, 0, 0};
  const FrameResult culled = render_frame(asset, scene, options);
  options.culling = false;
  const FrameResult full = render_frame(asset, scene, options);
  EXPECT_EQ(culled.counters.lights_culled, 1u);
  EXPECT_EQ(culled.counters.volumes_outside_view, 1u);  // the box behind the camera
  EXPECT_LT(culled.counters.shadow_volume_triangles, full.counters.shadow_volume_triangles);
  EXPECT_EQ(culled.visibility[0], full.visibility[0]);  // the sun's picture is unchanged
}

TEST_F(HeadlessGl, DumpsFollowTheContract) {
  const ShadowAsset asset = box_over_ground({1, 6, 1}, 0.25);
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  options.camera.eye = {5, 6, 8};
  const FrameResult frame = render_frame(asset, scene, options);
  const std::filesystem::path folder = testing::scratch_folder("wedge_view");
  write_visibility_dump(folder / "vis.exr", frame, asset, "hard", "box.glb");
  write_position_dump(folder / "pos.exr", frame, asset, "hard", "box.glb");
  write_screenshot(folder / "shot.png", frame, asset);
  const FloatImage vis = read_float_exr(folder / "vis.exr");
  const FloatImage pos = read_float_exr(folder / "pos.exr");
  EXPECT_EQ(vis.channel_names, std::vector<std::string>{"V0"});
  EXPECT_EQ(pos.channel_names, (std::vector<std::string>{"X", "Y", "Z"}));
  EXPECT_EQ(vis.width, 64);
  EXPECT_EQ(pos.height, 48);
  EXPECT_EQ(vis.attributes.at("wedge.method"), "hard");
  EXPECT_EQ(pos.attributes.at("wedge.scene"), "box.glb");
  const auto lights = nlohmann::json::parse(vis.attributes.at("wedge.lights"));
  EXPECT_EQ(lights[0]["center"], nlohmann::json::array({1, 6, 1}));
  EXPECT_EQ(lights[0]["radius"], 0.25);
  // Background pixels (the sky in the top row) hold NaN; the ground at the bottom does not.
  EXPECT_TRUE(std::isnan(pos.channels[0][0]) && std::isnan(pos.channels[1][0]) &&
              std::isnan(pos.channels[2][0]));
  const size_t bottom = size_t(63 / 2 + 47 * 64);
  EXPECT_FALSE(std::isnan(pos.channels[1][bottom]));
  EXPECT_NEAR(pos.channels[1][bottom], 0, 1e-4);  // on the ground plane y = 0
  EXPECT_TRUE(std::filesystem::file_size(folder / "shot.png") > 100);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace wedge::viewer
