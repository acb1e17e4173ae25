// End-to-end: meshprep build / info / check on the bundled scene and on planted defects,
// with the exit codes of docs/architecture.md (0 ok, 1 usage, 2 bad input, 3 check failed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "cli_runner.h"
#include "formats/shadow_asset.h"
#include "gltf_fixture.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;
using testing::box_mesh;
using testing::cross3;
using testing::read_bytes;
using testing::read_json;
using testing::sub;
using testing::Vec3;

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
  // 620 triangles: the process's own memory is most of the peak, so the summary gives it
  // in MiB, not per triangle.
  EXPECT_EQ(output.find("peak memory per input triangle"), std::string::npos) << output;
  EXPECT_NE(output.find("MiB of peak memory"), std::string::npos) << output;

  ASSERT_EQ(kMeshprep.run("check out/courtyard.glb --json out/check.json", &output), 0) << output;
  EXPECT_TRUE(read_json(kMeshprep.folder() / "out/check.json")["ok"].get<bool>());
  ASSERT_EQ(kMeshprep.run("info out/courtyard.glb --json out/info.json", &output), 0) << output;
  const auto info = read_json(kMeshprep.folder() / "out/info.json");
  EXPECT_EQ(info["formatVersion"], kShadowAssetVersion);
  EXPECT_EQ(info["loopTables"].size(), 7u);
  ASSERT_EQ(info["receivers"].size(), 1u);
  EXPECT_EQ(info["receivers"][0]["name"], "ground");
  EXPECT_EQ(info["receivers"][0]["triangles"], 2);
  EXPECT_NE(output.find("receiver ground"), std::string::npos) << output;
  // Every stage's time is in the report.
  const auto& stages = report["stageSeconds"];
  for (const char* stage :
       {"import", "repair", "closure", "shadowLod", "shadowLodRays", "shadowLodCollapses",
        "shadowLodChecks", "adjacency", "shadowMesh", "loops", "tree", "encode", "write"}) {
    ASSERT_TRUE(stages.contains(stage)) << stage;
    EXPECT_GE(stages[stage].get<double>(), 0.0) << stage;
  }
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o verbose -v", &output), 0) << output;
  EXPECT_NE(output.find("stages (s): import "), std::string::npos) << output;
}

TEST(MeshprepCli, OutputsAreByteIdenticalForAnyThreadCount) {
  const fs::path box = write_obj("box.obj", testing::box_mesh({0, 0, 0}, {1, 2, 3}));
  const fs::path torus = write_obj("torus.obj", testing::torus_mesh(2, 0.5, 20, 10));
  // The growth scene's 64 casters run in parallel inside one input.
  const std::string inputs = "'" + kCourtyard + "' '" + box.string() + "' '" + torus.string() +
                             "' '" WEDGE_DATA_DIR "/scenes/growth.gltf'";
  std::string output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o j1 -j 1", &output), 0) << output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o j3 -j 3 --draco", &output), 0) << output;
  ASSERT_EQ(kMeshprep.run("build " + inputs + " -o j3plain -j 3", &output), 0) << output;
  for (const char* name : {"courtyard.glb", "box.glb", "torus.glb", "growth.glb"}) {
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
  EXPECT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o lod --shadow-lod 2cm", &output), 1);
  EXPECT_NE(output.find("--shadow-lod 2cm: expected auto, off or a positive tolerance"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "lod/courtyard.glb"));
  std::ofstream(kMeshprep.folder() / "garbage.obj") << "v 1 2\nf 1 2 9\nthis is not an obj\n";
  EXPECT_EQ(kMeshprep.run("build garbage.obj -o garbage", &output), 2);
  EXPECT_NE(output.find("garbage.obj"), std::string::npos) << output;
}

