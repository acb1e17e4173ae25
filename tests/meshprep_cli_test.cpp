// End-to-end: meshprep build / info / check on the bundled scene and on planted defects,
// with the exit codes of ARCHITECTURE.md (0 ok, 1 usage, 2 bad input, 3 check failed).
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "formats/shadow_asset.h"
#include "mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::read_json;

const testing::CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_meshprep_cli");
const std::string kCourtyard = WEDGE_DATA_DIR "/scenes/courtyard.gltf";

// Writes `mesh` as an OBJ in the working folder.
fs::path write_obj(const std::string& name, const TriangleMesh& mesh) {
  const fs::path file = kMeshprep.folder() / name;
  std::ofstream out(file);
  for (const auto& p : mesh.positions) out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for (const auto& t : mesh.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return file;
}

TEST(MeshprepCli, BuildsTheCourtyardWithASummaryAndAJsonReport) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o out --json out/report.json", &output), 0)
      << output;
  EXPECT_NE(output.find("ring"), std::string::npos);
  EXPECT_NE(output.find("castShadows false"), std::string::npos);
  const auto report = read_json(kMeshprep.folder() / "out/report.json")["scenes"][0];
  EXPECT_EQ(report["source"], "courtyard.gltf");
  ASSERT_EQ(report["meshes"].size(), 4u);
  EXPECT_EQ(report["skippedNoShadows"], nlohmann::json::array({"ground"}));
  const auto& ring = report["meshes"][2];
  EXPECT_EQ(ring["name"], "ring");
  EXPECT_EQ(ring["trianglesIn"], 576);
  EXPECT_EQ(ring["shadowTriangles"], 4 * 576);
  EXPECT_EQ(ring["edges"], 576 * 3 / 2);
  EXPECT_EQ(ring["loopsPerLight"]["sun"]["loops"], 2);  // a ring seen from above: two rims
  EXPECT_FALSE(report["meshes"][1]["loopsPerLight"].contains("lamp"));  // out of the lamp's range
  EXPECT_GT(report["peakMemoryBytesPerTriangle"].get<double>(), 0);
  EXPECT_GT(report["assetBytesPerTriangle"].get<double>(), 0);

  ASSERT_EQ(kMeshprep.run("check out/courtyard.glb --json out/check.json", &output), 0) << output;
  EXPECT_TRUE(read_json(kMeshprep.folder() / "out/check.json")["ok"].get<bool>());
  ASSERT_EQ(kMeshprep.run("info out/courtyard.glb --json out/info.json", &output), 0) << output;
  const auto info = read_json(kMeshprep.folder() / "out/info.json");
  EXPECT_EQ(info["formatVersion"], kShadowAssetVersion);
  EXPECT_EQ(info["loopTables"].size(), 7u);
}

TEST(MeshprepCli, OutputsAreByteIdenticalForAnyThreadCount) {
  const fs::path box = write_obj("box.obj", testing::box_mesh({0, 0, 0}, {1, 2, 3}));
  const fs::path torus = write_obj("torus.obj", testing::torus_mesh(2, 0.5, 20, 10));
  const std::string inputs = "'" + kCourtyard + "' '" + box.string() + "' '" + torus.string() + "'";
  std::string output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o j1 -j 1", &output), 0) << output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o j3 -j 3 --draco", &output), 0) << output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o j3plain -j 3", &output), 0) << output;
  for (const char* name : {"courtyard.glb", "box.glb", "torus.glb"}) {
    const std::string one = read_bytes(kMeshprep.folder() / "j1" / name);
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(one, read_bytes(kMeshprep.folder() / "j3plain" / name)) << name;
    EXPECT_NE(one, read_bytes(kMeshprep.folder() / "j3" / name))
        << name;  // Draco is a different encoding
  }
}

