// Reads a shadow asset through the installed package's public headers and prints, one line
// each, every mesh's name, triangle and edge counts, and every light's name and radius, so
// that the test can hold them against `meshprep info --json`.
#include <wedgebake/core/errors.h>
#include <wedgebake/formats/shadow_asset.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: read_asset FILE.glb\n");
    return 1;
  }
  try {
    const wedge::ShadowAsset asset = wedge::read_shadow_asset(argv[1]);
    for (const wedge::AssetMesh& mesh : asset.meshes)
      std::printf("mesh %s %zu %zu\n", mesh.name.c_str(), mesh.triangles.size(), mesh.edges.size());
    for (const wedge::AssetLight& light : asset.lights)
      std::printf("light %s %.6g\n", light.name.c_str(), light.radius);
  } catch (const wedge::WedgeError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return static_cast<int>(error.code());
  }
  return 0;
}
