// glTF 2.0 import through tinygltf: the default scene's node hierarchy, every triangle
// primitive (plain or KHR_draco_mesh_compression), and KHR_lights_punctual point lights.
#pragma once

#include <filesystem>

#include "formats/scene_import.h"

namespace wedge {

/// Reads a .gltf or .glb file. External buffers must lie in the file's folder. Throws
/// InputError naming the file, and the node, mesh or accessor at fault.
ImportedScene import_gltf(const std::filesystem::path& file, const ImportOptions& options);

}  // namespace wedge
