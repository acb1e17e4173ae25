// An asset's planar light (formats/WEDGE_shadow_asset.md version 2) as lutgen's
// PlanarLight, for the Embree reference's area sampling and for the table a textured
// light's "analytic" coverage uses.
#pragma once

#include "formats/shadow_asset.h"
#include "lutgen/ama4d.h"
#include "lutgen/planar_light.h"

namespace wedge {

/// The rectangle of `light` (shape `rect`): its frame only, no texture.
PlanarLight planar_frame_of(const AssetLight& light);

/// The rectangle of `light` (shape `rect`), its embedded PNG decoded. Throws InputError
/// naming the light when the PNG does not decode.
PlanarLight planar_light_of(const AssetLight& light);

/// Texels per axis of the table a textured light gets when no --coverage table serves it:
/// the smallest sector-triangle size that meets 1/256 for the bundled softbox within
/// 2 MiB (docs/tables.md section 3).
inline constexpr int kTexturedLightTableSize = 31;

/// The sector-triangle ama4d table of a textured rect light, from its exact measure,
/// with the texture's file name and SHA-256 recorded. A textured light's measure has no
/// closed form a shader can evaluate, so this stands in for "analytic".
Ama4dTable textured_light_table(const AssetLight& light);

}  // namespace wedge
