// `meshprep plan` (meshprep/build_plan.h): the Ninja file it writes, run by Debian's
// ninja-build, builds the same bytes as `meshprep build`, reruns only the jobs whose
// inputs changed, and survives paths with spaces.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "cli_runner.h"
#include "gltf_fixture.h"
#include "meshprep/build_plan.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;

const testing::CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_meshprep_plan");
const std::string kFlags = "--light 0.5,4,0.5,0.3";

// Runs ninja on the plan in the working folder; returns its exit code and output.
int ninja(std::string& output) {
  const fs::path log = kMeshprep.folder() / "ninja.log";
  const std::string command = "cd '" + kMeshprep.folder().string() +
                              "' && ninja -f build.ninja > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  output = read_bytes(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write_parts(const fs::path& file, double size) {
  testing::write_gltf_parts(file, {{"box", testing::box_mesh({0, 0, 0}, {size, 1, 1}), ""},
                                   {"ring", testing::torus_mesh(2, 0.5, 16, 8), ""}});
}

TEST(BuildPlan, NinjaBuildsWhatMeshprepBuildsAndRerunsOnlyChangedScenes) {
  fs::create_directories(kMeshprep.folder() / "in put");
  const fs::path parts = kMeshprep.folder() / "in put" / "parts scene.gltf";
  write_parts(parts, 1);
  const std::string inputs = "'" WEDGE_DATA_DIR "/scenes/courtyard_softbox.gltf' '" +
                             parts.string() + "' '" WEDGE_DATA_DIR "/meshes/l_prism.off'";
  std::string output;
  ASSERT_EQ(kMeshprep.run("plan " + inputs + " -o build.ninja --assets assets --cache cache " +
                              "--build-flags '" + kFlags + "'",
                          &output),
            0)
      << output;
  ASSERT_EQ(ninja(output), 0) << output;
  EXPECT_NE(output.find("[3/3]"), std::string::npos) << output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o direct " + kFlags, &output), 0) << output;
  for (const char* asset : {"courtyard_softbox.glb", "parts scene.glb", "l_prism.glb"})
    EXPECT_EQ(read_bytes(kMeshprep.folder() / "assets" / asset),
              read_bytes(kMeshprep.folder() / "direct" / asset))
        << asset;
  ASSERT_EQ(ninja(output), 0) << output;
  EXPECT_NE(output.find("no work to do"), std::string::npos) << output;
  // The parts' external .bin is a dependency: changing the mesh reruns that job alone.
  write_parts(parts, 2);
  ASSERT_EQ(ninja(output), 0) << output;
  EXPECT_NE(output.find("[1/1]"), std::string::npos) << output;
  EXPECT_NE(output.find("parts scene.gltf"), std::string::npos) << output;
}

TEST(BuildPlan, ListsAGltfsExternalFilesAsDependencies) {
  const fs::path scene = kMeshprep.folder() / "deps.gltf";
  write_parts(scene, 1);
  const std::vector<fs::path> files = input_dependencies(scene);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].lexically_normal(), fs::absolute(kMeshprep.folder() / "deps.gltf.bin"));
  EXPECT_TRUE(input_dependencies(WEDGE_DATA_DIR "/meshes/l_prism.off").empty());
}

// A buffer URI is percent-encoded (glTF 2.0, 2.8): "enc%20b.bin" is the file "enc b.bin",
// which the plan lists and ninja then finds, building what meshprep builds.
TEST(BuildPlan, APercentEncodedBufferUriIsTheFileItNames) {
  const fs::path scene = kMeshprep.folder() / "enc.gltf";
  write_parts(scene, 1);
  fs::rename(kMeshprep.folder() / "enc.gltf.bin", kMeshprep.folder() / "enc b.bin");
  std::string text = read_bytes(scene);
  text.replace(text.find("enc.gltf.bin"), std::string("enc.gltf.bin").size(), "enc%20b.bin");
  std::ofstream(scene) << text;
  const std::vector<fs::path> files = input_dependencies(scene);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].filename(), "enc b.bin");
  std::string output;
  ASSERT_EQ(kMeshprep.run("plan enc.gltf -o build.ninja --assets enc_assets --cache enc_cache "
                          "--build-flags '" +
                              kFlags + "'",
                          &output),
            0)
      << output;
  ASSERT_EQ(ninja(output), 0) << output;
  ASSERT_EQ(kMeshprep.run("build enc.gltf -o enc_direct.glb " + kFlags, &output), 0) << output;
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "enc_assets" / "enc.glb"),
            read_bytes(kMeshprep.folder() / "enc_direct.glb"));
}

// What the build would refuse is refused when the plan is made, with no plan written: a
// JSON file that is not glTF, and a name with a line break (which no Ninja file holds).
TEST(BuildPlan, RefusesNonGltfJsonAndNamesWithLineBreaks) {
  std::string output;
  std::ofstream(kMeshprep.folder() / "notgltf.gltf") << R"({"hello": "world"})";
  EXPECT_EQ(kMeshprep.run("plan notgltf.gltf -o bad.ninja --assets a --cache c", &output), 2);
  EXPECT_NE(output.find("notgltf.gltf: not a glTF 2.x file"), std::string::npos) << output;
  fs::copy_file(WEDGE_DATA_DIR "/meshes/l_prism.off", kMeshprep.folder() / "line\nbreak.off",
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(kMeshprep.run("plan 'line\nbreak.off' -o bad.ninja --assets a --cache c", &output), 2);
  EXPECT_NE(output.find("holds a line break"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "bad.ninja"));
}

TEST(BuildPlan, RefusesInputsThatWouldWriteOneAsset) {
  std::string output;
  fs::create_directories(kMeshprep.folder() / "other");
  fs::copy_file(WEDGE_DATA_DIR "/meshes/l_prism.off", kMeshprep.folder() / "other" / "l_prism.off",
                fs::copy_options::overwrite_existing);
  EXPECT_EQ(kMeshprep.run("plan '" WEDGE_DATA_DIR "/meshes/l_prism.off' other/l_prism.off "
                          "-o twice.ninja --assets a --cache c",
                          &output),
            1);
  EXPECT_NE(output.find("two inputs would both write l_prism.glb"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "twice.ninja"));
}

}  // namespace
}  // namespace wedge::meshprep
