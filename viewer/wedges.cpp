#include "viewer/wedges.h"

#include <glm/glm.hpp>

namespace wedge::viewer {

namespace {

std::array<float, 4> point4(const glm::dvec3& p) {
  return {float(p.x), float(p.y), float(p.z), 1.0f};
}

glm::dvec3 vec(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

// The closest distance from `c` to the segment [a, b].
double distance_to_segment(const glm::dvec3& c, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0 ? glm::clamp(glm::dot(c - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(a + t * ab - c);
}

Wedge make_wedge(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& witness,
                 const AssetLight& light, double extrusion) {
  const glm::dvec3 c(light.position[0], light.position[1], light.position[2]);
  const double r = light.radius;
  // s + t (s - q) lies within t * (|s - c| + r) of s; T makes the nearest part of the
  // edge reach `extrusion` metres, which bounds every point the shading can see.
  const double clearance = std::max(1e-6, distance_to_segment(c, a, b) - r);
  const double t_max = extrusion / clearance;
  // The far set (1 + T) s - T q is the segment (1 + T)[a, b] - T c widened by T r.
  const glm::dvec3 far_a = (1 + t_max) * a - t_max * c, far_b = (1 + t_max) * b - t_max * c;
  const double widen = t_max * r;
  // Box axes: along the edge, along the mean extrusion direction, and their normal.
  glm::dvec3 x = b - a;
  if (glm::length(x) == 0) x = {1, 0, 0};
  x = glm::normalize(x);
  glm::dvec3 y = 0.5 * (far_a + far_b) - 0.5 * (a + b);
  y = y - glm::dot(y, x) * x;
  if (glm::length(y) < 1e-12)
    y = std::abs(x.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), y -= glm::dot(y, x) * x;
  y = glm::normalize(y);
  const glm::dvec3 z = glm::cross(x, y);
  glm::dvec3 lo(1e300), hi(-1e300);
  auto include = [&](const glm::dvec3& p, double grow) {
    const glm::dvec3 local(glm::dot(p, x), glm::dot(p, y), glm::dot(p, z));
    lo = glm::min(lo, local - grow);
    hi = glm::max(hi, local + grow);
  };
  include(far_a, widen);
  include(far_b, widen);
  const glm::dvec3 far_lo = lo, far_hi = hi;  // the box of the far capsule
  include(a, 0);
  include(b, 0);
  // The edge sits at one (y, z) of the frame (y and z are normal to it). A truncated
  // pyramid from a sliver around the edge out to the capsule is much thinner near the
  // edge than the box of both, which saves fill; it holds the capsule when its cross-
  // section at the capsule's near side already spans the capsule's box.
  const double y0 = glm::dot(a, y), z0 = glm::dot(a, z);
  const double x_lo = std::min(glm::dot(a, x), glm::dot(b, x)),
               x_hi = std::max(glm::dot(a, x), glm::dot(b, x));
  const double sliver = 1e-4 * std::max(1.0, glm::length(b - a));
  const double lambda = (far_lo.y - y0) / (far_hi.y - y0);  // where the capsule's box starts
  std::array<glm::dvec3, 8> corners;
  for (int corner = 0; corner < 8; ++corner) {
    const bool high_x = corner & 1, far = corner & 2, high_z = corner & 4;
    if (lambda > 0.05) {
      if (!far) {
        corners[size_t(corner)] = {high_x ? x_hi : x_lo, y0, high_z ? z0 + sliver : z0 - sliver};
      } else {
        // Solve near + lambda (far - near) = capsule box bound, per side.
        const double near_x = high_x ? x_hi : x_lo, near_z = high_z ? z0 + sliver : z0 - sliver;
        const double box_x = high_x ? far_hi.x : far_lo.x, box_z = high_z ? far_hi.z : far_lo.z;
        corners[size_t(corner)] = {near_x + (box_x - near_x) / lambda, far_hi.y,
                                   near_z + (box_z - near_z) / lambda};
      }
    } else {  // the light is too close to the edge for a pyramid: the box of everything
      corners[size_t(corner)] = {high_x ? hi.x : lo.x, far ? hi.y : lo.y, high_z ? hi.z : lo.z};
    }
  }
  Wedge wedge;
  wedge.a = point4(a);
  wedge.b = point4(b);
  wedge.witness = point4(witness);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 local(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y,
                           corner & 4 ? hi.z : lo.z);
    wedge.hull[size_t(corner)] = point4(local.x * x + local.y * y + local.z * z);
  }
  return wedge;
}

}  // namespace

std::vector<Wedge> wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                                    double extrusion) {
  std::vector<Wedge> wedges;
  const AssetLight& light = asset.lights[light_index];
  for (const AssetLoops& table : asset.loops) {
    if (table.light != light_index) continue;
    const AssetMesh& mesh = asset.meshes[table.mesh];
    for (std::uint32_t code : table.edges) {
      const EdgeRecord& edge = mesh.edges[code >> 1];
      const bool reversed = code & 1;
      const std::uint32_t from = reversed ? edge.v1 : edge.v0, to = reversed ? edge.v0 : edge.v1;
      // The lit face runs the edge in the loop's direction.
      const bool f0_runs_loop_way = edge.f0_forward != reversed;
      const auto& face = mesh.triangles[f0_runs_loop_way ? edge.f0 : edge.f1];
      std::uint32_t third = face[0];
      for (std::uint32_t v : face)
        if (v != edge.v0 && v != edge.v1) third = v;
      wedges.push_back(make_wedge(vec(mesh.positions[from]), vec(mesh.positions[to]),
                                  vec(mesh.positions[third]), light, extrusion));
    }
  }
  return wedges;
}

}  // namespace wedge::viewer
