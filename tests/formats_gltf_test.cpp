// glTF 2.0 import (tinygltf): hierarchy and transforms, several primitives, lights, the
// castShadows flag, Draco primitives, and refusals of hostile files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"
#include "core/errors.h"
#include "formats/scene_import.h"

namespace wedge {
namespace {

namespace fs = std::filesystem;

const ImportedMesh& mesh_named(const ImportedScene& scene, const std::string& name) {
  for (const auto& mesh : scene.meshes)
    if (mesh.name == name) return mesh;
  throw std::runtime_error("no mesh " + name);
}

std::array<double, 6> bounds_of(const TriangleMesh& mesh) {
  std::array<double, 6> b = {1e9, 1e9, 1e9, -1e9, -1e9, -1e9};
  for (const auto& p : mesh.positions)
    for (int a = 0; a < 3; ++a) b[a] = std::min(b[a], p[a]), b[a + 3] = std::max(b[a + 3], p[a]);
  return b;
}

TEST(GltfImport, FlattensTheCourtyardHierarchy) {
  const ImportedScene scene = import_scene(WEDGE_DATA_DIR "/scenes/courtyard.gltf", {});
  ASSERT_EQ(scene.meshes.size(), 5u);
  EXPECT_FALSE(mesh_named(scene, "ground").casts_shadows);
  // The crate's six faces come in two primitives; merged and welded they close the box.
  const TriangleMesh& crate = mesh_named(scene, "crate").mesh;
  EXPECT_EQ(crate.triangles.size(), 12u);
  EXPECT_EQ(crate.positions.size(), 8u);
  EXPECT_EQ(crate.boundary_edges(), 0u);
  // Rotated 45 degrees about y and moved to (-2, 0.5, 0).
  const auto b = bounds_of(crate);
  EXPECT_NEAR(b[0], -2 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(b[3], -2 + std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(b[1], 0, 1e-12);
  EXPECT_NEAR(b[4], 1, 1e-12);
  // Scaled by 2 about (12, 1, -9).
  const auto far = bounds_of(mesh_named(scene, "crate_far").mesh);
  EXPECT_NEAR(far[0], 11, 1e-12);
  EXPECT_NEAR(far[5], -8, 1e-12);
  // The wall's column-major matrix: scale 1.5, then translate z by -3.
  const auto wall = bounds_of(mesh_named(scene, "wall").mesh);
  EXPECT_NEAR(wall[4], 1.5, 1e-12);
  EXPECT_NEAR(wall[2], -3 - 1.5, 1e-12);
  EXPECT_NEAR(wall[5], -3 + 1.5, 1e-12);
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].name, "sun");
  EXPECT_EQ(scene.lights[0].position, (std::array<double, 3>{4, 12, 3}));
  EXPECT_EQ(scene.lights[0].radius, 0.5);
  EXPECT_EQ(scene.lights[0].range, 0);
  EXPECT_EQ(scene.lights[1].name, "lamp");
  EXPECT_EQ(scene.lights[1].range, 6);
  EXPECT_EQ(scene.lights[1].radius, 0.15);
}

class GltfFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("wedge_gltf_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // A glTF with one triangle list of a unit tetrahedron in an embedded buffer, and the
  // `nodes`, `extensions` and `extra` parts given by the test.
  // `mesh_fields` and `primitive_fields` are extra members (",\"extras\":...") of the mesh
  // and of its primitive.
  fs::path write(const std::string& nodes, const std::string& extra = "",
                 const std::string& mode = "4", const std::string& mesh_fields = "",
                 const std::string& primitive_fields = "") {
    // 4 float3 positions (48 bytes) then 12 uint16 indices (24 bytes), base64.
    const std::string buffer =
        "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/"
        "AAACAAEAAAABAAMAAAADAAIAAQACAAMA";
    const fs::path file = folder_ / "scene.gltf";
    std::ofstream(file)
        << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
        << R"("nodes":)" << nodes << ","
        << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":)" << mode
        << primitive_fields << "}]" << mesh_fields << "}],"
        << R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)"
        << R"({"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}],)"
        << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":24}],)"
        << R"("buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" << buffer
        << R"("}])" << extra << "}";
    return file;
  }

  std::string import_error(const fs::path& file) {
    try {
      import_scene(file, {});
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }

  fs::path folder_;
};

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.positions[t[0]];
    const auto& b = mesh.positions[t[1]];
    const auto& c = mesh.positions[t[2]];
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0])) /
         6;
  }
  return v;
}

