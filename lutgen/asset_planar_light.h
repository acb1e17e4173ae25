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

/// Texels per axis of the table a textured light with a large texture gets when no
/// --coverage table serves it (a small texture's E is evaluated exactly instead): the
/// largest sector-triangle size within 2 MiB as HALF with its sector table (32^4 texels
/// alone fill 2 MiB), which meets 1/256 for a smooth texture such as the bundled softbox
/// but not for hard texel edges (docs/tables.md section 3).
inline constexpr int kTexturedLightTableSize = 31;

/// The sector-triangle ama4d table of a textured rect light, from its exact measure,
/// with the texture's file name and SHA-256 recorded: what stands in for "analytic" where
/// the texture is too large for the exact term's texel walk.
Ama4dTable textured_light_table(const AssetLight& light);

}  // namespace wedge
