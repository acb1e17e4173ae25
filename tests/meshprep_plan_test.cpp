// `meshprep plan` (meshprep/build_plan.h): the Ninja file it writes, run by Debian's
// ninja-build, builds the same bytes as `meshprep build`, reruns only the jobs whose
// inputs changed, and survives paths with spaces.
#include <gtest/gtest.h>

#include <chrono>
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

// Runs ninja on the plan in `folder` (the working folder by default), with this build's
// meshprep first on PATH, as a user's install would be; returns its exit code and output.
int ninja(std::string& output, const fs::path& folder = kMeshprep.folder()) {
  const fs::path log = kMeshprep.folder() / "ninja.log";
  const std::string command = "PATH='" + fs::path(WEDGE_MESHPREP_PATH).parent_path().string() +
                              "':\"$PATH\" ninja -C '" + folder.string() + "' > '" + log.string() +
                              "' 2>&1";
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

// The plan names meshprep by name and every path relative to its own folder: the folder,
// moved with its inputs, still builds the same assets, with no cache (it is optional).
TEST(BuildPlan, AMovedFolderWithItsPlanStillBuilds) {
  const fs::path travel = kMeshprep.folder() / "travel";
  fs::remove_all(travel);
  fs::remove_all(kMeshprep.folder() / "moved");
  fs::create_directories(travel / "scenes");
  write_parts(travel / "scenes" / "parts.gltf", 1);
  std::string output;
  ASSERT_EQ(kMeshprep.run("plan travel/scenes/parts.gltf -o travel/build.ninja --assets "
                          "travel/assets --build-flags '" +
                              kFlags + "'",
                          &output),
            0)
      << output;
  const std::string plan = read_bytes(travel / "build.ninja");
  EXPECT_EQ(plan.find(kMeshprep.folder().string()), std::string::npos) << plan;
  EXPECT_NE(plan.find("meshprep = 'meshprep'"), std::string::npos) << plan;
  EXPECT_NE(plan.find("build assets/parts.glb: build_scene scenes/parts.gltf | "
                      "scenes/parts.gltf.bin"),
            std::string::npos)
      << plan;
  EXPECT_EQ(plan.find("--cache"), std::string::npos) << plan;
  fs::rename(travel, kMeshprep.folder() / "moved");
  ASSERT_EQ(ninja(output, kMeshprep.folder() / "moved"), 0) << output;
  ASSERT_EQ(kMeshprep.run("build moved/scenes/parts.gltf -o moved_direct.glb " + kFlags, &output),
            0)
      << output;
  EXPECT_EQ(read_bytes(kMeshprep.folder() / "moved/assets/parts.glb"),
            read_bytes(kMeshprep.folder() / "moved_direct.glb"));
}

// A .glb's external files are dependencies too: the Blender export's planar light names
// its texture, so touching the texture reruns that job.
TEST(BuildPlan, AGlbInputsExternalTextureIsADependency) {
  const fs::path blender = fs::path(WEDGE_BLENDER_EXPORT_DIR);
  ASSERT_TRUE(fs::exists(blender / "blender_scene.glb")) << "run `make testdata`";
  const fs::path folder = kMeshprep.folder() / "glb_deps";
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::copy_file(blender / "blender_scene.glb", folder / "blender_scene.glb");
  fs::copy_file(blender / "softbox.png", folder / "softbox.png");
  const std::vector<fs::path> files = input_dependencies(folder / "blender_scene.glb");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].lexically_normal(), fs::absolute(folder / "softbox.png"));
  std::string output;
  ASSERT_EQ(kMeshprep.run("plan glb_deps/blender_scene.glb -o glb_deps/build.ninja --assets "
                          "glb_deps/assets --cache glb_deps/cache",
                          &output),
            0)
      << output;
  ASSERT_EQ(ninja(output, folder), 0) << output;
  ASSERT_EQ(ninja(output, folder), 0) << output;
  EXPECT_NE(output.find("no work to do"), std::string::npos) << output;
  fs::last_write_time(
      folder / "softbox.png",
      fs::last_write_time(folder / "assets/blender_scene.glb") + std::chrono::seconds(2));
  ASSERT_EQ(ninja(output, folder), 0) << output;
  EXPECT_NE(output.find("[1/1]"), std::string::npos) << output;
  // The job's warnings reach ninja's output (the Plain light's default radius).
  EXPECT_NE(output.find("warning: light 'Plain'"), std::string::npos) << output;
}

// --build-flags go through `meshprep build`'s own parser when the plan is made: a typo
// or a bad value is a usage error naming the flags, and no plan is written.
TEST(BuildPlan, BuildFlagsAreCheckedWhenThePlanIsMade) {
  const std::string plan = "plan '" WEDGE_DATA_DIR "/meshes/l_prism.off' -o flags.ninja --assets a";
  // Each refused with exit 1 and a message that says why, before any plan is written.
  const std::pair<std::string, std::string> refused[] = {
      {"--drco", "--build-flags '--drco': unknown flag '--drco'; did you mean '--draco'?"},
      {"--leaf nan", "is not a finite number"},
      {"--light \"0,1", "quote is not closed"},
      // Values that only the build's own checks refuse are refused too.
      {"--shadow-lod aut", "(did you mean 'auto'?)"},
      {"--light 1,2", "expected x,y,z,radius"}};
  for (const auto& [flags, message] : refused) {
    std::string output;
    EXPECT_EQ(kMeshprep.run(plan + " --build-flags '" + flags + "'", &output), 1) << flags;
    EXPECT_NE(output.find(message), std::string::npos) << flags << "\n" << output;
  }
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "flags.ninja"));
  std::string output;
  EXPECT_EQ(kMeshprep.run(plan + " --build-flags '--light \"0, 4, 0, 0.3\" --draco'", &output), 0)
      << output;
  EXPECT_EQ(shell_words(R"(--light "0, 4,0,0.3" a\ b 'c "d"' "e\"f")", "x"),
            (std::vector<std::string>{"--light", "0, 4,0,0.3", "a b", "c \"d\"", "e\"f"}));
}

}  // namespace
}  // namespace wedge::meshprep
