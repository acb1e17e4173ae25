#include "formats/mesh_import.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

#include "formats/errors.h"
#include "formats/file_io.h"
#include "formats/openmesh_soup.h"

namespace wedge {

namespace {

constexpr std::uint32_t kUnused = ~std::uint32_t{0};

// Hash of a position's bit pattern (FNV-1a over the three doubles).
struct PositionHash {
  size_t operator()(const std::array<double, 3>& p) const {
    std::uint64_t hash = 1469598103934665603ull;
    for (double c : p) {
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof bits);
      hash = (hash ^ bits) * 1099511628211ull;
    }
    return static_cast<size_t>(hash ^ (hash >> 29));
  }
};

}  // namespace

size_t TriangleMesh::boundary_edges() const {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return static_cast<size_t>(
      std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
}

TriangleMesh make_welded_mesh(const std::vector<std::array<double, 3>>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::string& where) {
  TriangleMesh result;
  std::unordered_map<std::array<double, 3>, std::uint32_t, PositionHash> welded;
  welded.reserve(positions.size());
  std::vector<std::uint32_t> remap(positions.size(), kUnused);
  result.triangles.reserve(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    std::array<std::uint32_t, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t index = triangles[t][k];
      if (index >= positions.size()) {
        throw InputError(where + ": triangle " + std::to_string(t) + " refers to vertex " +
                         std::to_string(index) + " of " + std::to_string(positions.size()));
      }
      if (remap[index] == kUnused) {
        std::array<double, 3> position = positions[index];
        for (double& c : position) {
          if (!std::isfinite(c)) {
            throw InputError(where + ": vertex " + std::to_string(index) +
                             ": expected finite coordinates");
          }
          c += 0.0;  // -0 welds with +0
        }
        const auto [it, inserted] =
            welded.emplace(position, static_cast<std::uint32_t>(result.positions.size()));
        if (inserted) result.positions.push_back(position);
        remap[index] = it->second;
      }
      triangle[k] = remap[index];
    }
    result.triangles.push_back(triangle);
  }
  return result;
}

TriangleMesh load_triangle_mesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name + ": no such file");
  const std::string extension = lowercase_extension(file);
  if (extension != ".obj" && extension != ".ply" && extension != ".off" && extension != ".stl") {
    throw InputError(name + ": expected a mesh in .obj, .ply, .off or .stl, found extension '" +
                     extension + "'");
  }
  SoupImporter soup;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::IOManager().read(name, soup, options))
    throw InputError(
        name + ": OpenMesh could not read the mesh (corrupt, truncated or an unsupported variant)");
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (const auto& corners : soup.polygons) {
    // Fan triangulation, as OpenMesh's own triangulate() does for polygonal faces.
    for (size_t k = 1; k + 1 < corners.size(); ++k)
      triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }
  const std::vector<std::array<double, 3>>& positions = soup.points;
  TriangleMesh result = make_welded_mesh(positions, triangles, name);
  if (result.triangles.empty()) throw InputError(name + ": the mesh holds no faces");
  return result;
}

}  // namespace wedge
