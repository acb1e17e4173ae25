// Reads shadow assets through the installed package's public headers, as an engine would,
// and asserts what it gets: every table keeps the rules of formats/WEDGE_shadow_asset.md
// (written again here from the specification, not from the reader's code), a stored
// table broken on purpose breaks the rule it should, the meshes and lights are those that
// `meshprep info --json` reports, tables stored in the file (version 3) read as the
// derived ones, and a missing file is a bad-input error that names it.
// Usage: installed_reader_test [gtest flags] ASSET STORED FLIPPED INFO_JSON, where ASSET
// is a scene as `meshprep build` writes it, STORED the same with --stored-shadow-meshes,
// FLIPPED that with edge 0's forward flag of mesh 0 flipped, and INFO_JSON ASSET's
// `meshprep info --json`.
#include <gtest/gtest.h>
#include <wedgebake/core/errors.h>
#include <wedgebake/formats/shadow_asset.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

struct Inputs {
  std::filesystem::path asset, stored, flipped, info;
};
Inputs inputs;

// The corner of face `t` at which the side from -> to starts, or 3 when the face has no
// such side.
size_t corner_running(const std::array<std::uint32_t, 3>& t, std::uint32_t from, std::uint32_t to) {
  for (size_t k = 0; k < 3; ++k)
    if (t[k] == from && t[(k + 1) % 3] == to) return k;
  return 3;
}

// The broken rules of one mesh, each once: require(holds, rule) records `rule` when it
// does not hold and says whether it held, so that a check whose indices depend on an
// earlier one is skipped when that one failed.
class Rules {
 public:
  bool require(bool holds, const std::string& rule) {
    if (!holds && std::find(broken_.begin(), broken_.end(), rule) == broken_.end())
      broken_.push_back(rule);
    return holds;
  }
  const std::vector<std::string>& broken() const { return broken_; }

 private:
  std::vector<std::string> broken_;
};

// The rules of formats/WEDGE_shadow_asset.md that `mesh` breaks:
// - edges: v0 < v1, and f0 runs v0 -> v1 exactly when `forward`, f1 the other way (a
//   closed mesh has both faces); the face's faceEdges entry at that corner is the edge;
// - shadow mesh: vertex 3f + k is corner k of face f, bit for bit, carrying f's unit
//   normal; then f's cap, then for each edge with two faces the quad (b0, a0, a1), (b0,
//   a1, b1), where f0 runs a -> b, whose copies coincide so that it has zero area.
std::vector<std::string> broken_rules(const wedge::AssetMesh& mesh) {
  Rules rules;
  const size_t t = mesh.triangles.size();
  if (!rules.require(mesh.face_edges.size() == t, "faceEdges is not one triple per triangle") ||
      !rules.require(
          mesh.shadow.positions.size() == 3 * t && mesh.shadow.face_normals.size() == 3 * t,
          "the shadow mesh is not 3 vertices per triangle"))
    return rules.broken();
  std::vector<std::uint32_t> quads;  // indices of the expected edge quads, in edge order
  for (std::uint32_t e = 0; e < mesh.edges.size(); ++e) {
    const wedge::EdgeRecord& edge = mesh.edges[e];
    rules.require(edge.v0 < edge.v1, "an edge with v0 >= v1");
    const std::uint32_t a = edge.f0_forward ? edge.v0 : edge.v1;
    const std::uint32_t b = edge.f0_forward ? edge.v1 : edge.v0;
    if (!rules.require(edge.f0 < t, "an edge naming a face past the triangles")) continue;
    const size_t k0 = corner_running(mesh.triangles[edge.f0], a, b);
    if (!rules.require(k0 != 3, "an edge whose f0 does not run it as its forward flag says"))
      continue;
    rules.require(mesh.face_edges[edge.f0][k0] == e, "a faceEdges entry that is not its edge");
    if (edge.f1 == wedge::kNoFace) {
      rules.require(!mesh.closed, "an edge of a closed mesh with one face");
      continue;
    }
    if (!rules.require(edge.f1 < t, "an edge naming a face past the triangles")) continue;
    const size_t k1 = corner_running(mesh.triangles[edge.f1], b, a);
    if (!rules.require(k1 != 3, "an edge whose f1 does not run it opposite to f0")) continue;
    rules.require(mesh.face_edges[edge.f1][k1] == e, "a faceEdges entry that is not its edge");
    const auto a0 = static_cast<std::uint32_t>(3 * edge.f0 + k0);
    const auto b0 = static_cast<std::uint32_t>(3 * edge.f0 + (k0 + 1) % 3);
    const auto b1 = static_cast<std::uint32_t>(3 * edge.f1 + k1);
    const auto a1 = static_cast<std::uint32_t>(3 * edge.f1 + (k1 + 1) % 3);
    quads.insert(quads.end(), {b0, a0, a1, b0, a1, b1});
    rules.require(mesh.shadow.positions[a0] == mesh.shadow.positions[a1] &&
                      mesh.shadow.positions[b0] == mesh.shadow.positions[b1],
                  "an edge quad whose copies do not coincide");
  }
  if (!rules.require(mesh.shadow.indices.size() >= 3 * t,
                     "the shadow mesh has no cap for each face"))
    return rules.broken();
  for (size_t f = 0; f < t; ++f) {
    const auto& p = mesh.positions;
    const auto& c = mesh.triangles[f];
    const std::array<double, 3> u{p[c[1]][0] - p[c[0]][0], p[c[1]][1] - p[c[0]][1],
                                  p[c[1]][2] - p[c[0]][2]};
    const std::array<double, 3> w{p[c[2]][0] - p[c[0]][0], p[c[2]][1] - p[c[0]][1],
                                  p[c[2]][2] - p[c[0]][2]};
    const std::array<double, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                                  u[0] * w[1] - u[1] * w[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (size_t k = 0; k < 3; ++k) {
      rules.require(mesh.shadow.positions[3 * f + k] == p[c[k]], "a shadow vertex off its corner");
      rules.require(mesh.shadow.indices[3 * f + k] == 3 * f + k, "a cap that is not its face");
      const auto& m = mesh.shadow.face_normals[3 * f + k];
      for (size_t axis = 0; axis < 3; ++axis)
        rules.require(std::abs(m[axis] - n[axis] / length) <= 1e-6, "a face normal off its face's");
    }
  }
  rules.require(mesh.shadow.indices.size() == 3 * t + quads.size() &&
                    std::equal(quads.begin(), quads.end(), mesh.shadow.indices.begin() + 3 * t),
                "the edge quads are not (b0, a0, a1), (b0, a1, b1) in edge order");
  return rules.broken();
}

std::string joined(const std::vector<std::string>& rules) {
  std::string text;
  for (const std::string& rule : rules) text += (text.empty() ? "" : "; ") + rule;
  return text;
}

TEST(InstalledReader, EveryTableKeepsTheFormatsRules) {
  for (const std::filesystem::path& file : {inputs.asset, inputs.stored}) {
    const wedge::ShadowAsset asset = wedge::read_shadow_asset(file);
    ASSERT_FALSE(asset.meshes.empty()) << file;
    for (const wedge::AssetMesh& mesh : asset.meshes)
      EXPECT_TRUE(broken_rules(mesh).empty())
          << file << ": mesh " << mesh.name << ": " << joined(broken_rules(mesh));
  }
}

// The reader takes a stored table as it is, so a flipped forward flag reaches the rules,
// which must name it, in that mesh alone.
TEST(InstalledReader, TheRulesCatchAFlippedForwardFlag) {
  const wedge::ShadowAsset asset = wedge::read_shadow_asset(inputs.flipped);
  ASSERT_FALSE(asset.meshes.empty());
  const std::vector<std::string> broken = broken_rules(asset.meshes[0]);
  EXPECT_NE(std::find(broken.begin(), broken.end(),
                      "an edge whose f0 does not run it as its forward flag says"),
            broken.end())
      << joined(broken);
  for (size_t m = 1; m < asset.meshes.size(); ++m)
    EXPECT_TRUE(broken_rules(asset.meshes[m]).empty()) << asset.meshes[m].name;
}

TEST(InstalledReader, MeshesAndLightsAreThoseMeshprepInfoReports) {
  const wedge::ShadowAsset asset = wedge::read_shadow_asset(inputs.asset);
  const nlohmann::json info = nlohmann::json::parse(std::ifstream(inputs.info));
  ASSERT_EQ(asset.meshes.size(), info["meshes"].size());
  ASSERT_EQ(asset.lights.size(), info["lights"].size());
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    EXPECT_EQ(asset.meshes[m].name, info["meshes"][m]["name"]);
    EXPECT_EQ(asset.meshes[m].triangles.size(), info["meshes"][m]["triangles"]);
    EXPECT_EQ(asset.meshes[m].edges.size(), info["meshes"][m]["edges"]);
  }
  for (size_t l = 0; l < asset.lights.size(); ++l) {
    EXPECT_EQ(asset.lights[l].name, info["lights"][l]["name"]);
    EXPECT_DOUBLE_EQ(asset.lights[l].radius, info["lights"][l]["radius"].get<double>());
  }
}

