// End-to-end on a real Blender export (tests/tools/blender_scene.py, exported by Blender
// 3.4's stock glTF exporter, installed from Debian by tests/tools/make_blender_export.sh).
// Blender writes "castShadows": 0 for an unticked custom property and puts a light's
// radius on the light's or the node's extras; meshprep must read all of it as meant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cli_runner.h"
#include "formats/shadow_asset.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;

const testing::CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_meshprep_blender");
const fs::path kExport = fs::path(WEDGE_BLENDER_EXPORT_DIR) / "blender_scene.glb";
const fs::path kAddonExport = kExport.parent_path() / "blender_addon_scene.glb";

void expect_near(const std::vector<double>& got, const std::vector<double>& expected,
                 const std::string& what) {
  ASSERT_EQ(got.size(), expected.size()) << what;
  for (size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], expected[i], 1e-6) << what << " " << i;
}

std::vector<std::string> names(const nlohmann::json& list, const char* key = nullptr) {
  std::vector<std::string> result;
  for (const auto& item : list) result.push_back(key ? item[key] : item);
  std::sort(result.begin(), result.end());
  return result;
}

const nlohmann::json& light_named(const nlohmann::json& report, const std::string& name) {
  for (const auto& light : report["lightDetails"])
    if (light["name"] == name) return light;
  throw std::runtime_error("no light " + name);
}

class BlenderExport : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kExport)) << kExport << " is missing: run `make testdata`";
  }
};

TEST_F(BlenderExport, BuildsWithTheIntendedCastersAndRadii) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + kExport.string() +
                              "' -o out --light-radius 0.1 --json out/blender.json",
                          &output),
            0)
      << output;
  const auto report = testing::read_json(kMeshprep.folder() / "out/blender.json")["scenes"][0];
  // castShadows 0 on the Ground object (node extras) and on the Backdrop's mesh data
  // (mesh extras): both are receivers; everything else casts.
  EXPECT_EQ(names(report["meshes"], "name"), (std::vector<std::string>{"Card", "Crate", "Pillar"}));
  EXPECT_EQ(names(report["skippedNoShadows"]), (std::vector<std::string>{"Backdrop", "Ground"}));
  // The radius on the light data, on the object, and nowhere.
  EXPECT_EQ(light_named(report, "Lamp")["radius"], 0.25);
  EXPECT_EQ(light_named(report, "Lamp")["radiusSource"], "light extras.radius");
  EXPECT_DOUBLE_EQ(light_named(report, "Bulb")["radius"].get<double>(), 0.4);
  EXPECT_EQ(light_named(report, "Bulb")["radiusSource"], "node extras.radius");
  EXPECT_EQ(light_named(report, "Plain")["radius"], 0.1);
  EXPECT_EQ(light_named(report, "Plain")["radiusSource"], "--light-radius");
  // Blender's +Y up: the Lamp at Blender (1, 2, 6) is glTF (1, 6, -2).
  EXPECT_EQ(light_named(report, "Lamp")["position"], (std::vector<double>{1, 6, -2}));
  const std::string warnings = report["warnings"].dump();
  EXPECT_NE(warnings.find("light 'Plain'"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("light 'Lamp'"), std::string::npos) << warnings;
  // The Card is one open plane that casts: repair made it a slab, which is flagged.
  EXPECT_NE(warnings.find("mesh 'Card' looks like a receiver"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("mesh 'Crate' looks like"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("mesh 'Pillar' looks like"), std::string::npos) << warnings;

  // The Softbox Empty's extras.wedgeLight (docs/blender.md, "Planar lights"): a 1.2 x
  // 0.8 m rectangle at Blender (0, -1, 3), glTF (0, 3, 1), emitting down (-y).
  const auto& softbox = light_named(report, "Softbox");
  EXPECT_EQ(softbox["shape"], "rect");
  EXPECT_EQ(softbox["texture"], "softbox.png");
  const std::vector<double> centre = softbox["position"], u = softbox["u"], v = softbox["v"],
                            half = softbox["halfSize"];
  const std::vector<double> centre_expected{0, 3, 1}, u_expected{1, 0, 0}, v_expected{0, 0, -1},
      half_expected{0.6, 0.4};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(centre[i], centre_expected[i], 1e-6);
    EXPECT_NEAR(u[i], u_expected[i], 1e-6);
    EXPECT_NEAR(v[i], v_expected[i], 1e-6);
  }
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(half[i], half_expected[i], 1e-6);
  EXPECT_EQ(softbox["range"], 10.0);

  // The asset agrees: three shadow meshes, two receivers, and the radii stored.
  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "out/blender_scene.glb");
  EXPECT_EQ(asset.meshes.size(), 3u);
  EXPECT_EQ(asset.receivers.size(), 2u);
  ASSERT_EQ(asset.lights.size(), 4u);
  const auto rect = std::find_if(asset.lights.begin(), asset.lights.end(), [](const AssetLight& l) {
    return l.shape == AssetLightShape::rect;
  });
  ASSERT_NE(rect, asset.lights.end());
  EXPECT_EQ(rect->texture.file_name, "softbox.png");
  EXPECT_FALSE(rect->texture.png.empty());
  for (const AssetLight& light : asset.lights)
    EXPECT_EQ(light.radius, light_named(report, light.name)["radius"].get<double>()) << light.name;
  EXPECT_EQ(kMeshprep.run("check out/blender_scene.glb", &output), 0) << output;
}

