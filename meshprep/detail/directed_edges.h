// Which face runs each directed edge of a triangle mesh, by vertex index: the twin of a
// half-edge u -> v is the face that runs v -> u.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// The faces of a mesh by the directed edges they run.
class DirectedEdges {
 public:
  /// Indexes every directed edge of `mesh`'s faces (a later face running an edge again
  /// replaces the earlier one; the meshes this serves are consistently oriented).
  explicit DirectedEdges(const TriangleMesh& mesh) {
    face_of_.reserve(mesh.triangles.size() * 3);
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f)
      for (size_t k = 0; k < 3; ++k)
        face_of_[key(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3])] = f;
  }
  /// The face that runs `from` -> `to`, if any.
  std::optional<std::uint32_t> face_running(std::uint32_t from, std::uint32_t to) const {
    const auto it = face_of_.find(key(from, to));
    return it == face_of_.end() ? std::nullopt : std::optional(it->second);
  }

 private:
  static std::uint64_t key(std::uint32_t from, std::uint32_t to) {
    return std::uint64_t(from) << 32 | to;
  }
  std::unordered_map<std::uint64_t, std::uint32_t> face_of_;
};

}  // namespace wedge::meshprep
