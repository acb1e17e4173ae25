// The shadow asset (.glb): round trip, the Khronos validator, Draco through Draco's own
// decoder, and the reader's refusals of truncated, corrupt, foreign and wrong-version files.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/errors.h"
#include "formats/adjacency.h"
#include "formats/detail/openmesh_soup.h"
#include "formats/shadow_asset.h"
#include "formats/shadow_mesh.h"
#include "meshprep/asset_check.h"
#include "meshprep/caster.h"
#include "meshprep/detail/float_rounding.h"
#include "meshprep/repair.h"
#include "meshprep/scene_build.h"
#include "scratch_folder.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

namespace fs = std::filesystem;

const ShadowAsset& courtyard() {
  static const ShadowAsset asset = [] {
    SceneReport report;
    ShadowAsset built = build_scene(WEDGE_DATA_DIR "/scenes/courtyard.gltf", {}, report);
    built.generator = "wedgebake test";
    return built;
  }();
  return asset;
}

fs::path temporary(const std::string& name) {
  return testing::scratch_folder("wedge_asset") / name;
}

void write_bytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::string read_error(const std::vector<std::uint8_t>& bytes) {
  try {
    decode_shadow_asset(bytes.data(), bytes.size(), "asset.glb");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Replaces `from` by `to` (same length) in the asset's JSON chunk.
std::vector<std::uint8_t> patched(std::vector<std::uint8_t> bytes, const std::string& from,
                                  const std::string& to) {
  const std::string text(bytes.begin(), bytes.end());
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) std::copy(to.begin(), to.end(), bytes.begin() + std::ptrdiff_t(at));
  return bytes;
}

TEST(ShadowAsset, CourtyardHasTablesOnlyForCastersInRange) {
  const ShadowAsset& asset = courtyard();
  ASSERT_EQ(asset.meshes.size(), 4u);     // the ground casts no shadow
  ASSERT_EQ(asset.receivers.size(), 1u);  // but is kept, to be drawn and shadowed
  EXPECT_EQ(asset.receivers[0].name, "ground");
  EXPECT_EQ(asset.receivers[0].triangles.size(), 2u);
  ASSERT_EQ(asset.lights.size(), 2u);
  // The sun (no range) sees all four casters; the lamp (6 m) misses crate_far at 15 m.
  size_t sun = 0, lamp = 0;
  for (const AssetLoops& t : asset.loops) (t.light == 0 ? sun : lamp)++;
  EXPECT_EQ(sun, 4u);
  EXPECT_EQ(lamp, 3u);
  for (const AssetLoops& t : asset.loops)
    EXPECT_NE(asset.meshes[t.mesh].name, t.light == 1 ? "crate_far" : "");
  for (const AssetMesh& mesh : asset.meshes) {
    EXPECT_EQ(mesh.shadow.indices.size(), 3 * 4 * mesh.triangles.size());  // 4t triangles
    EXPECT_EQ(mesh.shadow.positions.size(), 3 * mesh.triangles.size());    // 3t vertices
  }
  EXPECT_TRUE(check_asset(asset).failures.empty());
}

// Positions that are not floats (cosines) must be rounded once, before anything is derived
// from them, so the stored tables agree with the stored floats.
TEST(ShadowAsset, TablesAgreeWithTheStoredFloats) {
  CasterReport report;
  ShadowAsset asset;
  asset.meshes.push_back(
      prepare_caster("torus", testing::torus_mesh(1.3, 0.37, 30, 14), {}, report));
  asset.tree = {asset.meshes[0].bounds, 5, 0};
  for (const auto& p : asset.meshes[0].positions) {
    const std::array<double, 3> widened = {p[0], p[1], p[2]};
    EXPECT_TRUE(asset.meshes[0].bounds.contains(Aabb{widened, widened}));
  }
  const AssetCheck check = check_asset(asset);
  EXPECT_TRUE(check.failures.empty()) << check.failures.front();
}

// The run-time API (for moving lights) agrees with the baked table at the static light.
TEST(ShadowAsset, RuntimeLoopsMatchTheBakedTables) {
  const ShadowAsset& asset = courtyard();
  for (const AssetLoops& table : asset.loops) {
    const Silhouette live =
        RuntimeSilhouette(asset.meshes[table.mesh])(asset.lights[table.light].position);
    ASSERT_EQ(live.loops.size(), table.flags.size());
    for (size_t i = 0; i < live.loops.size(); ++i) {
      const std::vector<std::uint32_t> baked(table.edges.begin() + table.offsets[i],
                                             table.edges.begin() + table.offsets[i + 1]);
      ASSERT_EQ(live.loops[i].edges.size(), baked.size());
      for (size_t k = 0; k < baked.size(); ++k) EXPECT_EQ(live.loops[i].edges[k], baked[k] >> 1);
      EXPECT_EQ(live.loops[i].convex, table.flags[i] == 1);
    }
  }
  // A light moved over the ring's hole sees different loops than the sun does.
  const Silhouette moved = RuntimeSilhouette(asset.meshes[2])({2, 5, 1});
  EXPECT_EQ(moved.loops.size(), 2u);
  EXPECT_TRUE(moved.loops[0].convex && moved.loops[1].convex);  // from straight above: two circles
}

TEST(ShadowAsset, RoundTripsExactly) {
  const std::vector<std::uint8_t> bytes = encode_shadow_asset(courtyard(), {});
  const ShadowAsset read = decode_shadow_asset(bytes.data(), bytes.size(), "courtyard.glb");
  EXPECT_EQ(read, courtyard());
  EXPECT_EQ(encode_shadow_asset(read, {}), bytes);  // and writes the same bytes again
}

// The courtyard with every caster simplified to a shadow proxy within 5 cm.
const ShadowAsset& courtyard_with_proxies() {
  static const ShadowAsset asset = [] {
    BuildOptions options;
    options.shadow_lod = parse_shadow_lod("0.05");
    SceneReport report;
    ShadowAsset built = build_scene(WEDGE_DATA_DIR "/scenes/courtyard.gltf", options, report);
    built.generator = "wedgebake test";
    return built;
  }();
  return asset;
}

TEST(ShadowAsset, AShadowProxyKeepsItsRenderMeshAndPassesTheChecks) {
  const ShadowAsset& asset = courtyard_with_proxies();
  const auto ring = std::find_if(asset.meshes.begin(), asset.meshes.end(),
                                 [](const AssetMesh& m) { return m.name == "ring"; });
  ASSERT_NE(ring, asset.meshes.end());
  ASSERT_TRUE(ring->lod.has_value()) << "the 576-triangle ring has room within 5 cm";
  EXPECT_EQ(ring->lod->render_triangles,
            courtyard().meshes[size_t(ring - asset.meshes.begin())].triangles);
  EXPECT_LT(ring->triangles.size(), ring->lod->render_triangles.size());
  EXPECT_EQ(ring->lod->min_tolerance, 0.05);
  // Boxes (12 triangles) have nothing to give: they stay their own shadow meshes.
  for (const AssetMesh& mesh : asset.meshes) {
    if (mesh.triangles.size() == 12) {
      EXPECT_FALSE(mesh.lod.has_value()) << mesh.name;
    }
  }
  const AssetCheck check = check_asset(asset);
  EXPECT_TRUE(check.failures.empty()) << check.failures.front();
  const std::vector<std::uint8_t> bytes = encode_shadow_asset(asset, {});
  const ShadowAsset read = decode_shadow_asset(bytes.data(), bytes.size(), "proxies.glb");
  EXPECT_EQ(read, asset);
  EXPECT_NE(read_error(patched(bytes, "\"fullTriangleCount\":576", "\"fullTriangleCount\":575"))
                .find("the render mesh has 576 triangles"),
            std::string::npos);
  // A proxy moved out through its render surface is caught by meshprep check.
  ShadowAsset swollen = asset;
  AssetMesh& mesh = swollen.meshes[size_t(ring - asset.meshes.begin())];
  std::swap(mesh.positions, mesh.lod->render_positions);
  std::swap(mesh.triangles, mesh.lod->render_triangles);
  for (auto& p : mesh.lod->render_positions)
    for (float& c : p) c *= 0.9f;
  bool named = false;
  for (const std::string& failure : check_asset(swollen).failures)
    named = named || failure.find("lie inside its shadow proxy") != std::string::npos;
  EXPECT_TRUE(named);
}

// A box [1, 2]^3 whose front face bulges to a vertex 1e-9 m past its top edge, joined to
// the top face by a sliver: closed, with every face of non-zero area in doubles, but the
// floats an asset stores put the vertex on the edge and give the sliver zero area.
TriangleMesh box_with_float_sliver() {
  TriangleMesh mesh;
  mesh.positions = {{1, 1, 1}, {2, 1, 1}, {2, 2, 1},
                    {1, 2, 1}, {1, 1, 2}, {2, 1, 2},
                    {2, 2, 2}, {1, 2, 2}, {1.5, 2 + 1e-9, 1 - 1e-9}};
  mesh.triangles = {{0, 2, 1}, {0, 3, 8}, {0, 8, 2}, {3, 2, 8},              // front, sliver
                    {3, 7, 6}, {3, 6, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5},   // top, back, bottom
                    {0, 5, 4}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};  // sides
  return mesh;
}

TEST(ShadowAsset, NoStoredFaceHasZeroArea) {
  const TriangleMesh sliver = box_with_float_sliver();
  ASSERT_EQ(zero_area_face_count(sliver), 0u);
  ASSERT_TRUE(check_closure(sliver, false).bounds_volume);
  TriangleMesh as_floats = sliver;
  for (auto& p : as_floats.positions)
    for (double& c : p) c = float_rounded(c);
  ASSERT_EQ(zero_area_face_count(as_floats), 1u) << "the floats flatten the sliver";

  CasterReport report;
  AssetMesh built = prepare_caster("sliver", sliver, {}, report);
  EXPECT_EQ(zero_area_face_count(stored_mesh(built)), 0u);
  EXPECT_EQ(report.repairs.degenerate_faces_removed, 1u);
  EXPECT_TRUE(built.closed);
  for (size_t f = 0; f < built.triangles.size(); ++f) {
    const auto& n = built.shadow.face_normals[3 * f];
    EXPECT_GT(std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]), 0.5f) << "face " << f;
  }
  ShadowAsset asset;
  built.tree_node = 0;
  asset.tree.bounds = built.bounds;
  asset.meshes.push_back(built);
  AssetCheck check = check_asset(asset);
  EXPECT_TRUE(check.failures.empty()) << check.failures.front();

  // The same mesh stored with its flat sliver, as a builder that skips the step would:
  // meshprep check refuses it, naming the faces.
  AssetMesh& flat = asset.meshes[0];
  flat.positions.clear();
  for (const auto& p : as_floats.positions)
    flat.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
  flat.triangles = as_floats.triangles;
  add_caster_tables(flat, "sliver", false, report);
  check = check_asset(asset);
  ASSERT_FALSE(check.failures.empty());
  EXPECT_NE(check.failures.front().find("1 faces have zero area as stored"), std::string::npos)
      << check.failures.front();

  // --no-repair and --strict refuse to change it.
  CasterOptions strict;
  strict.strict = true;
  EXPECT_THROW(prepare_caster("sliver", sliver, strict, report), InputError);
  CasterOptions no_repair;
  no_repair.repair = false;
  EXPECT_THROW(prepare_caster("sliver", sliver, no_repair, report), UnclosableMeshError);
}

