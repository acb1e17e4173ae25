// Projecting a 3D silhouette loop into the light's 2D frame, seen from a fragment
// (docs/coverage.md section 6): the common plane (the default) and the thesis's per-edge
// lightPlane (thesis section 4.2.2, shader in section 6.3; kept as a baseline).
#pragma once

#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "lutgen/convex_polygon.h"

namespace wedge {

/// A spherical area light: centre and radius in metres.
struct SphereLight {
  glm::dvec3 center;
  double radius = 0;
};

/// A 3D polygon: a planar occluder outline or a silhouette loop, implicitly closed.
using Loop3 = std::vector<glm::dvec3>;

/// The common-plane frame of one fragment: the plane through the light's centre normal
/// to w = (c - p)/|c - p|, with an orthonormal basis (u, v) and the tangent-cone radius
/// rho = R D / sqrt(D^2 - R^2) that scales the light's silhouette to the unit disk.
struct CommonPlaneFrame {
  glm::dvec3 fragment;
  glm::dvec3 center;
  glm::dvec3 w, u, v;
  double distance = 0;  ///< D = |c - p|
  double rho = 0;
  /// Projected vertices this close to O are taken to lie on it (kCentreSnapUlps).
  double snap_radius = 0;
};

/// The frame for fragment p, or nullopt when p lies inside the light (D <= R).
std::optional<CommonPlaneFrame> common_plane_frame(glm::dvec3 p, const SphereLight& light);

/// Clips a closed loop to where `height` >= 0 (an affine function of the point), keeping
/// the loop's order; a crossing is computed from the lexicographically smaller endpoint,
/// so two faces sharing an edge get bit-identical crossing points.
Loop3 clip_loop(const Loop3& loop, const std::function<double(glm::dvec3)>& height);

/// Clips the segment [a, b] in place to where `height` >= 0 (an affine function of the
/// point). Returns false when nothing of it is left.
bool clip_segment(glm::dvec3& a, glm::dvec3& b, const std::function<double(glm::dvec3)>& height);

/// Clips a loop to the half-space in front of the fragment (towards the light):
/// geometry behind the fragment cannot occlude it and cannot be projected centrally.
Loop3 clip_in_front(const CommonPlaneFrame& frame, const Loop3& loop);

/// How far from O, in ulps of the frame's largest magnitude (D, |p|, |c|), a projected
/// vertex is taken to lie exactly on O: rounding in the projection stays within a few.
inline constexpr double kCentreSnapUlps = 256;

/// Projects (already clipped) vertices centrally from p onto the common plane and
/// divides by rho: the unit-disk light frame with O at the origin. A vertex within
/// kCentreSnapUlps of O comes out as exactly O.
Polygon2 project_to_common_plane(const CommonPlaneFrame& frame, const Loop3& clipped_loop);

/// One edge as the thesis's shader sees it, in unit-sphere space (thesis section 4.2.1).
struct ThesisEdge {
  double d0 = 0;     ///< signed distance from the light's centre to the geoPlane
  double d1 = 0;     ///< distance from the basePoint to the projected first endpoint
  double d2 = 0;     ///< the same for the second endpoint
  bool same = true;  ///< endpoints on the same side of the basePoint (dot product > 0)
};

/// The thesis's lightPlane projection of edge (e0, e1) for fragment p: geoPlane through
/// the edge and p; basePoint = the light's centre projected onto it; lightPlane through
/// the basePoint with normal towards p; endpoints projected orthogonally onto it.
ThesisEdge project_thesis_edge(glm::dvec3 p, const SphereLight& light, glm::dvec3 e0,
                               glm::dvec3 e1);

/// A ThesisEdge as a segment in a unit-disk frame with the same E: the line y = |d0|,
/// with endpoints at x = d1 and x = d2 (same side) or x = -d1 and x = d2 (different
/// sides), so any 2D per-edge term can evaluate the thesis projection.
std::pair<glm::dvec2, glm::dvec2> thesis_edge_segment(const ThesisEdge& edge);

}  // namespace wedge
