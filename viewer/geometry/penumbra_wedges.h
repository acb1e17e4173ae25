// The penumbra wedges of one light (thesis 4.1; AAM03, docs/references.md): for each silhouette
// edge, its endpoints, a point on the caster's side of it, and a convex hull that holds every
// receiver point whose view of the light the edge crosses, so a shader run on the hull's
// pixels sees every point where the edge's coverage term E is not zero.
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <vector>

#include "formats/shadow_asset.h"
#include "shader_interface.h"

namespace wedge::viewer {

/// One wedge, laid out for a std430 shader storage buffer (vec4 each).
struct Wedge {
  std::array<float, 4> a{}, b{};   ///< the edge's endpoints (w unused)
  std::array<float, 4> witness{};  ///< third vertex of the edge's lit face: the caster's side
  /// A convex hexahedron, corner index = x + 2y + 4z in the edge's frame (x along the
  /// edge, y away from the light): a truncated pyramid, or a box when the light is close.
  std::array<std::array<float, 4>, 8> hull{};
  /// The hull's six face planes (n, d) with n outward and of unit length: a point x is
  /// inside when n . x + d <= 0 for all six. Faces in kHullFaces order.
  std::array<std::array<float, 4>, 6> planes{};
};

static_assert(sizeof(Wedge) == 16 * gpu::layout::wedge_vec4s,
              "Wedge must match wedge_buffer.glsl's std430 record");

/// A point as a record's vec4 (w = 1).
inline std::array<float, 4> point4(const glm::dvec3& p) {
  return {float(p.x), float(p.y), float(p.z), 1.0f};
}

/// An asset position in double.
inline glm::dvec3 vec(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

/// The hull's faces as corner indices, each counter-clockwise seen from outside.
inline constexpr int kHullFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

/// Where receivers can be: what a wedge hull must reach.
struct WedgeReach {
  double extrusion = 0;  ///< metres beyond each edge
  Aabb receivers;        ///< every surface that is shaded; empty means unbounded
};

/// One silhouette loop's run of wedges.
struct WedgeLoop {
  std::uint32_t mesh = 0;       ///< the caster
  size_t first = 0, count = 0;  ///< its wedges, in LightWedges::wedges
  bool convex = false;          ///< convex as seen from the light (the table's flag)
  size_t loops_of_mesh = 0;     ///< how many loops the caster has for this light
};

/// A light's wedges, loop after loop.
struct LightWedges {
  std::vector<Wedge> wedges;
  std::vector<WedgeLoop> loops;
};

/// The wedges of the silhouette edges in the asset's loop tables for light `light_index`,
/// of the meshes in `casters` only, in table order, with the loops they form. Each hull holds the
/// edge and the set of points s + t (s - q), s on the edge, q in the light (its sphere, or
/// its rectangle, docs/scenes.md section 9), 0 <= t <= T,
/// with T the smaller of the t that reaches `reach.extrusion` metres beyond the edge and the t past
/// which every such ray has left `reach.receivers`; that set holds every receiver point where the
/// edge's E is not zero.
LightWedges wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                             const std::vector<std::uint32_t>& casters, const WedgeReach& reach);

/// The wedge of one edge [a, b] for `light`, `witness` a point of the edge's face off its
/// line, with the hull wedges_for_light builds.
Wedge edge_wedge(const AssetLight& light, const glm::dvec3& a, const glm::dvec3& b,
                 const glm::dvec3& witness, const WedgeReach& reach);

/// The wedge of an edge that lies on the light itself (where a planar light's plane cuts a
/// caster), whose E is not 0 for any receiver that sees it: its hull is `box`, the
/// receivers' box, which must not be empty.
Wedge box_wedge(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& witness,
                const Aabb& box);

}  // namespace wedge::viewer