TEST(ShadowAsset, PassesTheKhronosValidator) {
  for (const char* kind : {"derived", "stored", "draco"}) {
    AssetWriteOptions options;
    options.draco = std::string(kind) == "draco";
    if (std::string(kind) == "stored") options.layout = ShadowMeshLayout::stored;
    // The plain assets carry shadow proxies and their render meshes.
    const fs::path file = temporary(std::string(kind) + ".glb");
    write_shadow_asset(options.draco ? courtyard() : courtyard_with_proxies(), file, options);
    const fs::path report = temporary("validator.json");
    const std::string command = "NODE_PATH='" WEDGE_NODE_MODULES "' node '" WEDGE_TOOLS_DIR
                                "/validate_gltf.js' '" +
                                file.string() + "' > '" + report.string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "validator errors in " << file << "; report in " << report;
    std::ifstream in(report);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\"numErrors\": 0"), std::string::npos) << text.substr(0, 2000);
  }
}

// `mesh` as an asset's caster, with its tables (closed or, open, with border edges).
AssetMesh caster_of(const std::string& name, const TriangleMesh& mesh, bool closed) {
  AssetMesh caster;
  caster.name = name;
  caster.closed = closed;
  for (const auto& p : mesh.positions)
    caster.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
  caster.triangles = mesh.triangles;
  Adjacency adjacency = build_adjacency(mesh, name, !closed);
  caster.shadow = build_shadow_mesh(mesh, adjacency);
  caster.edges = adjacency.edges;
  caster.face_edges = adjacency.face_edges;
  for (const auto& p : mesh.positions) caster.bounds.add(p);
  return caster;
}

