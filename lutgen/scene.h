// The scene files of `lutgen compare` (LUT-CONVENTIONS section 7): a sphere light,
// planar occluder loops, and receiver points (a grid on z = const, or a list).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lutgen/projection.h"

namespace wedge {

/// A parsed comparison scene. Units are metres.
struct Scene {
  SphereLight light;
  std::vector<Loop3> loops;
  std::vector<glm::dvec3> receivers;  ///< grid order: x varies slowest
};

/// Parses a scene from JSON text; `source` names it in errors, which give the JSON
/// pointer of the offending value, what was expected and what was found.
Scene parse_scene(const std::string& json_text, const std::string& source);

/// Reads and parses a scene file. Throws InputError.
Scene load_scene(const std::filesystem::path& file);

}  // namespace wedge
