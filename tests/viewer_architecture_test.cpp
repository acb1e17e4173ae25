// Real architectural CAD: the IFC building AC14-FZK-Haus of Debian's assimp-testmodels,
// converted to glTF 2.0 by assimp's own command-line tool, on a wide ground, under a low
// sun and under a 3 m soft light. meshprep's default build must succeed (its window panes,
// open walls and T-junction slivers closed or thickened), `meshprep check` must accept it,
// and wedge-fused must render it within 0.03 penumbra RMS, with at most 1% of pixels off
// by more than 0.05, of the visibility traced through every one of the model's own
// triangles (not the repaired meshes the asset stores).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "formats/scene_import.h"
#include "gl_fixture.h"
#include "meshprep/asset_check.h"
#include "scene_fixture.h"
#include "viewer/reference/traced_visibility.h"
#include "viewer/render.h"

namespace wedge::viewer {
namespace {

namespace fs = std::filesystem;

// The building's meshes as imported (world space), and the ground that receives: 80 m
// square, 1 cm under the terrain's top so the two never tie.
std::vector<testing::GltfPart> building_on_ground(const std::vector<ImportedMesh>& meshes) {
  std::vector<testing::GltfPart> parts;
  for (const ImportedMesh& mesh : meshes) parts.push_back({mesh.name, mesh.mesh, ""});
  parts.push_back(testing::ground_part(-34, -45, 46, 35, -0.01));
  return parts;
}

// The truth's occluders: every triangle of the export as it was read, before repair.
ShadowAsset original_triangles(const std::vector<ImportedMesh>& meshes) {
  ShadowAsset truth;
  for (const ImportedMesh& mesh : meshes) {
    AssetMesh occluder;
    occluder.name = mesh.name;
    for (const auto& p : mesh.mesh.positions) {
      occluder.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
      occluder.bounds.add(p);
    }
    occluder.triangles = mesh.mesh.triangles;
    truth.meshes.push_back(std::move(occluder));
  }
  return truth;
}

struct Measured {
  double penumbra_rms = 0, share_over_0_05 = 0;
  size_t penumbra = 0, surface = 0;
};

using Architecture = GlTest;

// One light: the default build, the check, wedge-fused against the original triangles.
Measured measure(const std::string& name, const ImportedLight& light, const Camera& camera) {
  const fs::path export_file = fs::path(WEDGE_TESTDATA_DIR) / "derived/fzk_haus.glb";
  EXPECT_TRUE(fs::exists(export_file)) << export_file << " is missing: run `make testdata`";
  const std::vector<ImportedMesh> meshes = import_scene(export_file, {}).meshes;
  const ShadowAsset asset =
      testing::build_parts("wedge_architecture", name, building_on_ground(meshes), {light});
  EXPECT_EQ(asset.meshes.size(), meshes.size()) << "every part casts";
  const meshprep::AssetCheck check = meshprep::check_asset(asset);
  EXPECT_TRUE(check.failures.empty()) << check.failures.front();

  const GpuScene gpu = upload_scene(asset);
  RenderOptions render;
  render.width = 160;
  render.height = 120;
  render.camera = camera;
  render.method = &find_method("wedge-fused");
  const FrameResult frame = render_frame(asset, gpu, render);
  const ReferenceResult truth =
      Reference(original_triangles(meshes))
          .visibility(frame.positions, frame.normals, camera.eye, asset.lights[0], 1024);
  Measured measured;
  double squares = 0;
  size_t over = 0;
  for (size_t p = 0; p < truth.visibility.size(); ++p) {
    if (std::isnan(frame.positions[4 * p])) continue;
    const double off = double(frame.visibility[0][p]) - truth.visibility[p];
    ++measured.surface;
    over += std::abs(off) > 0.05;
    if (truth.visibility[p] > 0 && truth.visibility[p] < 1) {
      ++measured.penumbra;
      squares += off * off;
    }
  }
  measured.penumbra_rms = std::sqrt(squares / double(std::max<size_t>(1, measured.penumbra)));
  measured.share_over_0_05 = double(over) / double(std::max<size_t>(1, measured.surface));
  std::printf("%s: %zu casters, %zu penumbra pixels of %zu: RMS %.4f, %.2f%% over 0.05\n",
              name.c_str(), asset.meshes.size(), measured.penumbra, measured.surface,
              measured.penumbra_rms, 100 * measured.share_over_0_05);
  return measured;
}

// The sun 15 degrees over the horizon, 300 m away, 0.53 degrees across (radius 1.39 m);
// the camera looks down on the far end of the roof's 24 m shadow, where its penumbra is
// widest (22 cm). Measured: penumbra RMS 0.0086, no pixel off by more than 0.05.
TEST_F(Architecture, LowSun) {
  const double elevation = 15 * std::acos(-1.0) / 180, distance = 300;
  const std::array<double, 3> sun{6 + distance * std::cos(elevation) * 0.8,
                                  distance * std::sin(elevation),
                                  -5 + distance * std::cos(elevation) * 0.6};
  Camera camera;
  camera.eye = {-2, 11, -4};
  camera.target = {-12, 0, -19};
  const Measured sun_light = measure("sun", testing::sphere_light_at("sun", sun, 1.39), camera);
  EXPECT_GT(sun_light.penumbra, 200u);
  EXPECT_LE(sun_light.penumbra_rms, 0.03);
  EXPECT_LE(sun_light.share_over_0_05, 0.01);
}

// A 3 m soft light (radius 1.5 m) 9 m up beside the house. Measured: penumbra RMS 0.0119,
// 0.02% of pixels off by more than 0.05 (0.043 and 3.5% with the control variate's fixed
// slope, whose noise the roof's stacked layers multiply).
TEST_F(Architecture, SoftLight) {
  Camera camera;
  camera.eye = {26, 18, 16};
  camera.target = {0, 0, -12};
  const Measured soft = measure("soft", testing::sphere_light_at("soft", {16, 9, 7}, 1.5), camera);
  EXPECT_GT(soft.penumbra, 1000u);
  EXPECT_LE(soft.penumbra_rms, 0.03);
  EXPECT_LE(soft.share_over_0_05, 0.01);
}

}  // namespace
}  // namespace wedge::viewer
