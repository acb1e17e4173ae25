#include "viewer/reference/traced_visibility.h"

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/embree_triangles.h"
#include "core/errors.h"
#include "core/geometry.h"
#include "core/progress.h"
#include "lutgen/asset_planar_light.h"
#include "viewer/reference/owen_sobol.h"

namespace wedge::viewer {

namespace {

// Whether the ray from p along the unit `direction` meets nothing in (near, far).
bool unoccluded(RTCScene scene, RTCIntersectContext& context, const glm::dvec3& p,
                const glm::dvec3& direction, double far, double near) {
  RTCRay ray{};
  ray.org_x = float(p.x);
  ray.org_y = float(p.y);
  ray.org_z = float(p.z);
  ray.dir_x = float(direction.x);
  ray.dir_y = float(direction.y);
  ray.dir_z = float(direction.z);
  ray.tnear = float(near);
  ray.tfar = float(far);
  ray.mask = 0xffffffffu;
  rtcOccluded1(scene, &context, &ray);
  return ray.tfar >= 0;  // Embree sets tfar to -inf on a hit
}

// One sample's shadow ray from a surface point: its unit direction, and how far it
// reaches before it meets the light.
struct ShadowRay {
  glm::dvec3 direction;
  double reach = 0;
};

// A sphere light seen from surface points: directions uniform in the solid angle of its
// cone, each ray up to the sphere's near side.
class SphereLightRays {
 public:
  SphereLightRays(const AssetLight& light, int samples)
      : center_(light.position[0], light.position[1], light.position[2]),
        radius_(light.radius),
        single_(samples == 1) {}

  // The light from `p`: `fixed`, the visibility inside the light (fully lit), or else the
  // cone of directions that ray() samples.
  struct View {
    std::optional<float> fixed;
    glm::dvec3 to_light{}, axis{}, tangent{}, bitangent{};
    double distance = 0, radius = 0, cos_max = 1;
    bool single = false;

    // The sample at (u, v) of the unit square. One sample aims at the centre.
    ShadowRay ray(double u, double v) const {
      // Uniform in solid angle: cos theta uniform in [cos_max, 1].
      const double cos_theta = single ? 1.0 : 1.0 - u * (1.0 - cos_max);
      const double sin_theta = std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
      const double phi = 2 * std::numbers::pi * v;
      const glm::dvec3 direction =
          cos_theta * axis + sin_theta * (std::cos(phi) * tangent + std::sin(phi) * bitangent);
      // Up to where the direction meets the light's sphere (nearest root).
      const double b = glm::dot(direction, to_light);
      const double disc = std::max(0.0, b * b - (distance * distance - radius * radius));
      return {direction, b - std::sqrt(disc)};
    }
  };

  View from(const glm::dvec3& p) const {
    View view;
    view.to_light = center_ - p;
    view.distance = glm::length(view.to_light);
    if (view.distance <= radius_) {
      view.fixed = 1.0f;
      return view;
    }
    view.axis = view.to_light / view.distance;
    const OrthonormalBasis basis = orthonormal_basis(view.axis);
    view.tangent = basis.u;
    view.bitangent = basis.v;
    const double sin_max = radius_ / view.distance;
    view.cos_max = std::sqrt(std::max(0.0, 1 - sin_max * sin_max));
    view.radius = radius_;
    view.single = single_;
    return view;
  }

 private:
  glm::dvec3 center_;
  double radius_;
  bool single_;
};

// A rectangle light (docs/scenes.md section 9) seen from surface points: samples
// stratified over its area and weighted by its texture (lutgen's PlanarLightSampler), every
// sample weighing the same, each ray up to its sample point; unlit on the side it faces
// away from.
class PlanarLightRays {
 public:
  PlanarLightRays(const AssetLight& light, const PlanarLightSampler& sampler, double epsilon)
      : planar_(planar_frame_of(light)), sampler_(sampler), epsilon_(epsilon) {}

  struct View {
    std::optional<float> fixed;
    const PlanarLightRays* light = nullptr;
    glm::dvec3 p{};

    ShadowRay ray(double u, double v) const {
      const glm::dvec3 offset = light->planar_.point_at(light->sampler_.sample({u, v})) - p;
      const double distance = glm::length(offset);
      return {offset / distance, distance - light->epsilon_};
    }
  };

  View from(const glm::dvec3& p) const {
    if (!planar_.lights(p)) return {0.0f, this, p};
    return {std::nullopt, this, p};
  }

