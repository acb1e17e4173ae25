// Reads a shadow asset through the installed package's public headers, checks the tables
// it gets against the rules of formats/WEDGE_shadow_asset.md (written again here from the
// specification, as an engine would), and prints, one line each, every mesh's name,
// triangle and edge counts, and every light's name and radius, so that the test can also
// hold them against `meshprep info --json`. Exits 3 naming every broken rule.
#include <wedgebake/core/errors.h>
#include <wedgebake/formats/shadow_asset.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// The corner of face `t` at which the side from -> to starts, or 3 when the face has no
// such side.
size_t corner_running(const std::array<std::uint32_t, 3>& t, std::uint32_t from, std::uint32_t to) {
  for (size_t k = 0; k < 3; ++k)
    if (t[k] == from && t[(k + 1) % 3] == to) return k;
  return 3;
}

// The rules of formats/WEDGE_shadow_asset.md, each an assertion on what the reader
// returned: require(holds, rule) records `rule` when it does not hold, once per rule, and
// says whether it held, so that a check whose indices depend on an earlier one is skipped
// when that one failed. Every broken rule of an asset is reported, not just the first.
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

// Checks `mesh` against the specification itself, not the reader's code:
// - edges: v0 < v1, and f0 runs v0 -> v1 exactly when `forward`, f1 the other way (a
//   closed mesh has both faces); the face's faceEdges entry at that corner is the edge;
// - shadow mesh: vertex 3f + k is corner k of face f, bit for bit, carrying f's unit
//   normal; then f's cap, then for each edge with two faces the quad (b0, a0, a1), (b0,
//   a1, b1), where f0 runs a -> b, whose copies coincide so that it has zero area.
void check_mesh(const wedge::AssetMesh& mesh, Rules& rules) {
  const size_t t = mesh.triangles.size();
  if (!rules.require(mesh.face_edges.size() == t, "faceEdges is not one triple per triangle") ||
      !rules.require(
          mesh.shadow.positions.size() == 3 * t && mesh.shadow.face_normals.size() == 3 * t,
          "the shadow mesh is not 3 vertices per triangle"))
    return;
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
    return;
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
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: read_asset FILE.glb\n");
    return 1;
  }
  try {
    const wedge::ShadowAsset asset = wedge::read_shadow_asset(argv[1]);
    bool sound = true;
    for (const wedge::AssetMesh& mesh : asset.meshes) {
      Rules rules;
      check_mesh(mesh, rules);
      for (const std::string& rule : rules.broken())
        std::fprintf(stderr, "%s: mesh %s: %s\n", argv[1], mesh.name.c_str(), rule.c_str());
      sound = sound && rules.broken().empty();
      std::printf("mesh %s %zu %zu\n", mesh.name.c_str(), mesh.triangles.size(), mesh.edges.size());
    }
    if (!sound) return 3;
    for (const wedge::AssetLight& light : asset.lights)
      std::printf("light %s %.6g\n", light.name.c_str(), light.radius);
  } catch (const wedge::WedgeError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return static_cast<int>(error.code());
  }
  return 0;
}
