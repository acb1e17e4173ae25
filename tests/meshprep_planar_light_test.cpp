// Planar lights through meshprep (docs/scenes.md section 9, formats/WEDGE_shadow_asset.md
// version 2): a node's extras.wedgeLight placed by its world matrix, its PNG embedded,
// culling by the rectangle's bounds and lit half-space, loops from its centre, the
// asset's round trip and the Khronos validator, version 1 still read, and the refusals.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/file_io.h"
#include "core/sha256.h"
#include "formats/shadow_asset.h"
#include "gltf_fixture.h"
#include "meshprep/asset_check.h"
#include "meshprep/scene_build.h"
#include "scratch_folder.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;

fs::path folder() {
  static const fs::path path = [] {
    const fs::path made = testing::scratch_folder("wedge_planar_light");
    fs::copy_file(WEDGE_DATA_DIR "/textures/softbox.png", made / "softbox.png",
                  fs::copy_options::overwrite_existing);
    return made;
  }();
  return path;
}

// A crate under the light, one above it (behind its plane), and the light: local X scaled
// by 2, local Y onto world -Z, so local -Z (the emission) is world -Y.
const std::string kLightMatrix = R"("matrix":[2,0,0,0, 0,0,-1,0, 0,1,0,0, 0.5,4,0,1])";

fs::path write_scene(const std::string& name, const std::string& light_fields) {
  const fs::path file = folder() / name;
  testing::write_gltf_parts(file, {{"under", testing::box_mesh({-0.5, 1, -0.5}, {0.5, 2, 0.5}), ""},
                                   {"above", testing::box_mesh({-0.5, 6, -0.5}, {0.5, 7, 0.5}), ""},
                                   {"softbox", {}, "," + light_fields}});
  return file;
}

const std::string kSoftboxExtras =
    R"("extras":{"wedgeLight":{"shape":"rect","size":[1.2,0.8],"texture":"softbox.png","range":20}})";

ShadowAsset build(const fs::path& file) {
  SceneReport report;
  return build_scene(file, {}, report);
}

TEST(PlanarLightAsset, PlacesTheRectangleEmbedsItsTextureAndCullsBehindIt) {
  const ShadowAsset asset = build(write_scene("softbox.gltf", kLightMatrix + "," + kSoftboxExtras));
  ASSERT_EQ(asset.lights.size(), 1u);
  const AssetLight& light = asset.lights[0];
  EXPECT_EQ(light.shape, AssetLightShape::rect);
  EXPECT_EQ(light.position, (std::array<double, 3>{0.5, 4, 0}));
  EXPECT_EQ(light.axis_u, (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(light.axis_v, (std::array<double, 3>{0, 0, -1}));
  EXPECT_EQ(light.half_size, (std::array<double, 2>{1.2, 0.4}));  // width 1.2 scaled by 2
  EXPECT_DOUBLE_EQ(light.radius, std::hypot(1.2, 0.4));
  EXPECT_EQ(light.range, 20);
  EXPECT_EQ(light.texture.file_name, "softbox.png");
  EXPECT_EQ(light.texture.png, read_file_bytes(folder() / "softbox.png"));
  EXPECT_EQ(light.texture.sha256, sha256_of_file(folder() / "softbox.png"));
  // Loops only for the crate on the lit side, taken from the light's centre.
  ASSERT_EQ(asset.loops.size(), 1u);
  EXPECT_EQ(asset.meshes[asset.loops[0].mesh].name, "under");
  EXPECT_EQ(asset.loops[0],
            loop_table(asset.meshes[asset.loops[0].mesh], light, 0, asset.loops[0].mesh));
  EXPECT_EQ(asset.loops[0].flags.size(), 1u);  // a box has one convex silhouette
  EXPECT_TRUE(check_asset(asset).failures.empty());
}

TEST(PlanarLightAsset, RoundTripsAsVersionTwoAndPassesTheKhronosValidator) {
  ShadowAsset asset = build(write_scene("round.gltf", kLightMatrix + "," + kSoftboxExtras));
  asset.generator = "wedgebake test";
  const fs::path file = folder() / "round.glb";
  write_shadow_asset(asset, file, {});
  EXPECT_EQ(read_shadow_asset(file), asset);
  const fs::path report = folder() / "round.validator.json";
  const std::string command = "NODE_PATH='" WEDGE_NODE_MODULES "' node '" WEDGE_TOOLS_DIR
                              "/validate_gltf.js' '" +
                              file.string() + "' > '" + report.string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "report in " << report;
  std::ifstream in(report);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"numErrors\": 0"), std::string::npos) << text.substr(0, 2000);
  // The validator saw the embedded PNG for what it is.
  EXPECT_NE(text.find("image/png"), std::string::npos) << text.substr(0, 2000);
}

// A texture's recorded SHA-256 is what tables are matched by: an asset whose hash was
// edited, or whose embedded PNG does not decode, is refused on read, so check, fit --for
// and the viewer all refuse it, naming the texture.
TEST(PlanarLightAsset, AnEditedTextureHashOrACorruptPngIsRefused) {
  const ShadowAsset built = build(write_scene("hash.gltf", kLightMatrix + "," + kSoftboxExtras));
  ShadowAsset edited = built;
  edited.lights[0].texture.sha256 = std::string(64, '0');
  const fs::path file = folder() / "hash.glb";
  write_shadow_asset(edited, file, {});
  try {
    read_shadow_asset(file);
    ADD_FAILURE() << "an edited hash was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("but the embedded PNG's SHA-256 is"),
              std::string::npos)
        << error.what();
  }
  ShadowAsset corrupt = built;
  std::vector<std::uint8_t>& png = corrupt.lights[0].texture.png;
  png.resize(png.size() / 2);  // the signature stays, the image data is cut
  corrupt.lights[0].texture.sha256 = sha256_hex(png.data(), png.size());
  write_shadow_asset(corrupt, file, {});
  try {
    read_shadow_asset(file);
    ADD_FAILURE() << "a corrupt PNG was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("softbox.png"), std::string::npos) << error.what();
  }
}

