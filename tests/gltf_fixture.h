// Writing small multi-part glTF scenes for the end-to-end tests: each part a node with its
// own mesh, positions and indices in one external .bin beside the .gltf.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge::testing {

/// One node of a fixture scene.
struct GltfPart {
  std::string name;
  TriangleMesh mesh;        ///< empty: a node without a mesh (an Empty, e.g. a light)
  std::string node_fields;  ///< extra members of the node, e.g. ,"scale":[0,0,0]
};

/// Writes `file` (.gltf) and `file`.bin with one node per part and one mesh per part
/// that has triangles, float positions and uint32 indices, and `extra` appended to the
/// top-level object.
inline void write_gltf_parts(const std::filesystem::path& file, const std::vector<GltfPart>& parts,
                             const std::string& extra = "") {
  std::string bin;
  std::ostringstream nodes, meshes, accessors, views, roots;
  size_t m = 0;  // meshes written so far
  for (size_t i = 0; i < parts.size(); ++i) {
    const TriangleMesh& mesh = parts[i].mesh;
    roots << (i == 0 ? "" : ",") << i;
    if (mesh.triangles.empty()) {
      nodes << (i == 0 ? "" : ",") << R"({"name":")" << parts[i].name << '"' << parts[i].node_fields
            << "}";
      continue;
    }
    const size_t position_offset = bin.size();
    for (const auto& p : mesh.positions)
      for (double c : p) {
        const float f = static_cast<float>(c);
        bin.append(reinterpret_cast<const char*>(&f), 4);
      }
    const size_t index_offset = bin.size();
    for (const auto& t : mesh.triangles)
      for (std::uint32_t v : t) bin.append(reinterpret_cast<const char*>(&v), 4);
    const char* sep = m == 0 ? "" : ",";
    nodes << (i == 0 ? "" : ",") << R"({"name":")" << parts[i].name << R"(","mesh":)" << m
          << parts[i].node_fields << "}";
    meshes << sep << R"({"primitives":[{"attributes":{"POSITION":)" << 2 * m << R"(},"indices":)"
           << 2 * m + 1 << "}]}";
    accessors << sep << R"({"bufferView":)" << 2 * m << R"(,"componentType":5126,"count":)"
              << mesh.positions.size() << R"(,"type":"VEC3"},{"bufferView":)" << 2 * m + 1
              << R"(,"componentType":5125,"count":)" << 3 * mesh.triangles.size()
              << R"(,"type":"SCALAR"})";
    views << sep << R"({"buffer":0,"byteOffset":)" << position_offset << R"(,"byteLength":)"
          << index_offset - position_offset << R"(},{"buffer":0,"byteOffset":)" << index_offset
          << R"(,"byteLength":)" << bin.size() - index_offset << "}";
    ++m;
  }
  std::ofstream(file.string() + ".bin", std::ios::binary) << bin;
  std::ofstream(file) << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[)"
                      << roots.str() << R"(]}],"nodes":[)" << nodes.str() << R"(],"meshes":[)"
                      << meshes.str() << R"(],"accessors":[)" << accessors.str()
                      << R"(],"bufferViews":[)" << views.str() << R"(],"buffers":[{"byteLength":)"
                      << bin.size() << R"(,"uri":")" << file.filename().string() << R"(.bin"}])"
                      << extra << "}";
}

}  // namespace wedge::testing
