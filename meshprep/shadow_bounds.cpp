#include "meshprep/shadow_bounds.h"

#include <cmath>

namespace wedge::meshprep {

Aabb extruded_shadow_bounds(const Aabb& caster, const std::array<double, 3>& light, double range) {
  Aabb bounds = caster;
  for (int corner = 0; corner < 8; ++corner) {
    const std::array<double, 3> p = {corner & 1 ? caster.max[0] : caster.min[0],
                                     corner & 2 ? caster.max[1] : caster.min[1],
                                     corner & 4 ? caster.max[2] : caster.min[2]};
    const std::array<double, 3> d = {p[0] - light[0], p[1] - light[1], p[2] - light[2]};
    const double distance = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (distance == 0) continue;
    const double stretch = std::max(0.0, range - distance) / distance;
    bounds.add(std::array<double, 3>{p[0] + d[0] * stretch, p[1] + d[1] * stretch, p[2] + d[2] * stretch});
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
  for (int a = 0; a < 3; ++a) diagonal += (scene.max[a] - scene.min[a]) * (scene.max[a] - scene.min[a]);
  return farthest + std::sqrt(diagonal);
}

bool light_affects_frustum(const CullingLight& light, const Frustum& frustum) {
  for (const Plane& plane : frustum) {
    const double distance = plane.normal[0] * light.position[0] + plane.normal[1] * light.position[1] +
                            plane.normal[2] * light.position[2] + plane.d;
    if (distance < -light.range) return false;
  }
  return true;
}

std::vector<SceneTree::Handle> casters_in_range(const SceneTree& tree, const CullingLight& light) {
  return tree.query(Sphere{light.position, light.range});
}

std::vector<SceneTree::Handle> visible_shadow_casters(const SceneTree& tree,
                                                      const std::vector<Aabb>& caster_boxes,
                                                      const CullingLight& light, const Frustum& frustum) {
  std::vector<SceneTree::Handle> visible;
  if (!light_affects_frustum(light, frustum)) return visible;
  for (SceneTree::Handle handle : casters_in_range(tree, light)) {
    if (intersects(extruded_shadow_bounds(caster_boxes[handle], light.position, light.range), frustum))
      visible.push_back(handle);
  }
  return visible;
}

}  // namespace wedge::meshprep
