// End-to-end on real models this project did not make (tests/tools/make_testdata.sh):
// CGAL's demo meshes, some with holes, borders, inconsistent orientation or degenerate
// faces; a gltfpack glTF (KHR_mesh_quantization), a draco_encoder .drc and a
// draco_transcoder glTF (KHR_draco_mesh_compression). Every mesh that can be closed
// must come out closed and pass `meshprep check` and the Khronos validator; the others
// must fail with a clear message.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <utility>

#include "cli_runner.h"
#include "formats/shadow_asset.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/repair.h"
#include "meshprep/scene_build.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;

const testing::CliRunner kMeshprep(WEDGE_MESHPREP_PATH, "wedge_meshprep_e2e");
const testing::CliRunner kValidator("node", "wedge_meshprep_e2e_validator");
const fs::path kTestdata = WEDGE_TESTDATA_DIR;

class RealModel : public ::testing::TestWithParam<std::string> {};

TEST_P(RealModel, ComesOutClosedCheckedAndValid) {
  const fs::path input = kTestdata / GetParam();
  ASSERT_TRUE(fs::exists(input)) << input << " is missing: run `make testdata`";
  const std::string stem = input.stem().string();
  std::string output;
  ASSERT_EQ(kMeshprep.run("build '" + input.string() + "' -o out --json 'out/" + stem + ".json'",
                          &output),
            0)
      << output;
  const auto report =
      testing::read_json(kMeshprep.folder() / "out" / (stem + ".json"))["scenes"][0];
  for (const auto& mesh : report["meshes"]) {
    EXPECT_TRUE(mesh["closed"].get<bool>()) << mesh["name"];
    EXPECT_TRUE(mesh["boundsVolume"].get<bool>()) << mesh["name"];
  }
  const fs::path asset = kMeshprep.folder() / "out" / (stem + ".glb");
  const ShadowAsset read = read_shadow_asset(asset);
  for (const AssetMesh& mesh : read.meshes) {
    EXPECT_TRUE(mesh.closed);
    EXPECT_EQ(mesh.shadow.indices.size(), 12 * mesh.triangles.size());  // 4t triangles
    // What was stored, held to CGAL's own verdicts (independent of meshprep's linear
    // checks) and to its signed volume: closed, a valid halfedge mesh, and bounding a
    // volume wherever CGAL's precondition (no self-intersections) holds.
    const TriangleMesh stored = stored_mesh(mesh);
    const CgalClosure cgal = check_closure_with_cgal(stored);
    EXPECT_TRUE(cgal.polygon_mesh) << mesh.name;
    EXPECT_TRUE(cgal.closed) << mesh.name;
    EXPECT_TRUE(cgal.self_intersects || cgal.bounds_volume) << mesh.name;
    // Positive volume, or (a sheet closed into a slab) flagged as looking like a receiver.
    EXPECT_TRUE(analyze_orientation(stored).volume > 0 ||
                report["warnings"].dump().find("mesh '" + mesh.name + "' looks like a receiver") !=
                    std::string::npos)
        << mesh.name;
  }
  EXPECT_EQ(kMeshprep.run("check '" + asset.string() + "'", &output), 0) << output;
  EXPECT_EQ(kValidator.run("'" WEDGE_TOOLS_DIR "/validate_gltf.js' '" + asset.string() + "'",
                           &output, "NODE_PATH='" WEDGE_NODE_MODULES "' "),
            0)
      << output.substr(0, 3000);
}

