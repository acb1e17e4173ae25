// The wedge hulls (viewer/geometry/penumbra_wedges.h) against their contract, and the horizon
// fraction (viewer/passes/horizon_clip.h) against sampling. Hulls: every point s + t (s - q), s on
// the edge, q in the light (a sphere, or a rectangle's area), 0 <= t <= T, lies inside the hull,
// for lights far from and close to the edge; and the split halves tile the hull.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <numbers>
#include <random>

#include "meshprep/caster.h"
#include "meshprep/scene_build.h"
#include "tests/fixtures/asset_fixtures.h"
#include "tests/fixtures/mesh_fixtures.h"
#include "viewer/geometry/penumbra_wedges.h"
#include "viewer/passes/horizon_clip.h"

namespace wedge::viewer {
namespace {

glm::dvec3 vec(const std::array<float, 4>& p) { return {p[0], p[1], p[2]}; }

// Whether `p` is inside the convex hexahedron, within `slack` metres of each face plane.
bool inside_hull(const Wedge& wedge, const glm::dvec3& p, double slack) {
  glm::dvec3 centre(0);
  for (const auto& corner : wedge.hull) centre += vec(corner) / 8.0;
  for (const auto& face : kHullFaces) {
    const glm::dvec3 a = vec(wedge.hull[size_t(face[0])]), b = vec(wedge.hull[size_t(face[1])]),
                     c = vec(wedge.hull[size_t(face[2])]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) == 0) continue;
    n = glm::normalize(n);
    if (glm::dot(n, centre - a) > 0) n = -n;  // outward
    if (glm::dot(n, p - a) > slack) return false;
  }
  return true;
}

// A random point of the set the hull must hold, for the wedge of edge [a, b].
glm::dvec3 sample_swept_point(const glm::dvec3& a, const glm::dvec3& b, const AssetLight& light,
                              double t_max, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1), signed_unit(-1, 1);
  const glm::dvec3 c(light.position[0], light.position[1], light.position[2]);
  glm::dvec3 q;
  if (light.shape == AssetLightShape::rect) {
    q = c +
        signed_unit(random) * light.half_size[0] *
            glm::dvec3(light.axis_u[0], light.axis_u[1], light.axis_u[2]) +
        signed_unit(random) * light.half_size[1] *
            glm::dvec3(light.axis_v[0], light.axis_v[1], light.axis_v[2]);
  } else {
    do q = {signed_unit(random), signed_unit(random), signed_unit(random)};
    while (glm::dot(q, q) > 1);
    q = c + light.radius * q;
  }
  const glm::dvec3 s = glm::mix(a, b, unit(random));
  return s + unit(random) * t_max * (s - q);
}

bool in_box(const Aabb& box, const glm::dvec3& p) {
  for (size_t axis = 0; axis < 3; ++axis)
    if (p[int(axis)] < box.min[axis] || p[int(axis)] > box.max[axis]) return false;
  return true;
}

// Checks every wedge of the box under `light`: samples out to `extrusion` metres, inside
// the receivers' box when one is given, hold.
void expect_hulls_hold_the_swept_set(const AssetLight& light, const Aabb& receivers = {}) {
  ShadowAsset asset;
  meshprep::CasterReport report;
  asset.meshes.push_back(
      meshprep::prepare_caster("box", testing::box_mesh({-1, 1, -1}, {1, 2, 1}), {}, report));
  asset.lights.push_back(light);
  const std::array<double, 3>& position = light.position;
  const double radius = light.radius;
  asset.loops.push_back(meshprep::loop_table(asset.meshes[0], asset.lights[0], 0, 0));
  const double extrusion = 30;
  const std::vector<Wedge> wedges = wedges_for_light(asset, 0, {0}, {extrusion, receivers}).wedges;
  ASSERT_GE(wedges.size(), 4u);
  std::mt19937 random(7);
  const glm::dvec3 c(position[0], position[1], position[2]);
  for (const Wedge& wedge : wedges) {
    const glm::dvec3 a = vec(wedge.a), b = vec(wedge.b);
    // T so that the nearest point of the edge reaches `extrusion`: t (|s - q|) >= extrusion.
    const double nearest = std::min(glm::length(a - c), glm::length(b - c)) - radius;
    const double t_max = extrusion / std::max(nearest, 1e-3);
    for (int sample = 0; sample < 4000; ++sample) {
      const glm::dvec3 p = sample_swept_point(a, b, asset.lights[0], t_max, random);
      if (glm::length(p - 0.5 * (a + b)) > extrusion) continue;  // beyond what is shaded
      if (!receivers.empty() && !in_box(receivers, p)) continue;
      for (const auto& plane : wedge.planes)  // the shader's test agrees
        ASSERT_LE(plane[0] * p.x + plane[1] * p.y + plane[2] * p.z + plane[3], 1e-4);
      ASSERT_TRUE(inside_hull(wedge, p, 1e-4))
          << "sample " << sample << " at " << p.x << ", " << p.y << ", " << p.z;
    }
  }
}

