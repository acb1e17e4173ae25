// `lutgen fit --for ASSET`: the tables an asset's lights need and no
// more, each meeting the target, and the manifest that names them.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/errors.h"
#include "core/sha256.h"
#include "lutgen/fit_for_asset.h"
#include "meshprep/scene_build.h"
#include "scratch_folder.h"
#include "tests/fixtures/asset_fixtures.h"

namespace wedge {
namespace {

ShadowAsset built(const std::string& scene) {
  meshprep::SceneReport report;
  return meshprep::build_scene(WEDGE_DATA_DIR "/scenes/" + scene, {}, report);
}

FitOptions quick_fit() {
  FitOptions options;
  options.max_error = 0.02;
  options.max_sphere_size = 16;
  options.max_ama_size = 12;
  options.verify.random_points = 5000;
  return options;
}

TEST(FitForAsset, OneTablePerLightShapeAndTextureEachMeetingTheTarget) {
  // The courtyard softbox: a sphere light (the sun) and a textured rectangle (the softbox).
  const ShadowAsset softbox = built("courtyard_softbox.gltf");
  const FitOptions options = quick_fit();
  size_t tried = 0;
  const std::vector<AssetTableFit> fits = fit_tables_for_asset(softbox, options, [&] { ++tried; });
  EXPECT_EQ(tried, asset_fit_candidates(softbox));
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(fits[0].shape, "disk");
  EXPECT_EQ(fits[0].chosen.kind, "sphere3d");
  EXPECT_EQ(fits[1].shape, "textured");
  EXPECT_EQ(fits[1].chosen.kind, "ama4d");
  EXPECT_EQ(fits[1].texture_sha256, softbox.lights[1].texture.sha256);
  for (const AssetTableFit& fit : fits) {
    EXPECT_TRUE(fit.chosen.met);
    EXPECT_LE(fit.chosen.report.max_error(), options.max_error) << fit.shape;
    ASSERT_EQ(fit.lights.size(), 1u);
  }
  EXPECT_EQ(fits[0].lights[0], softbox.lights[0].name);
  EXPECT_EQ(fits[1].lights[0], softbox.lights[1].name);

  // Written: the two tables and the manifest, nothing else.
  const std::filesystem::path folder = testing::scratch_folder("fit_for_asset");
  const nlohmann::json manifest =
      write_asset_tables(fits, "courtyard_softbox.glb", options, folder);
  std::set<std::string> written;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    written.insert(entry.path().filename().string());
  EXPECT_EQ(written,
            (std::set<std::string>{fits[0].file_name(), fits[1].file_name(), "tables.json"}));
  ASSERT_EQ(manifest["tables"].size(), 2u);
  for (size_t t = 0; t < fits.size(); ++t) {
    EXPECT_EQ(manifest["tables"][t]["file"], fits[t].file_name());
    EXPECT_EQ(manifest["tables"][t]["lights"][0], fits[t].lights[0]);
    EXPECT_LE(manifest["tables"][t]["maxAbsError"].get<double>(), options.max_error);
  }
}

TEST(FitForAsset, AUniformRectangleGetsARectTable) {
  const ShadowAsset rect = built("stability_rect_edge_on.gltf");
  ASSERT_EQ(rect.lights.size(), 1u);
  ASSERT_EQ(rect.lights[0].shape, AssetLightShape::rect);
  const std::vector<AssetTableFit> fits = fit_tables_for_asset(rect, quick_fit(), [] {});
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0].shape, "rect");
  EXPECT_EQ(fits[0].chosen.light, "rect");
}

// A window light at 1/256: no table of at most 2 MiB meets it, so the manifest marks the
// light exact (its E from the texels in the shader) and no table is written for it.
TEST(FitForAsset, AHardEdgedTextureNoTableReachesIsMarkedExact) {
  const std::filesystem::path folder = testing::scratch_folder("fit_for_asset_window");
  ShadowAsset window = built("courtyard_softbox.gltf");
  AssetLight& light = window.lights[1];
  light.texture.png = testing::window_png(folder);
  light.texture.sha256 = sha256_hex(light.texture.png.data(), light.texture.png.size());
  FitOptions options = quick_fit();
  options.max_error = 1.0 / 256;
  options.max_sphere_size = 24;
  options.verify.random_points = 200000;  // the default: fewer points miss the worst edges
  options.max_ama_size = 40;              // past 2 MiB (32^4 HALF texels alone fill it)
  const std::vector<AssetTableFit> fits = fit_tables_for_asset(window, options, [] {});
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_FALSE(fits[0].exact);
  EXPECT_TRUE(fits[1].exact);
  const nlohmann::json manifest = write_asset_tables(fits, "window.glb", options, folder / "out");
  ASSERT_EQ(manifest["tables"].size(), 2u);
  const auto& exact = manifest["tables"][1];
  EXPECT_EQ(exact["kind"], "exact");
  EXPECT_EQ(exact["textureSha256"], light.texture.sha256);
  EXPECT_EQ(exact["lights"][0], light.name);
  EXPECT_FALSE(exact.contains("file"));
  size_t written = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder / "out"))
    written += entry.path().extension() == ".exr";
  EXPECT_EQ(written, 1u);  // the sun's sphere3d table only
}

TEST(FitForAsset, RefusesAnAssetWithoutLightsAndATargetNoTableMeets) {
  ShadowAsset dark = built("stability_rect_edge_on.gltf");
  FitOptions options = quick_fit();
  options.max_error = 1e-9;
  EXPECT_THROW(fit_tables_for_asset(dark, options, [] {}), VerificationError);
  dark.lights.clear();
  EXPECT_THROW(fit_tables_for_asset(dark, quick_fit(), [] {}), InputError);
}

}  // namespace
}  // namespace wedge
