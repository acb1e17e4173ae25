// How far a caster's shadow proxy may lie from its render surface (`meshprep build
// --shadow-lod`), from the lights that reach it and the geometry its shadows can fall on.
//
// The rule (docs/shadow-lod.md). Moving a silhouette point by delta, at distance d_o from
// a light of radius R, changes the visible fraction on a receiver at distance d_r by about
// delta d_r / (2 R (d_r - d_o)) (similar triangles through the penumbra wedge, thesis 3.1).
// A receiver point lies at least g from the caster point, where g is the distance to the
// nearest other mesh's box, so d_r - d_o >= g and d_r / (d_r - d_o) <= 1 + d_o / g. The
// change stays under e when delta <= e 2 R g / (g + d_o): far receivers forgive about
// 2 R e, contact shadows (g -> 0) almost nothing. The caster's own surface is a receiver
// too: there g is measured by ray casting (self_shadow.h), and the smaller of the two
// gaps holds.
//
// What a screen's RMS error sees is the squared change over the area it covers: for a
// silhouette moved as far as the rule allows, about e^2 w per unit of its length, w =
// 2 R g / d_o the penumbra's width on the receiver. So e is not one number: it is
// epsilon sqrt(d_o / g) for receivers nearer than d_o (the same squared error for each
// unit of silhouette, whatever the receiver's distance), at most kLodNarrowPenumbraError,
// and epsilon for receivers at d_o or farther (so that a caster with no receiver is still
// bounded).
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "formats/aabb.h"

namespace wedge::meshprep {

/// epsilon: the largest change of a receiver's visible fraction that `--shadow-lod auto`
/// allows from one light where the receiver is at least as far behind the caster as the
/// light is in front (docs/shadow-lod.md section 3: chosen by measurement on seven scans,
/// from wedgeview's default view and two close ones).
inline constexpr double kLodVisibilityError = 1.0 / 80;

/// The largest change of visible fraction allowed in the narrowest penumbrae, however
/// near the receiver: a thin band of error, but not a missing shadow.
inline constexpr double kLodNarrowPenumbraError = 1.0 / 4;

/// `--shadow-lod auto|off|METRES`.
struct ShadowLod {
  enum class Mode { off, automatic, fixed };
  Mode mode = Mode::off;
  double metres = 0;  ///< the fixed tolerance, for Mode::fixed
  /// auto: the largest change of visible fraction allowed (--shadow-lod-error).
  double visibility_error = kLodVisibilityError;
  /// "off", "auto" or the tolerance in metres, as the flag spells it.
  std::string describe() const;
};

/// Parses the value of --shadow-lod; throws UsageError for anything but auto, off or a
/// positive number of metres.
ShadowLod parse_shadow_lod(const std::string& text);

/// A light as the rule sees it: its centre and the radius of its penumbra, which for a
/// rectangle is its smaller half side (the narrowest penumbra it casts).
struct LodLight {
  std::array<double, 3> centre{};
  double radius = 0;
};

/// The tolerance field of one caster, in metres at each point of its surface.
class LodTolerance {
 public:
  /// The same tolerance everywhere (--shadow-lod METRES), for a scene with `lights`.
  static LodTolerance uniform(double metres, std::vector<LodLight> lights = {});
  /// The rule above for `lights` and the boxes of every other mesh of the scene
  /// (receivers and other casters); at() adds the caster's own surface where its caller
  /// gives the self-shadow gaps. With no lights the tolerance is 0 everywhere: nothing
  /// casts, nothing is simplified.
  static LodTolerance from_lights(std::vector<LodLight> lights, std::vector<Aabb> receivers,
                                  double epsilon = kLodVisibilityError);
  /// The tolerance at `point`, metres, >= 0, from the other meshes' boxes alone.
  double at(const std::array<double, 3>& point) const { return at(point, {}); }
  /// The tolerance at `point` when, behind it, light i's shadow falls on the caster itself
  /// `self_gaps[i]` metres away (infinity where it does not; self_shadow_gaps() measures
  /// them, one per light in lights() order, or none). A uniform field ignores them.
  double at(const std::array<double, 3>& point, std::span<const double> self_gaps) const;
  /// True when at() depends on the caster's own shape (the rule, not a uniform field), so
  /// that its caller should measure the self-shadow gaps.
  bool bounds_self_shadow() const { return uniform_ < 0 && !lights_.empty(); }
  /// Everything at() and lights() depend on, as bytes (the caster cache's key holds them).
  std::string fingerprint() const;
  /// The lights of the scene: a proxy keeps the render mesh's facing towards each.
  const std::vector<LodLight>& lights() const { return lights_; }
  /// e above: the change of visible fraction allowed on a receiver `gap` metres behind a
  /// caster point `d_o` metres from the light (infinite gap: no receiver).
  double pixel_error(double gap, double d_o) const;

 private:
  double uniform_ = -1;  ///< >= 0 for a uniform field
  std::vector<LodLight> lights_;
  std::vector<Aabb> receivers_;
  double epsilon_ = 0;
};

/// The distance from `point` to `box`, 0 inside it.
double distance_to_box(const std::array<double, 3>& point, const Aabb& box);

/// Of `boxes`, those that can be the nearest one to a point in `own` (a caster's box):
/// none is farther from every such point than G, the least over `boxes` of the largest
/// distance from a corner of `own` to the box (the distance to a box is convex, so over
/// `own` it peaks at a corner), and a box farther than G from `own` is never the nearest.
/// LodTolerance::at() is the same for points in `own` with these alone, so a caster's
/// cache key changes only when a mesh near it does. A margin of 1% of own's diagonal
/// keeps points rounded just outside `own` exact.
std::vector<Aabb> boxes_that_can_be_nearest(const Aabb& own, const std::vector<Aabb>& boxes);

}  // namespace wedge::meshprep
