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

/// What a lenient read (`meshprep build --lenient`) dropped where a strict one refuses
/// the file: faces over a missing vertex or a non-finite coordinate, and faces or
/// vertices a header declares that could not be read.
struct LenientDrops {
  size_t faces = 0;
  size_t vertices = 0;
  std::string first;  ///< the first dropped element, as the strict read words its refusal

  /// Records dropped faces and vertices; the first drop's wording is kept.
  void add(size_t dropped_faces, size_t dropped_vertices, const std::string& why);
  /// "WHERE: --lenient dropped 3 faces and 1 vertices (first: ...)", or empty when
  /// nothing was dropped: the warning a lenient read prints.
  std::string warning(const std::string& where) const;
};

/// Builds a mesh from triangles over `positions`, welding bit-identical positions (after
/// turning -0 into +0) so that shared edges can be recognised. Welded vertices keep the
/// order of their first use. A triangle with a non-finite coordinate or an index past
/// the positions is refused with InputError starting with `where`, or, when `lenient` is
/// given, dropped and counted there.
TriangleMesh make_welded_mesh(const std::vector<std::array<double, 3>>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::string& where, LenientDrops* lenient = nullptr);

/// Reads a mesh by its extension: .obj with the project's streaming reader
/// (obj_reader.h), .ply, .off and .stl with OpenMesh. Throws InputError naming the file
/// when it cannot be read, has an unknown extension, holds no triangles, or holds a
/// corrupt element (a non-finite coordinate, an index past the vertices, fewer faces or
/// vertices than the header declares); with `lenient`, corrupt elements are dropped and
/// counted there instead.
TriangleMesh load_triangle_mesh(const std::filesystem::path& file, LenientDrops* lenient = nullptr);

/// The same with OpenMesh's reader for every format, OBJ included: the independent
/// reader the tests compare obj_reader.h against.
TriangleMesh load_triangle_mesh_with_openmesh(const std::filesystem::path& file,
                                              LenientDrops* lenient = nullptr);

}  // namespace wedge