void expect_hulls_hold_the_swept_set(const std::array<double, 3>& position, double radius,
                                     const Aabb& receivers = {}) {
  expect_hulls_hold_the_swept_set(testing::sphere_light("light", position, radius, 0, 40),
                                  receivers);
}

// A rectangle light at `position` with half sizes (hu, hv), tilted by `tilt` radians about
// its u axis (x) from facing straight down.
AssetLight rect_light(const std::array<double, 3>& position, double hu, double hv, double tilt) {
  AssetLight light = testing::sphere_light("panel", position, std::hypot(hu, hv), 0, 40);
  light.shape = AssetLightShape::rect;
  light.axis_u = {1, 0, 0};
  light.axis_v = {0, std::sin(tilt), -std::cos(tilt)};  // -(u x v) = (0, -cos, -sin)
  light.half_size = {hu, hv};
  return light;
}

TEST(WedgeHulls, HoldTheSweptSetUnderAFarLight) {
  expect_hulls_hold_the_swept_set({0.8, 6, 0.4}, 0.5);
  expect_hulls_hold_the_swept_set(rect_light({0.8, 6, 0.4}, 0.6, 0.3, 0.0));
}

// Far out along an edge's line, the swept set leans back past the edge's own end.
TEST(WedgeHulls, HoldTheSweptSetUnderALowSideLight) {
  expect_hulls_hold_the_swept_set({7, 3.5, 0.3}, 0.5);
  expect_hulls_hold_the_swept_set(rect_light({7, 3.5, 0.3}, 0.5, 0.4, 1.2));
}

TEST(WedgeHulls, HoldTheSweptSetUnderALargeCloseLight) {
  expect_hulls_hold_the_swept_set({0.3, 3.2, 0.2}, 0.9);
  expect_hulls_hold_the_swept_set(rect_light({0.3, 3.2, 0.2}, 1.1, 0.7, 0.3));
}

