// Reads a shadow asset through the installed package's public headers, checks the tables
// it gets against the invariants of formats/WEDGE_shadow_asset.md, and prints, one line
// each, every mesh's name, triangle and edge counts, and every light's name and radius,
// so that the test can also hold them against `meshprep info --json`. Exits 3 naming the
// first broken invariant.
#include <wedgebake/core/errors.h>
#include <wedgebake/formats/shadow_asset.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

// The first invariant `mesh` breaks, or an empty string: 3t shadow vertices, t caps and
// two zero-area triangles per edge, one edge triple per face, and edges whose ends are a
// side of both their faces (a closed mesh has no missing face).
std::string broken_invariant(const wedge::AssetMesh& mesh) {
  const size_t t = mesh.triangles.size(), e = mesh.edges.size();
  if (mesh.shadow.positions.size() != 3 * t) return "shadow positions are not 3 per triangle";
  if (mesh.shadow.indices.size() != 3 * (t + 2 * e))
    return "shadow indices are not the caps plus two triangles per edge";
  if (mesh.face_edges.size() != t) return "face_edges is not one triple per triangle";
  if (mesh.closed && 2 * e != 3 * t) return "a closed mesh with 2e != 3t";
  for (const wedge::EdgeRecord& edge : mesh.edges) {
    if (edge.v0 >= edge.v1) return "an edge with v0 >= v1";
    for (std::uint32_t f : {edge.f0, edge.f1}) {
      if (f == wedge::kNoFace && !mesh.closed) continue;
      if (f >= t) return "an edge naming a face past the triangles";
      int ends = 0;
      for (std::uint32_t v : mesh.triangles[f]) ends += v == edge.v0 || v == edge.v1;
      if (ends != 2) return "an edge that is not a side of its face";
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: read_asset FILE.glb\n");
    return 1;
  }
  try {
    const wedge::ShadowAsset asset = wedge::read_shadow_asset(argv[1]);
    for (const wedge::AssetMesh& mesh : asset.meshes) {
      if (const std::string broken = broken_invariant(mesh); !broken.empty()) {
        std::fprintf(stderr, "%s: mesh %s: %s\n", argv[1], mesh.name.c_str(), broken.c_str());
        return 3;
      }
      std::printf("mesh %s %zu %zu\n", mesh.name.c_str(), mesh.triangles.size(), mesh.edges.size());
    }
    for (const wedge::AssetLight& light : asset.lights)
      std::printf("light %s %.6g\n", light.name.c_str(), light.radius);
  } catch (const wedge::WedgeError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return static_cast<int>(error.code());
  }
  return 0;
}
