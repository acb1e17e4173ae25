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

/// The largest light coordinate, half size or radius accepted, in metres. The viewer works
/// in float, where products of two lengths (the cross and dot products of its
/// projections) must stay finite and keep some digits: 1e12 m is far beyond any scene, and
/// its square, 1e24, far from float's 3.4e38.
inline constexpr double kMaxLightExtent = 1e12;

/// Throws InputError naming `where` when `light`'s position, half size or radius is not
/// finite or exceeds kMaxLightExtent (a world matrix whose w is 0, a translation of
/// 1e300, a size of 1e30).
void require_light_within_bounds(const ImportedLight& light, const std::string& where);

}  // namespace wedge
