// A penumbra wedge's hull cut in two by the plane through the light's centre and its
// edge (thesis 4.3.3), for the thesis's split-wedge passes.
#pragma once

#include <array>
#include <vector>

#include "viewer/geometry/penumbra_wedges.h"

namespace wedge::viewer {

/// A wedge hull cut in two by the plane through the light's centre and the edge (the hard
/// shadow's side, thesis 4.3.3): closed triangle lists, outward-wound, each a convex volume.
struct SplitWedge {
  std::vector<std::array<float, 3>> inner;  ///< on the caster's side: the inner penumbra
  std::vector<std::array<float, 3>> outer;  ///< away from the caster: the outer penumbra
};

/// Splits `wedge`'s hull for a light centred at `center`.
SplitWedge split_wedge(const Wedge& wedge, const std::array<double, 3>& center);

}  // namespace wedge::viewer