INSTANTIATE_TEST_SUITE_P(
    CgalDemoData, RealModel,
    ::testing::Values("meshes/cube.off", "meshes/elephant.off", "meshes/knot1.off",
                      "meshes/blobby.off", "meshes/sphere.ply", "meshes/sphere.stl",
                      "meshes/couplingdown.off", "meshes/elephant-with-holes.off",
                      "meshes/mesh_with_border.off", "meshes/blobby_3cc.off",
                      "meshes/cube-ouvert.off", "meshes/open_cube.off", "meshes/fold.off",
                      "meshes/tet-shuffled.off", "meshes/mech-holes-shark.off",
                      "meshes/quads_to_stitch.off", "meshes/pig.stl",
                      "derived/elephant_gltfpack.glb", "derived/shark_gltfpack.glb",
                      "derived/elephant.drc", "derived/shark_draco.glb"),
    [](const ::testing::TestParamInfo<std::string>& param) {
      std::string name = param.param;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

// A CAD model compressed with KHR_draco_mesh_compression (draco_transcoder, positions
// quantized) builds as its uncompressed source does: every one of Khronos' 2CylinderEngine
// parts, the same casters closed and the same ones cast as slabs, and `check` accepts it.
TEST(RealModelDraco, ACompressedCadModelBuildsAsItsSource) {
  std::map<std::string, std::string> built;
  for (const std::string model :
       {"assimp/2CylinderEngine.glb", "derived/2CylinderEngine_draco.glb"}) {
    const fs::path input = kTestdata / model;
    ASSERT_TRUE(fs::exists(input)) << input << " is missing: run `make testdata`";
    const std::string stem = input.stem().string();
    std::string output;
    ASSERT_EQ(kMeshprep.run("build '" + input.string() + "' -o draco_out --json 'draco_out/" +
                                stem + ".json'",
                            &output),
              0)
        << output;
    const auto report =
        testing::read_json(kMeshprep.folder() / "draco_out" / (stem + ".json"))["scenes"][0];
    std::string summary;
    for (const auto& mesh : report["meshes"])
      summary +=
          mesh["name"].get<std::string>() + (mesh["closed"].get<bool>() ? " closed\n" : " open\n");
    // The parts left to count may differ: a shell sealed inside another is dropped only
    // when it touches nothing (repair.h, enclosed_shell_faces), and Draco's quantization
    // can move one onto its neighbour's surface.
    const std::regex part_total(" of its [0-9]+ parts");
    for (const auto& warning : report["warnings"]) {
      const std::string text = warning.get<std::string>();
      if (text.find("slabs") != std::string::npos)
        summary +=
            std::regex_replace(text.substr(text.find("mesh '")), part_total, " of its parts") +
            "\n";
    }
    built[model] = summary;
    EXPECT_EQ(report["meshes"].size(), 67u) << model;
    EXPECT_EQ(kMeshprep.run("check 'draco_out/" + stem + ".glb'", &output), 0) << output;
  }
  EXPECT_EQ(built["derived/2CylinderEngine_draco.glb"], built["assimp/2CylinderEngine.glb"]);
}

// Both of degtri_sliding's holes are long and far from planar; the bounded fallback, a
// centroid fan, closes them. Closed, it is a zero-thickness slab, so
// it is flagged as looking like a receiver.
// Shadow LOD on real scans under a light with no receiver near (so 2 R epsilon, 1.25 cm,
// where nothing is behind, less where a scan shadows itself; the dragon, about 100 units
// long, with a uniform 1.5): fewer triangles and silhouette edges, and `meshprep check`
// proves the render surface lies outside the proxy (render samples against
// Side_of_triangle_mesh). The dragon's twisted saddles once sank their proxy's vertices
// over render samples in every round, and it kept no proxy.
TEST(RealModelShadowLod, ProxiesAreSmallerAndLieInsideTheirScans) {
  const std::pair<std::string, std::string> cases[] = {
      {"elephant", "auto"}, {"knot1", "auto"}, {"lion", "auto"}, {"ChineseDragon-10kv", "1.5"}};
  for (const auto& [name, lod_on] : cases) {
    const std::string input = (kTestdata / "meshes" / (name + ".off")).string();
    ASSERT_TRUE(fs::exists(input)) << input << " is missing: run `make testdata`";
    std::string output;
    for (const std::string lod : {"off", "on"})
      ASSERT_EQ(kMeshprep.run("build '" + input + "' -o lod_" + lod + ".glb --light 0,3,0,0.5 " +
                                  "--shadow-lod " + (lod == "on" ? lod_on : lod) + " --json lod_" +
                                  lod + ".json -v",
                              &output),
                0)
          << output;
    // -v splits the simplification's time (the last build's output: LOD on).
    EXPECT_NE(output.find("shadow lod (s): self-shadow rays "), std::string::npos) << output;
    const ShadowAsset full = read_shadow_asset(kMeshprep.folder() / "lod_off.glb");
    const ShadowAsset proxied = read_shadow_asset(kMeshprep.folder() / "lod_on.glb");
    ASSERT_TRUE(proxied.meshes[0].lod.has_value()) << name;
    EXPECT_EQ(proxied.meshes[0].lod->render_triangles, full.meshes[0].triangles);
    // Measured: 53% (elephant), 54% (knot1), 29% (lion) of the triangles kept.
    EXPECT_LT(10 * proxied.meshes[0].triangles.size(), 6 * full.meshes[0].triangles.size()) << name;
    EXPECT_LT(proxied.loops[0].edges.size(), full.loops[0].edges.size()) << name;
    EXPECT_EQ(kMeshprep.run("check lod_on.glb", &output), 0) << output;
    // The report names the proxy, and how many render vertices the scan's shadow on itself
    // bounded: every scan here shadows itself somewhere under the light above it; a
    // uniform tolerance (the dragon's) is the user's, and nothing bounds it.
    const auto scene = testing::read_json(kMeshprep.folder() / "lod_on.json")["scenes"][0];
    const auto& lod = scene["meshes"][0]["shadowLod"];
    // The simplification's time, split: its three parts are disjoint spans inside it
    // (1 us of slack for the rounding of each to seconds).
    const auto& seconds = scene["stageSeconds"];
    EXPECT_GT(seconds["shadowLodCollapses"].get<double>(), 0) << name;
    EXPECT_LE(seconds["shadowLodRays"].get<double>() + seconds["shadowLodCollapses"].get<double>() +
                  seconds["shadowLodChecks"].get<double>(),
              seconds["shadowLod"].get<double>() + 1e-6)
        << name;
    EXPECT_EQ(seconds["shadowLodRays"].get<double>() > 0, lod_on == "auto") << name;
    EXPECT_EQ(lod["proxyTriangles"].get<size_t>(), proxied.meshes[0].triangles.size()) << name;
    const auto self_shadowed = lod["selfShadowedVertices"].get<size_t>();
    if (lod_on == "auto") {
      EXPECT_GT(self_shadowed, 0u) << name;
      EXPECT_LT(self_shadowed, proxied.meshes[0].lod->render_positions.size()) << name;
    } else {
      EXPECT_EQ(self_shadowed, 0u) << name;
    }
  }
}

TEST(RealModelRepairs, HolesTheDelaunayMethodsGiveUpOnAreClosedByAFan) {
  std::string output;
  const fs::path input = kTestdata / "meshes/degtri_sliding.off";
  ASSERT_EQ(kMeshprep.run("build '" + input.string() + "' -o fanned -v", &output), 0) << output;
  EXPECT_NE(output.find("2 long holes closed by a centroid fan"), std::string::npos) << output;
  EXPECT_NE(output.find("degtri_sliding.off: mesh 'degtri_sliding' looks like a receiver"),
            std::string::npos)
      << output;
  // An OFF file cannot carry extras.castShadows, so the advice is not to set it there.
  EXPECT_EQ(output.find("set extras.castShadows false on it"), std::string::npos) << output;
  EXPECT_NE(output.find(".off files cannot mark a mesh"), std::string::npos) << output;
  EXPECT_TRUE(read_shadow_asset(kMeshprep.folder() / "fanned/degtri_sliding.glb").meshes[0].closed);
  EXPECT_EQ(kMeshprep.run("check fanned/degtri_sliding.glb", &output), 0) << output;
}

// A tetrahedron crossed by a lone triangle: closed, the triangle becomes a flat slab that
// crosses the solid. Orientation by enclosed volume holds there (CGAL's
// does_bound_a_volume assumes no self-intersections); the slab is reported, and
// --check-self-intersections refuses the mesh.
TEST(RealModelRepairs, SelfIntersectingPartsAreOrientedAndFailWhenAskedAbout) {
  std::string output;
  const fs::path input = kTestdata / "meshes/tetra_intersected_by_triangle.off";
  EXPECT_EQ(
      kMeshprep.run("build '" + input.string() + "' -o si --check-self-intersections", &output), 2);
  EXPECT_NE(output.find("tetra_intersected_by_triangle.off: mesh 'tetra_intersected_by_triangle': "
                        "self-intersections remain in"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(kMeshprep.folder() / "si/tetra_intersected_by_triangle.glb"));
  ASSERT_EQ(kMeshprep.run("build '" + input.string() + "' -o si --json si/r.json", &output), 0)
      << output;
  EXPECT_NE(output.find("1 of its 2 parts enclose no volume"), std::string::npos) << output;
  const auto mesh = testing::read_json(kMeshprep.folder() / "si/r.json")["scenes"][0]["meshes"][0];
  EXPECT_GT(mesh["volume"].get<double>(), 0);
  EXPECT_EQ(kMeshprep.run("check si/tetra_intersected_by_triangle.glb", &output), 0) << output;
}

// Outputs are byte-identical whatever -j, the order of the inputs and what the process
// built before. Every model here goes through CGAL's repair, hole filling included;
// pig.stl used to differ between a lone build and a -j 4 batch, because CGAL's 3D
// Delaunay hole filler visits cells in heap-address order.
TEST(RealModelRepairs, OutputsAreByteIdenticalForAnyJobsAndOrder) {
  const std::vector<std::string> models = {
      "pig.stl",       "elephant-with-holes.off", "mech-holes-shark.off", "cube-ouvert.off",
      "fold.off",      "blobby_3cc.off",          "couplingdown.off",     "quads_to_stitch.off",
      "open_cube.off", "mesh_with_border.off"};
  std::string inputs, reversed;
  for (const std::string& model : models) {
    const fs::path file = kTestdata / "meshes" / model;
    ASSERT_TRUE(fs::exists(file)) << file << " is missing: run `make testdata`";
    inputs += " '" + file.string() + "'";
    reversed = " '" + file.string() + "'" + reversed;
  }
  const auto build = [&](const std::string& folder, const std::string& arguments) {
    std::string output;
    EXPECT_EQ(kMeshprep.run("build" + arguments + " --on-open open -q -o " + folder, &output), 0)
        << output;
    std::map<std::string, std::string> bytes;
    for (const std::string& model : models) {
      const std::string asset = fs::path(model).stem().string() + ".glb";
      bytes[asset] = testing::read_bytes(kMeshprep.folder() / folder / asset);
      EXPECT_FALSE(bytes[asset].empty()) << folder << "/" << asset;
    }
    return bytes;
  };
  const auto reference = build("det_j1", inputs + " -j 1");
  for (int repeat = 0; repeat < 2; ++repeat) {
    for (const char* jobs : {"2", "4", "8"}) {
      const std::string folder = std::string("det_j") + jobs + "_" + std::to_string(repeat);
      EXPECT_EQ(build(folder, inputs + " -j " + jobs), reference) << folder;
      EXPECT_EQ(build(folder + "_reversed", reversed + " -j " + jobs), reference) << folder;
    }
  }
  // Each model alone, in a fresh process.
  for (const std::string& model : models) {
    const std::string asset = fs::path(model).stem().string() + ".glb";
    std::string output;
    ASSERT_EQ(kMeshprep.run("build '" + (kTestdata / "meshes" / model).string() +
                                "' --on-open open -q -o det_alone",
                            &output),
              0)
        << output;
    EXPECT_EQ(testing::read_bytes(kMeshprep.folder() / "det_alone" / asset), reference.at(asset))
        << asset << " built alone";
  }
}

}  // namespace
}  // namespace wedge::meshprep
