// The Bullet sweep: what it must catch (boxes overlapping, a box in a pillar, the robot driving
// into a box, with the time), what it must let through (the paper scenarios, bodies resting on
// the floor, boxes side by side), and the same answer every time.
#include "sim/physics/collision_check.h"

#include <gtest/gtest.h>

#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "sim/testing/test_scenarios.h"
#include "sim/world/world.h"

namespace sim {
namespace {

std::optional<Overlap> Find(const Scenario& s) { return FindOverlap(s); }

Scenario Corridor() { return testing::StraightCorridor(12.0, 2.4, 2.7, 3.0); }

TEST(CollisionCheck, ThePaperScenariosAreFreeOfOverlaps) {
  for (const char* name : {"seq1_l_shaped_static", "seq2_s_shaped_static", "seq3_l_shaped_one_box",
                           "seq4_s_shaped_one_box", "seq5_forward_back_two_boxes"}) {
    const Scenario s = LoadScenario(std::string("scenarios/paper/") + name + ".yaml");
    const auto overlap = Find(s);
    EXPECT_FALSE(overlap) << name << ": " << overlap->first << " and " << overlap->second << " at "
                          << overlap->time_s << " s";
  }
}

TEST(CollisionCheck, BoxesSideBySideAndOnTheFloorAreNotOverlaps) {
  Scenario s = Corridor();
  testing::AddStaticBox(s, 1, Vec2(6.0, 0.0), Vec3(0.6, 0.6, 1.0), 0.0);
  testing::AddStaticBox(s, 2, Vec2(6.602, 0.0), Vec3(0.6, 0.6, 1.0), 0.0);  // 2 mm gap
  EXPECT_FALSE(Find(s));
}

TEST(CollisionCheck, OverlappingBoxesAreNamedWithTheTime) {
  Scenario s = Corridor();
  testing::AddStaticBox(s, 1, Vec2(6.0, 0.0), Vec3(0.6, 0.6, 1.0), 0.0);
  testing::AddStaticBox(s, 2, Vec2(6.5, 0.1), Vec3(0.6, 0.6, 1.0), 0.3);
  const auto overlap = Find(s);
  ASSERT_TRUE(overlap);
  EXPECT_EQ(overlap->first, "mover 'box1' (id 1)");
  EXPECT_EQ(overlap->second, "mover 'box2' (id 2)");
  EXPECT_EQ(overlap->time_s, 0.0);
  EXPECT_GT(overlap->depth_m, 0.05);
}

TEST(CollisionCheck, ABoxInAPillarHitsTheStaticWorld) {
  Scenario s = Corridor();
  Prop pillar;
  pillar.type = Prop::Type::kPillar;
  pillar.corridor = "main";
  pillar.side = 1;
  pillar.at_m = 8.0;
  pillar.width_m = 0.4;
  pillar.depth_m = 0.4;
  pillar.height_m = 2.7;
  pillar.elevation_m = 1.35;
  s.floor_plan.props.push_back(pillar);
  testing::AddStaticBox(s, 3, Vec2(8.0, 0.75), Vec3(0.4, 0.4, 1.0), 0.0);  // pillar: y 0.8-1.2
  const auto overlap = Find(s);
  ASSERT_TRUE(overlap);
  EXPECT_EQ(overlap->first, "mover 'box3' (id 3)");
  EXPECT_EQ(overlap->second, "the static world");
}

TEST(CollisionCheck, TheRobotDrivingIntoABoxIsCaughtWhenItsFrontReachesIt) {
  Scenario s = Corridor();
  s.robot.path = {Vec2(3, 0), Vec2(11, 0)};
  s.robot.start_delay_s = 0;
  s.duration_s = 20;
  testing::AddStaticBox(s, 4, Vec2(8.0, 0.0), Vec3(0.6, 0.6, 1.0), 0.0);
  const auto overlap = Find(s);
  ASSERT_TRUE(overlap);
  EXPECT_EQ(overlap->first, "the robot");
  EXPECT_EQ(overlap->second, "mover 'box4' (id 4)");
  // The robot's front (0.25 m ahead of its base) meets the box's face at x = 7.7 m.
  const RobotMotion robot(s.robot, s.duration_s);
  const double front = robot.PoseAt(overlap->time_s).translation().x() + 0.25;
  EXPECT_GT(front, 7.7 + 0.005);
  EXPECT_LT(front, 7.7 + 0.005 + 0.5 * 0.02 + 0.005) << "within one step of the contact";
  const auto again = Find(s);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->time_s, overlap->time_s);
  EXPECT_EQ(again->depth_m, overlap->depth_m);
}

TEST(CollisionCheck, FrameSourceRefusesAnOverlappingScenario) {
  Scenario s = Corridor();
  testing::AddStaticBox(s, 1, Vec2(6.0, 0.0), Vec3(0.6, 0.6, 1.0), 0.0);
  testing::AddStaticBox(s, 2, Vec2(6.3, 0.0), Vec3(0.6, 0.6, 1.0), 0.0);
  try {
    FrameSource source(s, false);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("mover 'box1' (id 1) and mover 'box2' (id 2) "
                                         "interpenetrate by"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("at t = 0 s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sim