// The courtyard with shadow proxies and an open caster beside it (a box without its top):
// the version 4 reader derives every edge table, face edge and shadow mesh bit for bit as
// the build made them, as the version 3 reader reads them stored.
TEST(ShadowAssetLayouts, DerivedTablesAreTheStoredOnes) {
  ShadowAsset asset = courtyard_with_proxies();
  TriangleMesh lidless = testing::box_mesh({20, 0, 20}, {21, 1, 21});
  lidless.triangles.erase(lidless.triangles.begin() + 2, lidless.triangles.begin() + 4);
  asset.meshes.push_back(caster_of("lidless", lidless, false));
  AssetWriteOptions stored;
  stored.layout = ShadowMeshLayout::stored;
  const std::vector<std::uint8_t> compact = encode_shadow_asset(asset, {});
  const std::vector<std::uint8_t> full = encode_shadow_asset(asset, stored);
  const ShadowAsset derived = decode_shadow_asset(compact.data(), compact.size(), "v4.glb");
  const ShadowAsset read = decode_shadow_asset(full.data(), full.size(), "v3.glb");
  EXPECT_EQ(derived.version, 4);
  EXPECT_EQ(read.version, 3);
  EXPECT_EQ(derived.meshes, asset.meshes);
  EXPECT_EQ(read.meshes, asset.meshes);
  EXPECT_EQ(derived.loops, read.loops);
  EXPECT_EQ(derived.lights, read.lights);
  EXPECT_EQ(derived.receivers, read.receivers);
  EXPECT_EQ(derived.tree, read.tree);
}

