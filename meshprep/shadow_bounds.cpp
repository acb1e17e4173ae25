#include "meshprep/shadow_bounds.h"

#include <cmath>

namespace wedge::meshprep {

Aabb extruded_shadow_bounds(const Aabb& caster, const std::array<double, 3>& light, double range) {
  // A vertex p closer than `range` moves to light + range * (p - light) / |p - light|, a
  // point of the sphere of radius `range`; farther vertices stay put, inside `caster`.
  // Thesis 5.2 bounds the moved points by extruding the box's eight corners, but the
  // sphere bulges past them (a box straight below the light extrudes its centre lower
  // than any corner), so that box can be too small. Here the moved points are bounded by
  // the spherical cap of directions within the box's bounding cone, which is exact for
  // the cone and so never too small.
  Aabb bounds = caster;
  std::array<double, 3> axis{}, half{};
  double distance_squared = 0, radius_squared = 0;
  for (int a = 0; a < 3; ++a) {
    axis[a] = 0.5 * (caster.min[a] + caster.max[a]) - light[a];
    half[a] = 0.5 * (caster.max[a] - caster.min[a]);
    distance_squared += axis[a] * axis[a];
    radius_squared += half[a] * half[a];
  }
  const double distance = std::sqrt(distance_squared);
  const bool surrounds_light = distance_squared <= radius_squared;
  const double sin_cone = surrounds_light ? 1 : std::sqrt(radius_squared) / distance;
  const double cos_cone = std::sqrt(std::max(0.0, 1 - sin_cone * sin_cone));
  std::array<double, 3> low{}, high{};
  for (int a = 0; a < 3; ++a) {
    const double c = surrounds_light ? 0 : axis[a] / distance;  // cos of the angle to +axis a
    const double s = std::sqrt(std::max(0.0, 1 - c * c));
    // The largest u_a over the cap is cos(angle - cone), or 1 when the cap reaches the axis.
    high[a] = c >= cos_cone ? 1 : c * cos_cone + s * sin_cone;
    low[a] = -c >= cos_cone ? -1 : c * cos_cone - s * sin_cone;
  }
  // Float vertex data may sit a rounding step outside the double box.
  const double slack = 1e-6 * (range + distance + std::sqrt(radius_squared));
  for (int a = 0; a < 3; ++a) {
    bounds.min[a] = std::min(bounds.min[a], light[a] + range * low[a]) - slack;
    bounds.max[a] = std::max(bounds.max[a], light[a] + range * high[a]) + slack;
  }
  return bounds;
}

double effective_range(const Aabb& scene, const std::array<double, 3>& light, double range) {
  if (range > 0) return range;
  double farthest = 0, diagonal = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double squared = 0;
    for (int a = 0; a < 3; ++a) {
      const double c = (corner >> a) & 1 ? scene.max[a] : scene.min[a];
      squared += (c - light[a]) * (c - light[a]);
    }
    farthest = std::max(farthest, std::sqrt(squared));
  }
  for (int a = 0; a < 3; ++a)
    diagonal += (scene.max[a] - scene.min[a]) * (scene.max[a] - scene.min[a]);
  return farthest + std::sqrt(diagonal);
}

bool light_affects_frustum(const CullingLight& light, const Frustum& frustum) {
  for (const Plane& plane : frustum) {
    const double distance = plane.normal[0] * light.position[0] +
                            plane.normal[1] * light.position[1] +
                            plane.normal[2] * light.position[2] + plane.d;
    if (distance < -light.range) return false;
  }
  return true;
}

CullingLight culling_light(const AssetLight& light, double range) {
  CullingLight culling{light.position, range, 0, std::nullopt};
  if (light.shape != AssetLightShape::rect) return culling;
  culling.radius = light.radius;
  const auto& u = light.axis_u;
  const auto& v = light.axis_v;
  // The emission direction -(u x v) (docs/scenes.md section 9).
  const std::array<double, 3> e = {u[2] * v[1] - u[1] * v[2], u[0] * v[2] - u[2] * v[0],
                                   u[1] * v[0] - u[0] * v[1]};
  culling.lit_side =
      Plane{e, -(e[0] * light.position[0] + e[1] * light.position[1] + e[2] * light.position[2])};
  return culling;
}

std::vector<SceneTree::Handle> casters_in_range(const SceneTree& tree, const CullingLight& light) {
  std::vector<SceneTree::Handle> found =
      tree.query(Sphere{light.position, light.range + light.radius});
  if (!light.lit_side) return found;
  const Plane& plane = *light.lit_side;
  std::erase_if(found, [&](SceneTree::Handle handle) {
    const Aabb& box = tree.box_of(handle);
    // The box corner farthest along the normal decides (the "p-vertex" test).
    double height = plane.d;
    for (int a = 0; a < 3; ++a)
      height += plane.normal[a] * (plane.normal[a] > 0 ? box.max[a] : box.min[a]);
    return height <= 0;
  });
  return found;
}

std::vector<SceneTree::Handle> visible_shadow_casters(const SceneTree& tree,
                                                      const std::vector<Aabb>& caster_boxes,
                                                      const CullingLight& light,
                                                      const Frustum& frustum) {
  std::vector<SceneTree::Handle> visible;
  if (!light_affects_frustum(light, frustum)) return visible;
  for (SceneTree::Handle handle : casters_in_range(tree, light)) {
    if (intersects(extruded_shadow_bounds(caster_boxes[handle], light.position, light.range),
                   frustum))
      visible.push_back(handle);
  }
  return visible;
}

}  // namespace wedge::meshprep