TEST(MeshprepCli, RepairsOrRefusesAnOpenBoxAsTheFlagsSay) {
  TriangleMesh open_box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  open_box.triangles.resize(10);  // the last face is missing
  const fs::path file = write_obj("open_box.obj", open_box);
  std::string output;
  ASSERT_EQ(
      kMeshprep.run("build '" + file.string() + "' -o repaired --json repaired/r.json", &output), 0)
      << output;
  const auto repairs =
      read_json(kMeshprep.folder() / "repaired/r.json")["scenes"][0]["meshes"][0]["repairs"];
  EXPECT_EQ(repairs["holesFilled"], 1);
  EXPECT_EQ(repairs["holeTrianglesAdded"], 2);
  ASSERT_EQ(kMeshprep.run("build '" + file.string() + "' -o verbose -v", &output), 0) << output;
  EXPECT_NE(output.find("repairs: 1 holes filled"), std::string::npos) << output;

  EXPECT_EQ(kMeshprep.run("build '" + file.string() + "' -o strict --strict", &output), 2);
  EXPECT_NE(output.find("mesh 'open_box' needs repair, which --strict forbids: 1 holes filled"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "strict/open_box.glb"));
  EXPECT_EQ(kMeshprep.run("build '" + file.string() + "' -o norepair --no-repair", &output), 2);
  EXPECT_NE(output.find("mesh 'open_box': not closed (4 border edges; --no-repair)"),
            std::string::npos)
      << output;
  ASSERT_EQ(
      kMeshprep.run("build '" + file.string() + "' -o open --no-repair --allow-open", &output), 0)
      << output;
  EXPECT_NE(output.find("warning: " + file.string() + ": mesh 'open_box' is open"),
            std::string::npos)
      << output;
  const ShadowAsset open = read_shadow_asset(kMeshprep.folder() / "open/open_box.glb");
  EXPECT_FALSE(open.meshes[0].closed);
  EXPECT_EQ(kMeshprep.run("check open/open_box.glb", &output), 0) << output;
}

TEST(MeshprepCli, RefusesBadInputWithExitCodesAndNoPartialOutput) {
  std::string output;
  EXPECT_EQ(kMeshprep.run("build", &output), 1);  // no input
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o limited --max-triangles 100", &output), 2);
  EXPECT_NE(output.find("exceed --max-triangles 100"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "limited/courtyard.glb"));
  const fs::path truncated = kMeshprep.folder() / "truncated.glb";
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o whole", &output), 0) << output;
  const std::string whole = read_bytes(kMeshprep.folder() / "whole/courtyard.glb");
  std::ofstream(truncated, std::ios::binary) << whole.substr(0, whole.size() / 2);
  EXPECT_EQ(kMeshprep.run("info truncated.glb", &output), 2);
  EXPECT_NE(output.find("truncated.glb: the header gives"), std::string::npos) << output;
  EXPECT_EQ(kMeshprep.run("build truncated.glb -o from_truncated", &output), 2);
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "from_truncated/truncated.glb"));
  std::ofstream(kMeshprep.folder() / "garbage.obj") << "v 1 2\nf 1 2 9\nthis is not an obj\n";
  EXPECT_EQ(kMeshprep.run("build garbage.obj -o garbage", &output), 2);
  EXPECT_NE(output.find("garbage.obj"), std::string::npos) << output;
}

TEST(MeshprepCli, CheckFailsWithExitThreeOnATamperedAsset) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o tamper", &output), 0) << output;
  ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "tamper/courtyard.glb");
  asset.loops[0].flags[0] ^= 1;                     // a loop's convexity flag
  asset.meshes[1].shadow.positions[7][0] += 0.25f;  // and a shadow vertex moved off its copy
  write_shadow_asset(asset, kMeshprep.folder() / "tampered.glb", {});
  EXPECT_EQ(kMeshprep.run("check tampered.glb", &output), 3);
  EXPECT_NE(output.find("mesh 'crate_far': stored shadow mesh differs"), std::string::npos)
      << output;
  EXPECT_NE(output.find("non-zero area"), std::string::npos) << output;
}

}  // namespace
}  // namespace wedge::meshprep
