// Mesh import for occluder models: OBJ, PLY, OFF and STL through OpenMesh. Faces are
// triangulated and identical positions welded, so shared edges can be recognised.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// Triangles over shared, welded positions, in the file's winding order.
struct TriangleMesh {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// Number of undirected edges used by exactly one triangle (0 for a closed mesh).
  size_t boundary_edges() const;
};

/// Builds a mesh from triangles over `positions`, welding bit-identical positions (after
/// turning -0 into +0) so that shared edges can be recognised. Welded vertices keep the
/// order of their first use. Throws InputError starting with `where` for a non-finite
/// coordinate or an index past the positions.
TriangleMesh make_welded_mesh(const std::vector<std::array<double, 3>>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::string& where);

/// Reads a mesh by its extension: .obj with the project's streaming reader
/// (obj_reader.h), .ply, .off and .stl with OpenMesh. Throws InputError naming the file
/// when it cannot be read, has an unknown extension, holds no triangles, or holds a
/// non-finite coordinate.
TriangleMesh load_triangle_mesh(const std::filesystem::path& file);

/// The same with OpenMesh's reader for every format, OBJ included: the independent
/// reader the tests compare obj_reader.h against.
TriangleMesh load_triangle_mesh_with_openmesh(const std::filesystem::path& file);

}  // namespace wedge