// A multi-part export with two parts that cannot be closed (every face of zero area, and
// a node scaled to 0): the build tries every part, then fails once, naming both with
// their file; --on-open skip keeps them as receivers and builds the rest.
TEST(MeshprepCli, AllUnclosablePartsAreListedOnceAndSkipBuildsTheRest) {
  std::vector<testing::GltfPart> parts;
  for (int i = 0; i < 5; ++i) {
    const double x = 3.0 * i;
    parts.push_back({"part" + std::to_string(i), testing::box_mesh({x, 0, 0}, {x + 1, 1, 1}), ""});
  }
  TriangleMesh sliver;  // collinear corners: no face has area
  sliver.positions = {{0, 0, 5}, {1, 0, 5}, {2, 0, 5}, {3, 0, 5}};
  sliver.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 3, 1}};
  parts.insert(parts.begin() + 2, {"sliver", sliver, ""});
  parts.push_back({"squashed", testing::box_mesh({0, 0, 0}, {1, 1, 1}), R"(,"scale":[0,0,0])"});
  const fs::path scene = kMeshprep.folder() / "parts.gltf";
  testing::write_gltf_parts(scene, parts);

  std::string output;
  EXPECT_EQ(kMeshprep.run("build parts.gltf -o failed -j 2", &output), 2);
  EXPECT_NE(output.find("parts.gltf: 2 of 7 meshes failed"), std::string::npos) << output;
  EXPECT_NE(output.find("parts.gltf: mesh 'sliver': all 3 faces have zero area"), std::string::npos)
      << output;
  EXPECT_NE(output.find("parts.gltf: mesh 'squashed': all 12 faces have zero area"),
            std::string::npos)
      << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 4) << output;  // one error
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "failed/parts.glb"));

  ASSERT_EQ(
      kMeshprep.run("build parts.gltf -o skipped --on-open skip --json skipped/r.json", &output), 0)
      << output;
  EXPECT_NE(output.find(
                "mesh 'sliver': all 3 faces have zero area; nothing to close; kept as a receiver"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("squashed                 cannot be closed: receiver only"),
            std::string::npos)
      << output;
  const auto report = read_json(kMeshprep.folder() / "skipped/r.json")["scenes"][0];
  EXPECT_EQ(report["meshes"].size(), 5u);
  EXPECT_EQ(report["skippedUnclosable"], nlohmann::json::array({"sliver", "squashed"}));
  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "skipped/parts.glb");
  EXPECT_EQ(asset.meshes.size(), 5u);
  EXPECT_EQ(asset.receivers.size(), 2u);
  EXPECT_EQ(kMeshprep.run("check skipped/parts.glb", &output), 0) << output;
  // open is --allow-open; an unknown policy is a usage error.
  EXPECT_EQ(kMeshprep.run("build parts.gltf -o bad --on-open maybe", &output), 1);
  EXPECT_NE(output.find("--on-open"), std::string::npos) << output;
}

