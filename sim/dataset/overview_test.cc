// The bird's-eye overview against the floor plan it draws.
#include "sim/dataset/overview.h"

#include <gtest/gtest.h>

#include "sim/testing/test_scenarios.h"

namespace sim {
namespace {

TEST(Overview, FloorBoxRobotAndMarginWhereThePlanPutsThem) {
  Scenario s = testing::StraightCorridor(10.0, 2.0, 2.7, 5.0);
  testing::AddStaticBox(s, 7, Vec2(7.5, 0.4), Vec3(0.6, 0.5, 0.9), 0.0);
  s.duration_s = 0.2;
  const mmvo::ImageRgb image = RenderOverview(s);  // 40 px/m, 1 m margin
  ASSERT_EQ(image.width, 480);                     // (10 + 2) m
  ASSERT_EQ(image.height, 160);                    // (2 + 2) m
  auto at = [&](double x, double y) {              // world point to pixel, +y up
    return image.pixels[size_t(int((2.0 - y) * 40)) * image.width + size_t(int((x + 1) * 40))];
  };
  EXPECT_EQ(at(2.0, -0.5), (mmvo::Rgb8{0xE6, 0xE6, 0xE6})) << "floor";
  EXPECT_EQ(at(2.0, 1.6), (mmvo::Rgb8{0xFF, 0xFF, 0xFF})) << "outside the walls";
  EXPECT_EQ(at(7.5, 0.4), (mmvo::Rgb8{0xE1, 0x57, 0x59})) << "the first mover's colour";
  EXPECT_EQ(at(5.05, 0.0), (mmvo::Rgb8{0x20, 0xA0, 0x40})) << "the robot at the start";
  EXPECT_EQ(at(2.0, 1.0 + 0.01), (mmvo::Rgb8{0x30, 0x30, 0x30})) << "the wall line";
}

}  // namespace
}  // namespace sim
