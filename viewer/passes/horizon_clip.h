// Beyond the thesis: the receiver's own horizon. A surface point sees only the part of a
// sphere light above its tangent plane, but the wedge algorithm occludes the light by
// silhouettes alone, so where the light's sphere crosses the plane of the surface (near a
// caster's terminator, on a face grazed by a large light) it counts light from below the
// horizon. The true visible fraction is at most the fraction above the horizon, which
// has a closed form, so taking the minimum of the two never moves a pixel away from the
// truth and fixes those pixels.
#pragma once

#include <glm/glm.hpp>

#include "viewer/frame/frame_targets.h"
#include "viewer/gl/program.h"
#include "viewer/methods/shadow_method.h"
#include "viewer/scene/scene_gpu.h"

namespace wedge::viewer {

/// The fraction of the cone of directions from a point to a sphere light (half-angle
/// asin(sin_max)) that lies above a plane through the point whose normal makes an angle
/// with elevation asin(sin_elevation) with the cone's axis: 1 when the cone is wholly
/// above, 0 when wholly below, else by the area of a spherical cap cut by a great circle
/// (Tovchigrechko and Vakser 2001, eq. 2, with one cap a hemisphere).
double horizon_fraction(double sin_elevation, double sin_max);

/// The pass that clips the light-intensity buffer to the horizon.
class HorizonClip {
 public:
  HorizonClip();

  /// Sets each pixel of the intensity buffer (holding 1 - C) to the smaller of its value
  /// and the horizon fraction of `light` at its surface point, with the surface normal
  /// turned towards the eye. Triangles whose light is wholly above that side's horizon
  /// are dropped (a geometry shader), the rest drawn with the depth test picking the
  /// visible ones: those the light grazes, and those it lies wholly below, which the
  /// shadow volumes leave lit where a shadow proxy, inside the render mesh, is thinner
  /// than the render surface's own skin between the point and the light.
  void apply(const GpuScene& scene, const AssetLight& light, const glm::mat4& view_projection,
             FrameTargets& frame, MethodCounters& counters) const;

 private:
  Program program_;
};

}  // namespace wedge::viewer