// A window pane (an open quad) and a card (one triangle) in an export with a solid box:
// by default both cast as drawn, closed by repair into zero-thickness slabs, as a mesh
// that holds a solid part and a pane does; each is named once in a warning, and meshprep
// check accepts them. --on-open fail refuses nothing that repair closes; --on-open open
// writes an open sheet marked open when it is not repaired.
TEST(MeshprepCli, OpenSheetsCastAsDrawnByDefault) {
  TriangleMesh pane;
  pane.positions = {{4, 0, 0}, {6, 0, 0}, {6, 2, 0}, {4, 2, 0}};
  pane.triangles = {{0, 1, 2}, {0, 2, 3}};
  TriangleMesh card;
  card.positions = {{8, 0, 1}, {9, 0, 1}, {8, 1, 1}};
  card.triangles = {{0, 1, 2}};
  TriangleMesh framed = testing::box_mesh({10, 0, 0}, {11, 1, 1});
  for (const auto& p : pane.positions) framed.positions.push_back({p[0] + 8, p[1], p[2]});
  framed.triangles.push_back({8, 9, 10});
  framed.triangles.push_back({8, 10, 11});
  const fs::path scene = kMeshprep.folder() / "panes.gltf";
  testing::write_gltf_parts(scene, {{"box", testing::box_mesh({0, 0, 0}, {1, 1, 1}), ""},
                                    {"pane", pane, ""},
                                    {"card", card, ""},
                                    {"framed", framed, ""}});
  std::string output;
  ASSERT_EQ(kMeshprep.run("build panes.gltf -o slabs", &output), 0) << output;
  for (const char* name : {"pane", "card", "framed"}) {
    const std::string warning = std::string("warning: panes.gltf: mesh '") + name + "'";
    const size_t at = output.find(warning);
    EXPECT_NE(at, std::string::npos) << output;
    EXPECT_EQ(output.find(warning, at + 1), std::string::npos) << "named once: " << output;
  }
  EXPECT_EQ(output.find("mesh 'box'"), std::string::npos) << output;
  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "slabs/panes.glb");
  ASSERT_EQ(asset.meshes.size(), 4u);
  EXPECT_EQ(asset.receivers.size(), 0u);
  // Each sheet and its copy turned the other way: the pane 2 + 2 faces, the card 1 + 1,
  // the framed mesh's box its 12 and its pane 2 + 2.
  EXPECT_EQ(asset.meshes[1].triangles.size(), 4u);
  EXPECT_EQ(asset.meshes[2].triangles.size(), 2u);
  EXPECT_EQ(asset.meshes[3].triangles.size(), 16u);
  for (const AssetMesh& mesh : asset.meshes) EXPECT_TRUE(mesh.closed) << mesh.name;
  EXPECT_EQ(kMeshprep.run("check slabs/panes.glb", &output), 0) << output;
  EXPECT_EQ(kMeshprep.run("build panes.gltf -o strict --on-open fail", &output), 0) << output;

  const fs::path card_file = write_obj("card.obj", card);
  EXPECT_EQ(kMeshprep.run("build '" + card_file.string() + "' -o card_fail --no-repair", &output),
            2);
  ASSERT_EQ(
      kMeshprep.run("build '" + card_file.string() + "' -o card_open --no-repair --on-open open",
                    &output),
      0)
      << output;
  EXPECT_NE(output.find("mesh 'card' is open (3 border edges); written marked open"),
            std::string::npos)
      << output;
  EXPECT_FALSE(read_shadow_asset(kMeshprep.folder() / "card_open/card.glb").meshes[0].closed);
}

// An OBJ export keeps its `o` and `g` parts as separate casters, named after them (a
// `g` that names a part again resumes it): the one part whose faces all have zero area
// fails alone, by name, and --on-open skip keeps it as a receiver beside the others.
TEST(MeshprepCli, ObjPartsAreSeparateCasters) {
  const fs::path file = kMeshprep.folder() / "parts.obj";
  {
    std::ofstream obj(file);
    const TriangleMesh box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
    for (const double x : {0.0, 3.0})
      for (const auto& p : box.positions)
        obj << "v " << p[0] + x << ' ' << p[1] << ' ' << p[2] << '\n';
    obj << "v 6 0 0\nv 7 0 0\nv 8 0 0\n";
    const auto faces = [&](std::uint32_t base, size_t from, size_t to) {
      for (size_t t = from; t < to; ++t)
        obj << "f " << box.triangles[t][0] + base << ' ' << box.triangles[t][1] + base << ' '
            << box.triangles[t][2] + base << '\n';
    };
    obj << "o left box\n";
    faces(1, 0, 6);
    obj << "g line\nf 17 18 19\n";
    obj << "g right\n";
    faces(9, 0, 12);
    obj << "g left box\n";  // resumes the first part
    faces(1, 6, 12);
  }
  std::string output;
  EXPECT_EQ(kMeshprep.run("build '" + file.string() + "' -o obj_failed", &output), 2);
  EXPECT_NE(output.find("parts.obj: 1 of 3 meshes failed"), std::string::npos) << output;
  EXPECT_NE(output.find("mesh 'line': all 1 faces have zero area"), std::string::npos) << output;
  ASSERT_EQ(kMeshprep.run("build '" + file.string() + "' -o obj_skip --on-open skip", &output), 0)
      << output;
  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "obj_skip/parts.glb");
  ASSERT_EQ(asset.meshes.size(), 2u);
  EXPECT_EQ(asset.meshes[0].name, "left box");
  EXPECT_EQ(asset.meshes[0].triangles.size(), 12u);
  EXPECT_TRUE(asset.meshes[0].closed);
  EXPECT_EQ(asset.meshes[1].name, "right");
  ASSERT_EQ(asset.receivers.size(), 1u);
  EXPECT_EQ(asset.receivers[0].name, "line");
  // A file of one part is one caster named after the file, as before.
  const fs::path single = write_obj("single.obj", testing::box_mesh({0, 0, 0}, {1, 1, 1}));
  ASSERT_EQ(kMeshprep.run("build '" + single.string() + "' -o obj_single", &output), 0) << output;
  EXPECT_EQ(read_shadow_asset(kMeshprep.folder() / "obj_single/single.glb").meshes[0].name,
            "single");
}

