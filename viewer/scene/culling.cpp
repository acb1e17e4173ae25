#include "viewer/scene/culling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meshprep/shadow_bounds.h"

namespace wedge::viewer {

meshprep::Frustum frustum_planes(const glm::mat4& m) {
  // Clip-space inequalities -w <= x, y <= w and 0 <= z <= w (the zero-to-one clip range)
  // become planes row3 +- row_i, row2 and row3 - row2 of the matrix (Gribb and Hartmann).
  const glm::dvec4 rows[4] = {{m[0][0], m[1][0], m[2][0], m[3][0]},
                              {m[0][1], m[1][1], m[2][1], m[3][1]},
                              {m[0][2], m[1][2], m[2][2], m[3][2]},
                              {m[0][3], m[1][3], m[2][3], m[3][3]}};
  const glm::dvec4 inequalities[6] = {rows[3] + rows[0], rows[3] - rows[0], rows[3] + rows[1],
                                      rows[3] - rows[1], rows[2],           rows[3] - rows[2]};
  meshprep::Frustum planes;
  for (const glm::dvec4& plane : inequalities) {
    const double length = glm::length(glm::dvec3(plane));
    if (length < 1e-12) continue;  // the far plane of an infinite projection
    planes.push_back({{plane.x / length, plane.y / length, plane.z / length}, plane.w / length});
  }
  return planes;
}

LightCulling cull_for_light(const ShadowAsset& asset, const meshprep::SceneTree& tree,
                            const AssetLight& light, double extrusion,
                            const meshprep::Frustum& frustum) {
  LightCulling culling;
  const double reach = light.range > 0 ? light.range : std::numeric_limits<double>::infinity();
  const meshprep::CullingLight sphere = meshprep::culling_light(light, reach);
  if (!meshprep::light_affects_frustum(sphere, frustum)) {
    culling.light_visible = false;
    culling.out_of_range = asset.meshes.size();
    return culling;
  }
  const std::vector<meshprep::SceneTree::Handle> in_range =
      meshprep::casters_in_range(tree, sphere);
  culling.out_of_range = asset.meshes.size() - in_range.size();
  for (meshprep::SceneTree::Handle mesh : in_range) {
    const Aabb volume =
        meshprep::extruded_shadow_bounds(asset.meshes[mesh].bounds, light.position, extrusion);
    if (meshprep::intersects(volume, frustum))
      culling.casters.push_back(mesh);
    else
      ++culling.volumes_outside_view;
  }
  return culling;
}

ScreenRect screen_rect(const Aabb& box, const glm::mat4& view_projection, int width, int height) {
  if (box.empty()) return {};
  glm::dvec2 lo(1e300), hi(-1e300);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec4 p =
        glm::dmat4(view_projection) *
        glm::dvec4(box.min[0] + (corner & 1) * (box.max[0] - box.min[0]),
                   box.min[1] + ((corner >> 1) & 1) * (box.max[1] - box.min[1]),
                   box.min[2] + ((corner >> 2) & 1) * (box.max[2] - box.min[2]), 1);
    if (p.w <= 1e-9) return {0, 0, width, height};
    const glm::dvec2 pixel((p.x / p.w * 0.5 + 0.5) * width, (p.y / p.w * 0.5 + 0.5) * height);
    lo = glm::min(lo, pixel);
    hi = glm::max(hi, pixel);
  }
  const int x0 = std::clamp(int(std::floor(lo.x)) - 1, 0, width);
  const int y0 = std::clamp(int(std::floor(lo.y)) - 1, 0, height);
  const int x1 = std::clamp(int(std::ceil(hi.x)) + 1, 0, width);
  const int y1 = std::clamp(int(std::ceil(hi.y)) + 1, 0, height);
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace wedge::viewer