// Version 3 stores the adjacency and the shadow meshes that older files leave to the
// reader to derive; the two must be the same tables.
TEST(InstalledReader, StoredTablesReadAsTheDerivedOnes) {
  const wedge::ShadowAsset derived = wedge::read_shadow_asset(inputs.asset);
  const wedge::ShadowAsset stored = wedge::read_shadow_asset(inputs.stored);
  ASSERT_EQ(derived.meshes.size(), stored.meshes.size());
  for (size_t m = 0; m < derived.meshes.size(); ++m) {
    const wedge::AssetMesh& a = derived.meshes[m];
    const wedge::AssetMesh& b = stored.meshes[m];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.triangles, b.triangles) << a.name;
    EXPECT_EQ(a.edges, b.edges) << a.name;
    EXPECT_EQ(a.face_edges, b.face_edges) << a.name;
    EXPECT_EQ(a.shadow.positions, b.shadow.positions) << a.name;
    EXPECT_EQ(a.shadow.indices, b.shadow.indices) << a.name;
  }
  ASSERT_EQ(derived.lights.size(), stored.lights.size());
  for (size_t l = 0; l < derived.lights.size(); ++l)
    EXPECT_EQ(derived.lights[l].name, stored.lights[l].name);
}

TEST(InstalledReader, AMissingFileIsABadInputErrorThatNamesIt) {
  const std::filesystem::path missing = inputs.asset.parent_path() / "missing.glb";
  ASSERT_FALSE(std::filesystem::exists(missing));
  try {
    wedge::read_shadow_asset(missing);
    ADD_FAILURE() << "read " << missing;
  } catch (const wedge::WedgeError& error) {
    EXPECT_EQ(error.code(), wedge::ExitCode::bad_input);
    EXPECT_NE(std::string(error.what()).find("missing.glb"), std::string::npos) << error.what();
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc != 5) {
    std::fprintf(stderr, "usage: installed_reader_test [gtest flags] ASSET STORED FLIPPED INFO\n");
    return 1;
  }
  inputs = {argv[1], argv[2], argv[3], argv[4]};
  return RUN_ALL_TESTS();
}