// Lights from the command line join the scene's own; a scene left without lights warns
// that it has no loop tables.
TEST(MeshprepCli, LightsFromTheCommandLineAndAWarningWithoutAny) {
  const fs::path box = write_obj("lonely_box.obj", testing::box_mesh({0, 0, 0}, {1, 1, 1}));
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + box.string() + "' -o nolight", &output), 0) << output;
  EXPECT_NE(output.find("lonely_box.obj: the scene has no lights, so no loop tables were written"),
            std::string::npos)
      << output;
  ASSERT_EQ(kMeshprep.run("build '" + box.string() +
                              "' -o lit --light 0.5,4,0.5,0.3 --light=-2,3,1e0,0.25,12 "
                              "--json lit/r.json",
                          &output),
            0)
      << output;
  EXPECT_EQ(output.find("no lights"), std::string::npos) << output;
  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "lit/lonely_box.glb");
  ASSERT_EQ(asset.lights.size(), 2u);
  EXPECT_EQ(asset.lights[0].position, (std::array<double, 3>{0.5, 4, 0.5}));
  EXPECT_EQ(asset.lights[0].radius, 0.3);
  EXPECT_EQ(asset.lights[0].range, 0);
  EXPECT_EQ(asset.lights[1].position, (std::array<double, 3>{-2, 3, 1}));
  EXPECT_EQ(asset.lights[1].radius, 0.25);
  EXPECT_EQ(asset.lights[1].range, 12);
  EXPECT_EQ(asset.loops.size(), 2u);  // one table per light for the box
  const auto lights = read_json(kMeshprep.folder() / "lit/r.json")["scenes"][0]["lightDetails"];
  EXPECT_EQ(lights[1]["radiusSource"], "--light");
  for (const char* bad : {"1,2,3", "1,2,3,0", "1,2,x,0.5", "1,2,3,0.5,-1", "1,2,3,0.5,6,7"}) {
    EXPECT_EQ(kMeshprep.run("build '" + box.string() + "' -o bad --light=" + bad, &output), 1)
        << bad;
    EXPECT_NE(output.find("--light " + std::string(bad)), std::string::npos) << output;
  }
}

TEST(MeshprepCli, CheckFailsWithExitThreeOnATamperedAsset) {
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o tamper", &output), 0) << output;
  ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "tamper/courtyard.glb");
  asset.loops[0].flags[0] ^= 1;                     // a loop's convexity flag
  asset.meshes[1].shadow.positions[7][0] += 0.25f;  // and a shadow vertex moved off its copy
  AssetWriteOptions stored;  // so that the shadow mesh is stored as tampered with
  stored.layout = ShadowMeshLayout::stored;
  write_shadow_asset(asset, kMeshprep.folder() / "tampered.glb", stored);
  EXPECT_EQ(kMeshprep.run("check tampered.glb", &output), 3);
  EXPECT_NE(output.find("check failed: tampered.glb: mesh 'crate_far': stored shadow mesh differs"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("non-zero area"), std::string::npos) << output;
}

