#include "sim/world/world.h"

#include <gtest/gtest.h>

#include "sim/scenario/scenario_yaml.h"
#include "sim/testing/test_scenarios.h"
#include "sim/world/floor_outline.h"
#include "sim/world/validate.h"

namespace sim {
namespace {

Scenario LShape() {
  Scenario s = testing::StraightCorridor();
  s.floor_plan.corridors[0].centre_line = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 8)};
  return s;
}

TEST(FloorOutline, StraightCorridorIsItsRectangle) {
  const FloorOutline outline = BuildFloorOutline(testing::StraightCorridor().floor_plan);
  ASSERT_EQ(outline.loops.size(), 1u);
  EXPECT_EQ(outline.loops[0].size(), 4u);
  EXPECT_TRUE(outline.Contains(Vec2(5, 0.9)));
  EXPECT_FALSE(outline.Contains(Vec2(5, 1.1)));
  EXPECT_FALSE(outline.Contains(Vec2(-0.1, 0)));
  EXPECT_NEAR(outline.DistanceToWall(Vec2(5, 0.25)), 0.75, 1e-4);
}

TEST(FloorOutline, LShapeHasAMitredOuterCorner) {
  const FloorOutline outline = BuildFloorOutline(LShape().floor_plan);
  ASSERT_EQ(outline.loops.size(), 1u);
  EXPECT_EQ(outline.loops[0].size(), 6u);
  EXPECT_TRUE(outline.Contains(Vec2(10.9, -0.9)));  // the outer corner square is floor
  EXPECT_FALSE(outline.Contains(Vec2(8.9, 1.1)));   // beyond the inner corner is wall
}

TEST(FloorOutline, OpenAreaJoinsItsCorridor) {
  Scenario s = testing::StraightCorridor();
  OpenArea hall;
  hall.centre = Vec2(12, 0);
  hall.size = Vec2(6, 6);
  s.floor_plan.open_areas.push_back(hall);
  const FloorOutline outline = BuildFloorOutline(s.floor_plan);
  ASSERT_EQ(outline.loops.size(), 1u);
  EXPECT_TRUE(outline.Contains(Vec2(12, 2.5)));
  EXPECT_TRUE(outline.Contains(Vec2(9.5, 0)));
}

TEST(World, WallsFloorCeilingAndLightsAreBuilt) {
  const World world = BuildWorld(LShape());
  EXPECT_GT(world.static_mesh.triangles.size(), 20u);
  EXPECT_EQ(world.static_mesh.faces.size(), world.static_mesh.triangles.size());
  EXPECT_FALSE(world.lights.empty());
  for (const PointLight& light : world.lights) EXPECT_NEAR(light.position.z(), 2.7 - 0.052, 1e-4);
  for (const Face& face : world.static_mesh.faces) {
    ASSERT_LT(face.material, world.materials.size());
    EXPECT_NEAR(face.normal.norm(), 1.0, 1e-5);
  }
}

TEST(World, PropOffTheWallIsAnErrorNamingItsLine) {
  Scenario s = testing::StraightCorridor();
  Prop poster;
  poster.where = "test.yaml:12:7";
  poster.corridor = "main";
  poster.at_m = 10.2;  // past the corridor's end
  s.floor_plan.props.push_back(poster);
  try {
    BuildWorld(s);
    FAIL() << "no error for a prop past the corridor end";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:12:7"), std::string::npos) << e.what();
  }
}

TEST(Validate, MoverStartingInsideAWallIsAnErrorNamingItsLine) {
  Scenario s = testing::StraightCorridor();
  testing::AddStaticBox(s, 3, Vec2(7, 0.9), Vec3(0.5, 0.5, 1.0), 0.0);  // reaches y = 1.15
  s.movers[0].where = "test.yaml:40:5";
  const World world = BuildWorld(s);
  const RobotMotion robot(s.robot, s.duration_s);
  try {
    CheckScenarioGeometry(s, world.outline, robot);
    FAIL() << "no error for a mover inside a wall";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.yaml:40:5"), std::string::npos) << what;
    EXPECT_NE(what.find("where it starts"), std::string::npos) << what;
  }
}

TEST(Validate, RobotOutsideTheFloorIsAnError) {
  Scenario s = testing::StraightCorridor();
  s.robot.path = {Vec2(5, 0.95), Vec2(6, 0.95)};
  s.robot.where = "test.yaml:30:3";
  const World world = BuildWorld(s);
  const RobotMotion robot(s.robot, s.duration_s);
  EXPECT_THROW(CheckScenarioGeometry(s, world.outline, robot), ScenarioError);
}

}  // namespace
}  // namespace sim