// A caster's bytes: 12 per welded vertex and 12 per triangle in version 4, against 72 per
// triangle more for the shadow mesh's vertices, 48 for its indices, 20 per edge and 12
// per triangle for the face edges in version 3: 10x for a closed mesh (v = t / 2 + 2 -
// 2g, e = 3t / 2), here within the JSON's few hundred bytes.
TEST(ShadowAssetLayouts, ADerivedCasterTakesATenthOfTheBytes) {
  ShadowAsset asset;
  asset.meshes.push_back(caster_of("torus", testing::torus_mesh(3, 1, 96, 48), true));
  const size_t t = asset.meshes[0].triangles.size(), v = asset.meshes[0].positions.size();
  AssetWriteOptions stored;
  stored.layout = ShadowMeshLayout::stored;
  const size_t compact = encode_shadow_asset(asset, {}).size();
  const size_t full = encode_shadow_asset(asset, stored).size();
  EXPECT_NEAR(double(compact), double(12 * v + 12 * t), 2000);
  EXPECT_NEAR(double(full), double(12 * v + 12 * t + 72 * t + 48 * t + 30 * t + 12 * t), 2000);
  EXPECT_GT(full, 9 * compact);
}

// A build for a version 4 asset leaves the shadow mesh to the reader: the caster holds
// none, reports the same counts, and the asset is byte for byte the one a build with the
// shadow mesh writes.
TEST(ShadowAssetLayouts, ABuildForADerivedAssetMakesNoShadowMesh) {
  const TriangleMesh torus = testing::torus_mesh(1.3, 0.37, 30, 14);
  CasterReport with_report, without_report;
  CasterOptions without;
  without.shadow_mesh = false;
  ShadowAsset with_mesh, without_mesh;
  with_mesh.meshes.push_back(prepare_caster("torus", torus, {}, with_report));
  without_mesh.meshes.push_back(prepare_caster("torus", torus, without, without_report));
  EXPECT_TRUE(without_mesh.meshes[0].shadow.indices.empty());
  EXPECT_EQ(without_report.shadow_triangles, with_mesh.meshes[0].shadow.indices.size() / 3);
  EXPECT_EQ(without_report.shadow_vertices, with_mesh.meshes[0].shadow.positions.size());
  with_mesh.tree.bounds = without_mesh.tree.bounds = with_mesh.meshes[0].bounds;
  const std::vector<std::uint8_t> bytes = encode_shadow_asset(without_mesh, {});
  EXPECT_EQ(bytes, encode_shadow_asset(with_mesh, {}));
  EXPECT_EQ(decode_shadow_asset(bytes.data(), bytes.size(), "v4.glb").meshes, with_mesh.meshes);
}