// `meshprep info` shows a rectangle light whole: its size, axes, the direction it emits
// towards, and its embedded texture, in text and in JSON.
TEST(MeshprepCli, InfoShowsAPlanarLightWhole) {
  std::string output;
  const std::string softbox = WEDGE_DATA_DIR "/scenes/courtyard_softbox.gltf";
  ASSERT_EQ(kMeshprep.run("build '" + softbox + "' -o info_softbox", &output), 0) << output;
  ASSERT_EQ(kMeshprep.run("info info_softbox/courtyard_softbox.glb --json info_softbox/info.json",
                          &output),
            0)
      << output;
  const ShadowAsset asset =
      read_shadow_asset(kMeshprep.folder() / "info_softbox/courtyard_softbox.glb");
  const auto rect = std::find_if(asset.lights.begin(), asset.lights.end(), [](const AssetLight& l) {
    return l.shape == AssetLightShape::rect;
  });
  ASSERT_NE(rect, asset.lights.end());
  EXPECT_NE(output.find("rectangle 1.6 x 1 m"), std::string::npos) << output;
  EXPECT_NE(output.find("texture softbox.png, " + std::to_string(rect->texture.png.size()) +
                        " bytes, SHA-256 " + rect->texture.sha256),
            std::string::npos)
      << output;
  const auto info = read_json(kMeshprep.folder() / "info_softbox/info.json");
  for (const auto& light : info["lights"]) {
    if (light["name"] != rect->name) {
      EXPECT_EQ(light["shape"], "sphere");
      continue;
    }
    EXPECT_EQ(light["shape"], "rect");
    EXPECT_EQ(light["halfSize"].get<std::vector<double>>()[0], rect->half_size[0]);
    EXPECT_EQ(light["texture"]["sha256"], rect->texture.sha256);
    // The emission direction is a unit vector perpendicular to both axes, -(u x v).
    const std::vector<double> n = light["emits"], u = light["u"], v = light["v"];
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1, 1e-12);
    EXPECT_NEAR(n[0] * u[0] + n[1] * u[1] + n[2] * u[2], 0, 1e-12);
    EXPECT_NEAR(n[0] * v[0] + n[1] * v[1] + n[2] * v[2], 0, 1e-12);
    EXPECT_NEAR(n[0], -(u[1] * v[2] - u[2] * v[1]), 1e-12);
  }
}