 private:
  PlanarLight planar_;
  const PlanarLightSampler& sampler_;
  double epsilon_;
};

// The visible fraction of `light` (a SphereLightRays or PlanarLightRays) at every pixel of
// `positions` (NaN where no surface), with its binomial standard error: `samples` rays
// each, stratified per pixel (owen_sobol.h), each one leaving the surface `epsilon` above
// it and blocked when it points below the tangent plane of the side that `eye` sees.
template <class LightRays>
ReferenceResult trace_pixels(RTCScene scene, double epsilon, const std::vector<float>& positions,
                             const std::vector<float>& normals, const glm::dvec3& eye,
                             const std::string& name, const LightRays& light, int samples) {
  const size_t pixels = positions.size() / 4;
  ReferenceResult result{std::vector<float>(pixels, 1.0f), std::vector<float>(pixels, 0.0f)};
  Progress progress("reference: light " + name, pixels);
  tbb::parallel_for(size_t{0}, pixels, [&](size_t pixel) {
    progress.advance();
    const glm::dvec3 p(positions[4 * pixel], positions[4 * pixel + 1], positions[4 * pixel + 2]);
    if (std::isnan(p.x)) return;
    const auto view = light.from(p);
    if (view.fixed) {
      result.visibility[pixel] = *view.fixed;
      return;
    }
    glm::dvec3 normal(normals[4 * pixel], normals[4 * pixel + 1], normals[4 * pixel + 2]);
    if (glm::dot(normal, eye - p) < 0) normal = -normal;  // the side the eye sees
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const OwenSobol pattern{static_cast<std::uint32_t>(pixel)};
    int visible = 0;
    for (int s = 0; s < samples; ++s) {
      const auto [u, v] = pattern(std::uint32_t(s));
      const ShadowRay ray = view.ray(u, v);
      if (glm::dot(ray.direction, normal) < 0) continue;  // into the surface itself
      visible +=
          unoccluded(scene, context, p, ray.direction, std::max(epsilon, ray.reach), epsilon);
    }
    const double fraction = double(visible) / samples;
    result.visibility[pixel] = float(fraction);
    result.standard_error[pixel] = float(std::sqrt(fraction * (1 - fraction) / samples));
  });
  return result;
}

}  // namespace

Reference::Reference(const ShadowAsset& asset, TracedCasters casters) {
  // First, so that a texture that does not decode throws before Embree holds anything.
  for (const AssetLight& light : asset.lights)
    if (light.shape == AssetLightShape::rect && !samplers_.count(light.texture.sha256))
      samplers_.emplace(light.texture.sha256, PlanarLightSampler(planar_light_of(light)));
  RTCDevice device = rtcNewDevice(nullptr);
  if (device == nullptr) throw GraphicsError("Embree: could not create a device");
  RTCScene scene = rtcNewScene(device);
  Aabb bounds;
  for (const AssetMesh& mesh : asset.meshes) {
    if (casters == TracedCasters::shadow)
      add_embree_triangles(device, scene, mesh.positions, mesh.triangles);
    else
      add_embree_triangles(device, scene, render_positions(mesh), render_triangles(mesh));
    bounds.add(render_bounds(mesh));
  }
  // Receivers (castShadows false, or kept as receivers by --on-open skip) block no ray:
  // the truth is the shadow of exactly what the author lets cast, as the wedge methods
  // draw it. Their surfaces still shade through the geometry pass and count for the scale.
  for (const AssetReceiver& receiver : asset.receivers)
    for (const auto& p : receiver.positions) bounds.add(std::array<double, 3>{p[0], p[1], p[2]});
  rtcCommitScene(scene);
  device_ = device;
  scene_ = scene;
  // Rays leave surfaces a little above them: float positions are good to about 1e-7
  // relative, so 1e-5 of the scene's size clears them without skipping real occluders.
  if (!bounds.empty()) {
    const glm::dvec3 extent(bounds.max[0] - bounds.min[0], bounds.max[1] - bounds.min[1],
                            bounds.max[2] - bounds.min[2]);
    epsilon_ = std::max(1e-6, 1e-5 * glm::length(extent));
  }
}

Reference::~Reference() {
  rtcReleaseScene(static_cast<RTCScene>(scene_));
  rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

ReferenceResult Reference::visibility(const std::vector<float>& positions,
                                      const std::vector<float>& normals, const glm::dvec3& eye,
                                      const AssetLight& light, int samples) const {
  auto* scene = static_cast<RTCScene>(scene_);
  if (light.shape == AssetLightShape::rect)
    return trace_pixels(scene, epsilon_, positions, normals, eye, light.name,
                        PlanarLightRays(light, samplers_.at(light.texture.sha256), epsilon_),
                        samples);
  return trace_pixels(scene, epsilon_, positions, normals, eye, light.name,
                      SphereLightRays(light, samples), samples);
}

}  // namespace wedge::viewer