// A glTF with no scenes, which glTF 2.0 (3.5.1) has treated as a library of entities, is
// built whole, every root node, with a warning that says so.
TEST_F(GltfFiles, AFileWithoutScenesBuildsEveryRootNodeAndSaysSo) {
  const fs::path file = write(R"([{"name":"a","mesh":0},{"name":"b","mesh":0,"children":[2]},)"
                              R"({"name":"c","mesh":0,"translation":[3,0,0]}])");
  std::string text = testing::read_bytes(file);
  const std::string scenes = R"("scene":0,"scenes":[{"nodes":[0]}],)";
  text.erase(text.find(scenes), scenes.size());
  std::ofstream(file) << text;
  const ImportedScene scene = import_scene(file, {});
  ASSERT_EQ(scene.meshes.size(), 3u);  // a, b and c, the child of b
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("no scenes (glTF 2.0 3.5.1: a library of entities); every "
                                   "root node is built"),
            std::string::npos)
      << scene.warnings[0];
}

TEST_F(GltfFiles, MirroredNodesKeepTheirFacesOutward) {
  const ImportedScene plain = import_scene(write(R"([{"mesh":0}])"), {});
  const ImportedScene mirrored = import_scene(write(R"([{"mesh":0,"scale":[-1,1,1]}])"), {});
  EXPECT_NEAR(signed_volume(plain.meshes[0].mesh), 1.0 / 6, 1e-12);
  // A negative determinant flips the winding (glTF 2.0 3.7.4); the importer flips it back.
  EXPECT_NEAR(signed_volume(mirrored.meshes[0].mesh), 1.0 / 6, 1e-12);
}

TEST_F(GltfFiles, HonoursCastShadowsAndReadsLightDefaults) {
  const std::string lights =
      R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[{"type":"point","range":4}]}})";
  ImportOptions options;
  options.default_light_radius = 0.25;
  const ImportedScene scene = import_scene(
      write(
          R"([{"mesh":0,"children":[1]},{"translation":[0,5,0],"extensions":{"KHR_lights_punctual":{"light":0}}}])",
          lights),
      options);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].radius, 0.25);
  EXPECT_EQ(scene.lights[0].range, 4);
  EXPECT_EQ(scene.lights[0].position, (std::array<double, 3>{0, 5, 0}));
  const ImportedScene off =
      import_scene(write(R"([{"mesh":0,"extras":{"castShadows":false}}])"), {});
  EXPECT_FALSE(off.meshes[0].casts_shadows);
}

