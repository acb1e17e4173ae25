// A streaming reader for the geometry of Wavefront OBJ files: `v` positions and `f`
// faces (with `v`, `v/vt`, `v//vn` and `v/vt/vn` corners, negative relative indices,
// polygons fan-triangulated, `\` line continuations); every other statement is skipped.
// It replaces OpenMesh's OBJ reader on the build path because that reader parses through
// iostreams and per-line string streams at about 17 MB/s, which alone took twice
// gltfpack's whole run on a 1M-triangle export (against an end-to-end target of 2x gltfpack); this
// one parses the bytes with std::from_chars in one pass. OpenMesh stays the reader of PLY, OFF and
// STL, and the independent reference the tests hold this reader to.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge {

/// An OBJ file's positions, in file order, and its faces as triangles over them.
struct ObjGeometry {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// The file's parts: each `o NAME` or `g NAME` statement starts (or, for a name seen
  /// before, resumes) the part of that name; faces before any belong to the part named "".
  /// Names in the order of their first statement.
  std::vector<std::string> part_names{""};
  /// Per triangle, its part (an index into part_names).
  std::vector<std::uint32_t> part_of;
  /// Faces with fewer than three corners, skipped (as OpenMesh's reader skips them).
  size_t short_faces = 0;
};

/// Parses OBJ text (`o` and `g` statements name the parts); `name` starts every error. Throws
/// InputError naming the line for a `v` without three numbers, a corner that is not an index, an
/// index of 0, or one that refers past the file's vertices, and for a non-finite coordinate. With
/// `lenient`, a face with a bad index is dropped and counted there, and a non-finite coordinate is
/// kept for make_welded_mesh to drop the faces that use it.
ObjGeometry parse_obj(const char* text, size_t size, const std::string& name,
                      LenientDrops* lenient = nullptr);

/// Reads and parses an OBJ file (parse_obj). Throws InputError naming the file when it
/// cannot be read.
ObjGeometry read_obj(const std::filesystem::path& file, LenientDrops* lenient = nullptr);

}  // namespace wedge
