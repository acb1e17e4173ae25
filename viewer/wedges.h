// The penumbra wedges of one light (thesis 4.1; [AAM03]): for each silhouette edge, its
// endpoints, a point on the caster's side of it, and a convex hull that holds every
// receiver point whose view of the light the edge crosses, so a shader run on the hull's
// pixels sees every point where the edge's coverage term E is not zero.
#pragma once

#include <array>
#include <vector>

#include "formats/shadow_asset.h"

namespace wedge::viewer {

/// One wedge, laid out for a std430 shader storage buffer (vec4 each).
struct Wedge {
  std::array<float, 4> a{}, b{};   ///< the edge's endpoints (w unused)
  std::array<float, 4> witness{};  ///< third vertex of the edge's lit face: the caster's side
  /// A convex hexahedron, corner index = x + 2y + 4z in the edge's frame (x along the
  /// edge, y away from the light): a truncated pyramid, or a box when the light is close.
  std::array<std::array<float, 4>, 8> hull{};
};

/// The wedges of every silhouette edge in the asset's loop tables for light `light_index`.
/// Each hull holds the edge and the set of points s + t (s - q), s on the edge, q in the
/// light's sphere, 0 <= t <= T, with T chosen so the set reaches `extrusion` metres
/// beyond the edge; that set holds every point where the edge's E is not zero.
std::vector<Wedge> wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                                    double extrusion);

}  // namespace wedge::viewer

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
