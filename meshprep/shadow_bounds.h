// Bounds of vertex-shader shadow volumes (thesis 5.2) and the light culling of thesis
// 5.4: lights against the view frustum, casters against a light's sphere of influence,
// and shadow volumes against the view frustum.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "formats/aabb.h"
#include "formats/shadow_asset.h"
#include "meshprep/scene_tree.h"

namespace wedge::meshprep {

/// The box of a caster's extruded shadow volume for the 6.5 vertex shader (back-facing
/// vertices move along p - light by max(0, range - |p - light|)). Thesis 5.2 extrudes the
/// eight corners of the caster's box, which can miss the bulge of the range sphere; this
/// bound adds the cap of that sphere over the box's bounding cone, so it is never smaller
/// than the true volume's box.
Aabb extruded_shadow_bounds(const Aabb& caster, const std::array<double, 3>& light, double range);

/// The extrusion length for a light whose range is unlimited (range 0): long enough that
/// every extruded point of every caster leaves the scene bounds, i.e. the distance from
/// the light to the farthest corner plus the scene's diagonal.
double effective_range(const Aabb& scene, const std::array<double, 3>& light, double range);

/// A light for culling: its sphere of influence has radius `range` + `radius` about
/// `position`; a planar light also lights only its lit half-space.
struct CullingLight {
  std::array<double, 3> position{};
  double range = 0;   ///< effective range
  double radius = 0;  ///< the light's own extent: a rectangle's bounding sphere (0: a point)
  /// A planar light's lit side, n . x + d > 0 with n its emission direction; a caster
  /// whose box lies wholly on the other side (or in the plane) cannot shadow anything lit.
  std::optional<Plane> lit_side;
};

/// The culling light of an asset light with effective range `range`: a sphere light
/// culls from its centre; a rectangle adds its bounding sphere and its lit half-space.
CullingLight culling_light(const AssetLight& light, double range);

/// Thesis 5.4 step (a): whether the light can affect anything in the frustum.
bool light_affects_frustum(const CullingLight& light, const Frustum& frustum);

/// Thesis 5.4 step (b): the tree objects in the light's sphere of influence (and, for a
/// planar light, not wholly behind it).
std::vector<SceneTree::Handle> casters_in_range(const SceneTree& tree, const CullingLight& light);

/// Thesis 5.4 steps (a) and (b) together: of the casters in range, those whose shadow
/// volume box (extruded from `caster_boxes[handle]`) meets the frustum. Empty when the
/// light itself is culled.
std::vector<SceneTree::Handle> visible_shadow_casters(const SceneTree& tree,
                                                      const std::vector<Aabb>& caster_boxes,
                                                      const CullingLight& light,
                                                      const Frustum& frustum);

}  // namespace wedge::meshprep
