#include "viewer/frame/light_outline.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/geometry.h"

namespace wedge::viewer {

namespace {

// Draws the segment between world points a and b, clipped to in front of the eye (w > a
// small epsilon) and rasterized by stepping one pixel at a time.
void draw_segment(std::vector<std::uint8_t>& rgb, int width, int height, const glm::dmat4& vp,
                  glm::dvec3 a, glm::dvec3 b) {
  glm::dvec4 pa = vp * glm::dvec4(a, 1), pb = vp * glm::dvec4(b, 1);
  const double near = 1e-6;
  if (pa.w <= near && pb.w <= near) return;
  if (pa.w < near) pa = glm::mix(pa, pb, (near - pa.w) / (pb.w - pa.w));
  if (pb.w < near) pb = glm::mix(pb, pa, (near - pb.w) / (pa.w - pb.w));
  const auto pixel = [&](const glm::dvec4& p) {
    return glm::dvec2((p.x / p.w * 0.5 + 0.5) * width, (0.5 - p.y / p.w * 0.5) * height);
  };
  const glm::dvec2 from = pixel(pa), to = pixel(pb);
  // Long lines off screen: clamp the steps, the pixels outside are skipped anyway.
  const int steps = int(std::min(4.0 * (width + height), std::ceil(glm::length(to - from)))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const glm::dvec2 at = glm::mix(from, to, double(s) / steps);
    const int x = int(std::floor(at.x)), y = int(std::floor(at.y));
    if (x < 0 || y < 0 || x >= width || y >= height) continue;
    std::uint8_t* p = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
    p[0] = 255;
    p[1] = 220;
    p[2] = 0;
  }
}

}  // namespace

void draw_light_outlines(std::vector<std::uint8_t>& rgb, int width, int height,
                         const glm::mat4& view_projection, const ShadowAsset& asset) {
  const glm::dmat4 vp(view_projection);
  for (const AssetLight& light : asset.lights) {
    if (light.shape != AssetLightShape::rect) continue;
    const glm::dvec3 c = to_dvec3(light.position), u = to_dvec3(light.axis_u),
                     v = to_dvec3(light.axis_v);
    const glm::dvec3 du = light.half_size[0] * u, dv = light.half_size[1] * v;
    const glm::dvec3 corners[4] = {c - du - dv, c + du - dv, c + du + dv, c - du + dv};
    for (int k = 0; k < 4; ++k)
      draw_segment(rgb, width, height, vp, corners[k], corners[(k + 1) % 4]);
    const double tick = 0.25 * std::min(light.half_size[0], light.half_size[1]) * 2;
    draw_segment(rgb, width, height, vp, c, c - tick * glm::cross(u, v));
  }
}

void turn_light(AssetLight& light, double yaw, double tilt) {
  if (light.shape != AssetLightShape::rect) return;
  glm::dvec3 u = to_dvec3(light.axis_u), v = to_dvec3(light.axis_v);
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1), yaw, glm::dvec3(0, 1, 0));
  u = glm::dvec3(turn * glm::dvec4(u, 0));
  v = glm::dvec3(turn * glm::dvec4(v, 0));
  v = glm::dvec3(glm::rotate(glm::dmat4(1), tilt, u) * glm::dvec4(v, 0));
  // Re-orthonormalize against drift over many small turns (Gram-Schmidt).
  u = glm::normalize(u);
  v = glm::normalize(v - glm::dot(v, u) * u);
  light.axis_u = {u.x, u.y, u.z};
  light.axis_v = {v.x, v.y, v.z};
}

}  // namespace wedge::viewer
