#include "lutgen/projection.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <tuple>

#include "core/geometry.h"

namespace wedge {

std::optional<CommonPlaneFrame> common_plane_frame(glm::dvec3 p, const SphereLight& light) {
  const glm::dvec3 to_light = light.center - p;
  const double distance = glm::length(to_light);
  if (!(distance > light.radius)) return std::nullopt;
  CommonPlaneFrame frame;
  frame.fragment = p;
  frame.center = light.center;
  frame.distance = distance;
  frame.w = to_light / distance;
  // Any orthonormal (u, v) works: the disk's coverage is rotation invariant. The one
  // basis (core/geometry.h) is the GPU's too, so the two projections agree point for point.
  const OrthonormalBasis basis = orthonormal_basis(frame.w);
  frame.u = basis.u;
  frame.v = basis.v;
  const double r = light.radius;
  frame.rho = r * distance / std::sqrt((distance - r) * (distance + r));
  const double magnitude = distance + glm::length(p) + glm::length(light.center);
  frame.snap_radius =
      kCentreSnapUlps * std::numeric_limits<double>::epsilon() * magnitude / frame.rho;
  return frame;
}

Loop3 clip_loop(const Loop3& loop, const std::function<double(glm::dvec3)>& height) {
  Loop3 result;
  for (size_t i = 0, n = loop.size(); i < n; ++i) {
    const glm::dvec3 p = loop[i];
    const glm::dvec3 q = loop[(i + 1) % n];
    const double sp = height(p);
    const double sq = height(q);
    if (sp >= 0) result.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      // From the lexicographically smaller endpoint, so that two faces sharing this
      // edge (traversed in opposite directions) get the bit-identical crossing point and
      // their edge terms still cancel.
      const bool from_p = std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
      result.push_back(from_p ? p + (q - p) * (sp / (sp - sq)) : q + (p - q) * (sq / (sq - sp)));
    }
  }
  return result;
}

bool clip_segment(glm::dvec3& a, glm::dvec3& b, const std::function<double(glm::dvec3)>& height) {
  const double ha = height(a), hb = height(b);
  if (ha < 0 && hb < 0) return false;
  if (ha < 0) a = a + (b - a) * (ha / (ha - hb));
  if (hb < 0) b = b + (a - b) * (hb / (hb - ha));
  return true;
}

Loop3 clip_in_front(const CommonPlaneFrame& frame, const Loop3& loop) {
  // Keep depth along w of at least a tiny fraction of D so the central projection is
  // finite; a vertex there projects far outside the light, where E no longer changes.
  const double near = 1e-9 * frame.distance;
  return clip_loop(loop,
                   [&](glm::dvec3 q) { return glm::dot(q - frame.fragment, frame.w) - near; });
}

Polygon2 project_to_common_plane(const CommonPlaneFrame& frame, const Loop3& clipped_loop) {
  // A vertex on the line from the fragment through the light's centre projects to O in
  // exact arithmetic, but rounding leaves it a few ulps of D (or of the coordinates) away,
  // in a direction that is noise. E is singular at an endpoint on O, so that noise would
  // give the faces of a mesh sharing the vertex inconsistent values and break the tie
  // rule (docs/scenes.md section 7). Snap such vertices to exactly O, where the symbolic
  // perturbation decides; moving a vertex by this much changes coverage by as little.
  Polygon2 result;
  result.reserve(clipped_loop.size());
  for (const glm::dvec3& q : clipped_loop) {
    const glm::dvec3 ray = q - frame.fragment;
    const glm::dvec3 on_plane = ray * (frame.distance / glm::dot(ray, frame.w));
    const glm::dvec3 offset = on_plane - (frame.center - frame.fragment);
    const glm::dvec2 projected(glm::dot(offset, frame.u) / frame.rho,
                               glm::dot(offset, frame.v) / frame.rho);
    result.push_back(glm::length(projected) <= frame.snap_radius ? glm::dvec2(0.0) : projected);
  }
  return result;
}

ThesisEdge project_thesis_edge(glm::dvec3 p, const SphereLight& light, glm::dvec3 e0,
                               glm::dvec3 e1) {
  // Unit-sphere space: scale everything by 1/R (thesis eq. 4.2).
  const double scale = 1.0 / light.radius;
  const glm::dvec3 fragment = p * scale;
  const glm::dvec3 center = light.center * scale;
  const glm::dvec3 a = e0 * scale;
  const glm::dvec3 b = e1 * scale;
  ThesisEdge edge;
  const glm::dvec3 normal_raw = glm::cross(a - fragment, b - fragment);
  const double normal_length = glm::length(normal_raw);
  if (!(normal_length > 0)) return edge;  // edge collinear with the fragment: no plane
  const glm::dvec3 geo_normal = normal_raw / normal_length;
  edge.d0 = glm::dot(center - a, geo_normal);
  const glm::dvec3 base = center - edge.d0 * geo_normal;
  const glm::dvec3 towards_fragment = fragment - base;
  const double towards_length = glm::length(towards_fragment);
  if (!(towards_length > 0)) return edge;
  const glm::dvec3 light_normal = towards_fragment / towards_length;
  const glm::dvec3 a_projected = a - glm::dot(a - base, light_normal) * light_normal;
  const glm::dvec3 b_projected = b - glm::dot(b - base, light_normal) * light_normal;
  const glm::dvec3 base_to_a = a_projected - base;
  const glm::dvec3 base_to_b = b_projected - base;
  edge.d1 = glm::length(base_to_a);
  edge.d2 = glm::length(base_to_b);
  edge.same = glm::dot(base_to_a, base_to_b) > 0;  // a zero product counts as "diff" (thesis 4.2.2)
  return edge;
}

std::pair<glm::dvec2, glm::dvec2> thesis_edge_segment(const ThesisEdge& edge) {
  const double height = std::abs(edge.d0);
  return {{edge.same ? edge.d1 : -edge.d1, height}, {edge.d2, height}};
}

}  // namespace wedge