// The same kind of scene made with Blender's own settings alone and exported with the
// add-on (integrations/blender/wedgebake_gltf.py, tests/tools/blender_addon_scene.py):
// Radius, area lights and Visibility > Shadow arrive as the artist set them.
TEST_F(BlenderExport, TheAddonWritesBlendersOwnLightAndShadowSettings) {
  ASSERT_TRUE(fs::exists(kAddonExport)) << kAddonExport << " is missing: run `make testdata`";
  std::string output;
  ASSERT_EQ(
      kMeshprep.run("build '" + kAddonExport.string() + "' -o out --json out/addon.json", &output),
      0)
      << output;
  const auto report = testing::read_json(kMeshprep.folder() / "out/addon.json")["scenes"][0];
  EXPECT_EQ(names(report["meshes"], "name"), (std::vector<std::string>{"Crate"}));
  EXPECT_EQ(names(report["skippedNoShadows"]), (std::vector<std::string>{"Ground"}));
  // No light fell back to --light-radius.
  EXPECT_EQ(report["warnings"].dump().find("--light-radius"), std::string::npos)
      << report["warnings"].dump();

  const auto& lamp = light_named(report, "Lamp");
  EXPECT_EQ(lamp["shape"], "sphere");
  EXPECT_NEAR(lamp["radius"].get<double>(), 0.3, 1e-6);
  EXPECT_EQ(lamp["radiusSource"], "node extras.radius");

  // A 1.2 x 0.8 m rectangle at Blender (0, -1, 3), glTF (0, 3, 1), shining straight down:
  // Blender's size along its local X, size_y along its local Y (glTF -Z).
  const auto& softbox = light_named(report, "Softbox");
  EXPECT_EQ(softbox["shape"], "rect");
  EXPECT_EQ(softbox["texture"], "softbox.png");
  expect_near(softbox["position"], {0, 3, 1}, "Softbox centre");
  expect_near(softbox["u"], {1, 0, 0}, "Softbox u");
  expect_near(softbox["v"], {0, 0, -1}, "Softbox v");
  expect_near(softbox["halfSize"], {0.6, 0.4}, "Softbox half size");

  // A disk of diameter 1 becomes the square of its area, side sqrt(pi) / 2; tilted 0.4 rad
  // about X, its local Y (glTF v) turns from -Z towards +Y. Its custom distance is its range.
  const double half_side = std::sqrt(3.14159265358979323846) / 4;
  const auto& disk = light_named(report, "Disk");
  EXPECT_EQ(disk["shape"], "rect");
  expect_near(disk["position"], {3, 4, 0}, "Disk centre");
  expect_near(disk["halfSize"], {half_side, half_side}, "Disk half size");
  expect_near(disk["u"], {1, 0, 0}, "Disk u");
  expect_near(disk["v"], {0, std::sin(0.4), -std::cos(0.4)}, "Disk v");
  EXPECT_DOUBLE_EQ(disk["range"].get<double>(), 12.0);

  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "out/blender_addon_scene.glb");
  EXPECT_EQ(asset.meshes.size(), 1u);
  EXPECT_EQ(asset.receivers.size(), 1u);
  EXPECT_EQ(asset.lights.size(), 3u);
}

}  // namespace
}  // namespace wedge::meshprep
