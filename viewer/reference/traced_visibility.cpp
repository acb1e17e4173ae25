#include "viewer/reference/traced_visibility.h"

#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <glm/glm.hpp>
#include <limits>
#include <numbers>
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

// Stores a pixel's fraction of visible samples and its binomial standard error.
void record(ReferenceResult& result, size_t pixel, int visible, int samples) {
  const double fraction = double(visible) / samples;
  result.visibility[pixel] = float(fraction);
  result.standard_error[pixel] = float(std::sqrt(fraction * (1 - fraction) / samples));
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
  if (light.shape == AssetLightShape::rect)
    return planar_visibility(positions, normals, eye, light, samples);
  const size_t pixels = positions.size() / 4;
  ReferenceResult result{std::vector<float>(pixels, 1.0f), std::vector<float>(pixels, 0.0f)};
  const glm::dvec3 center(light.position[0], light.position[1], light.position[2]);
  auto* scene = static_cast<RTCScene>(scene_);
  Progress progress("reference: light " + light.name, pixels);
  tbb::parallel_for(size_t{0}, pixels, [&](size_t pixel) {
    progress.advance();
    const glm::dvec3 p(positions[4 * pixel], positions[4 * pixel + 1], positions[4 * pixel + 2]);
    if (std::isnan(p.x)) return;
    const glm::dvec3 to_light = center - p;
    const double distance = glm::length(to_light);
    if (distance <= light.radius) return;  // inside the light: fully lit
    glm::dvec3 normal(normals[4 * pixel], normals[4 * pixel + 1], normals[4 * pixel + 2]);
    if (glm::dot(normal, eye - p) < 0) normal = -normal;  // the side the eye sees
    const glm::dvec3 axis = to_light / distance;
    const auto [tangent, bitangent] = orthonormal_basis(axis);
    const double sin_max = light.radius / distance;
    const double cos_max = std::sqrt(std::max(0.0, 1 - sin_max * sin_max));
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const OwenSobol pattern{static_cast<std::uint32_t>(pixel)};
    int visible = 0;
    for (int s = 0; s < samples; ++s) {
      const auto [u, v] = pattern(std::uint32_t(s));
      // Uniform in solid angle: cos theta uniform in [cos_max, 1].
      const double cos_theta = samples == 1 ? 1.0 : 1.0 - u * (1.0 - cos_max);
      const double sin_theta = std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
      const double phi = 2 * std::numbers::pi * v;
      const glm::dvec3 direction =
          cos_theta * axis + sin_theta * (std::cos(phi) * tangent + std::sin(phi) * bitangent);
      if (glm::dot(direction, normal) < 0) continue;  // into the surface itself
      // Up to where the direction meets the light's sphere (nearest root).
      const double b = glm::dot(direction, to_light);
      const double disc =
          std::max(0.0, b * b - (distance * distance - light.radius * light.radius));
      const double reach = b - std::sqrt(disc);
      visible += unoccluded(scene, context, p, direction, std::max(epsilon_, reach), epsilon_);
    }
    record(result, pixel, visible, samples);
  });
  return result;
}

ReferenceResult Reference::planar_visibility(const std::vector<float>& positions,
                                             const std::vector<float>& normals,
                                             const glm::dvec3& eye, const AssetLight& light,
                                             int samples) const {
  const size_t pixels = positions.size() / 4;
  ReferenceResult result{std::vector<float>(pixels, 1.0f), std::vector<float>(pixels, 0.0f)};
  const PlanarLight planar = planar_frame_of(light);
  const PlanarLightSampler& sampler = samplers_.at(light.texture.sha256);
  auto* scene = static_cast<RTCScene>(scene_);
  Progress progress("reference: light " + light.name, pixels);
  tbb::parallel_for(size_t{0}, pixels, [&](size_t pixel) {
    progress.advance();
    const glm::dvec3 p(positions[4 * pixel], positions[4 * pixel + 1], positions[4 * pixel + 2]);
    if (std::isnan(p.x)) return;
    if (!planar.lights(p)) {  // the unlit side
      result.visibility[pixel] = 0.0f;
      return;
    }
    glm::dvec3 normal(normals[4 * pixel], normals[4 * pixel + 1], normals[4 * pixel + 2]);
    if (glm::dot(normal, eye - p) < 0) normal = -normal;  // the side the eye sees
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const OwenSobol pattern{static_cast<std::uint32_t>(pixel)};
    int visible = 0;
    for (int s = 0; s < samples; ++s) {
      // Stratified over the unit square, then through the texture's inverse distribution:
      // stratified over the area and weighted by the texture, every sample weighing the same.
      const auto [u, v] = pattern(std::uint32_t(s));
      const glm::dvec2 unit(u, v);
      const glm::dvec3 offset = planar.point_at(sampler.sample(unit)) - p;
      const double distance = glm::length(offset);
      const glm::dvec3 direction = offset / distance;
      if (glm::dot(direction, normal) < 0) continue;  // into the surface itself
      visible += unoccluded(scene, context, p, direction, std::max(epsilon_, distance - epsilon_),
                            epsilon_);
    }
    record(result, pixel, visible, samples);
  });
  return result;
}

}  // namespace wedge::viewer
