#include "viewer/geometry/penumbra_wedges.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <limits>

#include "core/geometry.h"

namespace wedge::viewer {

namespace {

// The closest distance from `c` to the segment [a, b].
double distance_to_segment(const glm::dvec3& c, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0 ? glm::clamp(glm::dot(c - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(a + t * ab - c);
}

// What the rays s + t (s - q) start from: q ranges over the light, a sphere (centre,
// radius) or a rectangle (its four corners; docs/scenes.md section 9), and `bound` is the
// radius of a sphere about the centre that holds it.
struct LightOutline {
  glm::dvec3 center{0.0};
  double bound = 0;                 ///< the sphere's radius, or the rectangle's bounding one
  std::vector<glm::dvec3> corners;  ///< a rectangle's corners; empty for a sphere
  glm::dvec3 lo{0.0}, hi{0.0};      ///< the light's box
};

LightOutline outline_of(const AssetLight& light) {
  LightOutline outline;
  outline.center = {light.position[0], light.position[1], light.position[2]};
  outline.bound = light.radius;
  if (light.shape == AssetLightShape::rect) {
    const glm::dvec3 u(light.axis_u[0], light.axis_u[1], light.axis_u[2]);
    const glm::dvec3 v(light.axis_v[0], light.axis_v[1], light.axis_v[2]);
    for (const double x : {-1.0, 1.0})
      for (const double y : {-1.0, 1.0})
        outline.corners.push_back(outline.center + x * light.half_size[0] * u +
                                  y * light.half_size[1] * v);
    outline.lo = outline.hi = outline.corners[0];
    for (const glm::dvec3& corner : outline.corners) {
      outline.lo = glm::min(outline.lo, corner);
      outline.hi = glm::max(outline.hi, corner);
    }
  } else {
    outline.lo = outline.center - light.radius;
    outline.hi = outline.center + light.radius;
  }
  return outline;
}

// The t past which every ray s + t (s - q) has left `box` through some axis along which
// all of them move the same way (infinity when there is none): each coordinate is linear
// in t, so the slowest ray from the farthest start bounds it.
double exit_parameter(const glm::dvec3& a, const glm::dvec3& b, const LightOutline& light,
                      const Aabb& box) {
  double t_exit = std::numeric_limits<double>::infinity();
  if (box.empty()) return t_exit;
  for (int axis = 0; axis < 3; ++axis) {
    const double s_lo = std::min(a[axis], b[axis]), s_hi = std::max(a[axis], b[axis]);
    const double d_lo = s_lo - light.hi[axis], d_hi = s_hi - light.lo[axis];
    if (d_lo > 0) t_exit = std::min(t_exit, std::max(0.0, box.max[size_t(axis)] - s_lo) / d_lo);
    if (d_hi < 0) t_exit = std::min(t_exit, std::max(0.0, s_hi - box.min[size_t(axis)]) / -d_hi);
  }
  return t_exit;
}

// Where a wedge's hull must reach, in the edge's own frame: x along the edge, y along
// the mean extrusion direction, z = x cross y; and the far points, widened by `widen`,
// whose convex hull with the edge holds every receiver point with E != 0: for a sphere
// the segment (1 + T)[a, b] - T c widened by T r, for a rectangle the eight points
// (1 + T) s - T q, s an endpoint and q a corner (the planes through the edge that touch
// the outline pass through them).
struct WedgeFrame {
  glm::dvec3 x, y, z;
  std::vector<glm::dvec3> far_points;
  double widen = 0;
};

WedgeFrame wedge_frame(const glm::dvec3& a, const glm::dvec3& b, const LightOutline& light,
                       const WedgeReach& reach) {
  // s + t (s - q) lies within t * (|s - c| + bound) of s; T makes the nearest part of the
  // edge reach `extrusion` metres, which bounds every point the shading can see, unless
  // every ray has left the receivers' box before that.
  const glm::dvec3& c = light.center;
  const double clearance = std::max(1e-6, distance_to_segment(c, a, b) - light.bound);
  const double t_max =
      std::min(reach.extrusion / clearance, exit_parameter(a, b, light, reach.receivers));
  WedgeFrame frame;
  if (light.corners.empty()) {
    frame.far_points = {(1 + t_max) * a - t_max * c, (1 + t_max) * b - t_max * c};
    frame.widen = t_max * light.bound;
  } else {
    for (const glm::dvec3& s : {a, b})
      for (const glm::dvec3& q : light.corners)
        frame.far_points.push_back((1 + t_max) * s - t_max * q);
  }
  frame.x = glm::length(b - a) == 0 ? glm::dvec3(1, 0, 0) : glm::normalize(b - a);
  glm::dvec3 far_centre(0.0);
  for (const glm::dvec3& p : frame.far_points) far_centre += p / double(frame.far_points.size());
  glm::dvec3 y = far_centre - 0.5 * (a + b);
  y = y - glm::dot(y, frame.x) * frame.x;
  frame.y = glm::length(y) < 1e-12 ? orthonormal_basis(frame.x).u : glm::normalize(y);
  frame.z = glm::cross(frame.x, frame.y);
  return frame;
}

// The hull's eight corners in the frame's coordinates (corner = x + 2y + 4z): a
// truncated pyramid from a sliver around the edge out to the far points' box, or the
// box of both when the light is too close to the edge for a pyramid.
std::array<glm::dvec3, 8> hull_corners(const WedgeFrame& frame, const glm::dvec3& a,
                                       const glm::dvec3& b) {
  glm::dvec3 lo(1e300), hi(-1e300);
  auto include = [&](const glm::dvec3& p, double grow) {
    const glm::dvec3 local(glm::dot(p, frame.x), glm::dot(p, frame.y), glm::dot(p, frame.z));
    lo = glm::min(lo, local - grow);
    hi = glm::max(hi, local + grow);
  };
  for (const glm::dvec3& p : frame.far_points) include(p, frame.widen);
  const glm::dvec3 far_lo = lo, far_hi = hi;  // the box of the far points
  include(a, 0);
  include(b, 0);
  // The edge sits at one (y, z) of the frame (y and z are normal to it). A truncated
  // pyramid from a sliver around the edge out to the far points is much thinner near the
  // edge than the box of both, which saves fill; it holds the far points when its cross-
  // section at the far points' near side already spans the far points' box.
  const double y0 = glm::dot(a, frame.y), z0 = glm::dot(a, frame.z);
  const double x_lo = std::min(glm::dot(a, frame.x), glm::dot(b, frame.x)),
               x_hi = std::max(glm::dot(a, frame.x), glm::dot(b, frame.x));
  const double sliver = 1e-4 * std::max(1.0, glm::length(b - a));
  const double lambda = (far_lo.y - y0) / (far_hi.y - y0);  // where the far points' box starts
  std::array<glm::dvec3, 8> corners;
  for (int corner = 0; corner < 8; ++corner) {
    const bool high_x = corner & 1, far = corner & 2, high_z = corner & 4;
    if (lambda > 0.05) {
      if (!far) {
        corners[size_t(corner)] = {high_x ? x_hi : x_lo, y0, high_z ? z0 + sliver : z0 - sliver};
      } else {
        // A side is linear in y, so it holds the far points' box over [far_lo.y, far_hi.y]
        // when it does at both ends: near + lambda (far - near) and far itself past the
        // box bound, per side.
        const double near_x = high_x ? x_hi : x_lo, near_z = high_z ? z0 + sliver : z0 - sliver;
        const double box_x = high_x ? far_hi.x : far_lo.x, box_z = high_z ? far_hi.z : far_lo.z;
        const double side_x = high_x ? 1.0 : -1.0, side_z = high_z ? 1.0 : -1.0;
        const double far_x =
            side_x * std::max(side_x * box_x, side_x * (near_x + (box_x - near_x) / lambda));
        const double far_z =
            side_z * std::max(side_z * box_z, side_z * (near_z + (box_z - near_z) / lambda));
        corners[size_t(corner)] = {far_x, far_hi.y, far_z};
      }
    } else {  // the light is too close to the edge for a pyramid: the box of everything
      corners[size_t(corner)] = {high_x ? hi.x : lo.x, far ? hi.y : lo.y, high_z ? hi.z : lo.z};
    }
  }
  return corners;
}

// The hull's six face planes (n, d), n outward and of unit length, from its world
// corners; a flat face holds nothing back and gets a plane every point is inside of.
std::array<std::array<float, 4>, 6> hull_planes(const std::array<glm::dvec3, 8>& world) {
  glm::dvec3 centre(0);
  for (const glm::dvec3& corner : world) centre += corner / 8.0;
  std::array<std::array<float, 4>, 6> planes;
  for (size_t face = 0; face < 6; ++face) {
    const glm::dvec3& p0 = world[size_t(kHullFaces[face][0])];
    // Newell's normal: robust for the sliver faces at the edge.
    glm::dvec3 n = newell_normal(4, [&](size_t k) { return world[size_t(kHullFaces[face][k])]; });
    if (glm::length(n) == 0) {
      planes[face] = {0, 0, 0, -1};
      continue;
    }
    n = glm::normalize(n);
    if (glm::dot(n, centre - p0) > 0) n = -n;
    planes[face] = {float(n.x), float(n.y), float(n.z), float(-glm::dot(n, p0))};
  }
  return planes;
}

// The wedge of edge [a, b] with the hull whose world corners are `world`.
Wedge wedge_with_hull(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& witness,
                      const std::array<glm::dvec3, 8>& world) {
  Wedge wedge;
  wedge.a = point4(a);
  wedge.b = point4(b);
  wedge.witness = point4(witness);
  for (size_t corner = 0; corner < 8; ++corner) wedge.hull[corner] = point4(world[corner]);
  wedge.planes = hull_planes(world);
  return wedge;
}

Wedge make_wedge(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& witness,
                 const LightOutline& light, const WedgeReach& reach) {
  const WedgeFrame frame = wedge_frame(a, b, light, reach);
  const std::array<glm::dvec3, 8> corners = hull_corners(frame, a, b);
  std::array<glm::dvec3, 8> world;
  for (size_t corner = 0; corner < 8; ++corner) {
    const glm::dvec3& local = corners[corner];
    world[corner] = local.x * frame.x + local.y * frame.y + local.z * frame.z;
  }
  return wedge_with_hull(a, b, witness, world);
}

}  // namespace

Wedge edge_wedge(const AssetLight& light, const glm::dvec3& a, const glm::dvec3& b,
                 const glm::dvec3& witness, const WedgeReach& reach) {
  return make_wedge(a, b, witness, outline_of(light), reach);
}

Wedge box_wedge(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& witness,
                const Aabb& box) {
  std::array<glm::dvec3, 8> world;
  for (size_t corner = 0; corner < 8; ++corner) {
    world[corner] = {corner & 1 ? box.max[0] : box.min[0], corner & 2 ? box.max[1] : box.min[1],
                     corner & 4 ? box.max[2] : box.min[2]};
  }
  return wedge_with_hull(a, b, witness, world);
}

LightWedges wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                             const std::vector<std::uint32_t>& casters, const WedgeReach& reach) {
  LightWedges result;
  const LightOutline light = outline_of(asset.lights[light_index]);
  std::vector<bool> drawn(asset.meshes.size(), false);
  for (std::uint32_t mesh : casters) drawn[mesh] = true;
  for (const AssetLoops& table : asset.loops) {
    if (table.light != light_index || !drawn[table.mesh]) continue;
    const AssetMesh& mesh = asset.meshes[table.mesh];
    for (size_t loop = 0; loop + 1 < table.offsets.size(); ++loop) {
      result.loops.push_back({table.mesh, result.wedges.size(),
                              table.offsets[loop + 1] - table.offsets[loop],
                              (table.flags[loop] & 1) != 0, table.offsets.size() - 1});
      for (std::uint32_t e = table.offsets[loop]; e < table.offsets[loop + 1]; ++e) {
        const std::uint32_t code = table.edges[e];
        const EdgeRecord& edge = mesh.edges[code >> 1];
        const bool reversed = code & 1;
        const std::uint32_t from = reversed ? edge.v1 : edge.v0, to = reversed ? edge.v0 : edge.v1;
        // The lit face runs the edge in the loop's direction.
        const bool f0_runs_loop_way = edge.f0_forward != reversed;
        const auto& face = mesh.triangles[f0_runs_loop_way ? edge.f0 : edge.f1];
        std::uint32_t third = face[0];
        for (std::uint32_t v : face)
          if (v != edge.v0 && v != edge.v1) third = v;
        result.wedges.push_back(make_wedge(vec(mesh.positions[from]), vec(mesh.positions[to]),
                                           vec(mesh.positions[third]), light, reach));
      }
    }
  }
  return result;
}

}  // namespace wedge::viewer