// What DCC tools write for castShadows: JSON booleans, and Blender's integers 0 and 1, on
// the node, the mesh or the primitive; false at any of them wins. Anything else warns,
// names the object, and casts.
TEST_F(GltfFiles, ReadsCastShadowsAsBooleansOrZeroAndOneAtEveryLevel) {
  auto casts = [&](const std::string& node_extras, const std::string& mesh_fields,
                   const std::string& primitive_fields) {
    return import_scene(write(R"([{"mesh":0,"name":"thing")" + node_extras + "}]", "", "4",
                              mesh_fields, primitive_fields),
                        {})
        .meshes[0]
        .casts_shadows;
  };
  EXPECT_TRUE(casts("", "", ""));
  EXPECT_FALSE(casts(R"(,"extras":{"castShadows":0})", "", ""));
  EXPECT_FALSE(casts(R"(,"extras":{"castShadows":0.0})", "", ""));
  EXPECT_FALSE(casts("", R"(,"extras":{"castShadows":false})", ""));
  EXPECT_FALSE(casts("", R"(,"extras":{"castShadows":0})", ""));
  EXPECT_FALSE(casts("", "", R"(,"extras":{"castShadows":0})"));
  EXPECT_TRUE(casts(R"(,"extras":{"castShadows":1})", R"(,"extras":{"castShadows":true})", ""));
  // false wins over true, whichever level says which.
  EXPECT_FALSE(casts(R"(,"extras":{"castShadows":1})", "", R"(,"extras":{"castShadows":0})"));
  EXPECT_FALSE(casts(R"(,"extras":{"castShadows":false})", R"(,"extras":{"castShadows":1})", ""));

  for (const std::string bad : {R"("no")", "2", R"({"value":0})", "-1", "0.5"}) {
    const ImportedScene scene = import_scene(
        write(R"([{"mesh":0,"name":"thing","extras":{"castShadows":)" + bad + "}}]"), {});
    EXPECT_TRUE(scene.meshes[0].casts_shadows) << bad;
    ASSERT_EQ(scene.warnings.size(), 1u) << bad;
    EXPECT_NE(scene.warnings[0].find("scene.gltf: node 0 'thing': extras.castShadows is "),
              std::string::npos)
        << scene.warnings[0];
    EXPECT_NE(scene.warnings[0].find("assumed it casts shadows"), std::string::npos);
  }
  const ImportedScene on_mesh = import_scene(
      write(R"([{"mesh":0}])", "", "4", R"(,"name":"body","extras":{"castShadows":"off"})"), {});
  ASSERT_EQ(on_mesh.warnings.size(), 1u);
  EXPECT_NE(on_mesh.warnings[0].find("mesh 0 'body': extras.castShadows is \"off\""),
            std::string::npos)
      << on_mesh.warnings[0];
}

// castShadows is inherited down the node tree: false on a parent (what gltfpack -kn keeps
// when it merges the meshes below a node) makes every mesh under it a receiver, however
// deep, and a child's true cannot undo it; siblings outside the subtree still cast.
TEST_F(GltfFiles, CastShadowsFalseOnAParentHoldsForEveryNodeBelowIt) {
  const ImportedScene scene =
      import_scene(write(R"([{"name":"group","extras":{"castShadows":false},"children":[1]},)"
                         R"({"name":"middle","children":[2,3]},{"mesh":0,"name":"deep"},)"
                         R"({"mesh":0,"name":"insists","extras":{"castShadows":true}},)"
                         R"({"mesh":0,"name":"outside"}])"),
                   {});
  // Only node 0 is a scene root here; the scene below lists the outside node too.
  ASSERT_EQ(scene.meshes.size(), 2u);
  for (const ImportedMesh& mesh : scene.meshes) EXPECT_FALSE(mesh.casts_shadows) << mesh.name;
  const ImportedScene flagged_middle = import_scene(
      write(R"([{"name":"root","children":[1,4]},)"
            R"({"name":"middle","extras":{"castShadows":0},"children":[2,3]},)"
            R"({"mesh":0,"name":"deep"},{"mesh":0,"name":"insists","extras":{"castShadows":1}},)"
            R"({"mesh":0,"name":"outside"}])"),
      {});
  ASSERT_EQ(flagged_middle.meshes.size(), 3u);
  for (const ImportedMesh& mesh : flagged_middle.meshes)
    EXPECT_EQ(mesh.casts_shadows, mesh.name == "outside") << mesh.name;
}

// A glTF 1.0 file is named as such, whether JSON (asset.version "1.0", or objects keyed by
// name as 1.0 has them) or binary (KHR_binary_glTF's container version 1).
TEST_F(GltfFiles, AGltf1FileIsNamedAsUnsupported) {
  const fs::path versioned = folder_ / "old.gltf";
  std::ofstream(versioned) << R"({"asset":{"version":"1.0"},"meshes":{"box":{"primitives":[]}}})";
  const fs::path unversioned = folder_ / "older.gltf";
  std::ofstream(unversioned) << R"({"meshes":{"box":{"primitives":[]}},"scene":"defaultScene"})";
  const fs::path binary = folder_ / "old.glb";
  std::ofstream(binary, std::ios::binary)
      << std::string("glTF\x01\0\0\0\x18\0\0\0\x02\0\0\0\0\0\0\0{}  ", 24);
  for (const fs::path& file : {versioned, unversioned, binary}) {
    const std::string error = import_error(file);
    EXPECT_NE(error.find(file.filename().string() + ": glTF 1.0"), std::string::npos) << error;
    EXPECT_NE(error.find("re-export it as glTF 2.0"), std::string::npos) << error;
  }
}

