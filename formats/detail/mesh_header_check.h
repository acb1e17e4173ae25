// Checks of PLY, OFF and STL headers before OpenMesh reads the file. OpenMesh's readers
// trust their headers: a PLY without `end_header` loops forever printing "Unsupported
// keyword", and an OFF or PLY that claims two billion elements allocates for them before
// it finds the file short. Each count is held to what the file's size can hold.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace wedge {

/// What a header declares, for comparing with what the reader then found.
struct DeclaredCounts {
  std::optional<std::uint64_t> vertices, faces;
  /// ASCII STL only: facets with a coordinate that is not a finite number, which
  /// OpenMesh's reader drops without a word, and the first of them ("line 7: ...").
  std::uint64_t corrupt_faces = 0;
  std::string first_corrupt;
};

/// Throws InputError naming `file` and the header line at fault when a .ply, .off or
/// .stl header is malformed or claims more elements than the file's bytes can hold;
/// returns the counts it declares, and for an ASCII STL the facets whose coordinates are
/// not finite numbers. Other extensions pass unchecked.
DeclaredCounts check_mesh_header(const std::filesystem::path& file);

}  // namespace wedge
