// The scene files of `lutgen compare` (docs/scenes.md sections 7 and 9): a sphere light
// or a planar one (`"shape": "rect"`),
// planar occluder loops, and receiver points (a grid on z = const, or a list). As an
// extension, "meshes" adds closed occluder meshes:
//   "meshes": [{"file": "cube.obj", "scale": 1, "translate": [x, y, z]}]
// (file relative to the scene's folder; scale and translate optional), and "loops" may
// then be empty.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lutgen/detail/triangulate.h"
#include "lutgen/planar_light.h"
#include "lutgen/projection.h"

namespace wedge {

/// A parsed comparison scene. Units are metres.
struct Scene {
  SphereLight light;  ///< the sphere light, unless planar_light is set
  /// A rectangle light (docs/scenes.md section 9); when set, it is the scene's light.
  std::optional<PlanarLight> planar_light;
  std::vector<Loop3> loops;
  std::vector<Triangle> mesh_triangles;  ///< closed meshes, outward-facing winding
  /// The meshes' own topology: triangle t is mesh_corners[t] over mesh_vertices, each
  /// mesh file's indices as it stores them, so that edges pair by vertex, never by position.
  std::vector<glm::dvec3> mesh_vertices;
  std::vector<std::array<std::uint32_t, 3>> mesh_corners;
  std::vector<glm::dvec3> receivers;  ///< grid order: x varies slowest
};

/// Adds a closed mesh to `scene`: its triangles to mesh_triangles, and its vertices and
/// indices (offset past the meshes before it) to mesh_vertices and mesh_corners.
void add_mesh(Scene& scene, const std::vector<glm::dvec3>& vertices,
              const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// Parses a scene from JSON text; `source` names it in errors, which give the JSON
/// pointer of the offending value, what was expected and what was found. Mesh files are
/// looked up relative to `base_folder`; a mesh that is not closed is refused.
Scene parse_scene(const std::string& json_text, const std::string& source,
                  const std::filesystem::path& base_folder = ".");

/// Reads and parses a scene file. Throws InputError.
Scene load_scene(const std::filesystem::path& file);

}  // namespace wedge
