// The ray-traced reference (Embree 3): each pixel's visible fraction of a light, from the
// world position the geometry pass stored there, with its standard error: for a sphere
// light by uniform cone sampling of its solid angle, for a rectangle by sampling its area
// in proportion to its texture, both with Owen-scrambled Sobol samples (owen_sobol.h).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "lutgen/planar_light_sampler.h"
#include "viewer/reference/traced_casters.h"

namespace wedge::viewer {

/// Visible fraction and its binomial standard error sqrt(v (1 - v) / N), per pixel.
struct ReferenceResult {
  std::vector<float> visibility;
  std::vector<float> standard_error;
};

/// Ray-traces `asset`'s casters: its receivers (castShadows false) block no ray, so the
/// truth honours the author's choice of what casts, as every wedge method does.
class Reference {
 public:
  /// The surfaces shaded are always the render meshes (the geometry pass's positions);
  /// `casters` says what blocks the rays.
  explicit Reference(const ShadowAsset& asset, TracedCasters casters = TracedCasters::render);
  ~Reference();
  Reference(const Reference&) = delete;
  Reference& operator=(const Reference&) = delete;

  /// `positions` holds xyzw per pixel (NaN for background, which gets visibility 1), and
  /// `normals` the surface's normal there (xyz0; zero for none). Samples per pixel:
  /// `samples`, the first points of Sobol's sequence Owen-scrambled by a hash of the pixel
  /// (owen_sobol.h): stratified at every count, and the same on every run and thread count.
  /// A sphere light maps them over its cone's (cos theta, phi) domain, each ray up to the
  /// sphere; a rectangle light (docs/scenes.md section 9) over its area, weighted by its
  /// texture (lutgen's PlanarLightSampler), each ray up to its sample point, and 0 on the
  /// side it does not light. The surface itself is opaque: a direction
  /// below the tangent plane of the side that `eye` sees is blocked. (A ray that starts into the
  /// surface would skip it within the ray offset, and see the part of a light that lies inside a
  /// caster.)
  ReferenceResult visibility(const std::vector<float>& positions, const std::vector<float>& normals,
                             const glm::dvec3& eye, const AssetLight& light, int samples) const;

 private:
  void* device_ = nullptr;
  void* scene_ = nullptr;
  double epsilon_ = 1e-4;
  /// Per planar light texture (its SHA-256; "" for a uniform rectangle), the area sampler,
  /// built once: the texture never changes, only the light's frame may (the window).
  std::map<std::string, PlanarLightSampler> samplers_;
};

}  // namespace wedge::viewer
