// One notion of a valid shadow mesh: every real model that meshprep builds with its
// defaults (models of Debian's libcgal-demo and assimp-testmodels that nobody here made,
// and planted pinches and slivers of our own), `meshprep check` accepts, and every
// method renders, wedge-fused included, close to the Embree truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "formats/scene_import.h"
#include "gl_fixture.h"
#include "meshprep/asset_check.h"
#include "meshprep/scene_build.h"
#include "scene_fixture.h"
#include "tests/fixtures/mesh_fixtures.h"
#include "viewer/frame/metrics.h"
#include "viewer/methods/method_registry.h"
#include "viewer/render.h"

namespace wedge::viewer {
namespace {

namespace fs = std::filesystem;

// Two unit boxes sharing one edge (four faces on it), and a box whose front face bulges
// to a vertex 1e-9 m past its top edge, bridged by a sliver that the stored floats
// flatten: what repair must split apart and what it must remove before storing.
std::vector<std::pair<std::string, TriangleMesh>> own_models() {
  TriangleMesh pinched = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  const TriangleMesh second = testing::box_mesh({1, 1, 0}, {2, 2, 1});
  std::vector<std::uint32_t> remap;
  for (const auto& p : second.positions) {
    const auto it = std::find(pinched.positions.begin(), pinched.positions.end(), p);
    remap.push_back(static_cast<std::uint32_t>(it - pinched.positions.begin()));
    if (it == pinched.positions.end()) pinched.positions.push_back(p);
  }
  for (const auto& t : second.triangles)
    pinched.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  TriangleMesh sliver;
  sliver.positions = {{1, 1, 1}, {2, 1, 1}, {2, 2, 1},
                      {1, 2, 1}, {1, 1, 2}, {2, 1, 2},
                      {2, 2, 2}, {1, 2, 2}, {1.5, 2 + 1e-9, 1 - 1e-9}};
  sliver.triangles = {{0, 2, 1}, {0, 3, 8}, {0, 8, 2}, {3, 2, 8}, {3, 7, 6}, {3, 6, 2}, {4, 5, 6},
                      {4, 6, 7}, {0, 1, 5}, {0, 5, 4}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return {{"pinched_boxes", pinched}, {"float_sliver", sliver}};
}

// The meshes of `model` scaled to stand 1 m tall (or wide) on a 6 m ground that casts
// nothing, as one glTF scene, under one 0.4 m light up and to the side; built by meshprep
// with its defaults.
ShadowAsset model_scene(const std::string& name, const std::vector<TriangleMesh>& meshes) {
  Aabb box;
  for (const TriangleMesh& mesh : meshes)
    for (const auto& p : mesh.positions) box.add(p);
  double size = 0;
  for (int a = 0; a < 3; ++a) size = std::max(size, box.max[a] - box.min[a]);
  std::vector<testing::GltfPart> parts;
  for (size_t m = 0; m < meshes.size(); ++m) {
    TriangleMesh placed = meshes[m];
    for (auto& p : placed.positions)
      p = {(p[0] - (box.min[0] + box.max[0]) / 2) / size, (p[1] - box.min[1]) / size + 0.2,
           (p[2] - (box.min[2] + box.max[2]) / 2) / size};
    parts.push_back({"part" + std::to_string(m), placed, ""});
  }
  parts.push_back(testing::ground_part(-3, -3, 3, 3));
  return testing::build_parts("wedge_real_models", name, parts,
                              {testing::sphere_light_at("light", {1.2, 3.0, 0.9}, 0.4)});
}

// Builds `meshes` as a scene, checks it as `meshprep check` does, and renders it with
// every registered method; wedge-fused must stay near the 256-ray reference.
void expect_every_method_renders(const std::string& name, const std::vector<TriangleMesh>& meshes) {
  const ShadowAsset asset = model_scene(name, meshes);
  ASSERT_FALSE(asset.meshes.empty());
  const meshprep::AssetCheck check = meshprep::check_asset(asset);
  EXPECT_TRUE(check.failures.empty()) << check.failures.front();
  const GpuScene scene = upload_scene(asset);
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  options.camera.eye = {2.0, 2.2, 2.4};
  options.camera.target = {0, 0.4, 0};
  options.settings.samples = 256;
  std::optional<FrameResult> truth;
  for (const MethodEntry& entry : shadow_methods()) {
    SCOPED_TRACE(std::string(entry.name));
    options.method = &entry;
    FrameResult frame;
    ASSERT_NO_THROW(frame = render_frame(asset, scene, options));
    ASSERT_EQ(frame.visibility.size(), 1u);
    size_t outside = 0;
    for (float v : frame.visibility[0]) outside += !(v >= 0.0f && v <= 1.0f);
    EXPECT_EQ(outside, 0u);
    if (entry.family == MethodFamily::ray_traced) truth = std::move(frame);
  }
  ASSERT_TRUE(truth.has_value());
  options.method = &find_method("wedge-fused");
  const ErrorMetrics fused = compare_visibility(render_frame(asset, scene, options),
                                                visibility_image(*truth), asset.lights, "truth");
  std::printf("%s: %zu casters, wedge-fused RMS %.4f, %.2f%% of pixels over 0.05\n", name.c_str(),
              asset.meshes.size(), fused.rms, 100 * fused.share_over_0_05);
  EXPECT_LT(fused.rms, 0.05);
}

class RealModelRendering : public GlTest, public ::testing::WithParamInterface<std::string> {};
using OwnModelRendering = GlTest;

TEST_P(RealModelRendering, EveryMethodRendersWhatBuilds) {
  const fs::path input = fs::path(WEDGE_TESTDATA_DIR) / GetParam();
  ASSERT_TRUE(fs::exists(input)) << input << " is missing: run `make testdata`";
  std::vector<TriangleMesh> meshes;
  for (const ImportedMesh& mesh : import_scene(input, {}).meshes) meshes.push_back(mesh.mesh);
  expect_every_method_renders(input.stem().string(), meshes);
}

INSTANTIATE_TEST_SUITE_P(
    RealModels, RealModelRendering,
    ::testing::Values("assimp/WusonOBJ.obj", "assimp/Wuson.ply", "assimp/Wuson.off",
                      "assimp/Wuson.stl", "assimp/sphereWithHole.stl", "assimp/concave_polygon.obj",
                      "assimp/regr01.obj", "assimp/spider.obj", "assimp/Spider_binary.stl",
                      "assimp/cube_binary.ply", "assimp/2CylinderEngine.glb",
                      "meshes/mesh_with_border.off", "meshes/cube-ouvert.off",
                      "meshes/open_cube.off", "meshes/fold.off", "meshes/blobby_3cc.off",
                      "meshes/quads_to_stitch.off", "meshes/degtri_sliding.off",
                      "meshes/tetra_intersected_by_triangle.off", "meshes/tet-shuffled.off",
                      "meshes/couplingdown.off", "meshes/knot1.off"),
    [](const ::testing::TestParamInfo<std::string>& param) {
      std::string name = param.param;
      std::replace_if(
          name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
      return name;
    });

TEST_F(OwnModelRendering, PinchesAndSliversRenderWithEveryMethod) {
  for (const auto& [name, mesh] : own_models()) {
    SCOPED_TRACE(name);
    expect_every_method_renders(name, {mesh});
  }
}

}  // namespace
}  // namespace wedge::viewer