// A light's radius on the node's extras wins over the light's own; with neither, the
// default applies and a warning names the light.
TEST_F(GltfFiles, ReadsTheLightRadiusFromTheNodeOrTheLightAndWarnsOnTheDefault) {
  const std::string lights =
      R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)"
      R"({"type":"point","extras":{"radius":0.25}},{"type":"point"}]}})";
  ImportOptions options;
  options.default_light_radius = 0.125;
  const ImportedScene scene = import_scene(
      write(
          R"([{"mesh":0,"children":[1,2,3]},)"
          R"({"name":"on_light","extensions":{"KHR_lights_punctual":{"light":0}}},)"
          R"({"name":"on_node","extras":{"radius":0.5},"extensions":{"KHR_lights_punctual":{"light":0}}},)"
          R"({"name":"nowhere","extensions":{"KHR_lights_punctual":{"light":1}}}])",
          lights),
      options);
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].radius, 0.25);
  EXPECT_EQ(scene.lights[0].radius_source, "light extras.radius");
  EXPECT_EQ(scene.lights[1].radius, 0.5);
  EXPECT_EQ(scene.lights[1].radius_source, "node extras.radius");
  EXPECT_EQ(scene.lights[2].radius, 0.125);
  EXPECT_EQ(scene.lights[2].radius_source, "--light-radius");
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("light 'nowhere'"), std::string::npos) << scene.warnings[0];
  EXPECT_NE(scene.warnings[0].find("--light-radius 0.125 m"), std::string::npos)
      << scene.warnings[0];
  // A radius that is there but not a positive number is an error, not a default.
  const std::string bad =
      R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[{"type":"point"}]}})";
  const std::string error = import_error(write(
      R"([{"mesh":0,"children":[1]},{"name":"l","extras":{"radius":"big"},"extensions":{"KHR_lights_punctual":{"light":0}}}])",
      bad));
  EXPECT_NE(error.find("node 1 'l': extras.radius must be a positive number"), std::string::npos)
      << error;
}

TEST_F(GltfFiles, RefusesHostileAndBrokenFiles) {
  EXPECT_NE(import_error(write(R"([{"mesh":0,"children":[0]}])")).find("cycle"), std::string::npos);
  EXPECT_NE(import_error(write(R"([{"mesh":7}])")).find("mesh 7 does not exist"),
            std::string::npos);
  const fs::path file = folder_ / "external.gltf";
  std::ofstream(file)
      << R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":8,"uri":"../../../../etc/passwd"}]})";
  EXPECT_NE(import_error(file).find("etc/passwd"), std::string::npos)
      << import_error(file);  // refused, named
  const fs::path empty = folder_ / "empty.glb";
  std::ofstream(empty) << "";
  EXPECT_NE(import_error(empty).find("empty.glb"), std::string::npos);
  ImportOptions tight;
  tight.max_triangles = 2;
  try {
    import_scene(write(R"([{"mesh":0}])"), tight);
    FAIL() << "the triangle limit was not enforced";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("exceed --max-triangles 2"), std::string::npos);
  }
}

TEST_F(GltfFiles, ReadsTriangleStrips) {
  // As a strip, the 12 indices make 10 triangles, 4 of them degenerate (repeated index).
  const ImportedScene strip = import_scene(write(R"([{"mesh":0}])", "", "5"), {});
  EXPECT_EQ(strip.meshes[0].mesh.triangles.size(), 10u);
}

}  // namespace
}  // namespace wedge