// --ground on a lone model: a receiver plane just under it, facing up, that holds the
// whole shadow of its box from every light (each corner's projection grown by the light's
// radius times the projection's spread), and no more than ten box diagonals out.
TEST(MeshprepCli, GroundCatchesTheShadowOfALoneModel) {
  write_obj("lone.obj", box_mesh({-0.5, 0.2, -0.3}, {0.5, 1.2, 0.3}));
  std::string output;
  ASSERT_EQ(kMeshprep.run("build lone.obj --ground --light 1.5,3,1,0.25 --light -2,4,-1,0.1 "
                          "-o ground.glb --json ground.json",
                          &output),
            0)
      << output;
  const ShadowAsset asset = read_shadow_asset(kMeshprep.folder() / "ground.glb");
  ASSERT_EQ(asset.meshes.size(), 1u);
  ASSERT_EQ(asset.receivers.size(), 1u);
  const AssetReceiver& ground = asset.receivers[0];
  EXPECT_EQ(ground.name, "ground");
  EXPECT_EQ(read_json(kMeshprep.folder() / "ground.json")["scenes"][0]["skippedNoShadows"],
            nlohmann::json::array({"ground"}));
  const double diagonal = std::sqrt(1.0 + 1.0 + 0.36);
  float x0 = INFINITY, x1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
  for (const auto& p : ground.positions) {
    EXPECT_NEAR(p[1], 0.2 - 1e-4 * diagonal, 1e-6);
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]), z0 = std::min(z0, p[2]),
    z1 = std::max(z1, p[2]);
  }
  for (const auto& t : ground.triangles) {
    const Vec3 a{ground.positions[t[0]][0], 0, ground.positions[t[0]][2]};
    const Vec3 b{ground.positions[t[1]][0], 0, ground.positions[t[1]][2]};
    const Vec3 c{ground.positions[t[2]][0], 0, ground.positions[t[2]][2]};
    EXPECT_GT(cross3(sub(b, a), sub(c, a))[1], 0) << "the ground faces +Y";
  }
  const double height = 0.2 - 1e-4 * diagonal;
  for (const AssetLight& light : asset.lights) {
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c{corner & 1 ? 0.5 : -0.5, corner & 2 ? 1.2 : 0.2, corner & 4 ? 0.3 : -0.3};
      const auto& p = light.position;
      const double t = (p[1] - height) / (p[1] - c[1]);
      const double grow = light.radius * (t - 1);
      const double x = p[0] + t * (c[0] - p[0]), z = p[2] + t * (c[2] - p[2]);
      EXPECT_LE(x1 - x0, 2 * 10 * diagonal + 1e-4);
      EXPECT_TRUE(x - grow >= x0 && x + grow <= x1 && z - grow >= z0 && z + grow <= z1)
          << light.name << " corner " << corner << " shadow at " << x << ", " << z;
    }
  }
  // A light level with the model casts to the horizon: the plane stops at ten diagonals.
  ASSERT_EQ(kMeshprep.run("build lone.obj --ground --light 3,0.7,0,0.1 -o low.glb", &output), 0)
      << output;
  const ShadowAsset low = read_shadow_asset(kMeshprep.folder() / "low.glb");
  float low_x0 = INFINITY;
  for (const auto& p : low.receivers[0].positions) low_x0 = std::min(low_x0, p[0]);
  EXPECT_NEAR(low_x0, -10 * diagonal, 1e-4);
}

// The mistakes of a first export: a light inside a caster, and a model in millimetres lit
// as if it were in metres. Each gets a warning naming the light or the sizes; a sound
// scene gets neither.
TEST(MeshprepCli, WarnsOfALightInsideACasterAndOfUnitsThatAreNotMetres) {
  std::string output;
  write_obj("room.obj", box_mesh({-1, 0, -1}, {1, 2, 1}));
  ASSERT_EQ(kMeshprep.run("build room.obj --light 0.2,1,0,0.1 -o inside.glb", &output), 0)
      << output;
  EXPECT_NE(output.find("light 'cli-light-1' at (0.2, 1, 0) lies inside caster 'room'"),
            std::string::npos)
      << output;
  // A 1.8 m statue exported in millimetres, with the light placed in metres.
  write_obj("statue_mm.obj", box_mesh({-300, 0, -300}, {300, 1800, 300}));
  ASSERT_EQ(kMeshprep.run("build statue_mm.obj --light 3,8,4,0.1 -o mm.glb", &output), 0) << output;
  EXPECT_NE(output.find("lies inside caster 'statue_mm'"), std::string::npos) << output;
  EXPECT_NE(output.find("glTF's unit is the metre"), std::string::npos) << output;
  // Lit from outside, in metres: no placement warning.
  write_obj("statue.obj", box_mesh({-0.3, 0, -0.3}, {0.3, 1.8, 0.3}));
  ASSERT_EQ(kMeshprep.run("build statue.obj --light 3,8,4,0.1 -o m.glb", &output), 0) << output;
  EXPECT_EQ(output.find("lies inside"), std::string::npos) << output;
  EXPECT_EQ(output.find("unit"), std::string::npos) << output;
  ASSERT_EQ(kMeshprep.run("build '" + kCourtyard + "' -o courtyard_placement", &output), 0);
  EXPECT_EQ(output.find("lies inside"), std::string::npos) << output;
  EXPECT_EQ(output.find("unit"), std::string::npos) << output;
}

}  // namespace
}  // namespace wedge::meshprep