// A version 1 asset (sphere lights, no "shape") still reads.
TEST(PlanarLightAsset, VersionOneAssetsStillRead) {
  ShadowAsset asset = build(WEDGE_DATA_DIR "/scenes/courtyard.gltf");
  AssetWriteOptions stored;  // version 3's layout, as version 1 stored it
  stored.layout = ShadowMeshLayout::stored;
  std::vector<std::uint8_t> bytes = encode_shadow_asset(asset, stored);
  std::string text(bytes.begin(), bytes.end());
  const auto replace_all = [&](const std::string& from, const std::string& to) {
    ASSERT_EQ(from.size(), to.size());
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
      text.replace(at, from.size(), to);
  };
  replace_all("\"version\":3", "\"version\":1");
  replace_all("\"shape\":\"sphere\"", "\"shapX\":\"sphere\"");
  bytes.assign(text.begin(), text.end());
  const ShadowAsset old = decode_shadow_asset(bytes.data(), bytes.size(), "v1.glb");
  EXPECT_EQ(old.lights, asset.lights);
  EXPECT_EQ(old.loops, asset.loops);
}

void expect_refused(const std::string& name, const std::string& light_fields,
                    const std::string& needle) {
  try {
    build(write_scene(name, light_fields));
    ADD_FAILURE() << "accepted " << light_fields;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("'softbox'"), std::string::npos) << error.what();
  }
}

TEST(PlanarLightAsset, RefusesSkewedMirroredAndUnsandboxedLights) {
  const std::string rect = R"("extras":{"wedgeLight":{"shape":"rect","size":[1,1]}})";
  expect_refused("skew.gltf", R"("matrix":[1,0,0,0, 0.3,1,0,0, 0,0,1,0, 0,4,0,1],)" + rect,
                 "not orthogonal");
  expect_refused("mirror.gltf", R"("matrix":[-1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,4,0,1],)" + rect,
                 "mirrors");
  expect_refused("outside.gltf",
                 kLightMatrix + R"(,"extras":{"wedgeLight":{"shape":"rect","size":[1,1],)"
                                R"("texture":"../../etc/passwd"}})",
                 "outside the glTF's folder");
  std::ofstream(folder() / "fake.png") << "not a png at all";
  expect_refused("fake.gltf",
                 kLightMatrix + R"(,"extras":{"wedgeLight":{"shape":"rect","size":[1,1],)"
                                R"("texture":"fake.png"}})",
                 "not a PNG");
  expect_refused("size.gltf",
                 kLightMatrix + R"(,"extras":{"wedgeLight":{"shape":"rect","size":[1,-2]}})",
                 "size[1]");
  expect_refused("shape.gltf", kLightMatrix + R"(,"extras":{"wedgeLight":{"shape":"tube"}})",
                 "shape");
}

// Lights the viewer's float arithmetic cannot hold: a size of 1.7e308 or 1e30, a matrix
// whose w is 0 (the position divides by it) or a translation of 1e300. Each is refused,
// naming the node, for rectangles and spheres alike.
TEST(PlanarLightAsset, RefusesLightsBeyondFloatReach) {
  expect_refused(
      "huge.gltf",
      kLightMatrix + R"(,"extras":{"wedgeLight":{"shape":"rect","size":[1.7e308,1.7e308]}})",
      "too large");
  expect_refused("large.gltf",
                 kLightMatrix + R"(,"extras":{"wedgeLight":{"shape":"rect","size":[1e30,1e30]}})",
                 "too large");
  expect_refused("w0.gltf",
                 R"("matrix":[1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,4,0,0],)"
                 R"("extras":{"wedgeLight":{"shape":"rect","size":[1,1]}})",
                 "world position");
  expect_refused("far.gltf",
                 R"("matrix":[1,0,0,0, 0,0,-1,0, 0,1,0,0, 1e300,4,0,1],)"
                 R"("extras":{"wedgeLight":{"shape":"rect","size":[1,1]}})",
                 "world position");
  expect_refused(
      "far_sphere.gltf",
      R"("translation":[0,1e300,0],"extras":{"wedgeLight":{"shape":"sphere","radius":0.5}})",
      "world position");
  expect_refused(
      "big_sphere.gltf",
      R"("translation":[0,4,0],"extras":{"wedgeLight":{"shape":"sphere","radius":1e30}})",
      "too large");
}

// {"shape": "sphere", "radius": r} stands in for a KHR_lights_punctual point light.
TEST(PlanarLightAsset, ASphereWedgeLightIsASphereLight) {
  const ShadowAsset asset = build(write_scene(
      "sphere.gltf",
      R"("translation":[0,4,0],"extras":{"wedgeLight":{"shape":"sphere","radius":0.3}})"));
  ASSERT_EQ(asset.lights.size(), 1u);
  EXPECT_EQ(asset.lights[0].shape, AssetLightShape::sphere);
  EXPECT_EQ(asset.lights[0].radius, 0.3);
  EXPECT_EQ(asset.loops.size(), 2u);  // a sphere light lights both crates
}

}  // namespace
}  // namespace wedge::meshprep
