// Placing a node's `extras.wedgeLight` (docs/scenes.md section 9) in the world: the
// rectangle's frame from the node's world matrix, its texture resolved inside the glTF's
// folder.
#pragma once

#include <Imath/ImathMatrix.h>

#include <filesystem>
#include <string>

#include "formats/detail/gltf_extras.h"
#include "formats/scene_import.h"

namespace wedge {

/// The light `extra` describes on the node `where` names, called `name`, placed by
/// `world`. A rectangle is [-w/2, w/2] x [-h/2, h/2] in the node's local XY plane and
/// emits towards local -Z. Throws InputError naming `where` when the images of local X
/// and Y are not orthogonal or vanish, when the matrix mirrors the light, and when the
/// texture is missing, outside `folder` (the glTF's canonical folder) or not a PNG.
ImportedLight place_wedge_light(const WedgeLightExtra& extra, const Imath::M44d& world,
                                const std::filesystem::path& folder, const std::string& where,
                                const std::string& name);

}  // namespace wedge
