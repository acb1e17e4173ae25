// The difference picture's colours and scale (viewer/frame/difference_chart.h): one colour map
// per sign that only darkens as the error grows, white at none, and a scale read off the
// errors themselves.
#include <gtest/gtest.h>

#include <cmath>

#include "viewer/frame/difference_chart.h"

namespace wedge::viewer {
namespace {

TEST(DifferenceChart, EachSignHasItsOwnHueAndDarkensMonotonically) {
  EXPECT_EQ(difference_colour(0), (std::array<std::uint8_t, 3>{255, 255, 255}));
  EXPECT_EQ(difference_colour(-1), (std::array<std::uint8_t, 3>{33, 102, 172}));
  EXPECT_EQ(difference_colour(1), (std::array<std::uint8_t, 3>{178, 24, 43}));
  // Clamped past the scale.
  EXPECT_EQ(difference_colour(-7), difference_colour(-1));
  EXPECT_EQ(difference_colour(3), difference_colour(1));
  for (double sign : {-1.0, 1.0}) {
    std::array<std::uint8_t, 3> previous = difference_colour(0);
    for (int step = 1; step <= 100; ++step) {
      const auto colour = difference_colour(sign * step / 100.0);
      for (size_t c = 0; c < 3; ++c) EXPECT_LE(colour[c], previous[c]) << sign << " " << step;
      EXPECT_LT(colour[0] + colour[1] + colour[2], previous[0] + previous[1] + previous[2] + 1);
      // Too dark is blue-dominant, too bright red-dominant, from the first visible step.
      if (step >= 10) {
        EXPECT_EQ(sign<0, colour[2]> colour[0]) << step;
      }
      previous = colour;
    }
  }
}

// A frame of 1000 surface pixels: 990 exact, 10 off by known amounts; the scale is the
// 99.5th percentile of the errors above 1/1000, rounded up to 1, 2 or 5 times 10^k.
TEST(DifferenceChart, TheScaleIsANiceCeilingOfTheVisibleErrors) {
  FrameResult frame;
  frame.width = 1000;
  frame.height = 1;
  frame.positions.assign(4 * 1000, 0.0f);
  frame.visibility = {std::vector<float>(1000, 0.5f)};
  FloatImage reference;
  reference.width = 1000;
  reference.height = 1;
  reference.channel_names = {"V0"};
  reference.channels = {std::vector<float>(1000, 0.5f)};
  AssetLight light;
  const std::vector<AssetLight> lights = {light};
  EXPECT_EQ(difference_scale(frame, reference, lights), 0.01);  // nothing visible: the floor
  for (int i = 0; i < 10; ++i) reference.channels[0][size_t(i)] = 0.5f - 0.03f * float(i + 1);
  // Errors 0.03 to 0.30; the 99.5th percentile of the ten is the largest, 0.30 -> 0.5.
  EXPECT_DOUBLE_EQ(difference_scale(frame, reference, lights), 0.5);
  for (int i = 0; i < 10; ++i) reference.channels[0][size_t(i)] = 0.5f - 0.0031f;
  EXPECT_DOUBLE_EQ(difference_scale(frame, reference, lights), 0.01);
  for (int i = 0; i < 10; ++i) reference.channels[0][size_t(i)] = 0.5f + 0.15f;
  EXPECT_DOUBLE_EQ(difference_scale(frame, reference, lights), 0.2);
  // Pixels the light does not reach do not count.
  std::vector<AssetLight> ranged = lights;
  ranged[0].position = {100, 0, 0};
  ranged[0].range = 1;
  EXPECT_EQ(difference_scale(frame, reference, ranged), 0.01);
}

}  // namespace
}  // namespace wedge::viewer
