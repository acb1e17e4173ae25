// What the ray-traced reference lets block its rays: the casters' render meshes (the
// truth) or their shadow meshes (what the wedge methods extrude).
#pragma once

namespace wedge::viewer {

/// What the reference traces for a caster.
enum class TracedCasters {
  render,  ///< its render mesh: the ground truth
  /// its shadow mesh, which is its shadow proxy where meshprep --shadow-lod built one
  /// (docs/shadow-lod.md): the exact shadows of what the wedge methods extrude, so that
  /// against the truth it measures a proxy's own error, apart from any method's
  shadow,
};

}  // namespace wedge::viewer
