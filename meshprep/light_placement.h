// Checks of where a scene's lights stand against its casters, for the mistakes a first
// export makes: a light inside a solid (it lights nothing outside it), and a model whose
// units are not metres (glTF's unit), with lights placed as if they were.
#pragma once

#include <string>
#include <vector>

#include "formats/shadow_asset.h"

namespace wedge::meshprep {

/// Warnings about `asset`'s lights, each naming `source`:
/// - a light whose centre lies inside a closed caster (generalized winding number above
///   one half over the caster's faces);
/// - casters over kLargeScene across and more than kUnitsRatio times as large as the
///   farthest light is from their box (a model in millimetres lit from a few metres
///   away; a room lit from within is not that large), or smaller than the nearest
///   light's distance from their box by that ratio squared (a model in kilometres, or
///   lights placed in millimetres).
std::vector<std::string> light_placement_warnings(const ShadowAsset& asset,
                                                  const std::string& source);

/// The size ratio past which light_placement_warnings suspects the units.
inline constexpr double kUnitsRatio = 50;
/// Metres: a scene lit from within must be this large before its size is suspect.
inline constexpr double kLargeScene = 100;

}  // namespace wedge::meshprep
