// The window's light outline and light turning (viewer/frame/light_outline.h), on the CPU: the
// outline's pixels are where the camera projects the rectangle's edges, and turning keeps
// the light's frame orthonormal and turns its emission as asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/fixtures/asset_fixtures.h"
#include "viewer/camera.h"
#include "viewer/frame/light_outline.h"

namespace wedge::viewer {
namespace {

AssetLight panel() {
  AssetLight light = testing::sphere_light("panel", {0, 2, 0}, std::hypot(1.0, 0.5), 0, 40);
  light.shape = AssetLightShape::rect;
  light.axis_u = {1, 0, 0};
  light.axis_v = {0, 1, 0};  // in the plane z = 0, emitting away from a camera on +z
  light.half_size = {1.0, 0.5};
  return light;
}

bool yellow(const std::vector<std::uint8_t>& rgb, int width, int x, int y) {
  const std::uint8_t* p = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
  return p[0] == 255 && p[1] == 220 && p[2] == 0;
}

TEST(LightOutline, DrawsTheRectangleWhereTheCameraSeesIt) {
  ShadowAsset asset;
  asset.lights = {panel(), testing::sphere_light("sun", {0, 9, 0}, 0.5, 0, 40)};
  Camera camera;
  camera.eye = {0, 2, 6};
  camera.target = {0, 2, 0};
  const int width = 200, height = 100;
  const glm::mat4 vp = camera.view_projection(double(width) / height);
  std::vector<std::uint8_t> rgb(size_t(3) * width * height, 0);
  draw_light_outlines(rgb, width, height, vp, asset);
  // Every corner's projection is on the outline (within a pixel), the middle is not.
  const auto project = [&](glm::dvec3 p) {
    const glm::dvec4 c = glm::dmat4(vp) * glm::dvec4(p, 1);
    return glm::dvec2((c.x / c.w * 0.5 + 0.5) * width, (0.5 - c.y / c.w * 0.5) * height);
  };
  for (const glm::dvec3 corner : {glm::dvec3(-1, 1.5, 0), glm::dvec3(1, 1.5, 0),
                                  glm::dvec3(1, 2.5, 0), glm::dvec3(-1, 2.5, 0)}) {
    const glm::dvec2 at = project(corner);
    bool found = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        found = found || yellow(rgb, width, int(at.x) + dx, int(at.y) + dy);
    EXPECT_TRUE(found) << corner.x << ", " << corner.y;
  }
  const glm::dvec2 inside = project({0.5, 2.25, 0});
  EXPECT_FALSE(yellow(rgb, width, int(inside.x), int(inside.y)));
  size_t drawn = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) drawn += rgb[i] == 255;
  EXPECT_GT(drawn, 100u);  // four edges of tens of pixels
  EXPECT_LT(drawn, 1000u);
  // Behind the eye: nothing.
  std::vector<std::uint8_t> behind(rgb.size(), 0);
  asset.lights[0].position = {0, 2, 12};
  draw_light_outlines(behind, width, height, vp, asset);
  EXPECT_EQ(std::count(behind.begin(), behind.end(), 255), 0);
}

TEST(LightOutline, TurningKeepsTheFrameOrthonormal) {
  AssetLight light = panel();
  for (int step = 0; step < 1000; ++step) turn_light(light, 0.01, 0.013);
  const glm::dvec3 u(light.axis_u[0], light.axis_u[1], light.axis_u[2]);
  const glm::dvec3 v(light.axis_v[0], light.axis_v[1], light.axis_v[2]);
  EXPECT_NEAR(glm::length(u), 1, 1e-12);
  EXPECT_NEAR(glm::length(v), 1, 1e-12);
  EXPECT_NEAR(glm::dot(u, v), 0, 1e-12);
  // A quarter turn of tilt about u takes v = +y to +z: the emission -(u x v) from -z to +y.
  AssetLight quarter = panel();
  turn_light(quarter, 0, std::numbers::pi / 2);
  EXPECT_NEAR(quarter.axis_v[2], 1, 1e-12);
  // Spheres do not turn.
  AssetLight sun = testing::sphere_light("sun", {0, 9, 0}, 0.5, 0, 40);
  turn_light(sun, 1, 1);
  EXPECT_EQ(sun.axis_v, (std::array<double, 3>{0, 1, 0}));
}

}  // namespace
}  // namespace wedge::viewer