// A version 4 asset's welded mesh must fit its tables: an edge count other than the
// triangles', or two faces that run an edge the same way, is refused by name.
TEST(ShadowAssetLayouts, AWeldedMeshThatDoesNotFitIsRefused) {
  ShadowAsset short_count = courtyard();
  short_count.meshes[1].edges.pop_back();
  const std::string counted = read_error(encode_shadow_asset(short_count, {}));
  EXPECT_NE(counted.find("edgeCount: "), std::string::npos) << counted;
  EXPECT_NE(counted.find("but the triangles have"), std::string::npos) << counted;
  ShadowAsset turned = courtyard();
  std::swap(turned.meshes[1].triangles[0][1], turned.meshes[1].triangles[0][2]);
  const std::string orientation = read_error(encode_shadow_asset(turned, {}));
  EXPECT_NE(orientation.find("meshes[1].triangles"), std::string::npos) << orientation;
  EXPECT_NE(orientation.find("inconsistent orientation"), std::string::npos) << orientation;
}

// Draco's own decoder (the draco_decoder tool) reads the compressed shadow mesh back:
// the same 3t vertices and 4t triangles, every quad still of zero area, and the extruded
// volume still closed (integer winding numbers).
TEST(ShadowAsset, DracoShadowMeshesSurviveDracosOwnDecoder) {
  AssetWriteOptions options;
  options.draco = true;
  const std::vector<std::uint8_t> bytes = encode_shadow_asset(courtyard(), options);
  const ShadowAsset read = decode_shadow_asset(bytes.data(), bytes.size(), "draco.glb");
  const AssetMesh& ring = read.meshes[2];
  ASSERT_EQ(ring.name, "ring");
  EXPECT_GT(ring.shadow_position_step, 0);
  // Find the Draco payload of the ring's primitive through the JSON chunk.
  std::uint32_t json_length;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  const auto json = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  const auto& primitive = json["meshes"][2]["primitives"][0];
  const auto& view =
      json["bufferViews"]
          [primitive["extensions"]["KHR_draco_mesh_compression"]["bufferView"].get<int>()];
  const size_t bin = 20 + json_length + 8;
  const size_t offset = bin + view.value("byteOffset", 0), length = view["byteLength"];
  const fs::path drc = temporary("ring.drc"), ply = temporary("ring.ply");
  write_bytes(drc, std::vector<std::uint8_t>(bytes.begin() + std::ptrdiff_t(offset),
                                             bytes.begin() + std::ptrdiff_t(offset + length)));
  const std::string command =
      "draco_decoder -i '" + drc.string() + "' -o '" + ply.string() + "' > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  SoupImporter soup;
  OpenMesh::IO::Options read_options;
  ASSERT_TRUE(OpenMesh::IO::IOManager().read(ply.string(), soup, read_options));
  const size_t t = ring.triangles.size();
  ASSERT_EQ(soup.points.size(), 3 * t);
  ASSERT_EQ(soup.polygons.size(), 4 * t);
  ShadowMeshData decoded;
  for (const auto& p : soup.points)
    decoded.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
  for (const auto& f : soup.polygons)
    decoded.indices.insert(decoded.indices.end(), f.begin(), f.end());
  EXPECT_EQ(decoded.indices, ring.shadow.indices);  // sequential encoding keeps the order
  for (size_t q = 3 * t; q < decoded.indices.size(); q += 6) {
    ASSERT_EQ(decoded.positions[decoded.indices[q + 1]], decoded.positions[decoded.indices[q + 2]]);
    ASSERT_EQ(decoded.positions[decoded.indices[q]], decoded.positions[decoded.indices[q + 5]]);
  }
  decoded.face_normals = ring.shadow.face_normals;
  const std::array<double, 3> light = read.lights[0].position;
  const auto extruded = extrude_shadow_mesh(decoded, light, 40);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  for (int i = 0; i < 50; ++i) {
    const testing::Vec3 p = {2 + coordinate(random), coordinate(random) * 0.5,
                             1 + coordinate(random)};
    const double w = testing::winding_number(extruded, decoded.indices, p);
    EXPECT_NEAR(w, std::round(w), 1e-6);
  }
}