// The rectangle's hulls are bounded by its corners, not its bounding sphere: for a long
// thin panel along the edge's normal they are much thinner than a sphere light's.
TEST(WedgeHulls, RectangleHullsHugTheOutline) {
  ShadowAsset asset;
  meshprep::CasterReport report;
  asset.meshes.push_back(
      meshprep::prepare_caster("box", testing::box_mesh({-1, 1, -1}, {1, 2, 1}), {}, report));
  const AssetLight panel = rect_light({0, 6, 0}, 1.5, 0.05, 0.0);  // long in x, thin in z
  const AssetLight sphere = testing::sphere_light("ball", {0, 6, 0}, panel.radius, 0, 40);
  const auto volume = [&](const AssetLight& light) {
    asset.lights = {light};
    asset.loops = {meshprep::loop_table(asset.meshes[0], light, 0, 0)};
    double sum = 0;
    for (const Wedge& wedge : wedges_for_light(asset, 0, {0}, {10, {}}).wedges) {
      // The hull's box volume, a proxy for its fill.
      glm::dvec3 lo(1e300), hi(-1e300);
      for (const auto& corner : wedge.hull) {
        lo = glm::min(lo, vec(corner));
        hi = glm::max(hi, vec(corner));
      }
      sum += (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    }
    return sum;
  };
  EXPECT_LT(volume(panel), 0.7 * volume(sphere));
}

// Bounded by the receivers' box (a ground slab just under the box), the hulls still
// hold every swept point in it, and end much closer to the caster.
TEST(WedgeHulls, HoldTheSweptSetInsideTheReceiversBox) {
  Aabb ground;
  ground.add(std::array<double, 3>{-8, -0.01, -8});
  ground.add(std::array<double, 3>{8, 2.5, 8});
  expect_hulls_hold_the_swept_set({0.8, 6, 0.4}, 0.5, ground);
  expect_hulls_hold_the_swept_set({7, 3.5, 0.3}, 0.5, ground);
}

// The pyramid is thin at the edge: far thinner there than the box of the whole set.
TEST(WedgeHulls, AreThinAtTheEdge) {
  ShadowAsset asset;
  meshprep::CasterReport report;
  asset.meshes.push_back(
      meshprep::prepare_caster("box", testing::box_mesh({-1, 1, -1}, {1, 2, 1}), {}, report));
  asset.lights.push_back(testing::sphere_light("light", {0.8, 6, 0.4}, 0.5, 0, 40));
  asset.loops.push_back(meshprep::loop_table(asset.meshes[0], asset.lights[0], 0, 0));
  EXPECT_TRUE(
      wedges_for_light(asset, 0, {}, {30, {}}).wedges.empty());  // no caster drawn, no wedge
  Aabb ground;
  ground.add(std::array<double, 3>{-8, 0, -8});
  ground.add(std::array<double, 3>{8, 2, 8});
  const std::vector<Wedge> bounded = wedges_for_light(asset, 0, {0}, {30, ground}).wedges;
  const std::vector<Wedge> unbounded = wedges_for_light(asset, 0, {0}, {30, {}}).wedges;
  ASSERT_EQ(bounded.size(), unbounded.size());
  for (size_t w = 0; w < bounded.size(); ++w)  // the far side stops near the ground
    EXPECT_LT(glm::length(vec(bounded[w].hull[2]) - vec(bounded[w].a)),
              0.5 * glm::length(vec(unbounded[w].hull[2]) - vec(unbounded[w].a)));
  for (const Wedge& wedge : unbounded) {
    // Corners 0, 1, 4, 5 are the near side (y = 0 in the edge's frame).
    const double near_width = glm::length(vec(wedge.hull[0]) - vec(wedge.hull[4]));
    const double far_width = glm::length(vec(wedge.hull[2]) - vec(wedge.hull[6]));
    EXPECT_LT(near_width, 0.01);
    EXPECT_GT(far_width, 1.0);
  }
}

// The horizon fraction against counting: directions uniform in the cone's solid angle,
// the share above the plane, for lights from small to large and planes through, above
// and below the cone.
TEST(HorizonFraction, MatchesUniformConeSampling) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const double sin_max : {0.1, 0.4, 0.8, 0.97}) {
    for (const double sin_elevation : {-0.9, -0.5, -0.2, 0.0, 0.05, 0.3, 0.6}) {
      const double cos_max = std::sqrt(1 - sin_max * sin_max);
      // The cone around +z; the plane's normal tilted in x-z so n . z = sin(elevation).
      const glm::dvec3 normal(std::sqrt(1 - sin_elevation * sin_elevation), 0, sin_elevation);
      const int samples = 200000;
      int above = 0;
      for (int s = 0; s < samples; ++s) {
        const double cos_theta = 1 - unit(random) * (1 - cos_max);
        const double sin_theta = std::sqrt(1 - cos_theta * cos_theta);
        const double phi = 2 * std::numbers::pi * unit(random);
        const glm::dvec3 d(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
        above += glm::dot(d, normal) > 0;
      }
      const double counted = double(above) / samples;
      EXPECT_NEAR(horizon_fraction(sin_elevation, sin_max), counted, 0.004)
          << "sin_max " << sin_max << ", sin_elevation " << sin_elevation;
    }
  }
}

}  // namespace
}  // namespace wedge::viewer
