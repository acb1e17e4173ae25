#include "formats/mesh_import.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cmath>
#include <map>

#include "formats/errors.h"

namespace wedge {

namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble>;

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

TriangleMesh load_triangle_mesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name + ": no such file");
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension != ".obj" && extension != ".ply" && extension != ".off" && extension != ".stl") {
    throw InputError(name + ": expected a mesh in .obj, .ply, .off or .stl, found extension '" +
                     extension + "'");
  }
  PolyMesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, name))
    throw InputError(name + ": OpenMesh could not read the mesh");
  TriangleMesh result;
  std::map<std::array<double, 3>, std::uint32_t> welded;
  std::vector<std::uint32_t> remap(mesh.n_vertices());
  for (const auto vertex : mesh.vertices()) {
    const auto p = mesh.point(vertex);
    const std::array<double, 3> position = {p[0], p[1], p[2]};
    for (double c : position) {
      if (!std::isfinite(c)) {
        throw InputError(name + ": vertex " + std::to_string(vertex.idx()) +
                         ": expected finite coordinates");
      }
    }
    const auto [it, inserted] =
        welded.emplace(position, static_cast<std::uint32_t>(result.positions.size()));
    if (inserted) result.positions.push_back(position);
    remap[static_cast<size_t>(vertex.idx())] = it->second;
  }
  for (const auto face : mesh.faces()) {
    std::vector<std::uint32_t> corners;
    for (const auto vertex : mesh.fv_range(face))
      corners.push_back(remap[static_cast<size_t>(vertex.idx())]);
    // Fan triangulation, as OpenMesh's own triangulate() does for polygonal faces.
    for (size_t k = 1; k + 1 < corners.size(); ++k)
      result.triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }
  if (result.triangles.empty()) throw InputError(name + ": the mesh holds no faces");
  return result;
}

}  // namespace wedge