TEST(ShadowAssetReader, RefusesTruncatedCorruptForeignAndWrongVersions) {
  const std::vector<std::uint8_t> bytes = encode_shadow_asset(courtyard(), {});
  EXPECT_NE(read_error({}).find("too short"), std::string::npos);
  EXPECT_NE(
      read_error(std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 100)).find("truncated"),
      std::string::npos);
  EXPECT_NE(read_error(patched(bytes, "glTF", "gLTF")).find("not a .glb"), std::string::npos);
  EXPECT_NE(read_error(patched(bytes, "\"WEDGE_shadow_asset\":{", "\"WEDGE_shadow_assez\":{"))
                .find("not a wedgebake shadow asset"),
            std::string::npos);
  EXPECT_NE(read_error(patched(bytes, "\"version\":4", "\"version\":7")).find("version 7"),
            std::string::npos);
  EXPECT_NE(read_error(patched(bytes, "\"treeNode\":", "\"treeNodX\":")).find("treeNode: missing"),
            std::string::npos);
  EXPECT_NE(read_error(patched(bytes, "\"vertexCount\":8}", "\"vertexCount\":9}"))
                .find("expected 9 records"),
            std::string::npos);
  // Loop offsets that would pass "at least 3 edges" only by wrapping round 2^32.
  ShadowAsset wrapping = courtyard();
  AssetLoops& table = wrapping.loops[0];
  table.offsets = {0, 0xFFFFFFFEu, static_cast<std::uint32_t>(table.edges.size())};
  table.flags = {0, 0};
  EXPECT_NE(read_error(encode_shadow_asset(wrapping, {})).find("offsets: loop 1 has fewer than 3"),
            std::string::npos)
      << read_error(encode_shadow_asset(wrapping, {}));
  const std::string corrupt = read_error(patched(bytes, "\"asset\":{", "\"asset\":["));
  EXPECT_NE(corrupt.find("asset.glb"), std::string::npos) << corrupt;
  // Random byte damage must give an InputError or a valid asset, never a crash.
  std::mt19937 random(9);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> damaged = bytes;
    for (int k = 0; k < 4; ++k)
      damaged[random() % damaged.size()] ^= std::uint8_t(1 + random() % 255);
    try {
      decode_shadow_asset(damaged.data(), damaged.size(), "damaged.glb");
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace wedge::meshprep
